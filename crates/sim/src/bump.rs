//! The nonlinear bump response: an asymmetric damper and a tire that can leave the road.
//!
//! Coordinates are measured from static equilibrium, positive up; gravity enters only through
//! the static tire load Fst = (Ms + Mu)·g (SPEC.md, "Nonlinear time-domain model"):
//!
//! ```text
//! v  = żs − żu                              damper velocity (v > 0: rebound, v < 0: compression)
//! Fd = c(v)·v,  c = Cr if v > 0, Cc if v < 0 damper force (positive in rebound)
//! Ft = max(0, Fst + Kt(z0 − zu) + Ct(ż0 − żu))   unilateral tire force
//! Ms z̈s = −Ks(zs − zu) − Fd
//! Mu z̈u =  Ks(zs − zu) + Fd + Ft − Fst
//! ```
//!
//! The right-hand side is continuous but has kinks where v = 0 and where the tire force
//! reaches zero, and the road velocity jumps at the ends of some profiles. The driver
//! integrates with Dormand–Prince 5(4) ([`crate::ode`]), stops exactly at the road's break
//! points (each step evaluates one road segment only), locates every damper reversal, lift-off
//! and touch-down on the dense output (Illinois method) and restarts the step there, so that no
//! step straddles a kink. Output is the dense output sampled on a uniform grid; metrics are
//! computed from every step (five samples each, peaks refined by golden-section search on the
//! dense output), not from the plotting grid.

use serde::{Deserialize, Serialize};

use crate::numeric::golden_max;
use crate::ode::{self, Step, Tolerances};
use crate::params::{ParamError, QuarterCar};
use crate::road::{Road, RoadParam, RoadProfile};

/// Everything the bump simulation needs, checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BumpInput {
    /// The car (Cc and Cr used as they are: no equivalent damper here).
    pub car: QuarterCar,
    /// The road profile.
    pub road: RoadProfile,
    /// Vehicle speed V, m/s.
    pub speed_m_per_s: f64,
    /// Simulated time T, s.
    pub duration_s: f64,
}

impl Default for BumpInput {
    fn default() -> Self {
        Self {
            car: QuarterCar::report_car(),
            road: RoadProfile::default(),
            speed_m_per_s: RoadParam::Speed.spec().default,
            duration_s: RoadParam::Duration.spec().default,
        }
    }
}

impl BumpInput {
    /// Checks every field against the parameter tables.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.car.validate()?;
        RoadProfile::new(self.road.shape, self.road.height_m, self.road.length_m)?;
        RoadParam::Speed.spec().check(self.speed_m_per_s)?;
        RoadParam::Duration.spec().check(self.duration_s)?;
        Ok(())
    }

    /// The value of one road parameter, SI.
    pub fn road_value(&self, p: RoadParam) -> f64 {
        match p {
            RoadParam::Height => self.road.height_m,
            RoadParam::Length => self.road.length_m,
            RoadParam::Speed => self.speed_m_per_s,
            RoadParam::Duration => self.duration_s,
        }
    }

    /// Sets one road parameter after checking it against the table; on error nothing changes.
    pub fn set_road(&mut self, p: RoadParam, value: f64) -> Result<(), ParamError> {
        let v = p.spec().check(value)?;
        let slot = match p {
            RoadParam::Height => &mut self.road.height_m,
            RoadParam::Length => &mut self.road.length_m,
            RoadParam::Speed => &mut self.speed_m_per_s,
            RoadParam::Duration => &mut self.duration_s,
        };
        *slot = v;
        Ok(())
    }
}

/// Solver settings (not model parameters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Error control of the integrator.
    pub tol: Tolerances,
    /// Points of the uniform output grid, including both ends.
    pub n_output_points: usize,
    /// Step budget before giving up with an error.
    pub max_steps: usize,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self { tol: Tolerances { rel_tol: 1e-8, abs_tol: 1e-10 }, n_output_points: 2001, max_steps: 200_000 }
    }
}

