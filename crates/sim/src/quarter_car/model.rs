//! The quarter car as a switched system ([`SwitchedSystem`]) for the nonlinear runs: one
//! corner ([`crate::corner`]) between the body and the wheel, the road under the wheel; its
//! output channels and tracked quantities.
//!
//! ```text
//! y = [zs, zu, żs, żu],   x = zs − zu,   v = żs − żu
//! Ms z̈s = −Ks x − Fd + Fb + u            (the corner's force on the body, a control force u)
//! Mu z̈u =  Ks x + Fd − Fb + Ft − Fst − u  (on the wheel)
//! ```
//!
//! u is zero for the passive car; [`Model::with_control`] adds a force linear in the state and
//! the road ([`ControlForce`]: the ideal skyhook, groundhook, hybrid and LQR laws), limited to
//! ±F_max if asked (an actuator's saturation), with two more channels and three more tracks;
//! [`Model::with_actuator`] may instead put a semi-active damper in the car's damper's place,
//! the on-off skyhook's with two more switches (its band's edges, [`Band`]).

use super::car::QuarterCar;
use super::control_force::{Actuator, Band, ControlForce, HOLD_BAND_M_S};
use super::linear::LinearModel;
use crate::corner::metrics::{CORNER_TRACKS, CornerMotion, corner_track_kinds, corner_track_value};
use crate::corner::{CORNER_SWITCHES, Corner, CornerForces, Switch};
use crate::road::Road;
use crate::solve::Record;
use crate::system::channels::{Channel, Channels};
use crate::system::events::EventKind;
use crate::system::{Branches, MAX_SWITCHES, SwitchMeaning, SwitchValues, SwitchedSystem, TrackKind};

pub use crate::corner::metrics::SETTLING_ACCEL_M_S2;

/// The nonlinear quarter car with its parameters unpacked, on a road at a speed.
#[derive(Clone, Copy)]
pub struct Model<'a> {
    car: QuarterCar,
    corner: Corner,
    /// 1/Ms and 1/Mu, 1/kg (a multiplication is cheaper than a division, and this is the
    /// integrator's innermost function).
    inv_mass: (f64, f64),
    road: &'a dyn Road,
    speed: f64,
    /// The tracks for this car (the stop force's only with a stop), then the control's.
    tracks: [TrackKind; CORNER_TRACKS + CONTROL_TRACKS],
    /// The actuator (`None`: passive) and the function that evaluates it: a pointer set only by
    /// [`Model::with_actuator`], so that a program that never controls a car (the quarter car's
    /// page) never links the laws' code.
    control: Option<(Actuator, ActuatorFn)>,
}

/// The control's tracks after the corner's: ∫u·v dt (the actuator's work on the suspension),
/// max |u·v| (its peak power) and max |u|.
pub const CONTROL_TRACKS: usize = 3;

/// The quarter car at one instant: its corner's forces and the two accelerations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eval {
    /// The corner's forces.
    pub corner: CornerForces,
    /// z̈s, m/s².
    pub sprung_accel_m_s2: f64,
    /// z̈u, m/s².
    pub unsprung_accel_m_s2: f64,
    /// The control force u, N (up on the body, down on the wheel; 0 for the passive car).
    pub control_n: f64,
    /// A semi-active damper's coefficient c(t), N·s/m (NaN without one).
    pub semi_active_coeff: f64,
}

