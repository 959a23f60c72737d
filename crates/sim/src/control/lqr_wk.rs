//! The LQR with a Wk-weighted cost: the same active force u between body and wheel as
//! [`super::lqr`], designed to minimise
//!
//! ```text
//! J = E[ a_w² + q_travel·(zs − zu)² + q_tire·(zu − z0)² + r·u² ],   a_w = Wk(z̈s)
//! ```
//!
//! the comfort the trade-off chart plots (ISO 2631-1's Wk, all four of its sections), instead
//! of the unweighted z̈s. Wk enters as a shaping filter in the state: its eight states xf
//! ([`wk_state_space`]) driven by z̈s = c·x + d·u join the car's four x = [zs − zu, żs, zu − z0, żu],
//!
//! ```text
//! ẋf = Af·xf + Bf·(c·x + d·u)          a_w = Cf·xf + Df·(c·x + d·u)      (Df = 0)
//! X = [x; xf]:  Ã = [[A, 0], [Bf·c, Af]],  B̃ = [B; Bf·d],  G̃ = [G; 0],  a_w = Cw·X + Dw·u
//! Q = CwᵀCw + diag(q_travel, 0, q_tire, 0, 0 …),  N = Cwᵀ·Dw,  R = Dw² + r
//! ```
//!
//! and the Riccati equation ([`super::care`]) gives u = −K·X: four gains on the car's state and
//! eight on the filter's, a dynamic controller whose filter an accelerometer on the body feeds.
//! Wk has no direct path (its 100 Hz limit), so Dw = 0 and R = r: the force must have a price
//! (r > 0), or a free force makes the design singular.
//!
//! What its front bounds: at each of its weights no linear law (static, as the skyhook's, or
//! dynamic) has a lower E[J] on a road of white velocity (tested). On the chart's axes (the
//! ISO 8608 band, the tire's force with its damping Ct rather than its deflection alone) that
//! makes it a close bound, not an exact one: a law that spends more travel or force than the
//! weights allow can still lie below it.
//!
//! The closed loop's frequency response is solved on the Hessenberg form of Ã − B̃K, found once
//! (Laub 1981): O(n²) a frequency for its twelve states.

use nalgebra::{Complex, DMatrix};
use serde::{Deserialize, Serialize};

use super::tradeoff::{Front, TradeoffPoint};
use super::{Control, ControlParam};
use crate::comfort::weighting::wk_state_space;
use crate::error::SimError;
use crate::iso8608::{RoadClass, iso_band_hz};
use crate::params::ParamError;
use crate::quarter_car::LinearModel;
use crate::random_road::spectral::BandQuadrature;

/// The states of the car (4) and of the Wk filter (8).
pub const STATES: usize = 12;

/// The design: the gains on [zs − zu, żs, zu − z0, żu, the filter's eight], the Riccati
/// solution's quality and the closed loop.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WkLqrDesign {
    /// u = −Σ kᵢ·Xᵢ: N/m, N·s/m, N/m, N·s/m, then N per unit of each filter state (m/s²).
    pub gains: Vec<f64>,
    /// The Riccati equation's relative residual.
    pub riccati_residual: f64,
    /// The closed loop's largest eigenvalue real part, 1/s (negative: stable).
    pub closed_loop_abscissa: f64,
}

/// Ã, B̃, G̃ (for ż0) and the weighted acceleration's row Cw and direct part Dw.
pub fn augmented(lin: &LinearModel) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, f64) {
    let (a, b, g) = super::lqr::state_space(lin);
    let (af, bf, cf, df) = wk_state_space();
    let (c, d) = super::lqr::accel_row(lin);
    let n = STATES;
    let mut big_a = DMatrix::zeros(n, n);
    big_a.view_mut((0, 0), (4, 4)).copy_from(&a);
    big_a.view_mut((4, 0), (8, 4)).copy_from(&(&bf * &c));
    big_a.view_mut((4, 4), (8, 8)).copy_from(&af);
    let mut big_b = DMatrix::zeros(n, 1);
    big_b.view_mut((0, 0), (4, 1)).copy_from(&b);
    big_b.view_mut((4, 0), (8, 1)).copy_from(&(&bf * d));
    let mut big_g = DMatrix::zeros(n, 1);
    big_g.view_mut((0, 0), (4, 1)).copy_from(&g);
    let mut cw = DMatrix::zeros(1, n);
    cw.view_mut((0, 0), (1, 4)).copy_from(&(&c * df));
    cw.view_mut((0, 4), (1, 8)).copy_from(&cf);
    (big_a, big_b, big_g, cw, df * d)
}

