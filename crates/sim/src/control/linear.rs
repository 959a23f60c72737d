//! A control law in the linear analyses: the controlled quarter car as a [`LinearSystem`] (the
//! seam's general path gives its frequency response), the invariant points, and its ride on a
//! random road with the actuator's force and power.
//!
//! A force u between the masses (up on the body) that is linear in the state,
//! u = d·z + v·ż + r·z0, enters the equations of motion as
//!
//! ```text
//! M z̈ + (C + Cu) ż + (K + Ku) z = (B_d + Bu) z0,   Cu = [[−v], [v]],  Ku = [[−d], [d]],  Bu = [r, −r]ᵀ
//! ```
//!
//! (rows: body, wheel). The sum of the two equations of motion, Ms z̈s + Mu z̈u = Ft − Fst, has no
//! u in it: with Ct = 0, at ω = √(Kt/Mu) the wheel's own inertia balances the tire and
//! |z̈s/z0| = Kt/Ms whatever u is, and at ω = √(Kt/(Ms+Mu)) the travel is |(zs − zu)/z0| =
//! (Ms+Mu)/Ms (Hedrick & Butsuen 1990): no law that acts between the masses moves them.

use serde::{Deserialize, Serialize};

use super::{Control, ControlForce, ControlParam, Law};
use crate::error::SimError;
use crate::iso8608::{RoadClass, iso_band_hz};
use crate::quarter_car::{FrfOutput, LinearModel};
use crate::random_road::spectral::{BandQuadrature, RIDE_VARIANCES, SpectralRms, rms_of};
use crate::system::linear::LinearSystem;

/// The index of the control force in [`system`]'s outputs (after the five of [`FrfOutput::ALL`]).
pub const CONTROL_FORCE: usize = FrfOutput::ALL.len();

/// The index of the damper velocity v = żs − żu in [`system`]'s outputs.
pub const DAMPER_VELOCITY: usize = FrfOutput::ALL.len() + 1;

/// The law's force as a linear function of the state (the LQR's gains designed here).
pub fn force(lin: &LinearModel, control: &Control) -> Result<ControlForce, SimError> {
    control.validate()?;
    let (sky, ground, alpha) =
        (control.get(ControlParam::CSky), control.get(ControlParam::CGround), control.get(ControlParam::HybridAlpha));
    Ok(match control.law {
        Law::Passive => ControlForce::default(),
        Law::SkyhookIdeal => ControlForce { vel: [-sky, 0.0], ..ControlForce::default() },
        Law::GroundhookIdeal => ControlForce { vel: [0.0, ground], ..ControlForce::default() },
        Law::HybridIdeal => ControlForce { vel: [-alpha * sky, (1.0 - alpha) * ground], ..ControlForce::default() },
        Law::Lqr => super::lqr::design(lin, control)?.force(),
        Law::Skyhook | Law::Groundhook | Law::SkyhookOnOff | Law::Add => {
            return Err(SimError::Param(crate::params::ParamError::Invalid {
                field: "control",
                reason: format!(
                    "{} is a semi-active damper (its coefficient switches with the motion): it has no linear response; \
                     run it in the time domain (the bump test, the random road's run), or take {} for the linear analyses",
                    control.law.key(),
                    control.law.ideal_counterpart().key()
                ),
            }));
        }
    })
}

/// The controlled quarter car: the passive car's five outputs ([`FrfOutput::ALL`]), then the
/// control force u ([`CONTROL_FORCE`], N per m of road) and the damper velocity
/// ([`DAMPER_VELOCITY`]): [`LinearModel::controlled_system`].
pub fn system(lin: &LinearModel, u: &ControlForce) -> LinearSystem<2, 1> {
    lin.controlled_system(u)
}

/// The invariant points of a quarter car (exact for Ct = 0; approximate otherwise).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InvariantPoints {
    /// ω = √(Kt/Mu), rad/s: the wheel's frequency on its tire with the body held still.
    pub body_accel_omega_rad_s: f64,
    /// |z̈s/z0| there, Kt/Ms, 1/s².
    pub body_accel_per_road_s2: f64,
    /// ω = √(Kt/(Ms + Mu)), rad/s: the whole car on its tire (the locked suspension).
    pub travel_omega_rad_s: f64,
    /// |(zs − zu)/z0| there, (Ms + Mu)/Ms.
    pub travel_per_road: f64,
}