/// The quarter car's output channels: CSV columns after `t_s`, JSON keys of `series`.
pub const CHANNELS: [Channel; 16] = [
    Channel { key: "z0_m", label: "Road height z0", unit: "m", flag: false },
    Channel { key: "z0_vel_m_s", label: "Road velocity ż0", unit: "m/s", flag: false },
    Channel { key: "zs_m", label: "Body displacement zs", unit: "m", flag: false },
    Channel { key: "zu_m", label: "Wheel displacement zu", unit: "m", flag: false },
    Channel { key: "zs_vel_m_s", label: "Body velocity żs", unit: "m/s", flag: false },
    Channel { key: "zu_vel_m_s", label: "Wheel velocity żu", unit: "m/s", flag: false },
    Channel { key: "sprung_accel_m_s2", label: "Body acceleration z̈s", unit: "m/s²", flag: false },
    Channel { key: "unsprung_accel_m_s2", label: "Wheel acceleration z̈u", unit: "m/s²", flag: false },
    Channel { key: "travel_m", label: "Suspension travel zs − zu", unit: "m", flag: false },
    Channel { key: "damper_force_n", label: "Damper force F(v)", unit: "N", flag: false },
    Channel { key: "tire_force_n", label: "Tire force Ft", unit: "N", flag: false },
    Channel { key: "in_contact", label: "Tire in contact", unit: "", flag: true },
    Channel { key: "damper_coeff_n_s_per_m", label: "Damper coefficient acting", unit: "N·s/m", flag: false },
    Channel { key: "stop_force_n", label: "Stop force", unit: "N", flag: false },
    // A controlled car's only:
    Channel { key: "control_force_n", label: "Control force u", unit: "N", flag: false },
    Channel { key: "control_power_w", label: "Actuator power u·v", unit: "W", flag: false },
];

/// The passive car's channels: [`CHANNELS`] but the control's two.
pub const PASSIVE_CHANNELS: usize = 14;

impl<'a> Model<'a> {
    /// A car on any road at speed V (m/s).
    pub fn new(car: &QuarterCar, road: &'a dyn Road, speed_m_per_s: f64) -> Self {
        Self {
            car: *car,
            corner: Corner::new(car.corner_spec(), car.static_tire_load_n()),
            inv_mass: (1.0 / car.sprung_mass_kg, 1.0 / car.unsprung_mass_kg),
            road,
            speed: speed_m_per_s,
            tracks: {
                let mut t = [TrackKind::Unused; CORNER_TRACKS + CONTROL_TRACKS];
                t[..CORNER_TRACKS].copy_from_slice(&corner_track_kinds(car.suspension.has_stops()));
                t[CORNER_TRACKS..].copy_from_slice(&[TrackKind::Integral, TrackKind::Max, TrackKind::Max]);
                t
            },
            control: None,
        }
    }

    /// The car with a control force u between the masses, limited to ±`limit_n` (`None`: no
    /// limit).
    pub fn with_control(self, force: ControlForce, limit_n: Option<f64>) -> Self {
        self.with_actuator(Actuator::Force { force, limit_n: limit_n.unwrap_or(f64::INFINITY) })
    }

    /// The car with an actuator between the masses. A semi-active damper takes the place of the
    /// car's own: the car's damper is taken out here ([`QuarterCar::without_damper`]), so that no
    /// caller can leave both acting.
    pub fn with_actuator(mut self, actuator: Actuator) -> Self {
        if let Actuator::SemiActive(_) = actuator {
            self.car = self.car.without_damper();
            self.corner = Corner::new(self.car.corner_spec(), self.car.static_tire_load_n());
        }
        self.control = Some((actuator, controlled_force));
        self
    }

    /// Whether a control force acts.
    pub fn is_controlled(&self) -> bool {
        self.control.is_some()
    }

    /// The car.
    pub fn car(&self) -> &QuarterCar {
        &self.car
    }

    /// The speed, m/s.
    pub fn speed_m_per_s(&self) -> f64 {
        self.speed
    }

    /// Whether the car has a stop.
    pub fn has_stops(&self) -> bool {
        self.corner.has_stops()
    }

    /// (longest, shortest) undamped natural period of the linear car, s.
    fn natural_periods_s(&self) -> (f64, f64) {
        let omegas = super::modal::undamped_modes(&LinearModel::from_car(&self.car)).map(|m| m.omega_rad_s);
        let tau = std::f64::consts::TAU;
        (tau / omegas[0].min(omegas[1]), tau / omegas[0].max(omegas[1]))
    }