/// What happened at an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// Tire force reached zero: the wheel leaves the road.
    LiftOff,
    /// Tire force rose from zero: the wheel is back on the road.
    TouchDown,
    /// The damper started extending (Cr acts from here).
    ReboundStart,
    /// The damper started compressing (Cc acts from here).
    CompressionStart,
}

/// A located event.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// What.
    pub kind: EventKind,
    /// When, s.
    pub t_s: f64,
}

/// Time histories on the uniform output grid (all SI; accelerations absolute, not + g).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TimeSeries {
    /// Time, s.
    pub t_s: Vec<f64>,
    /// Road height z0, m.
    pub z0_m: Vec<f64>,
    /// Road velocity ż0, m/s.
    pub z0_vel_m_s: Vec<f64>,
    /// Body displacement zs, m.
    pub zs_m: Vec<f64>,
    /// Wheel displacement zu, m.
    pub zu_m: Vec<f64>,
    /// Body velocity żs, m/s.
    pub zs_vel_m_s: Vec<f64>,
    /// Wheel velocity żu, m/s.
    pub zu_vel_m_s: Vec<f64>,
    /// Body acceleration z̈s, m/s².
    pub sprung_accel_m_s2: Vec<f64>,
    /// Wheel acceleration z̈u, m/s².
    pub unsprung_accel_m_s2: Vec<f64>,
    /// Suspension travel zs − zu, m (positive: extended).
    pub travel_m: Vec<f64>,
    /// Damper force c(v)·v, N (positive in rebound).
    pub damper_force_n: Vec<f64>,
    /// Tire force Ft ≥ 0, N (static load included).
    pub tire_force_n: Vec<f64>,
    /// Whether the tire touches the road (Ft > 0).
    pub in_contact: Vec<bool>,
    /// The damper coefficient acting, N·s/m (Cr in rebound, Cc in compression).
    pub damper_coeff_n_s_per_m: Vec<f64>,
}

/// Summary numbers of a bump response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// max |z̈s|, m/s².
    pub peak_sprung_accel_m_s2: f64,
    /// When it occurs, s.
    pub peak_sprung_accel_t_s: f64,
    /// max |z̈u|, m/s².
    pub peak_unsprung_accel_m_s2: f64,
    /// When it occurs, s.
    pub peak_unsprung_accel_t_s: f64,
    /// RMS of z̈s over the simulated time, m/s².
    pub rms_sprung_accel_m_s2: f64,
    /// max(−travel), m (how far the suspension compresses from static).
    pub max_compression_m: f64,
    /// max(travel), m (how far it extends from static).
    pub max_extension_m: f64,
    /// min Ft, N (0 when the wheel leaves the road).
    pub min_tire_force_n: f64,
    /// Number of lift-offs.
    pub n_liftoffs: usize,
    /// Total time airborne, s.
    pub airborne_time_s: f64,
    /// Last time |z̈s| ≥ 0.05 m/s² ([`SETTLING_ACCEL_M_S2`]); `None` if still above at the end.
    pub settling_time_s: Option<f64>,
}

/// Threshold of "settled": |z̈s| below this for good, m/s².
pub const SETTLING_ACCEL_M_S2: f64 = 0.05;

/// The result of a bump simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BumpResponse {
    /// Time histories.
    pub series: TimeSeries,
    /// Summary.
    pub metrics: Metrics,
    /// Lift-offs, touch-downs and damper reversals, in time order.
    pub events: Vec<Event>,
    /// Accepted integrator steps.
    pub n_steps: usize,
    /// Rejected integrator steps.
    pub n_rejected: usize,
}

/// The nonlinear model with its parameters unpacked.
#[derive(Clone, Copy)]
pub struct Model<'a> {
    ms: f64,
    mu: f64,
    ks: f64,
    kt: f64,
    ct: f64,
    cc: f64,
    cr: f64,
    fst: f64,
    road: &'a dyn Road,
    speed: f64,
}

