//! The frequency response of any linear model ([`LinearSystem`]), written once: at each
//! frequency the dynamic stiffness K − ω²M + iωC is solved for the road input (each wheel's
//! delayed by its own time) and every output formed from the result.
//!
//! ```text
//! s = iω,  u_j = e^(−iωτ_j)                        (unit road displacement at the front wheel)
//! (K + sC + s²M) Z = (B_d + s B_v) u              (Gaussian elimination, partial pivoting)
//! H = (C_d + s C_v + s² C_a) Z + (D_d + s D_v) u   per output
//! ```
//!
//! A result keeps the complex H of every output and its magnitude; phases are unwrapped from
//! H when asked ([`Curve::phase_deg`]: a page shows one output's phase at a time). Its peaks
//! are the resonances ([`resonances`]), each refined to the zero of a slope
//! ([`transfer_and_slope`]). The quarter car's closed-form transfer functions are this path's
//! test oracle (`crate::quarter_car::linear`).
//!
//! Files: `factor.rs` (the elimination), `transfer.rs` (every output at one frequency, and one
//! with its slope), `resonances.rs` (the peaks and the envelope), `response.rs` (what a
//! response holds), `grid.rs` (the frequencies); here the sweeps that use them.

mod factor;
mod grid;
mod resonances;
mod response;
mod transfer;

pub use factor::solve;
pub use grid::{DEFAULT_FROM_HZ, DEFAULT_N_POINTS, DEFAULT_TO_HZ, FrequencyGrid, MAX_FREQ_HZ, MAX_POINTS, MIN_FREQ_HZ};
pub use resonances::resonances;
pub use response::{Curve, Frf, Peak};
pub use transfer::{dof_response, transfer, transfer_and_slope, transfers};

use nalgebra::Complex;

use crate::system::linear::LinearSystem;
use transfer::{Rows, transfers_with};

/// Evaluates every output of `sys` over the grid and locates its resonances.
///
/// With every road input at one delay (the quarter car, the seat, a control law) a resonance is
/// an interior local maximum of the magnitude, refined on its slope's zero. With inputs at
/// several delays (a wheelbase, the rear wheels behind the front ones) most local maxima of a
/// curve are lobes of the inputs' interference, as many as the delay fits periods into the
/// grid, not resonances: there the resonances are the maxima of the envelope
/// E(ω) = Σ_g |H_g(ω)|, H_g the output's response to the inputs of delay group g alone (what the
/// output reaches where the delays bring the groups into phase, the curve's upper bound),
/// refined, with `mag` the envelope's value.
pub fn frequency_response<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, grid: &FrequencyGrid) -> Frf {
    let mut frf = curves(sys, grid);
    frf.peaks = resonances(sys, &frf, None);
    frf
}

/// Every output of `sys` over the grid, without the peak search (`peaks` empty): for a chart,
/// where a delayed input's ripple would make the search cost more than the curves.
pub fn curves<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, grid: &FrequencyGrid) -> Frf {
    let n = grid.freq_hz().len();
    let mut curves: Vec<Curve> = sys
        .outputs
        .iter()
        .map(|o| Curve {
            key: o.key.to_string(),
            unit: o.unit.to_string(),
            h: Vec::with_capacity(n),
            mag: Vec::with_capacity(n),
        })
        .collect();
    let mut h = vec![Complex::new(0.0, 0.0); sys.outputs.len()];
    let rows = Rows::of(sys);
    for &f in grid.freq_hz() {
        transfers_with(sys, &rows, f * std::f64::consts::TAU, &mut h);
        for (curve, v) in curves.iter_mut().zip(&h) {
            curve.h.push((v.re, v.im));
            // √(re² + im²): no overflow or underflow is possible at these magnitudes (1e-12
            // to 1e9), and it is several times cheaper than `hypot`.
            curve.mag.push(v.norm_sqr().sqrt());
        }
    }
    Frf { freq_hz: grid.freq_hz().to_vec(), curves, peaks: Vec::new() }
}

#[cfg(test)]
mod tests {
    use super::resonances::{Envelope, delay_groups};
    use super::*;

    #[test]
    fn the_slope_is_the_derivative_and_peaks_are_where_it_vanishes() {
        // dH/dω against a central difference (error ~ δ²H‴, far below 1e-7 here) for every
        // output of the quarter car, with a delay on its input to exercise u′.
        let mut sys = crate::quarter_car::LinearModel::from_car(&crate::quarter_car::QuarterCar::report_car()).system();
        sys.delays_s = [0.05];
        for k in 0..sys.outputs.len() {
            for w in [1.0, 8.6, 40.0, 69.0, 200.0] {
                let (h, dh) = transfer_and_slope(&sys, k, w);
                assert!((h - transfer(&sys, k, w)).norm() <= 1e-12 * h.norm(), "H at {w}");
                let d = 1e-5 * w;
                let fd = (transfer(&sys, k, w + d) - transfer(&sys, k, w - d)) / (2.0 * d);
                assert!((dh - fd).norm() <= 1e-6 * fd.norm().max(1e-9), "output {k} at {w}: {dh} vs {fd}");
            }
        }
        sys.delays_s = [0.0];
        let frf = frequency_response(&sys, &FrequencyGrid::default_hz());
        for p in &frf.peaks {
            let k = sys.outputs.iter().position(|o| o.key == p.output).expect("an output");
            let (h, dh) = transfer_and_slope(&sys, k, p.omega_rad_s);
            // At the peak the slope of |H|² vanishes to rounding: relative to |H|²/ω.
            assert!((h.conj() * dh).re.abs() <= 1e-9 * h.norm_sqr() / p.omega_rad_s, "{}: {p:?}", p.output);
        }
    }