    /// The longest undamped natural period 2π/ω of the linear car, s (body bounce for any
    /// ordinary car): how long a record must go on past a settling time to show it.
    pub fn longest_natural_period_s(&self) -> f64 {
        self.natural_periods_s().0
    }

    /// Stored energy at (t, y) on segment `seg`, J: kinetic, the corner's springs, and the
    /// weight's potential Fst·zu (coordinates from static equilibrium, so the springs' preloads
    /// and gravity on the body cancel):
    ///
    /// ```text
    /// E = ½Ms żs² + ½Mu żu² + ½Ks x² + V(e) + ½Kt δ²·[δ > 0] + Fst zu
    /// ```
    ///
    /// With the road's power Ft ż0 in and the damper's F·v and the tire damping's Ct δ̇² out,
    /// dE/dt balances exactly while the tire is in contact (see the energy tests).
    pub fn stored_energy(&self, seg: usize, t: f64, y: &[f64; 4]) -> f64 {
        let c = &self.car;
        let e = self.eval(seg, t, y, None);
        0.5 * c.sprung_mass_kg * y[2] * y[2]
            + 0.5 * c.unsprung_mass_kg * y[3] * y[3]
            + self.corner.stored_energy_j(&e.corner, y[0] - y[1])
            + self.corner.static_tire_load_n() * y[1]
    }

    /// The state [zs, zu, żs, żu] at t = 0 for a start state: zero (static equilibrium), or
    /// spring and tire at their free length, at rest: zu = Fst/Kt (the tire's static
    /// deflection) and zs = zu + Ms·g/Ks (the spring's) above equilibrium.
    pub fn start_state(&self, start: super::StartState) -> [f64; 4] {
        match start {
            super::StartState::StaticEquilibrium => [0.0; 4],
            super::StartState::UnloadedSprings => {
                let zu = self.car.static_tire_deflection_m();
                [zu + self.car.spring_free_extension_m(), zu, 0.0, 0.0]
            }
        }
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
        let fst = self.corner.static_tire_load_n();
        let delta = fst / kt;
        let u = if y[1] <= delta { 0.5 * kt * y[1] * y[1] } else { 0.5 * kt * delta * delta + fst * (y[1] - delta) };
        0.5 * c.sprung_mass_kg * y[2] * y[2]
            + 0.5 * c.unsprung_mass_kg * y[3] * y[3]
            + 0.5 * c.spring_rate_n_per_m * (y[0] - y[1]).powi(2)
            + u
    }

    /// Every channel's value at one instant (see [`CHANNELS`]).
    fn channel_value(&self, e: &Eval, y: &[f64; 4], k: usize) -> f64 {
        let f = &e.corner;
        match k {
            0 => f.z0_m,
            1 => f.z0_vel_m_s,
            2 => y[0],
            3 => y[1],
            4 => y[2],
            5 => y[3],
            6 => e.sprung_accel_m_s2,
            7 => e.unsprung_accel_m_s2,
            8 => y[0] - y[1],
            9 => f.damper_n,
            10 => f.tire_n,
            11 => f64::from(u8::from(f.tire_n > 0.0)),
            12 if e.semi_active_coeff.is_finite() => e.semi_active_coeff,
            12 => f.damper_coeff_n_s_per_m,
            13 => f.stop_n,
            14 => e.control_n,
            _ => e.control_n * (y[2] - y[3]),
        }
    }

    /// The traces of the channels `keys` (every channel for `None`) over a record of this model.
    pub fn traces(&self, record: &Record<4, usize>, keys: Option<&[&str]>) -> crate::system::channels::Traces {
        crate::system::channels::Traces::of(self, record, keys)
    }
}

/// The actuator's two switches after the corner's (an on-off semi-active damper's: the edges
/// żs = ±ε of its band, [`Band`]).
const BAND_ABOVE: usize = CORNER_SWITCHES;
const BAND_BELOW: usize = CORNER_SWITCHES + 1;

