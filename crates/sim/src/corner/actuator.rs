//! An actuator at a corner: the force of a control law between a body point and its wheel, as
//! a model takes it (the laws that make it are `crate::control`'s). An element of any model
//! with corners: it reads the corner's local state [body point z, wheel zu, their velocities]
//! and the road under the wheel, brings two switching functions (an on-off damper's band, a
//! group of the model's layout: [`BAND_SWITCH_GROUP`]) and three tracks (its work, peak power
//! and peak force: [`ACTUATOR_TRACKS`]).

use serde::{Deserialize, Serialize};

use super::CORNER_SWITCHES;
use crate::system::TrackKind;
use crate::system::layout::SwitchGroup;

/// An actuator's events.
pub mod events {
    use crate::system::events::EventKind;

    /// The body's velocity entered an on-off skyhook damper's switching band |żs| ≤ ε: the
    /// damper switches between c_max and c_min across it, or holds the body still in it.
    pub const SWITCH_BAND_ENTRY: EventKind = EventKind::new("switch_band_entry");
    /// It left the band: the damper gives c_max or c_min again.
    pub const SWITCH_BAND_EXIT: EventKind = EventKind::new("switch_band_exit");

    /// Every kind an actuator reports.
    pub const ALL: [EventKind; 2] = [SWITCH_BAND_ENTRY, SWITCH_BAND_EXIT];
}

/// An actuator's two switching functions: the edges żs = +ε and żs = −ε of an on-off damper's
/// band ([`Band`]), decided after a corner's six at a road break.
pub static BAND_SWITCH_GROUP: SwitchGroup = SwitchGroup {
    name: "actuator",
    n: 2,
    // Leaving the band upwards (above's function turning positive) or downwards.
    event: |i, positive| if positive == (i == 0) { events::SWITCH_BAND_EXIT } else { events::SWITCH_BAND_ENTRY },
    keeps_side_at_zero: |_| false,
    break_rank: |i| CORNER_SWITCHES + i,
};

/// An actuator's tracks: ∫u·v dt (its work on the suspension), max |u·v| (its peak power) and
/// max |u|.
pub const ACTUATOR_TRACKS: [TrackKind; 3] = [TrackKind::Integral, TrackKind::Max, TrackKind::Max];

/// Track `k` of [`ACTUATOR_TRACKS`] for a force `u` (N) at damper velocity `v` (m/s).
#[inline]
pub fn actuator_track_value(k: usize, u: f64, v: f64) -> f64 {
    match k {
        0 => u * v,
        1 => (u * v).abs(),
        _ => u.abs(),
    }
}

/// The band of the flags `b` of an actuator's two switches, and whether its corner's damper
/// is in rebound (`rebound`: the corner's direction flag).
pub fn band_of(b: &[bool]) -> Band {
    match (b[0], b[1]) {
        (true, _) => Band::Above,
        (false, true) => Band::Inside,
        (false, false) => Band::Below,
    }
}

/// The band's two switching functions at body-point velocity `body_vel_m_s`.
pub fn band_switches(body_vel_m_s: f64) -> [f64; 2] {
    [body_vel_m_s - HOLD_BAND_M_S, body_vel_m_s + HOLD_BAND_M_S]
}

/// The control force u (N, up on the body and down on the wheel) as a linear function of the
/// state and the road: u = disp·[zs, zu] + vel·[żs, żu] + road·z0.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ControlForce {
    /// N/m per zs and zu.
    pub disp: [f64; 2],
    /// N·s/m per żs and żu.
    pub vel: [f64; 2],
    /// N/m per z0.
    pub road: f64,
}

impl ControlForce {
    /// u at a state [zs, zu, żs, żu] over a road height z0.
    pub fn at(&self, y: &[f64; 4], z0: f64) -> f64 {
        self.disp[0] * y[0] + self.disp[1] * y[1] + self.vel[0] * y[2] + self.vel[1] * y[3] + self.road * z0
    }
}

/// A semi-active damper's law: the coefficient c(t) in [c_min, c_max] chosen from the motion; it
/// can only dissipate (its force −c·v on the body opposes the damper velocity v = żs − żu).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SemiActiveLaw {
    /// Clipped continuous skyhook: c = clip(c_sky·żs/v, c_min, c_max) while żs·v > 0, else c_min.
    Skyhook,
    /// Clipped continuous groundhook: c = clip(−c_ground·żu/v, c_min, c_max) while −żu·v > 0,
    /// else c_min.
    Groundhook,
    /// On-off skyhook: c_max while żs·v > 0, else c_min; on żs = 0 the body is held still while
    /// the coefficient that holds it lies in the range (see [`SemiActiveDamper::coefficient`]).
    SkyhookOnOff,
    /// Acceleration-driven damper (Savaresi): c_max while z̈s·v > 0, else c_min; in between the
    /// switching surface z̈s = 0 holds (see [`SemiActiveDamper::coefficient`]).
    Add,
}