/// Every force and kinematic quantity at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forces {
    /// Road height, m.
    pub z0: f64,
    /// Road velocity, m/s.
    pub z0_vel: f64,
    /// Damper velocity żs − żu, m/s.
    pub v: f64,
    /// Acting damper coefficient, N·s/m.
    pub coeff: f64,
    /// Damper force c(v)·v, N.
    pub damper: f64,
    /// Spring force Ks(zs − zu), N.
    pub spring: f64,
    /// Tire force before clipping, N (negative: the road would have to pull).
    pub tire_raw: f64,
    /// Tire force max(0, tire_raw), N.
    pub tire: f64,
    /// z̈s, m/s².
    pub accel_s: f64,
    /// z̈u, m/s².
    pub accel_u: f64,
}

impl<'a> Model<'a> {
    /// Unpacks a checked input.
    pub fn new(input: &'a BumpInput) -> Self {
        Self::with_road(&input.car, &input.road, input.speed_m_per_s)
    }

    /// A car on any road at speed V (m/s).
    pub fn with_road(c: &QuarterCar, road: &'a dyn Road, speed_m_per_s: f64) -> Self {
        Self {
            ms: c.sprung_mass_kg,
            mu: c.unsprung_mass_kg,
            ks: c.spring_rate_n_per_m,
            kt: c.tire_rate_n_per_m,
            ct: c.tire_damping_n_s_per_m,
            cc: c.compression_damping_n_s_per_m,
            cr: c.rebound_damping_n_s_per_m,
            fst: c.static_tire_load_n(),
            road,
            speed: speed_m_per_s,
        }
    }

    /// Times (s) at which the road's segments start, after t = 0.
    fn break_times(&self) -> Vec<f64> {
        self.road.break_points_m().iter().map(|x| x / self.speed).filter(|t| *t > 0.0).collect()
    }

    /// The road segment in force from time t on (right-continuous).
    fn segment_at(&self, t: f64) -> usize {
        self.road.segment_of(self.speed * t)
    }

    /// Forces and accelerations at (t, y = [zs, zu, żs, żu]) with the road formula of `seg`.
    pub fn forces(&self, seg: usize, t: f64, y: &[f64; 4]) -> Forces {
        let (z0, slope) = self.road.eval_on(seg, self.speed * t);
        let z0_vel = self.speed * slope;
        let v = y[2] - y[3];
        let coeff = if v > 0.0 { self.cr } else { self.cc };
        let damper = coeff * v;
        let spring = self.ks * (y[0] - y[1]);
        let tire_raw = self.fst + self.kt * (z0 - y[1]) + self.ct * (z0_vel - y[3]);
        let tire = tire_raw.max(0.0);
        Forces {
            z0,
            z0_vel,
            v,
            coeff,
            damper,
            spring,
            tire_raw,
            tire,
            accel_s: (-spring - damper) / self.ms,
            accel_u: (spring + damper + tire - self.fst) / self.mu,
        }
    }

    /// The right-hand side ẏ = f(t, y) on segment `seg`.
    pub fn rhs(&self, seg: usize, t: f64, y: &[f64; 4]) -> [f64; 4] {
        let f = self.forces(seg, t, y);
        [y[2], y[3], f.accel_s, f.accel_u]
    }

    /// The switching functions: damper velocity and unclipped tire force.
    fn switches(&self, seg: usize, t: f64, y: &[f64; 4]) -> [f64; 2] {
        let f = self.forces(seg, t, y);
        [f.v, f.tire_raw]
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
        let delta = self.fst / self.kt;
        let u = if y[1] <= delta {
            0.5 * self.kt * y[1] * y[1]
        } else {
            0.5 * self.kt * delta * delta + self.fst * (y[1] - delta)
        };
        0.5 * self.ms * y[2] * y[2] + 0.5 * self.mu * y[3] * y[3] + 0.5 * self.ks * (y[0] - y[1]).powi(2) + u
    }
}