/// The invariant points of `lin`.
pub fn invariant_points(lin: &LinearModel) -> InvariantPoints {
    let (ms, mu, kt) = (lin.sprung_mass_kg, lin.unsprung_mass_kg, lin.tire_rate_n_per_m);
    InvariantPoints {
        body_accel_omega_rad_s: (kt / mu).sqrt(),
        body_accel_per_road_s2: kt / ms,
        travel_omega_rad_s: (kt / (ms + mu)).sqrt(),
        travel_per_road: (ms + mu) / ms,
    }
}

/// What a car reaches at the invariant points' frequencies: the points hold exactly for Ct = 0,
/// and a car with tire damping (the report car's 200 N·s/m) misses them, law by law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InvariantValues {
    /// |z̈s/z0| at ω = √(Kt/Mu), 1/s² (Kt/Ms exactly for Ct = 0).
    pub body_accel_per_road_s2: f64,
    /// |(zs − zu)/z0| at ω = √(Kt/(Ms + Mu)) ((Ms + Mu)/Ms exactly for Ct = 0).
    pub travel_per_road: f64,
}

/// The values `control` reaches on `lin` at the invariant points' frequencies (the passive
/// car's for [`Law::Passive`]; a semi-active law has none: an error naming it).
pub fn invariant_values(lin: &LinearModel, control: &Control) -> Result<InvariantValues, SimError> {
    let p = invariant_points(lin);
    let sys = system(lin, &force(lin, control)?);
    Ok(InvariantValues {
        body_accel_per_road_s2: crate::frf::transfer(&sys, FrfOutput::SprungAccel as usize, p.body_accel_omega_rad_s)
            .norm(),
        travel_per_road: crate::frf::transfer(&sys, FrfOutput::Travel as usize, p.travel_omega_rad_s).norm(),
    })
}

/// A law's ride on a random road (the linear model over the ISO 8608 band) and what its
/// actuator does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlRide {
    /// The RMS responses (as for the passive car).
    pub rms: SpectralRms,
    /// RMS control force, N.
    pub control_force_n: f64,
    /// Mean power the actuator puts into the suspension, E[u·v], W (negative: it dissipates on
    /// average).
    pub mean_power_w: f64,
    /// The share of time u·v > 0, when the force needs power (a damper, semi-active or not,
    /// cannot give it): 1/2 + arcsin(ρ)/π for Gaussian u and v with correlation ρ.
    pub power_share: f64,
    /// The mean power an actuator that cannot regenerate must supply, E[max(u·v, 0)], W:
    /// [`positive_power`] of the Gaussian u and v (E[u·v] < 0 hides it).
    pub positive_power_w: f64,
}

/// E[max(u·v, 0)] of zero-mean jointly Gaussian u, v with RMS values σu, σv and correlation ρ:
/// σu·σv·(ρ/2 + (√(1 − ρ²) + ρ·arcsin ρ)/π), the half of E[u·v] + E[|u·v|] (E[|XY|] of unit
/// normals, 2(√(1 − ρ²) + ρ·arcsin ρ)/π: Nabeya, *Ann. Inst. Statist. Math.* 3 (1951)).
pub fn positive_power(sigma_u: f64, sigma_v: f64, rho: f64) -> f64 {
    let rho = rho.clamp(-1.0, 1.0);
    let abs = 2.0 * ((1.0 - rho * rho).sqrt() + rho * rho.asin()) / std::f64::consts::PI;
    (sigma_u * sigma_v * 0.5 * (rho + abs)).max(0.0)
}

