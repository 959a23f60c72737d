//! The model: the forces of the nonlinear quarter car at one instant (damper law, spring,
//! tire contact) and the right-hand side of its equations of motion.
//!
//! ```text
//! v  = żs − żu                              damper velocity (v > 0: rebound, v < 0: compression)
//! Fd = c(v)·v,  c = Cr if v > 0, Cc if v < 0 damper force (positive in rebound)
//! Ft = max(0, Fst + Kt(z0 − zu) + Ct(ż0 − żu))   unilateral tire force
//! Ms z̈s = −Ks(zs − zu) − Fd
//! Mu z̈u =  Ks(zs − zu) + Fd + Ft − Fst
//! ```

use super::problem::{BumpInput, SolverSettings};
use crate::params::QuarterCar;
use crate::road::Road;

/// The nonlinear model with its parameters unpacked.
#[derive(Clone, Copy)]
pub struct Model<'a> {
    car: QuarterCar,
    fst: f64,
    road: &'a dyn Road,
    speed: f64,
}

/// Every force and kinematic quantity at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forces {
    /// Road height z0, m.
    pub z0_m: f64,
    /// Road velocity ż0, m/s.
    pub z0_vel_m_s: f64,
    /// Damper velocity v = żs − żu, m/s.
    pub damper_vel_m_s: f64,
    /// Acting damper coefficient, N·s/m.
    pub damper_coeff_n_s_per_m: f64,
    /// Damper force c(v)·v, N (positive in rebound).
    pub damper_n: f64,
    /// Spring force Ks(zs − zu), N.
    pub spring_n: f64,
    /// Tire force before clipping, N (negative: the road would have to pull).
    pub tire_raw_n: f64,
    /// Tire force max(0, tire_raw), N.
    pub tire_n: f64,
    /// z̈s, m/s².
    pub sprung_accel_m_s2: f64,
    /// z̈u, m/s².
    pub unsprung_accel_m_s2: f64,
}

impl<'a> Model<'a> {
    /// Unpacks a checked input.
    pub fn new(input: &'a BumpInput) -> Self {
        Self::with_road(&input.car, &input.road, input.speed_m_per_s)
    }

    /// A car on any road at speed V (m/s).
    pub fn with_road(car: &QuarterCar, road: &'a dyn Road, speed_m_per_s: f64) -> Self {
        Self { car: *car, fst: car.static_tire_load_n(), road, speed: speed_m_per_s }
    }

    /// The car and the speed in words, for error reports.
    pub fn describe(&self, duration_s: f64, settings: &SolverSettings) -> String {
        let c = &self.car;
        format!(
            "Ms {} kg, Mu {} kg, Ks {} N/m, Kt {} N/m, Ct {} N·s/m, Cc {} N·s/m, Cr {} N·s/m, V {} m/s, T {} s, \
             rtol {:e}, atol {:e}",
            c.sprung_mass_kg,
            c.unsprung_mass_kg,
            c.spring_rate_n_per_m,
            c.tire_rate_n_per_m,
            c.tire_damping_n_s_per_m,
            c.compression_damping_n_s_per_m,
            c.rebound_damping_n_s_per_m,
            self.speed,
            duration_s,
            settings.tol.rel_tol,
            settings.tol.abs_tol
        )
    }

    /// Times (s) at which the road's segments start, after t = 0.
    pub(super) fn break_times(&self) -> Vec<f64> {
        self.road.break_points_m().iter().map(|x| x / self.speed).filter(|t| *t > 0.0).collect()
    }

    /// The road segment in force from time t on (right-continuous).
    pub(super) fn segment_at(&self, t: f64) -> usize {
        self.road.segment_of(self.speed * t)
    }

    /// Forces and accelerations at (t, y = [zs, zu, żs, żu]) with the road formula of `seg`.
    pub fn forces(&self, seg: usize, t: f64, y: &[f64; 4]) -> Forces {
        let c = &self.car;
        let (z0, slope) = self.road.eval_on(seg, self.speed * t);
        let z0_vel = self.speed * slope;
        let v = y[2] - y[3];
        let coeff = if v > 0.0 { c.rebound_damping_n_s_per_m } else { c.compression_damping_n_s_per_m };
        let damper = coeff * v;
        let spring = c.spring_rate_n_per_m * (y[0] - y[1]);
        let tire_raw = self.fst + c.tire_rate_n_per_m * (z0 - y[1]) + c.tire_damping_n_s_per_m * (z0_vel - y[3]);
        let tire = tire_raw.max(0.0);
        Forces {
            z0_m: z0,
            z0_vel_m_s: z0_vel,
            damper_vel_m_s: v,
            damper_coeff_n_s_per_m: coeff,
            damper_n: damper,
            spring_n: spring,
            tire_raw_n: tire_raw,
            tire_n: tire,
            sprung_accel_m_s2: (-spring - damper) / c.sprung_mass_kg,
            unsprung_accel_m_s2: (spring + damper + tire - self.fst) / c.unsprung_mass_kg,
        }
    }

    /// The right-hand side ẏ = f(t, y) on segment `seg`.
    pub fn rhs(&self, seg: usize, t: f64, y: &[f64; 4]) -> [f64; 4] {
        let f = self.forces(seg, t, y);
        [y[2], y[3], f.sprung_accel_m_s2, f.unsprung_accel_m_s2]
    }

    /// The switching functions: damper velocity and unclipped tire force.
    pub(super) fn switches(&self, seg: usize, t: f64, y: &[f64; 4]) -> [f64; 2] {
        let f = self.forces(seg, t, y);
        [f.damper_vel_m_s, f.tire_raw_n]
    }

    /// Mechanical energy on a flat road at rest (z0 = 0), J: kinetic + spring + the tire's and
    /// gravity's potential. Non-increasing with positive damping once the road input is over.
    ///
    /// ```text
    /// E = ½Ms żs² + ½Mu żu² + ½Ks(zs − zu)² + U(zu),  δ = Fst/Kt,
    /// U = ½Kt zu²                  for zu ≤ δ (tire compressed)
    /// U = ½Kt δ² + Fst (zu − δ)    for zu > δ (airborne: gravity only)
    /// ```
    pub fn energy_flat_road(&self, y: &[f64; 4]) -> f64 {
        let c = &self.car;
        let kt = c.tire_rate_n_per_m;
        let delta = self.fst / kt;
        let u =
            if y[1] <= delta { 0.5 * kt * y[1] * y[1] } else { 0.5 * kt * delta * delta + self.fst * (y[1] - delta) };
        0.5 * c.sprung_mass_kg * y[2] * y[2]
            + 0.5 * c.unsprung_mass_kg * y[3] * y[3]
            + 0.5 * c.spring_rate_n_per_m * (y[0] - y[1]).powi(2)
            + u
    }
}