/// The cost's matrices (Q, R, N) for the weights of `control`.
pub fn cost(lin: &LinearModel, control: &Control) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let (_, _, _, cw, dw) = augmented(lin);
    super::lqr::cost_of(&cw, dw, control)
}

/// The gains for the car and the weights of `control` (its law not read); r = 0 is refused,
/// naming the field.
pub fn design(lin: &LinearModel, control: &Control) -> Result<WkLqrDesign, SimError> {
    control.validate()?;
    if control.get(ControlParam::LqrForceWeight) <= 0.0 {
        let spec = ControlParam::LqrForceWeight.spec();
        return Err(SimError::Param(ParamError::Invalid {
            field: spec.key,
            reason: format!(
                "the Wk-weighted LQR needs {} > 0 (up to {} {}): Wk has no direct path from the force, so a free force \
                 makes the design singular",
                spec.symbol, spec.max, spec.unit
            ),
        }));
    }
    let (a, b, _, _, _) = augmented(lin);
    let (q, r, n) = cost(lin, control);
    let s = super::care::solve(&a, &b, &q, &r, &n).map_err(|e| SimError::Design {
        what: "Wk-weighted LQR gains",
        reason: e.0,
        inputs: super::lqr::design_inputs(lin, control),
    })?;
    Ok(WkLqrDesign {
        gains: s.k.iter().copied().collect(),
        riccati_residual: s.relative_residual,
        closed_loop_abscissa: s.closed_loop_abscissa,
    })
}

/// E[J] (the Wk-weighted cost of `control`'s weights) of any gains on the twelve states, on a
/// road of white velocity with two-sided intensity `w` (m²/s); `None` when the loop is unstable.
/// A law of the car's state alone (the skyhook's, [`super::lqr`]'s) has zeros on the filter's.
pub fn expected_cost(lin: &LinearModel, control: &Control, gains: &[f64], w: f64) -> Option<f64> {
    let (a, b, g, _, _) = augmented(lin);
    super::lqr::cost_rate((&a, &b, &g), &cost(lin, control), &DMatrix::from_row_slice(1, STATES, gains), w)
}

/// The closed loop's frequency response, set up once: A_cl = Ã − B̃K = Q·H·Qᵀ with H upper
/// Hessenberg.
pub struct ClosedLoopResponse {
    h: DMatrix<f64>,
    /// Qᵀ·G̃.
    g: Vec<f64>,
    /// The outputs' rows times Q: z̈s, the travel zs − zu, the dynamic tire force.
    rows: [Vec<f64>; 3],
    /// The tire force's direct part per unit of road velocity, Ct.
    tire_direct: f64,
}

/// The outputs of [`ClosedLoopResponse::at`], in order.
pub const OUTPUTS: [&str; 3] = ["sprung_accel", "travel", "tire_force"];

impl ClosedLoopResponse {
    /// The car `lin` under the gains of `design`.
    pub fn of(lin: &LinearModel, design: &WkLqrDesign) -> Self {
        let (a, b, g, _, _) = augmented(lin);
        let k = DMatrix::from_row_slice(1, STATES, &design.gains);
        let (q, h) = (&a - &b * &k).hessenberg().unpack();
        let (c, d) = super::lqr::accel_row(lin);
        let mut acc = -(&k * d);
        for j in 0..4 {
            acc[(0, j)] += c[(0, j)];
        }
        let mut travel = DMatrix::zeros(1, STATES);
        travel[(0, 0)] = 1.0;
        // The force on the tire from the road, −Kt·(zu − z0) − Ct·(żu − ż0).
        let mut tire = DMatrix::zeros(1, STATES);
        tire[(0, 2)] = -lin.tire_rate_n_per_m;
        tire[(0, 3)] = -lin.tire_damping_n_s_per_m;
        let times_q = |row: DMatrix<f64>| (row * &q).iter().copied().collect();
        Self {
            g: (q.transpose() * g).iter().copied().collect(),
            rows: [times_q(acc), times_q(travel), times_q(tire)],
            h,
            tire_direct: lin.tire_damping_n_s_per_m,
        }
    }

