//! The resonances of a frequency response: with every road input at one delay, each curve's
//! interior local maxima refined on the slope's zero; with inputs at several delays (a
//! wheelbase), the maxima of the envelope Σ_g |H_g| over the delay groups, which has no
//! interference lobes ([`resonances`]).

use nalgebra::Complex;

use super::factor::Factored;
use super::response::{Frf, Peak};
use super::transfer::{
    Rows, stiffness, stiffness_slope, transfer, transfer_and_slope, transfer_and_slope_with, transfers_factored,
};
use crate::numeric::brent_max;
use crate::system::linear::LinearSystem;

/// The maximum of |H(ω)| of output `k` between the grid points `lo_hz` and `hi_hz` (a local
/// maximum of the sampled magnitude lies between them): the zero of d|H|²/dω = 2 Re(H̄ H′),
/// positive below the peak and negative above, by the Illinois method to rounding (a
/// search for the largest value itself can place a flat top only to about √ε). Where the slope
/// does not change sign across the bracket, Brent's search in log ω.
fn refine_peak<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, k: usize, lo_hz: f64, hi_hz: f64) -> Peak {
    let slope = |w: f64| {
        let (h, dh) = transfer_and_slope(sys, k, w);
        (h.conj() * dh).re
    };
    let (lo, hi) = (lo_hz * std::f64::consts::TAU, hi_hz * std::f64::consts::TAU);
    let (g_lo, g_hi) = (slope(lo), slope(hi));
    let omega = if g_lo > 0.0 && g_hi < 0.0 {
        // To 1e-13 of the frequency: where the slope's rounding (relative 1e-16 of |H||H′|)
        // leaves the root.
        crate::numeric::illinois_to(slope, lo, hi, g_lo, g_hi, 1e-13 * hi)
    } else {
        let mag_sq = |lw: f64| transfer(sys, k, lw.exp()).norm_sqr();
        brent_max(mag_sq, lo.ln(), hi.ln(), 1e-9).0.exp()
    };
    let mag = transfer(sys, k, omega).norm();
    Peak { output: sys.outputs[k].key.to_string(), freq_hz: omega / std::f64::consts::TAU, omega_rad_s: omega, mag }
}

/// The resonances of `frf` (the curves of `sys`, from [`super::curves`]), as
/// [`super::frequency_response`] finds them: of every output, or of the output `only` alone (a
/// page's one number).
pub fn resonances<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    frf: &Frf,
    only: Option<&str>,
) -> Vec<Peak> {
    let freqs = &frf.freq_hz;
    let wanted = |k: usize| only.is_none_or(|key| sys.outputs[k].key == key);
    let mut peaks = Vec::new();
    // One input (a constant: the compiler drops the envelope's code from a one-input model's
    // program) or every input at one delay: the curve's own maxima.
    let groups = if R == 1 { Vec::new() } else { delay_groups(sys) };
    if R == 1 || groups.len() <= 1 {
        for (k, curve) in frf.curves.iter().enumerate().filter(|(k, _)| wanted(*k)) {
            for (i, m) in curve.mag.windows(3).enumerate() {
                if m[1] > m[0] && m[1] >= m[2] {
                    peaks.push(refine_peak(sys, k, freqs[i], freqs[i + 2]));
                }
            }
        }
        return peaks;
    }
    // The envelope has no lobes: its maxima are found on every `stride`-th point of the grid,
    // at least 60 a decade (a resonance's half-power band is wider than that step, 3.9 %, for
    // any damping ratio above 2 %), each then refined between its neighbours.
    let stride = envelope_stride(freqs);
    let coarse: Vec<f64> = freqs.iter().copied().step_by(stride).collect();
    let envelope = Envelope::of(&groups, &coarse);
    let null = null_outputs(sys, frf);
    for (k, e) in envelope.values.iter().enumerate() {
        if null[k] || !wanted(k) {
            continue;
        }
        for (i, m) in e.windows(3).enumerate() {
            if m[1] > m[0] && m[1] >= m[2] {
                peaks.push(refine_envelope_peak(&groups, k, coarse[i], coarse[i + 2]));
            }
        }
    }
    peaks
}

/// Every how many points of `freqs` the envelope is sampled: as many as leave 60 a decade.
fn envelope_stride(freqs: &[f64]) -> usize {
    let (Some(&lo), Some(&hi)) = (freqs.first(), freqs.last()) else { return 1 };
    let decades = (hi / lo).log10();
    if decades.is_nan() || decades <= 0.0 || freqs.len() < 3 {
        return 1;
    }
    let per_decade = (freqs.len() - 1) as f64 / decades;
    ((per_decade / 60.0).floor() as usize).max(1)
}

/// `sys` with only the road inputs `keep` says, each without its delay.
fn with_inputs<const D: usize, const R: usize>(
    sys: &LinearSystem<D, R>,
    keep: impl Fn(usize) -> bool,
) -> LinearSystem<D, R> {
    let mut g = sys.clone();
    g.delays_s = [0.0; R];
    for j in (0..R).filter(|&j| !keep(j)) {
        for i in 0..D {
            g.b_disp[i][j] = 0.0;
            g.b_vel[i][j] = 0.0;
        }
        for o in &mut g.outputs {
            o.road[j] = 0.0;
            o.road_vel[j] = 0.0;
        }
    }
    g
}