    #[test]
    fn with_a_wheelbase_the_peaks_are_the_resonances_not_the_lobes() {
        // The default half car at 20 m/s: the heave curve has a lobe per period of the delay
        // L/V in the grid, the resonances are few, and each lies near one of the car's
        // undamped natural frequencies.
        let car = crate::half_car::HalfCar::default();
        let sys = crate::half_car::frf_system(&car, 20.0, 0.0);
        let grid = FrequencyGrid::default_hz();
        let frf = frequency_response(&sys, &grid);
        let heave = frf.curve("heave").expect("heave");
        let maxima = heave.mag.windows(3).filter(|m| m[1] > m[0] && m[1] >= m[2]).count();
        let resonances: Vec<&Peak> = frf.peaks_of("heave").collect();
        assert!(maxima >= 10, "{maxima} lobes");
        assert!(!resonances.is_empty() && resonances.len() <= 4, "{resonances:?}");
        let modes = crate::half_car::half_car_modes(&car);
        for p in &resonances {
            let near = modes.undamped.iter().any(|m| (p.freq_hz / m.freq_hz - 1.0).abs() < 0.25);
            assert!(near, "{p:?} is near no natural frequency");
        }
        // The envelope bounds the curve (to rounding) wherever it is sampled.
        let groups = delay_groups(&sys);
        let env = Envelope::of(&groups, grid.freq_hz());
        let k = sys.outputs.iter().position(|o| o.key == "heave").expect("heave");
        assert!(env.values[k].iter().zip(&heave.mag).all(|(e, m)| *m <= e * (1.0 + 1e-12)));
    }

    #[test]
    fn a_symmetric_half_cars_heave_resonances_are_its_in_phase_peaks() {
        // A car symmetric front to rear: the heave responses to the front and to the rear
        // input are equal, so the envelope 2|H_front| is the response with no delay, whose
        // peaks the one-group path refines on the slope's zero (an independent route).
        let mut car = crate::half_car::HalfCar::default();
        car.rear = car.front;
        car.cg_to_rear_m = car.cg_to_front_m;
        let grid = FrequencyGrid::default_hz();
        let delayed = frequency_response(&crate::half_car::frf_system(&car, 15.0, 0.0), &grid);
        let mut in_phase = crate::half_car::frf_system(&car, 15.0, 0.0);
        in_phase.delays_s = [0.0, 0.0];
        let in_phase = frequency_response(&in_phase, &grid);
        let (a, b): (Vec<&Peak>, Vec<&Peak>) =
            (delayed.peaks_of("heave").collect(), in_phase.peaks_of("heave").collect());
        assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
        for (p, q) in a.iter().zip(&b) {
            // Both on their slope's zero to 1e-13; the slopes' rounding differs.
            assert!((p.freq_hz / q.freq_hz - 1.0).abs() < 1e-9, "{p:?} vs {q:?}");
            assert!((p.mag / q.mag - 1.0).abs() < 1e-10, "{p:?} vs {q:?}");
        }
    }

    #[test]
    fn phase_unwraps_across_the_branch_cut() {
        // A phase that falls steadily through −180°: unwrapped it keeps falling.
        let h: Vec<(f64, f64)> = (0..200).map(|i| -(i as f64) * 0.05).map(|p: f64| (p.cos(), p.sin())).collect();
        let c = Curve { key: "x".into(), unit: "m/m".into(), mag: vec![1.0; 200], h };
        let p = c.phase_deg();
        assert!(p.windows(2).all(|w| w[1] < w[0] && w[0] - w[1] < 3.0));
        assert!((p[199] + 199.0 * 0.05f64.to_degrees()).abs() < 1e-9);
    }

    #[test]
    fn the_curves_without_the_peak_search_are_the_same_curves() {
        let car = crate::half_car::HalfCar::default();
        let sys = crate::half_car::frf_system(&car, 12.0, 0.3);
        let grid = FrequencyGrid::log_hz(0.1, 50.0, 300).expect("grid");
        let (full, bare) = (frequency_response(&sys, &grid), curves(&sys, &grid));
        assert_eq!((&full.freq_hz, &full.curves), (&bare.freq_hz, &bare.curves));
        assert!(bare.peaks.is_empty() && !full.peaks.is_empty());
    }
}