/// The ride of the controlled car `sys` ([`system`]) on a class-`class` road at V m/s.
pub fn ride_of(lin: &LinearModel, sys: &LinearSystem<2, 1>, class: RoadClass, speed_m_per_s: f64) -> ControlRide {
    let q = BandQuadrature::new(class, speed_m_per_s, iso_band_hz(speed_m_per_s));
    // The passive car's five ride variances (its damper velocity is this system's), then u.
    let mut wanted = RIDE_VARIANCES;
    wanted[4] = (DAMPER_VELOCITY, false);
    let v = q.variances(sys, &[&wanted[..], &[(CONTROL_FORCE, false)]].concat());
    let cov = q.covariance(sys, CONTROL_FORCE, DAMPER_VELOCITY);
    let (force_rms, vel_rms) = (v[5].sqrt(), v[4].sqrt());
    let rho = if force_rms > 0.0 && vel_rms > 0.0 { (cov / (force_rms * vel_rms)).clamp(-1.0, 1.0) } else { -1.0 };
    ControlRide {
        rms: rms_of([v[0], v[1], v[2], v[3], v[4]], lin.static_tire_load_n(), class, speed_m_per_s),
        control_force_n: force_rms,
        mean_power_w: cov,
        power_share: if force_rms > 0.0 { 0.5 + rho.asin() / std::f64::consts::PI } else { 0.0 },
        positive_power_w: positive_power(force_rms, vel_rms, rho),
    }
}

/// The ride of `control` on the car `lin`; an unstable closed loop has none
/// ([`SimError::Unstable`], naming its largest pole real part: [`super::stability`]).
pub fn ride(
    lin: &LinearModel,
    control: &Control,
    class: RoadClass,
    speed_m_per_s: f64,
) -> Result<ControlRide, SimError> {
    super::stability::check_stable(lin, control)?;
    Ok(ride_of(lin, &system(lin, &force(lin, control)?), class, speed_m_per_s))
}

#[cfg(test)]
mod tests {
    use nalgebra::{Complex, DMatrix};

    use super::*;
    use crate::quarter_car::QuarterCar;

    fn car(ct: f64) -> LinearModel {
        LinearModel::from_car(&QuarterCar { tire_damping_n_s_per_m: ct, ..QuarterCar::report_car() })
    }

    fn laws() -> Vec<Control> {
        let mut out: Vec<Control> = Law::LINEAR.into_iter().map(Control::with_law).collect();
        // And a few more coefficients: strong skyhook, pure groundhook share, a heavy LQR.
        let mut c = Control::with_law(Law::SkyhookIdeal);
        c.set(ControlParam::CSky, 15_000.0).expect("in range");
        out.push(c);
        let mut c = Control::with_law(Law::HybridIdeal);
        c.set(ControlParam::HybridAlpha, 0.1).expect("in range");
        out.push(c);
        let mut c = Control::with_law(Law::Lqr);
        c.set(ControlParam::LqrTireWeight, 1e8).expect("in range");
        c.set(ControlParam::LqrForceWeight, 0.0).expect("in range");
        out.push(c);
        out
    }

    #[test]
    fn no_law_between_the_masses_moves_the_invariant_points() {
        // Ct = 0 (the points' condition); to 1e-9 relative: rounding of the 2 × 2 solve.
        for cs in [0.0, 500.0, 3000.0] {
            let mut l = car(0.0);
            l.damping_n_s_per_m = cs;
            let p = invariant_points(&l);
            for c in laws() {
                if cs == 0.0 && c.law == Law::Passive {
                    continue; // undamped: the passive car is singular at its own resonances only
                }
                let sys = system(&l, &force(&l, &c).expect("a law"));
                let acc = crate::frf::transfer(&sys, FrfOutput::SprungAccel as usize, p.body_accel_omega_rad_s).norm();
                let travel = crate::frf::transfer(&sys, FrfOutput::Travel as usize, p.travel_omega_rad_s).norm();
                assert!(
                    (acc / p.body_accel_per_road_s2 - 1.0).abs() < 1e-9,
                    "{:?} Cs {cs}: {acc} vs {}",
                    c.law,
                    p.body_accel_per_road_s2
                );
                assert!((travel / p.travel_per_road - 1.0).abs() < 1e-9, "{:?} Cs {cs}: {travel}", c.law);
            }
        }
        // The report car: Kt/Ms = 750 s⁻².
        assert!((invariant_points(&car(0.0)).body_accel_per_road_s2 - 750.0).abs() < 1e-12);
    }