/// The inputs of `sys` grouped by their delay: one system per distinct delay, carrying that
/// group's inputs alone with their delay removed (a common phase e^(−iωτ) leaves every
/// magnitude as it is).
pub(super) fn delay_groups<const D: usize, const R: usize>(sys: &LinearSystem<D, R>) -> Vec<LinearSystem<D, R>> {
    let mut delays: Vec<f64> = Vec::with_capacity(R);
    for &tau in &sys.delays_s {
        if !delays.contains(&tau) {
            delays.push(tau);
        }
    }
    if delays.len() <= 1 {
        return Vec::new();
    }
    delays.iter().map(|&tau| with_inputs(sys, |j| sys.delays_s[j] == tau)).collect()
}

/// Which outputs the inputs cancel in exactly (the roll of a car whose tracks are in phase):
/// those whose envelope is at rounding level, below 1e-9 of the sum of every single input's
/// |H_j|, at each of about twenty frequencies of the grid (the curves' own values there). Such
/// a curve is rounding noise, and its maxima are no resonances.
fn null_outputs<const D: usize, const R: usize>(sys: &LinearSystem<D, R>, frf: &Frf) -> Vec<bool> {
    let singles: Vec<LinearSystem<D, R>> = (0..R).map(|j| with_inputs(sys, |l| l == j)).collect();
    let single_rows: Vec<Rows> = singles.iter().map(Rows::of).collect();
    let n_out = sys.outputs.len();
    let mut null = vec![true; n_out];
    let (mut h, mut gross) = (vec![Complex::new(0.0, 0.0); n_out], vec![0.0; n_out]);
    let freqs = &frf.freq_hz;
    for i in (0..freqs.len()).step_by(freqs.len().div_ceil(20).max(1)) {
        envelope_into(&singles, &single_rows, freqs[i] * std::f64::consts::TAU, &mut h, &mut gross);
        for ((n, curve), g) in null.iter_mut().zip(&frf.curves).zip(&gross) {
            *n &= curve.mag[i] <= 1e-9 * g;
        }
    }
    null
}

/// Every output's envelope Σ_g |H_g| over a grid (one row per output).
pub(super) struct Envelope {
    pub(super) values: Vec<Vec<f64>>,
}

impl Envelope {
    pub(super) fn of<const D: usize, const R: usize>(groups: &[LinearSystem<D, R>], freqs: &[f64]) -> Self {
        let n_out = groups.first().map_or(0, |g| g.outputs.len());
        let mut values = vec![Vec::with_capacity(freqs.len()); n_out];
        let mut h = vec![Complex::new(0.0, 0.0); n_out];
        let mut sum = vec![0.0; n_out];
        let rows: Vec<Rows> = groups.iter().map(Rows::of).collect();
        for &f in freqs {
            envelope_into(groups, &rows, f * std::f64::consts::TAU, &mut h, &mut sum);
            for (row, &v) in values.iter_mut().zip(&sum) {
                row.push(v);
            }
        }
        Envelope { values }
    }
}

/// Every output's envelope at ω into `sum` (`h`: scratch).
fn envelope_into<const D: usize, const R: usize>(
    groups: &[LinearSystem<D, R>],
    rows: &[Rows],
    omega: f64,
    h: &mut [Complex<f64>],
    sum: &mut [f64],
) {
    sum.fill(0.0);
    let Some(first) = groups.first() else { return };
    let f = Factored::new(stiffness(first, omega));
    for (g, rows) in groups.iter().zip(rows) {
        transfers_factored(g, rows, omega, &f, h);
        for (s, v) in sum.iter_mut().zip(h.iter()) {
            *s += v.norm_sqr().sqrt();
        }
    }
}

/// The maximum of output `k`'s envelope E = Σ_g |H_g| between the grid points `lo_hz` and
/// `hi_hz`: the zero of its slope dE/dω = Σ_g Re(H̄_g H′_g)/|H_g| ([`transfer_and_slope`] of
/// each group), positive below the peak and negative above, by the Illinois method to 1e-13 of
/// the frequency as [`refine_peak`] does; where the slope does not change sign across the
/// bracket, Brent's search in log ω.
fn refine_envelope_peak<const D: usize, const R: usize>(
    groups: &[LinearSystem<D, R>],
    k: usize,
    lo_hz: f64,
    hi_hz: f64,
) -> Peak {
    // The groups share the dynamic stiffness: one factorisation per frequency for all.
    let slope = |w: f64| {
        let (f, da) = (Factored::new(stiffness(&groups[0], w)), stiffness_slope(&groups[0], w));
        groups
            .iter()
            .map(|g| {
                let (h, dh) = transfer_and_slope_with(g, k, w, &f, &da);
                let n = h.norm();
                if n > 0.0 { (h.conj() * dh).re / n } else { 0.0 }
            })
            .sum::<f64>()
    };
    let envelope = |w: f64| groups.iter().map(|g| transfer(g, k, w).norm()).sum::<f64>();
    let (lo, hi) = (lo_hz * std::f64::consts::TAU, hi_hz * std::f64::consts::TAU);
    let (g_lo, g_hi) = (slope(lo), slope(hi));
    let omega = if g_lo > 0.0 && g_hi < 0.0 {
        crate::numeric::illinois_to(slope, lo, hi, g_lo, g_hi, 1e-13 * hi)
    } else {
        brent_max(|lw: f64| envelope(lw.exp()), lo.ln(), hi.ln(), 1e-9).0.exp()
    };
    Peak {
        output: groups[0].outputs[k].key.to_string(),
        freq_hz: omega / std::f64::consts::TAU,
        omega_rad_s: omega,
        mag: envelope(omega),
    }
}