/// How the model evaluates its actuator: [`controlled_force`].
type ActuatorFn = fn(&Actuator, &[f64; 4], f64, (f64, f64), Option<&Branches>) -> (f64, f64);

/// u and a semi-active coefficient (called through a pointer: the passive car's evaluation, the
/// integrator's innermost function, stays as small as it was).
fn controlled_force(
    actuator: &Actuator,
    y: &[f64; 4],
    z0: f64,
    body: (f64, f64),
    frozen: Option<&Branches>,
) -> (f64, f64) {
    let frozen = frozen.map(|b| {
        let band = match (b[BAND_ABOVE], b[BAND_BELOW]) {
            (true, _) => Band::Above,
            (false, true) => Band::Inside,
            (false, false) => Band::Below,
        };
        (band, b[Switch::DamperDirection as usize])
    });
    actuator.force_and_coefficient(y, z0, body, frozen)
}

impl Channels<4> for Model<'_> {
    type Seg = usize;

    fn channels(&self) -> &[Channel] {
        if self.is_controlled() { &CHANNELS } else { &CHANNELS[..PASSIVE_CHANNELS] }
    }

    fn channel_values(&self, seg: usize, t: f64, y: &[f64; 4], which: &[usize], out: &mut [f64]) {
        let e = self.eval(seg, t, y, None);
        for (o, &k) in out.iter_mut().zip(which) {
            *o = self.channel_value(&e, y, k);
        }
    }
}

