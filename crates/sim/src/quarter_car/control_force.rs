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