/// The half-width ε of the on-off skyhook's switching band |żs| < ε, m/s (0.01 % of a bump's
/// body velocity): inside it the damper holds the body ([`SemiActiveDamper::coefficient`]).
pub const HOLD_BAND_M_S: f64 = 1e-4;

/// The time constant τ with which the on-off skyhook's band returns żs to 0, s (a tenth of the
/// wheel-hop period of any car in the tables: the hold is over before the wheel moves much).
pub const HOLD_TIME_S: f64 = 1e-3;

/// Where the body's velocity is against the on-off skyhook's band: the branch the solver holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Band {
    /// żs > ε.
    Above,
    /// |żs| ≤ ε.
    Inside,
    /// żs < −ε.
    Below,
}

impl Band {
    /// The band of a body velocity żs, m/s.
    pub fn of(body_vel_m_s: f64) -> Band {
        if body_vel_m_s > HOLD_BAND_M_S {
            Band::Above
        } else if body_vel_m_s < -HOLD_BAND_M_S {
            Band::Below
        } else {
            Band::Inside
        }
    }
}

/// A semi-active damper in place of the passive one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SemiActiveDamper {
    /// Which law.
    pub law: SemiActiveLaw,
    /// c_sky or c_ground, N·s/m (not read by ADD and on-off skyhook).
    pub gain_n_s_per_m: f64,
    /// Least coefficient, N·s/m.
    pub c_min_n_s_per_m: f64,
    /// Greatest coefficient, N·s/m.
    pub c_max_n_s_per_m: f64,
}

impl SemiActiveDamper {
    /// Its range (c_min, c_max), N·s/m: the fan its force lies in, c·v.
    pub fn range(&self) -> (f64, f64) {
        (self.c_min_n_s_per_m, self.c_max_n_s_per_m)
    }

    /// Whether the law switches (the on-off skyhook: its band's two edges are switching
    /// functions, located as events).
    pub fn switches(&self) -> bool {
        self.law == SemiActiveLaw::SkyhookOnOff
    }

    /// The coefficient at a state [zs, zu, żs, żu], N·s/m, with `body_n` the force on the body
    /// from everything but this damper (N) and `ms` the body's mass (kg); `band`, the on-off
    /// skyhook's band as the solver holds it (`None`: the state's), and `rebound` whether v > 0
    /// as it holds it.
    ///
    /// The clipped laws' *forces* are continuous in the state, not their coefficients: with
    /// żs ≠ 0 the clipped skyhook's c jumps from c_max (the ideal ratio c_sky·żs/v running to
    /// +∞ as v → 0 on the side where it is asked) to c_min (where it is not) as v crosses 0, but
    /// c·v is 0 from both sides; as żs → 0 the coefficient runs to c_min continuously. So a run has
    /// kinks, no jump of force, and no switch to locate.
    ///
    /// The switching laws slide (Filippov): with c_eq = body_n/v, the coefficient that makes
    /// z̈s = 0, z̈s = (c_eq − c)·v/Ms. **ADD** asks c_max while z̈s·v > 0, i.e. while c_eq > c_max
    /// with c_max acting; with c_eq < c_min, c_min acting gives z̈s·v < 0, as it asks; in between
    /// c_max gives z̈s·v < 0 and c_min z̈s·v > 0: both push the motion back onto z̈s = 0, and an
    /// ideal switch chatters there infinitely fast. The limit of that chattering (Filippov's
    /// solution, what a fast valve averages to) is c_eq: so ADD is c = clip(c_eq, c_min, c_max),
    /// exactly, continuous in the state. **On-off skyhook** jumps between c_max and c_min where żs
    /// changes sign, and on żs = 0 both sides push back while c_min < c_eq < c_max (the same
    /// condition for either sign of v): the body is then held still. Its jumps are events (the
    /// band's edges żs = ±ε, [`HOLD_BAND_M_S`]); inside the band c = clip(c_eq + Ms·żs/(τ·v)),
    /// which gives z̈s = −żs/τ ([`HOLD_TIME_S`]) while it lies in the range — the hold, its żs
    /// returned to 0 — and leaves the band only saturated, on the side where the law gives the
    /// same coefficient (so the exit is continuous). The band changes the motion by at most
    /// ε·τ = 1e-7 m of body travel per hold.
    pub fn coefficient(&self, y: &[f64; 4], body_n: f64, ms: f64, band: Option<Band>, rebound: bool) -> f64 {
        let v = y[2] - y[3];
        let (lo, hi) = self.range();
        let clipped = |wanted: f64| {
            if v != 0.0 && wanted * v > 0.0 { (wanted / v).clamp(lo, hi) } else { lo }
        };
        match self.law {
            SemiActiveLaw::Skyhook => clipped(self.gain_n_s_per_m * y[2]),
            SemiActiveLaw::Groundhook => clipped(-self.gain_n_s_per_m * y[3]),
            SemiActiveLaw::Add => clipped(body_n),
            SemiActiveLaw::SkyhookOnOff => match band.unwrap_or(Band::of(y[2])) {
                Band::Inside => clipped(body_n + ms * y[2] / HOLD_TIME_S),
                side => {
                    if (side == Band::Above) == rebound {
                        hi
                    } else {
                        lo
                    }
                }
            },
        }
    }
}