    /// The outputs ([`OUTPUTS`]) per metre of road at ω, rad/s.
    pub fn at(&self, omega: f64) -> Vec<Complex<f64>> {
        let s = Complex::new(0.0, omega);
        // (sI − H)·y = Qᵀ·G̃·s (the road's velocity s·z0), by elimination down the one
        // subdiagonal with a row swap where it is the larger pivot.
        let n = STATES;
        let mut m = vec![Complex::new(0.0, 0.0); n * n];
        for i in 0..n {
            for j in i.saturating_sub(1)..n {
                m[i * n + j] = Complex::new(-self.h[(i, j)], 0.0);
            }
            m[i * n + i] += s;
        }
        let mut y: Vec<Complex<f64>> = self.g.iter().map(|&v| s * v).collect();
        for k in 0..n - 1 {
            if m[(k + 1) * n + k].norm_sqr() > m[k * n + k].norm_sqr() {
                for j in k..n {
                    m.swap(k * n + j, (k + 1) * n + j);
                }
                y.swap(k, k + 1);
            }
            let l = m[(k + 1) * n + k] / m[k * n + k];
            for j in k + 1..n {
                let v = m[k * n + j];
                m[(k + 1) * n + j] -= l * v;
            }
            let v = y[k];
            y[k + 1] -= l * v;
        }
        for i in (0..n).rev() {
            let mut acc = y[i];
            for j in i + 1..n {
                acc -= m[i * n + j] * y[j];
            }
            y[i] = acc / m[i * n + i];
        }
        let dot = |row: &[f64]| row.iter().zip(&y).map(|(r, v)| v * *r).sum::<Complex<f64>>();
        vec![dot(&self.rows[0]), dot(&self.rows[1]), dot(&self.rows[2]) + s * self.tire_direct]
    }
}

/// The Wk-weighted LQR's design for `control`'s weights on a class-`class` road at V m/s, as a
/// point of the trade-off chart (`value` its q_tire): the ISO 8608 band, as every front's.
pub fn point(
    lin: &LinearModel,
    control: &Control,
    class: RoadClass,
    speed_m_per_s: f64,
    value: f64,
) -> Result<TradeoffPoint, SimError> {
    let response = ClosedLoopResponse::of(lin, &design(lin, control)?);
    let q = BandQuadrature::new(class, speed_m_per_s, iso_band_hz(speed_m_per_s));
    let v = q.variances_of(|omega| response.at(omega), &[(0, true), (1, false), (2, false)]);
    Ok(TradeoffPoint {
        value,
        weighted_sprung_accel_m_s2: v[0].sqrt(),
        dynamic_tire_load_ratio: v[2].sqrt() / lin.static_tire_load_n(),
        travel_m: v[1].sqrt(),
    })
}

/// The Wk-weighted LQR's front: `control`'s q_travel and r, q_tire swept as the LQR's front
/// sweeps it ([`super::tradeoff::swept`]), `n` designs (2 to 100), a design without a
/// stabilising solution left out; none when r = 0 (the error says why).
pub fn front(
    lin: &LinearModel,
    control: &Control,
    class: RoadClass,
    speed_m_per_s: f64,
    n: usize,
) -> Result<Front, SimError> {
    let (p, values) = super::tradeoff::swept(super::Law::Lqr, n).expect("the LQR sweeps q_tire");
    let mut points = Vec::with_capacity(values.len());
    for v in values {
        let mut c = *control;
        c.values[p as usize] = v;
        match point(lin, &c, class, speed_m_per_s, v) {
            Ok(pt) => points.push(pt),
            Err(SimError::Design { .. }) => {}
            Err(e) => return Err(e),
        }
    }
    Ok(front_of(points))
}