/// Illinois (modified regula falsi) root of `g` on [a, b] with g(a)·g(b) < 0.
fn illinois(mut g: impl FnMut(f64) -> f64, mut a: f64, mut b: f64, mut ga: f64, mut gb: f64) -> f64 {
    let mut side = 0i8;
    for _ in 0..100 {
        if (b - a).abs() <= 1e-14 {
            break;
        }
        let c = (a * gb - b * ga) / (gb - ga);
        let c = if c.is_finite() && c > a.min(b) && c < a.max(b) { c } else { 0.5 * (a + b) };
        let gc = g(c);
        if gc == 0.0 || !gc.is_finite() {
            return c;
        }
        if (gc > 0.0) == (gb > 0.0) {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
    }
    // The end of the bracket on the far side of the root: the step ends just past the switch.
    b.max(a)
}

/// Running maximum of one quantity, refined by golden-section search within a step.
#[derive(Debug, Clone, Copy)]
struct Tracker {
    best: f64,
    t: f64,
}

impl Tracker {
    fn new() -> Self {
        Self { best: f64::NEG_INFINITY, t: 0.0 }
    }

    /// Offers the samples of one step (values at θ = 0, ¼, ½, ¾, 1). Around every sample that,
    /// with the curvature the samples show, could hide a value above the best so far, a
    /// golden-section search on the dense output finds the local maximum.
    fn offer(&mut self, samples: &[f64; 5], step: &Step<4>, q: &impl Fn(f64) -> f64) {
        // Between samples a smooth q can exceed them by about |Δ²q|/8 (quadratic model);
        // twice that, plus rounding, is the margin.
        let d2 = (1..4).map(|k| (samples[k - 1] - 2.0 * samples[k] + samples[k + 1]).abs()).fold(0.0, f64::max);
        let margin = 0.25 * d2 + 1e-12 * self.best.abs().max(1e-300);
        for (k, &v) in samples.iter().enumerate() {
            if v > self.best {
                self.best = v;
                self.t = step.t0 + k as f64 / 4.0 * step.h;
            }
        }
        for (k, &v) in samples.iter().enumerate() {
            if v + margin < self.best {
                continue;
            }
            let centre = k as f64 / 4.0;
            let (th, val) = golden_max(q, (centre - 0.25).max(0.0), (centre + 0.25).min(1.0), 40);
            if val > self.best {
                self.best = val;
                self.t = step.t0 + th * step.h;
            }
        }
    }
}

/// The dense output of one step at θ = 0, ¼, ½, ¾, 1 with the forces there: shared by event
/// detection, metrics and the RMS quadrature.
struct Samples {
    ys: [[f64; 4]; 5],
    forces: [Forces; 5],
}

const THETAS: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];

impl Samples {
    fn of(model: &Model<'_>, seg: usize, step: &Step<4>) -> Self {
        let ys = THETAS.map(|th| step.at(th));
        let mut k = 0;
        let forces = ys.map(|y| {
            let f = model.forces(seg, step.t0 + THETAS[k] * step.h, &y);
            k += 1;
            f
        });
        Self { ys, forces }
    }
}

/// Everything gathered from accepted steps.
struct Collector {
    series: TimeSeries,
    dt: f64,
    n_out: usize,
    duration: f64,
    peak_s: Tracker,
    peak_u: Tracker,
    compression: Tracker,
    extension: Tracker,
    neg_tire: Tracker,
    accel_sq_integral: f64,
    /// The last step in which |z̈s| ≥ threshold, with the segment and the θ of that sample.
    last_unsettled: Option<(Step<4>, usize, f64)>,
}