/// What acts between the masses besides the spring and the car's damper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Actuator {
    /// An active force linear in the state, limited to ±`limit_n`.
    Force {
        /// The law's force.
        force: ControlForce,
        /// Its saturation, N.
        limit_n: f64,
    },
    /// A semi-active damper (the car's own damper is taken out: see `Model::with_actuator`).
    SemiActive(SemiActiveDamper),
}

impl Actuator {
    /// Whether its band's two switches can switch (an on-off damper's).
    pub fn has_band(&self) -> bool {
        matches!(self, Actuator::SemiActive(d) if d.switches())
    }

    /// Whether it takes the place of the corner's own damper (a semi-active damper).
    pub fn replaces_damper(&self) -> bool {
        matches!(self, Actuator::SemiActive(_))
    }

    /// u (N, up on the body) and the semi-active coefficient (NaN for an active force) at a state
    /// over a road height z0, with `body_n` the other forces on the body (N), `ms` its mass, and
    /// the switches' branches as the solver holds them (`None`: the state's; see
    /// [`SemiActiveDamper::coefficient`]).
    pub fn force_and_coefficient(
        &self,
        y: &[f64; 4],
        z0: f64,
        (body_n, ms): (f64, f64),
        frozen: Option<(Band, bool)>,
    ) -> (f64, f64) {
        match self {
            Actuator::Force { force, limit_n } => (force.at(y, z0).clamp(-limit_n, *limit_n), f64::NAN),
            Actuator::SemiActive(d) => {
                let v = y[2] - y[3];
                let (band, rebound) = match frozen {
                    Some((b, r)) => (Some(b), r),
                    None => (None, v > 0.0),
                };
                let c = d.coefficient(y, body_n, ms, band, rebound);
                (-c * v, c)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clipped_skyhooks_coefficient_jumps_across_v_0_while_its_force_does_not() {
        // A lecturer's correction: "both semi-active coefficients are continuous" was false.
        let d = SemiActiveDamper {
            law: SemiActiveLaw::Skyhook,
            gain_n_s_per_m: 2_500.0,
            c_min_n_s_per_m: 300.0,
            c_max_n_s_per_m: 4_000.0,
        };
        // żs = 0.2 m/s; v = żs − żu just above and just below 0.
        let at = |v: f64| {
            let y = [0.0, 0.0, 0.2, 0.2 - v];
            let c = d.coefficient(&y, 0.0, 250.0, None, v > 0.0);
            (c, c * v)
        };
        let (above, below) = (at(1e-9), at(-1e-9));
        assert_eq!((above.0, below.0), (4_000.0, 300.0), "c jumps from c_max to c_min");
        assert!(above.1.abs() < 1e-5 && below.1.abs() < 1e-5, "the force c·v is 0 from both sides");
        // As żs → 0 (v fixed) the coefficient runs to c_min continuously.
        let y = |zs_dot: f64| [0.0, 0.0, zs_dot, zs_dot - 0.1];
        let cs: Vec<f64> = [0.1, 0.05, 1e-5].iter().map(|&z| d.coefficient(&y(z), 0.0, 250.0, None, true)).collect();
        assert!(cs[0] > cs[1] && cs[1] > cs[2] && (cs[2] - 300.0).abs() < 1.0, "{cs:?}");
    }
}
