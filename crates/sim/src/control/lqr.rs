//! The LQR active suspension of the quarter car: a force u between the body and the wheel (up on
//! the body), beside the passive spring Ks and the passive damper Cs, that minimises
//!
//! ```text
//! J = E[ z̈s² + q_travel·(zs − zu)² + q_tire·(zu − z0)² + r·u² ]
//! ```
//!
//! on a road whose velocity ż0 is white (ISO 8608's profiles, waviness w = 2). The state
//! x = [zs − zu, żs, zu − z0, żu] makes the road a disturbance that enters through ż0 only:
//!
//! ```text
//! ẋ₁ = x₂ − x₄
//! ẋ₂ = (−Ks x₁ − Cs (x₂ − x₄) + u) / Ms                 = c·x + u/Ms       (z̈s)
//! ẋ₃ = x₄ − ż0
//! ẋ₄ = ( Ks x₁ + Cs (x₂ − x₄) − Kt x₃ − Ct (x₄ − ż0) − u) / Mu
//! ```
//!
//! z̈s depends on u, so the cost has a cross term: with z̈s = c·x + d·u (d = 1/Ms),
//! Q = cᵀc + diag(q_travel, 0, q_tire, 0), N = cᵀd, R = d² + r. The gains do not depend on the
//! road's intensity (white disturbance, the separation of LQR design and noise): k from the
//! Riccati equation ([`super::care`]), u = −k·x.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::{Control, ControlForce, ControlParam};
use crate::error::SimError;
use crate::quarter_car::LinearModel;

/// What the full-state law needs that a car cannot measure (said beside the gains).
pub const ESTIMATOR_NOTE: &str = "The law feeds back the tire's deflection zu − z0, which no sensor measures (the road under a rolling tire): \
     a car runs it through an estimator (a Kalman filter on the travel and the accelerations), and does less than these full-state figures, its bound.";

/// The LQR design: gains, the Riccati solution's quality and the closed loop.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LqrDesign {
    /// [k_travel (N/m), k_body_velocity (N·s/m), k_tire_deflection (N/m), k_wheel_velocity (N·s/m)]:
    /// u = −(k₁(zs − zu) + k₂żs + k₃(zu − z0) + k₄żu).
    pub gains: [f64; 4],
    /// The Riccati equation's relative residual.
    pub riccati_residual: f64,
    /// The closed loop's largest eigenvalue real part, 1/s (negative: stable).
    pub closed_loop_abscissa: f64,
}

impl LqrDesign {
    /// The force law in the seam's coordinates (z = [zs, zu], the road z0).
    pub fn force(&self) -> ControlForce {
        let [k1, k2, k3, k4] = self.gains;
        ControlForce { disp: [-k1, k1 - k3], vel: [-k2, -k4], road: k3 }
    }
}

/// The state-space matrices (A, B for u, G for ż0) of the state x = [zs − zu, żs, zu − z0, żu].
pub fn state_space(lin: &LinearModel) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let (ms, mu) = (lin.sprung_mass_kg, lin.unsprung_mass_kg);
    let (ks, kt, cs, ct) =
        (lin.spring_rate_n_per_m, lin.tire_rate_n_per_m, lin.damping_n_s_per_m, lin.tire_damping_n_s_per_m);
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(4, 4, &[
        0.0, 1.0, 0.0, -1.0,
        -ks / ms, -cs / ms, 0.0, cs / ms,
        0.0, 0.0, 0.0, 1.0,
        ks / mu, cs / mu, -kt / mu, -(cs + ct) / mu,
    ]);
    let b = DMatrix::from_column_slice(4, 1, &[0.0, 1.0 / ms, 0.0, -1.0 / mu]);
    let g = DMatrix::from_column_slice(4, 1, &[0.0, 0.0, -1.0, ct / mu]);
    (a, b, g)
}

/// The cost's matrices (Q, R, N) for the weights of `control`.
pub fn cost(lin: &LinearModel, control: &Control) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let (c, d) = accel_row(lin);
    cost_of(&c, d, control)
}

/// z̈s = c·x + d·u on the car's state.
pub(crate) fn accel_row(lin: &LinearModel) -> (DMatrix<f64>, f64) {
    let ms = lin.sprung_mass_kg;
    let (ks, cs) = (lin.spring_rate_n_per_m, lin.damping_n_s_per_m);
    (DMatrix::from_row_slice(1, 4, &[-ks / ms, -cs / ms, 0.0, cs / ms]), 1.0 / ms)
}

/// (Q, R, N) of a cost whose acceleration term is (c·x + d·u)², with `control`'s weights on
/// the travel (state 0), the tire's deflection (state 2) and the force.
pub(crate) fn cost_of(c: &DMatrix<f64>, d: f64, control: &Control) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let mut q = c.transpose() * c;
    q[(0, 0)] += control.get(ControlParam::LqrTravelWeight);
    q[(2, 2)] += control.get(ControlParam::LqrTireWeight);
    let r = DMatrix::from_element(1, 1, d * d + control.get(ControlParam::LqrForceWeight));
    let n = c.transpose() * d;
    (q, r, n)
}