impl Collector {
    fn push_output(&mut self, model: &Model<'_>, seg: usize, t: f64, y: &[f64; 4]) {
        let f = model.forces(seg, t, y);
        let s = &mut self.series;
        s.t_s.push(t);
        s.z0_m.push(f.z0);
        s.z0_vel_m_s.push(f.z0_vel);
        s.zs_m.push(y[0]);
        s.zu_m.push(y[1]);
        s.zs_vel_m_s.push(y[2]);
        s.zu_vel_m_s.push(y[3]);
        s.sprung_accel_m_s2.push(f.accel_s);
        s.unsprung_accel_m_s2.push(f.accel_u);
        s.travel_m.push(y[0] - y[1]);
        s.damper_force_n.push(f.damper);
        s.tire_force_n.push(f.tire);
        s.in_contact.push(f.tire > 0.0);
        s.damper_coeff_n_s_per_m.push(f.coeff);
    }

    fn take_step(&mut self, model: &Model<'_>, seg: usize, step: &Step<4>, smp: &Samples, last: bool) {
        // Uniform output points in [t0, t1) (and t1 itself on the last step).
        loop {
            let i = self.series.t_s.len();
            if i >= self.n_out {
                break;
            }
            let t = if i + 1 == self.n_out { self.duration } else { i as f64 * self.dt };
            if t < step.t1() || (last && t <= step.t1() + 1e-12) {
                let theta = ((t - step.t0) / step.h).clamp(0.0, 1.0);
                self.push_output(model, seg, t, &step.at(theta));
            } else {
                break;
            }
        }
        let at = |theta: f64| model.forces(seg, step.t0 + theta * step.h, &step.at(theta));
        let (forces, ys) = (&smp.forces, &smp.ys);
        self.peak_s.offer(&forces.map(|f| f.accel_s.abs()), step, &|th| at(th).accel_s.abs());
        self.peak_u.offer(&forces.map(|f| f.accel_u.abs()), step, &|th| at(th).accel_u.abs());
        self.compression.offer(&ys.map(|y| y[1] - y[0]), step, &|th| {
            let y = step.at(th);
            y[1] - y[0]
        });
        self.extension.offer(&ys.map(|y| y[0] - y[1]), step, &|th| {
            let y = step.at(th);
            y[0] - y[1]
        });
        self.neg_tire.offer(&forces.map(|f| -f.tire), step, &|th| -at(th).tire);
        // Boole's rule on the five samples for ∫ z̈s² dt.
        let a2 = forces.map(|f| f.accel_s * f.accel_s);
        self.accel_sq_integral +=
            step.h / 90.0 * (7.0 * a2[0] + 32.0 * a2[1] + 12.0 * a2[2] + 32.0 * a2[3] + 7.0 * a2[4]);
        if let Some(k) = (0..5).rev().find(|&k| forces[k].accel_s.abs() >= SETTLING_ACCEL_M_S2) {
            self.last_unsettled = Some((*step, seg, THETAS[k]));
        }
    }

    fn settling_time(&self, model: &Model<'_>) -> Option<f64> {
        let Some((step, seg, theta)) = self.last_unsettled else { return Some(0.0) };
        if (step.t0 + theta * step.h) >= self.duration - 1e-12 {
            return None; // still moving at the end
        }
        let excess =
            |th: f64| model.forces(seg, step.t0 + th * step.h, &step.at(th)).accel_s.abs() - SETTLING_ACCEL_M_S2;
        let hi = (theta + 0.25).min(1.0);
        let (ga, gb) = (excess(theta), excess(hi));
        let th = if ga >= 0.0 && gb < 0.0 { illinois(excess, theta, hi, ga, gb) } else { theta };
        Some(step.t0 + th * step.h)
    }
}

fn solver_error(t: f64, what: &str) -> ParamError {
    ParamError::Invalid { field: "solver", reason: format!("the bump simulation stopped at t = {t:.6} s: {what}") }
}

/// Simulates the bump with the default solver settings.
pub fn simulate(input: &BumpInput) -> Result<BumpResponse, ParamError> {
    simulate_with(input, &SolverSettings::default())
}

