//! The force of a control law between the quarter car's masses, as the model takes it (the laws
//! that make it are `crate::control`'s).

use serde::{Deserialize, Serialize};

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
}

/// A semi-active damper in place of the passive one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SemiActiveDamper {
    /// Which law.
    pub law: SemiActiveLaw,
    /// c_sky or c_ground, N·s/m.
    pub gain_n_s_per_m: f64,
    /// Least coefficient, N·s/m.
    pub c_min_n_s_per_m: f64,
    /// Greatest coefficient, N·s/m.
    pub c_max_n_s_per_m: f64,
}

impl SemiActiveDamper {
    /// The coefficient at a state [zs, zu, żs, żu], N·s/m. Continuous in the state (at v → 0
    /// the ideal ratio runs to c_max, and c·v to 0 from both sides; at żs → 0 it runs to c_min):
    /// no switch to locate, only kinks.
    pub fn coefficient(&self, y: &[f64; 4]) -> f64 {
        let v = y[2] - y[3];
        let wanted = match self.law {
            SemiActiveLaw::Skyhook => self.gain_n_s_per_m * y[2],
            SemiActiveLaw::Groundhook => -self.gain_n_s_per_m * y[3],
        };
        if v != 0.0 && wanted * v > 0.0 {
            (wanted / v).clamp(self.c_min_n_s_per_m, self.c_max_n_s_per_m)
        } else {
            self.c_min_n_s_per_m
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
    /// u (N, up on the body) and the semi-active coefficient (NaN for an active force) at a state
    /// over a road height z0.
    pub fn force_and_coefficient(&self, y: &[f64; 4], z0: f64) -> (f64, f64) {
        match self {
            Actuator::Force { force, limit_n } => (force.at(y, z0).clamp(-limit_n, *limit_n), f64::NAN),
            Actuator::SemiActive(d) => {
                let c = d.coefficient(y);
                (-c * (y[2] - y[3]), c)
            }
        }
    }
}