/// The Wk-weighted LQR's front of its designs (q_tire swept).
pub fn front_of(points: Vec<TradeoffPoint>) -> Front {
    let swept = ControlParam::LqrTireWeight.spec().key;
    Front { law: super::Law::Lqr, swept, points, unstable: Vec::new(), wk_weighted_cost: true }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Law;
    use crate::quarter_car::QuarterCar;

    fn lin() -> LinearModel {
        LinearModel::from_car(&QuarterCar::report_car())
    }

    #[test]
    fn the_gains_solve_the_riccati_equation_and_stabilise() {
        for (qt, qd, r) in [(1e4, 1e5, 1e-6), (1.0, 1e7, 1e-8), (1e6, 1e3, 1e-4), (1e2, 1e9, 1e-8), (1e9, 1e11, 1e-2)] {
            let mut c = Control::with_law(Law::Lqr);
            c.set(ControlParam::LqrTravelWeight, qt).expect("in range");
            c.set(ControlParam::LqrTireWeight, qd).expect("in range");
            c.set(ControlParam::LqrForceWeight, r).expect("in range");
            let d = design(&lin(), &c).expect("a design");
            assert!(d.riccati_residual < 1e-8, "{qt} {qd} {r}: residual {}", d.riccati_residual);
            assert!(d.closed_loop_abscissa < 0.0);
            assert_eq!(d.gains.len(), STATES);
        }
    }

    #[test]
    fn a_free_force_is_refused_naming_its_weight() {
        let mut c = Control::with_law(Law::Lqr);
        c.set(ControlParam::LqrForceWeight, 0.0).expect("in range");
        let e = design(&lin(), &c).expect_err("singular");
        assert!(e.to_string().contains("lqr-force-weight") && e.to_string().contains("r > 0"), "{e}");
        assert!(front(&lin(), &c, RoadClass::C, 20.0, 5).is_err());
    }

    /// Gains on the car's state as gains on the twelve (none on the filter's).
    fn static_gains(k: [f64; 4]) -> Vec<f64> {
        let mut g = vec![0.0; STATES];
        g[..4].copy_from_slice(&k);
        g
    }

    #[test]
    fn no_linear_law_has_a_lower_wk_cost() {
        // E[J] by the closed loop's Lyapunov equation (a route independent of the Riccati
        // solve): the design's cost is below that of the unweighted LQR's gains, of ideal
        // skyhooks (u = −c_sky·żs: k₂ = c_sky) from 0.5 to 20 kN·s/m, of the passive car, and of
        // every perturbation of its own gains.
        let l = lin();
        let w = 1e-4;
        for (qd, r) in [(1e5, 1e-6), (1e7, 1e-7), (1e3, 1e-5)] {
            let mut c = Control::with_law(Law::Lqr);
            c.set(ControlParam::LqrTireWeight, qd).expect("in range");
            c.set(ControlParam::LqrForceWeight, r).expect("in range");
            let d = design(&l, &c).expect("a design");
            let best = expected_cost(&l, &c, &d.gains, w).expect("stable");
            let plain = crate::control::lqr::design(&l, &c).expect("a design").gains;
            let mut others = vec![("passive".to_string(), static_gains([0.0; 4])), ("LQR".into(), static_gains(plain))];
            for sky in [500.0, 2500.0, 5000.0, 13_698.0, 20_000.0] {
                others.push((format!("skyhook {sky}"), static_gains([0.0, sky, 0.0, 0.0])));
            }
            for (name, k) in others {
                let j = expected_cost(&l, &c, &k, w).expect("stable");
                assert!(j > best, "q_tire {qd}, r {r}: {name} costs {j}, the design {best}");
            }
            for i in 0..STATES {
                for f in [-0.05, 0.05] {
                    let mut k = d.gains.clone();
                    k[i] += f * k[i].abs().max(1.0);
                    let j = expected_cost(&l, &c, &k, w).expect("still stable");
                    assert!(j > best, "gain {i} × {f}: {j} vs {best}");
                }
            }
        }
    }

    #[test]
    fn the_hessenberg_response_is_the_closed_loops() {
        // Against a dense complex solve of (sI − A_cl)⁻¹·G̃·s at frequencies across the band: to
        // 1e-9 relative.
        let l = lin();
        let c = Control::with_law(Law::Lqr);
        let d = design(&l, &c).expect("a design");
        let r = ClosedLoopResponse::of(&l, &d);
        let (a, b, g, _, _) = augmented(&l);
        let a_cl = &a - &b * DMatrix::from_row_slice(1, STATES, &d.gains);
        let cplx = |m: &DMatrix<f64>| m.map(|v| Complex::new(v, 0.0));
        for f in [0.1, 1.0, 1.3, 5.0, 10.0, 50.0] {
            let s = Complex::new(0.0, std::f64::consts::TAU * f);
            let x = (DMatrix::<Complex<f64>>::identity(STATES, STATES) * s - cplx(&a_cl))
                .lu()
                .solve(&(cplx(&g) * s))
                .expect("regular");
            let got = r.at(s.im);
            assert!((got[1] - x[0]).norm() <= 1e-9 * x[0].norm(), "{f} Hz travel: {} vs {}", got[1], x[0]);
            let tire = -x[2] * l.tire_rate_n_per_m - (x[3] - s) * l.tire_damping_n_s_per_m;
            assert!((got[2] - tire).norm() <= 1e-9 * tire.norm(), "{f} Hz tire: {} vs {tire}", got[2]);
        }
    }

    /// A front's comfort at the tire ratio `x`, between the two designs that bracket it.
    fn comfort_at(points: &[TradeoffPoint], x: f64) -> Option<f64> {
        points.windows(2).find_map(|w| {
            let (x0, x1) = (w[0].dynamic_tire_load_ratio, w[1].dynamic_tire_load_ratio);
            ((x0 - x) * (x1 - x) <= 0.0).then(|| {
                let t = (x - x0) / (x1 - x0);
                w[0].weighted_sprung_accel_m_s2
                    + t * (w[1].weighted_sprung_accel_m_s2 - w[0].weighted_sprung_accel_m_s2)
            })
        })
    }

    #[test]
    fn the_wk_front_bounds_the_strong_skyhook_where_the_plain_one_does_not() {
        // The lecturer's point: ideal skyhook at c_sky = 13 698 reaches Wk 0.468 m/s² at a tire
        // ratio of 0.2695 (class C, 36 km/h), below the unweighted LQR's front. With weights
        // that leave the travel and the force nearly free (q_travel 1, r 1e-8) the Wk-weighted
        // front passes below it, 0.42, and below the unweighted front at the same weights; at
        // the page's default weights (q_travel 1e4 a travel of 12 mm costs as much as 1.2 m/s²)
        // its best comfort, 0.50, is above the skyhook's: the bound is the cost's, not the
        // chart's.
        let l = lin();
        let mut sky = Control::with_law(Law::SkyhookIdeal);
        sky.set(ControlParam::CSky, 13_698.0).expect("in range");
        let p = crate::control::tradeoff::point(&l, &sky, RoadClass::C, 10.0, 13_698.0).expect("stable");
        assert!(
            (p.weighted_sprung_accel_m_s2 - 0.468).abs() < 5e-4 && (p.dynamic_tire_load_ratio - 0.2695).abs() < 5e-5
        );
        let mut free = Control::with_law(Law::Lqr);
        free.set(ControlParam::LqrTravelWeight, 1.0).expect("in range");
        free.set(ControlParam::LqrForceWeight, 1e-8).expect("in range");
        let wk_front = front(&l, &free, RoadClass::C, 10.0, 30).expect("r > 0");
        assert_eq!(wk_front.points.len(), 30);
        let plain = crate::control::tradeoff::fronts(&l, &free, RoadClass::C, 10.0, 30)
            .into_iter()
            .find(|f| f.law == Law::Lqr)
            .expect("the LQR's front");
        let x = p.dynamic_tire_load_ratio;
        let (wk_at, plain_at) = (comfort_at(&wk_front.points, x), comfort_at(&plain.points, x));
        let wk_at = wk_at.expect("the Wk front spans the skyhook's tire ratio");
        assert!((wk_at - 0.42).abs() < 0.01 && wk_at < p.weighted_sprung_accel_m_s2, "{wk_at}");
        assert!(plain_at.is_none_or(|v| v > wk_at), "{plain_at:?} vs {wk_at}");
        let default = front(&l, &Control::with_law(Law::Lqr), RoadClass::C, 10.0, 30).expect("r > 0");
        let best = default.points.iter().map(|p| p.weighted_sprung_accel_m_s2).fold(f64::INFINITY, f64::min);
        assert!((best - 0.50).abs() < 0.005, "{best}");
    }
}