impl SwitchedSystem<4> for Model<'_> {
    type Seg = usize;
    type Eval = Eval;

    fn eval(&self, seg: usize, t: f64, y: &[f64; 4], frozen: Option<&Branches>) -> Eval {
        let (z0, slope) = self.road.eval_on(seg, self.speed * t);
        let z0_vel = self.speed * slope;
        let corner = self.corner.forces(
            (y[0] - y[1], y[2] - y[3]),
            (y[1], y[3]),
            (z0, z0_vel),
            frozen.map(|b| &b[..CORNER_SWITCHES]),
        );
        let (control_n, semi_active_coeff) = match &self.control {
            None => (0.0, f64::NAN),
            Some((actuator, f)) => f(actuator, y, z0, (corner.on_body_n, self.car.sprung_mass_kg), frozen),
        };
        Eval {
            corner,
            sprung_accel_m_s2: (corner.on_body_n + control_n) * self.inv_mass.0,
            unsprung_accel_m_s2: (corner.on_wheel_n - control_n) * self.inv_mass.1,
            control_n,
            semi_active_coeff,
        }
    }

    fn derivative(&self, y: &[f64; 4], e: &Eval) -> [f64; 4] {
        [y[2], y[3], e.sprung_accel_m_s2, e.unsprung_accel_m_s2]
    }

    fn n_switches(&self) -> usize {
        CORNER_SWITCHES + 2
    }

    fn active_switches(&self) -> Branches {
        let mut b = [false; MAX_SWITCHES];
        b[..CORNER_SWITCHES].copy_from_slice(&self.corner.active_switches());
        let band = matches!(self.control, Some((Actuator::SemiActive(d), _)) if d.switches());
        b[BAND_ABOVE] = band;
        b[BAND_BELOW] = band;
        b
    }

    fn switches(&self, y: &[f64; 4], e: &Eval) -> SwitchValues {
        let mut g = [-1.0; MAX_SWITCHES];
        g[..CORNER_SWITCHES].copy_from_slice(&self.corner.switches(&e.corner, y[0] - y[1]));
        g[BAND_ABOVE] = y[2] - HOLD_BAND_M_S;
        g[BAND_BELOW] = y[2] + HOLD_BAND_M_S;
        g
    }

    fn start_branches(&self, y: &[f64; 4], e: &Eval) -> Branches {
        let g = self.corner.switches(&e.corner, y[0] - y[1]);
        let mut b = [false; MAX_SWITCHES];
        b[..CORNER_SWITCHES]
            .copy_from_slice(&self.corner.start_branches(&g, e.sprung_accel_m_s2 - e.unsprung_accel_m_s2));
        b[BAND_ABOVE] = y[2] - HOLD_BAND_M_S > 0.0;
        b[BAND_BELOW] = y[2] + HOLD_BAND_M_S > 0.0;
        b
    }

    fn keeps_side_at_zero(&self, i: usize) -> bool {
        i == Switch::DamperDirection as usize
    }

    fn break_order(&self) -> Vec<usize> {
        Switch::BREAK_ORDER.iter().map(|s| *s as usize).chain([BAND_ABOVE, BAND_BELOW]).collect()
    }

    fn meaning(&self, i: usize, positive: bool) -> SwitchMeaning {
        let kind = match i {
            // Leaving the band upwards (above's function turning positive) or downwards.
            BAND_ABOVE | BAND_BELOW if positive == (i == BAND_ABOVE) => EventKind::SwitchBandExit,
            BAND_ABOVE | BAND_BELOW => EventKind::SwitchBandEntry,
            _ => Switch::ALL[i % CORNER_SWITCHES].event(positive),
        };
        SwitchMeaning { kind, corner: None }
    }

    fn break_times(&self) -> Vec<f64> {
        self.road.break_points_m().iter().map(|x| x / self.speed).filter(|t| *t > 0.0).collect()
    }

    fn segment_at(&self, t: f64) -> usize {
        self.road.segment_of(self.speed * t)
    }

    fn max_step_s(&self, duration_s: f64) -> f64 {
        // No step longer than a quarter of the wheel-hop period: the error estimate allows
        // longer ones once the wheel has settled, but the dense output (7th order, a power of h
        // behind the step) then falls behind it, and with it the switch times (2.9e-7 s off at
        // duration/20 over 2 700 bumps against an rtol 1e-12 run; 2.1e-8 s with this cap, as
        // many attempts).
        (duration_s / 20.0).min(0.25 * self.natural_periods_s().1)
    }

    fn tracks(&self) -> &[TrackKind] {
        if self.is_controlled() { &self.tracks } else { &self.tracks[..CORNER_TRACKS] }
    }

    fn track_values(&self, y: &[f64; 4], e: &Eval, out: &mut [f64]) {
        for (k, o) in out.iter_mut().enumerate().take(self.tracks().len()) {
            *o = self.track_value(y, e, k);
        }
    }

    fn track_value(&self, y: &[f64; 4], e: &Eval, k: usize) -> f64 {
        if k >= CORNER_TRACKS {
            let power = e.control_n * (y[2] - y[3]);
            return match k - CORNER_TRACKS {
                0 => power,
                1 => power.abs(),
                _ => e.control_n.abs(),
            };
        }
        let motion = CornerMotion {
            body_accel_m_s2: e.sprung_accel_m_s2,
            wheel_accel_m_s2: e.unsprung_accel_m_s2,
            travel_m: y[0] - y[1],
            wheel_vel_m_s: y[3],
        };
        corner_track_value(k, &e.corner, &motion, self.car.tire_damping_n_s_per_m)
    }

    fn describe(&self) -> String {
        let c = &self.car;
        // The two-stage damper's and the stops' values by their keys, as a link writes them
        // (not `{:?}`: Debug formatting would cost the page's WebAssembly for this message alone).
        let suspension: String =
            c.suspension.active_params().iter().map(|(p, v)| format!(", {} {v}", p.spec().key)).collect();
        format!(
            "Ms {} kg, Mu {} kg, Ks {} N/m, Kt {} N/m, Ct {} N·s/m, Cc {} N·s/m, Cr {} N·s/m{suspension}, V {} m/s",
            c.sprung_mass_kg,
            c.unsprung_mass_kg,
            c.spring_rate_n_per_m,
            c.tire_rate_n_per_m,
            c.tire_damping_n_s_per_m,
            c.compression_damping_n_s_per_m,
            c.rebound_damping_n_s_per_m,
            self.speed,
        )
    }
}