/// Simulates the bump from static equilibrium at rest, the wheel reaching the profile at t = 0.
pub fn simulate_with(input: &BumpInput, settings: &SolverSettings) -> Result<BumpResponse, ParamError> {
    input.validate()?;
    run(&Model::new(input), input.duration_s, settings)
}

/// Simulates a car on any [`Road`] (e.g. a random road) from static equilibrium at rest.
pub fn simulate_road(
    car: &QuarterCar,
    road: &dyn Road,
    speed_m_per_s: f64,
    duration_s: f64,
    settings: &SolverSettings,
) -> Result<BumpResponse, ParamError> {
    car.validate()?;
    RoadParam::Speed.spec().check(speed_m_per_s)?;
    crate::params::ParamSpec { max: 600.0, ..*RoadParam::Duration.spec() }.check(duration_s)?;
    run(&Model::with_road(car, road, speed_m_per_s), duration_s, settings)
}

fn run(model: &Model<'_>, duration: f64, settings: &SolverSettings) -> Result<BumpResponse, ParamError> {
    if !(2..=1_000_000).contains(&settings.n_output_points) {
        return Err(ParamError::Invalid { field: "n_output_points", reason: "must be 2 to 1000000".into() });
    }
    let model = *model;
    let tol = settings.tol;
    let n_out = settings.n_output_points;
    let mut col = Collector {
        series: TimeSeries::default(),
        dt: duration / (n_out - 1) as f64,
        n_out,
        duration,
        peak_s: Tracker::new(),
        peak_u: Tracker::new(),
        compression: Tracker::new(),
        extension: Tracker::new(),
        neg_tire: Tracker::new(),
        accel_sq_integral: 0.0,
        last_unsettled: None,
    };
    let breaks: Vec<f64> = model.break_times().into_iter().filter(|t| *t < duration).collect();
    let mut events = Vec::new();
    let mut t = 0.0;
    let mut y = [0.0; 4];
    let mut seg = model.segment_at(0.0);
    let mut f0 = model.rhs(seg, t, &y);
    let h_max = duration / 20.0;
    let mut h = ode::initial_step(&y, &f0, &tol, h_max);
    let mut skip_start = [false; 2];
    let (mut n_steps, mut n_rejected) = (0usize, 0usize);
    let mut in_contact = true;
    // v = 0 at rest: the damper's first direction is that of v̇ = z̈s − z̈u.
    let mut rebound = f0[2] - f0[3] > 0.0;

    while t < duration {
        if n_steps + n_rejected >= settings.max_steps {
            return Err(solver_error(t, "too many steps"));
        }
        let t_stop = breaks.iter().copied().find(|b| *b > t + 1e-14).unwrap_or(duration).min(duration);
        let mut h_try = h.min(t_stop - t);
        if t + h_try > t_stop - 1e-12 * t_stop.max(1.0) {
            h_try = t_stop - t;
        }
        if h_try.is_nan() || h_try <= 1e-14 * t.max(1.0) {
            return Err(solver_error(t, "step size underflow"));
        }
        let mut rhs = |tt: f64, yy: &[f64; 4]| model.rhs(seg, tt, yy);
        let mut s = ode::step(&mut rhs, t, &y, &f0, h_try, &tol);
        if s.err > 1.0 {
            n_rejected += 1;
            h = ode::next_step_size(h_try, s.err);
            continue;
        }
        let h_next = ode::next_step_size(h_try, s.err).min(h_max);

        // Locate the first switch inside the step on the dense output (sampled at THETAS; a
        // switch that comes and goes between two samples of one step is a graze too brief to matter).
        let g_at = |st: &Step<4>, th: f64| model.switches(seg, st.t0 + th * st.h, &st.at(th));
        let mut smp = Samples::of(&model, seg, &s);
        let samples = smp.forces.map(|f| [f.v, f.tire_raw]);
        let mut first: Option<(usize, f64)> = None;
        for i in 0..2 {
            let k0 = usize::from(skip_start[i]);
            for k in (k0 + 1)..THETAS.len() {
                let (ga, gb) = (samples[k - 1][i], samples[k][i]);
                if (ga > 0.0 && gb <= 0.0) || (ga < 0.0 && gb >= 0.0) {
                    let (a, b) = (THETAS[k - 1], THETAS[k]);
                    let root = illinois(|th| g_at(&s, th)[i], a, b, ga, gb);
                    if first.is_none_or(|(_, r)| root < r) {
                        first = Some((i, root));
                    }
                    break;
                }
            }
        }
        let mut switched = [false; 2];
        if let Some((i, theta)) = first
            && theta < 1.0
        {
            // Restart exactly at the switch: redo the step up to it.
            s = ode::step(&mut rhs, t, &y, &f0, theta * h_try, &tol);
            smp = Samples::of(&model, seg, &s);
            switched[i] = true;
        } else if let Some((i, _)) = first {
            switched[i] = true;
        }
        n_steps += 1;
        let reached_end = s.t1() >= duration - 1e-12 * duration.max(1.0);
        col.take_step(&model, seg, &s, &smp, reached_end);
        t = if reached_end { duration } else { s.t1() };
        y = s.y1;
        f0 = s.f1;
        h = h_next;
        skip_start = switched;
        if switched[0] {
            rebound = !rebound;
            events.push(Event {
                kind: if rebound { EventKind::ReboundStart } else { EventKind::CompressionStart },
                t_s: t,
            });
        }
        if switched[1] {
            in_contact = !in_contact;
            events.push(Event { kind: if in_contact { EventKind::TouchDown } else { EventKind::LiftOff }, t_s: t });
        }
        // Crossing a road break point: the road velocity may jump, and with it the tire force.
        if (t - t_stop).abs() <= 1e-12 * t_stop.max(1.0) && t < duration {
            seg = model.segment_at(t + 1e-12 * t.max(1.0));
            f0 = model.rhs(seg, t, &y);
            let g = model.switches(seg, t, &y);
            if (g[1] > 0.0) != in_contact {
                in_contact = g[1] > 0.0;
                events.push(Event { kind: if in_contact { EventKind::TouchDown } else { EventKind::LiftOff }, t_s: t });
            }
            if g[0] != 0.0 && (g[0] > 0.0) != rebound {
                rebound = g[0] > 0.0;
                events.push(Event {
                    kind: if rebound { EventKind::ReboundStart } else { EventKind::CompressionStart },
                    t_s: t,
                });
            }
            skip_start = [false; 2];
        }
    }

    let (mut n_liftoffs, mut airborne, mut lift_t) = (0usize, 0.0, None);
    for e in &events {
        match e.kind {
            EventKind::LiftOff => {
                n_liftoffs += 1;
                lift_t = Some(e.t_s);
            }
            EventKind::TouchDown => {
                if let Some(t0) = lift_t.take() {
                    airborne += e.t_s - t0;
                }
            }
            _ => {}
        }
    }
    if let Some(t0) = lift_t {
        airborne += duration - t0;
    }
    let metrics = Metrics {
        peak_sprung_accel_m_s2: col.peak_s.best,
        peak_sprung_accel_t_s: col.peak_s.t,
        peak_unsprung_accel_m_s2: col.peak_u.best,
        peak_unsprung_accel_t_s: col.peak_u.t,
        rms_sprung_accel_m_s2: (col.accel_sq_integral / duration).sqrt(),
        max_compression_m: col.compression.best,
        max_extension_m: col.extension.best,
        min_tire_force_n: -col.neg_tire.best,
        n_liftoffs,
        airborne_time_s: airborne,
        settling_time_s: col.settling_time(&model),
    };
    Ok(BumpResponse { series: col.series, metrics, events, n_steps, n_rejected })
}