    #[test]
    fn with_tire_damping_the_laws_miss_the_invariant_point_each_its_own_way() {
        // The lecturer's recomputation for the default car (Ct = 200 N·s/m), against the Ct = 0
        // ideal 750 s⁻²: passive 578, skyhook 568, LQR 628, groundhook 686 (each to half a unit).
        let l = car(200.0);
        for (law, want) in
            [(Law::Passive, 578.0), (Law::SkyhookIdeal, 568.0), (Law::Lqr, 628.0), (Law::GroundhookIdeal, 686.0)]
        {
            let v = invariant_values(&l, &Control::with_law(law)).expect("a linear law");
            assert!((v.body_accel_per_road_s2 - want).abs() <= 0.5, "{law:?}: {}", v.body_accel_per_road_s2);
        }
        // With Ct = 0 every law reaches the ideal.
        let v = invariant_values(&car(0.0), &Control::with_law(Law::Lqr)).expect("a linear law");
        assert!((v.body_accel_per_road_s2 / 750.0 - 1.0).abs() < 1e-9);
    }

    /// Independent reference: the closed loop in the state x = [zs − zu, żs, zu − z0, żu] with
    /// the law written as a force on the body from x (skyhook u = −c_sky·x₂, groundhook
    /// u = c_ground·x₄, LQR u = −k·x), solved as (iωI − A + Bk) X = G·iω by nalgebra's LU.
    fn state_space_transfers(l: &LinearModel, k: [f64; 4], omega: f64) -> [Complex<f64>; 6] {
        let (a, b, g) = crate::control::lqr::state_space(l);
        let kk = DMatrix::from_row_slice(1, 4, &k);
        let a_cl = (&a - &b * &kk).map(|v| Complex::new(v, 0.0));
        let s = Complex::new(0.0, omega);
        let m = DMatrix::<Complex<f64>>::identity(4, 4) * s - a_cl;
        let x = m.lu().solve(&(g.map(|v| Complex::new(v, 0.0)) * s)).expect("regular");
        let (kt, ct) = (l.tire_rate_n_per_m, l.tire_damping_n_s_per_m);
        let one = Complex::new(1.0, 0.0);
        let zs = x[0] + x[2] + one;
        let u = -(0..4).map(|i| x[i] * k[i]).sum::<Complex<f64>>();
        [zs, x[2] + one, x[0], -zs * omega * omega, -(x[2] * kt + x[2] * s * ct), u]
    }

    #[test]
    fn each_law_on_the_general_path_is_its_state_space_closed_loop() {
        // To 1e-9 relative: two formulations (the seam's matrices in z, the state space in x) and
        // two solvers; the tire force's low-frequency cancellation costs up to 1e3 of rounding.
        let l = car(200.0);
        for c in laws() {
            let u = force(&l, &c).expect("a law");
            let (sky, ground, alpha) =
                (c.get(ControlParam::CSky), c.get(ControlParam::CGround), c.get(ControlParam::HybridAlpha));
            let k = match c.law {
                Law::Passive => [0.0; 4],
                Law::SkyhookIdeal => [0.0, sky, 0.0, 0.0],
                Law::GroundhookIdeal => [0.0, 0.0, 0.0, -ground],
                Law::HybridIdeal => [0.0, alpha * sky, 0.0, -(1.0 - alpha) * ground],
                Law::Lqr => crate::control::lqr::design(&l, &c).expect("a design").gains,
                _ => unreachable!("linear laws only"),
            };
            let sys = system(&l, &u);
            for omega in [0.5, 6.0, 8.6, 25.0, 69.0, 300.0] {
                let want = state_space_transfers(&l, k, omega);
                let got = crate::frf::transfers(&sys, omega);
                for (i, w) in want.iter().enumerate() {
                    assert!(
                        (got[i] - w).norm() <= 1e-9 * w.norm().max(1e-9),
                        "{:?} output {i} at ω {omega}: {} vs {w}",
                        c.law,
                        got[i]
                    );
                }
            }
        }
    }