/// The LQR gains for the car and the weights of `control`.
pub fn design(lin: &LinearModel, control: &Control) -> Result<LqrDesign, SimError> {
    control.validate()?;
    let (a, b, _) = state_space(lin);
    let (q, r, n) = cost(lin, control);
    let s = super::care::solve(&a, &b, &q, &r, &n).map_err(|e| SimError::Design {
        what: "LQR gains",
        reason: e.0,
        inputs: design_inputs(lin, control),
    })?;
    Ok(LqrDesign {
        gains: [s.k[(0, 0)], s.k[(0, 1)], s.k[(0, 2)], s.k[(0, 3)]],
        riccati_residual: s.relative_residual,
        closed_loop_abscissa: s.closed_loop_abscissa,
    })
}

/// The car and the weights a design was asked for, as its failure names them.
pub(crate) fn design_inputs(lin: &LinearModel, control: &Control) -> String {
    format!(
        "Ms {} kg, Mu {} kg, Ks {} N/m, Kt {} N/m, Cs {} N·s/m, Ct {} N·s/m, q_travel {}, q_tire {}, r {}",
        lin.sprung_mass_kg,
        lin.unsprung_mass_kg,
        lin.spring_rate_n_per_m,
        lin.tire_rate_n_per_m,
        lin.damping_n_s_per_m,
        lin.tire_damping_n_s_per_m,
        control.get(ControlParam::LqrTravelWeight),
        control.get(ControlParam::LqrTireWeight),
        control.get(ControlParam::LqrForceWeight)
    )
}

/// The expected cost rate E[J] of any gain k on a road of white velocity with two-sided
/// intensity `w` (m²/s): w·gᵀPg, with P from the closed loop's Lyapunov equation
/// (A − Bk)ᵀP + P(A − Bk) + Q − Nk − kᵀNᵀ + kᵀRk = 0. `None` when the loop is unstable.
pub fn expected_cost(lin: &LinearModel, control: &Control, gains: &[f64; 4], w: f64) -> Option<f64> {
    let (a, b, g) = state_space(lin);
    cost_rate((&a, &b, &g), &cost(lin, control), &DMatrix::from_row_slice(1, 4, gains), w)
}

/// E[J] of the gain `k` on (A, B, G) for the cost (Q, R, N), the disturbance white with
/// intensity `w`: [`expected_cost`] for any state.
pub(crate) fn cost_rate(
    (a, b, g): (&DMatrix<f64>, &DMatrix<f64>, &DMatrix<f64>),
    (q, r, n): &(DMatrix<f64>, DMatrix<f64>, DMatrix<f64>),
    k: &DMatrix<f64>,
    w: f64,
) -> Option<f64> {
    let a_cl = a - b * k;
    if super::care::spectral_abscissa(&a_cl) >= 0.0 {
        return None;
    }
    let c = q - n * k - k.transpose() * n.transpose() + k.transpose() * r * k;
    let p = super::care::lyapunov(&a_cl, &c)?;
    Some(w * (g.transpose() * p * g)[(0, 0)])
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
        for (qt, qd, r) in [(1e4, 1e5, 1e-6), (1.0, 1e7, 0.0), (1e6, 1e3, 1e-4), (1e2, 1e9, 1e-8), (1e9, 1e11, 1e-2)] {
            let mut c = Control::with_law(Law::Lqr);
            c.set(ControlParam::LqrTravelWeight, qt).expect("in range");
            c.set(ControlParam::LqrTireWeight, qd).expect("in range");
            c.set(ControlParam::LqrForceWeight, r).expect("in range");
            let d = design(&lin(), &c).expect("a design");
            assert!(d.riccati_residual < 1e-9, "{qt} {qd} {r}: residual {}", d.riccati_residual);
            assert!(d.closed_loop_abscissa < 0.0);
        }
    }

    #[test]
    fn no_weight_on_travel_and_a_free_force_leave_a_drift_the_cost_cannot_see() {
        // q_travel = 0, r = 0: u = Ks·x₁ holds any constant travel at no cost (z̈s = 0, the tire
        // unmoved), an eigenvalue 0 of the Hamiltonian: no stabilising solution, said so.
        let mut c = Control::with_law(Law::Lqr);
        c.values[ControlParam::LqrTravelWeight as usize] = 0.0;
        c.set(ControlParam::LqrForceWeight, 0.0).expect("in range");
        let (a, b, _) = state_space(&lin());
        let (q, r, n) = cost(&lin(), &c);
        assert!(crate::control::care::solve(&a, &b, &q, &r, &n).is_err());
        // Which is why the table starts q_travel at 1: the design names the field.
        let e = design(&lin(), &c).expect_err("out of range");
        assert_eq!(
            e.to_string(),
            "LQR weight on travel (lqr-travel-weight) = 0 1/s⁴ is out of range: allowed 1 to 1000000000 1/s⁴"
        );
    }

    #[test]
    fn the_gains_are_optimal() {
        // E[J] = w·gᵀPg of the closed loop, by a route independent of the Riccati solve: every
        // perturbation of the optimal gains, in each direction and both signs, costs more, and
        // the passive car (k = 0) costs more still.
        let c = Control::with_law(Law::Lqr);
        let l = lin();
        let d = design(&l, &c).expect("a design");
        let w = 1e-4;
        let best = expected_cost(&l, &c, &d.gains, w).expect("stable");
        let passive = expected_cost(&l, &c, &[0.0; 4], w).expect("stable");
        assert!(passive > best, "{passive} vs {best}");
        for i in 0..4 {
            for f in [-0.05, 0.05] {
                let mut k = d.gains;
                k[i] += f * k[i].abs().max(10.0);
                let j = expected_cost(&l, &c, &k, w).expect("still stable");
                assert!(j > best, "gain {i} × {f}: {j} vs {best}");
            }
        }
    }
}