    #[test]
    fn skyhook_removes_the_body_resonance_and_groundhook_costs_comfort() {
        let l = car(200.0);
        let class = RoadClass::C;
        let passive = ride(&l, &Control::passive(), class, 20.0).expect("ride");
        let sky = ride(&l, &Control::with_law(Law::SkyhookIdeal), class, 20.0).expect("ride");
        let ground = ride(&l, &Control::with_law(Law::GroundhookIdeal), class, 20.0).expect("ride");
        assert!(sky.rms.weighted_sprung_accel_m_s2 < 0.8 * passive.rms.weighted_sprung_accel_m_s2);
        assert!(ground.rms.weighted_sprung_accel_m_s2 > passive.rms.weighted_sprung_accel_m_s2);
        assert!(ground.rms.dynamic_tire_load_n < passive.rms.dynamic_tire_load_n);
        // The passive car has no force and needs no power.
        assert_eq!((passive.control_force_n, passive.power_share), (0.0, 0.0));
        // The ideal skyhook needs power part of the time (a damper cannot push the way it moves).
        assert!(sky.power_share > 0.05 && sky.power_share < 0.95, "{}", sky.power_share);
        // A peak of |Zs/Z0| at the body's frequency with passive damping; none with skyhook.
        let grid = crate::frf::FrequencyGrid::log_hz(0.3, 5.0, 400).expect("grid");
        let zs = |c: &Control| {
            crate::frf::frequency_response(&system(&l, &force(&l, c).expect("a law")), &grid)
                .curve("zs")
                .map(|c| c.mag.iter().copied().fold(0.0, f64::max))
                .expect("zs")
        };
        assert!(zs(&Control::passive()) > 3.0);
        assert!(zs(&Control::with_law(Law::SkyhookIdeal)) < 1.2);
    }

    #[test]
    fn the_mean_power_is_the_integral_of_the_force_times_the_damper_velocity() {
        // A damper is a law too: u = −c·v on top of the passive damper dissipates c·E[v²].
        let l = car(200.0);
        let c = 700.0;
        let u = ControlForce { vel: [-c, c], ..ControlForce::default() };
        let r = ride_of(&l, &system(&l, &u), RoadClass::C, 20.0);
        let v2 = r.rms.damper_velocity_m_s.powi(2);
        assert!((r.mean_power_w + c * v2).abs() < 1e-9 * c * v2, "{} vs {}", r.mean_power_w, -c * v2);
        assert!(r.power_share.abs() < 1e-12, "a damper never needs power: {}", r.power_share);
        assert!(r.positive_power_w.abs() < 1e-9 * c * v2, "nor any positive power: {}", r.positive_power_w);
    }

    #[test]
    fn the_positive_power_is_the_gaussian_mean_of_max_uv_0() {
        // Against the bivariate normal density integrated numerically (an independent check of
        // the closed form), at correlations from −0.95 to 0.95, σu = 3, σv = 0.5.
        let (su, sv) = (3.0, 0.5);
        for rho in [-0.95, -0.5, 0.0, 0.3, 0.8, 0.95] {
            let (n, half) = (1200, 8.0);
            let h = 2.0 * half / n as f64;
            let norm = 1.0 / (2.0 * std::f64::consts::PI * (1.0f64 - rho * rho).sqrt());
            let mut sum = 0.0;
            for i in 0..n {
                let x = -half + (i as f64 + 0.5) * h;
                for j in 0..n {
                    let y = -half + (j as f64 + 0.5) * h;
                    let q = (x * x - 2.0 * rho * x * y + y * y) / (1.0 - rho * rho);
                    sum += (x * y).max(0.0) * norm * (-0.5 * q).exp();
                }
            }
            let numeric = su * sv * sum * h * h;
            let closed = positive_power(su, sv, rho);
            assert!((closed - numeric).abs() < 1e-5 * su * sv, "ρ {rho}: {closed} vs {numeric}");
        }
        // Its ends: never any at ρ = −1 (a damper), all of E[u·v] at ρ = 1, σuσv/π at ρ = 0.
        assert_eq!(positive_power(su, sv, -1.0), 0.0);
        assert!((positive_power(su, sv, 1.0) - su * sv).abs() < 1e-12);
        assert!((positive_power(su, sv, 0.0) - su * sv / std::f64::consts::PI).abs() < 1e-12);
        // The ideal skyhook dissipates on average yet needs power: E[max(u·v, 0)] > 0 > E[u·v].
        let l = car(200.0);
        let sky = ride(&l, &Control::with_law(Law::SkyhookIdeal), RoadClass::C, 20.0).expect("ride");
        assert!(sky.mean_power_w < 0.0 && sky.positive_power_w > 0.0, "{sky:?}");
    }
}
