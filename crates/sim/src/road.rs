//! Road profiles: pure functions of distance x (m) with their exact slopes, so that the road
//! velocity ż0 = V·dz0/dx needs no numerical differentiation.
//!
//! Every profile starts at x = 0 (the wheel reaches it at t = 0) and is flat before. Each is
//! split into *segments* on which it is smooth; the integrator stops at segment boundaries
//! ([`Bump::break_points_m`]) and evaluates each step on one segment only, so the
//! jumps in slope at the ends of a half-sine or a ramp are resolved exactly.
//!
//! ```text
//! half-sine   z0 = h sin(π x/L)                  0 ≤ x ≤ L
//! haversine   z0 = h (1 − cos(2π x/L)) / 2       0 ≤ x ≤ L
//! step up     z0 = h (1 − cos(π x/L)) / 2        0 ≤ x ≤ L,   h beyond
//! step down   z0 = −h (1 − cos(π x/L)) / 2       0 ≤ x ≤ L,  −h beyond
//! ramp        z0 = h x/L                         0 ≤ x ≤ L,   h beyond
//! pothole     z0 = −h (1 − cos(2π x/L)) / 2      0 ≤ x ≤ L
//! ```

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::bump_test::BumpParam;
use crate::params::ParamError;

/// The shape of the road input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BumpShape {
    /// h·sin(πx/L): kinks (slope jumps) at both ends.
    HalfSine,
    /// h·(1 − cos(2πx/L))/2: smooth slope, a gentler bump of the same height.
    Haversine,
    /// A step of height h rounded over length ℓ.
    StepUp,
    /// A drop of depth h rounded over length ℓ.
    StepDown,
    /// A straight ramp rising h over L, then flat (slope jumps at both ends).
    Ramp,
    /// A dip of depth h: a negative haversine.
    Pothole,
}

impl BumpShape {
    /// All shapes, in menu order.
    pub const ALL: [BumpShape; 6] = [
        BumpShape::HalfSine,
        BumpShape::Haversine,
        BumpShape::StepUp,
        BumpShape::StepDown,
        BumpShape::Ramp,
        BumpShape::Pothole,
    ];

    /// Key used by the CLI (`--shape`), URLs and JSON.
    pub fn key(self) -> &'static str {
        match self {
            BumpShape::HalfSine => "half-sine",
            BumpShape::Haversine => "haversine",
            BumpShape::StepUp => "step-up",
            BumpShape::StepDown => "step-down",
            BumpShape::Ramp => "ramp",
            BumpShape::Pothole => "pothole",
        }
    }

    /// Label for people.
    pub fn label(self) -> &'static str {
        match self {
            BumpShape::HalfSine => "Half-sine bump",
            BumpShape::Haversine => "Haversine (1 − cos) bump",
            BumpShape::StepUp => "Rounded step up",
            BumpShape::StepDown => "Rounded step down",
            BumpShape::Ramp => "Ramp",
            BumpShape::Pothole => "Pothole",
        }
    }

    /// Looks a shape up by key.
    pub fn from_key(key: &str) -> Result<BumpShape, ParamError> {
        Self::ALL.into_iter().find(|s| s.key() == key).ok_or_else(|| ParamError::Invalid {
            field: "shape",
            reason: format!(
                "'{}' is not a road shape: allowed {}",
                key.chars().take(40).collect::<String>(),
                Self::ALL.map(BumpShape::key).join(", ")
            ),
        })
    }
}

/// A road as the simulation sees it: height and slope by distance, on segments inside which it
/// is smooth. The integrator stops at every break point and evaluates a step on one segment.
pub trait Road {
    /// The segment containing x (right-continuous at break points).
    fn segment_of(&self, x_m: f64) -> usize;
    /// Height z0 (m) and slope dz0/dx with the formula of `segment` (also slightly outside it).
    fn eval_on(&self, segment: usize, x_m: f64) -> (f64, f64);
    /// Distances (m) where the profile or its slope may jump.
    fn break_points_m(&self) -> Vec<f64>;
}

impl Road for Bump {
    fn segment_of(&self, x_m: f64) -> usize {
        Bump::segment_of(self, x_m)
    }
    fn eval_on(&self, segment: usize, x_m: f64) -> (f64, f64) {
        Bump::eval_on(self, segment, x_m)
    }
    fn break_points_m(&self) -> Vec<f64> {
        Bump::break_points_m(self).to_vec()
    }
}

/// A road profile: shape, height and length (both checked against the table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bump {
    /// The shape.
    pub shape: BumpShape,
    /// Height h, m (depth for pothole and step down).
    pub height_m: f64,
    /// Length ℓ, m.
    pub length_m: f64,
}

impl Default for Bump {
    fn default() -> Self {
        Self {
            shape: BumpShape::HalfSine,
            height_m: BumpParam::Height.spec().default,
            length_m: BumpParam::Length.spec().default,
        }
    }
}

impl Bump {
    /// The field a bump-test parameter names among a test's road (this bump), speed and
    /// duration, which both models' inputs hold alike: the one match their `value` and `set`
    /// read and write through.
    pub(crate) fn test_field<'a>(
        &'a mut self,
        p: BumpParam,
        speed_m_per_s: &'a mut f64,
        duration_s: &'a mut f64,
    ) -> &'a mut f64 {
        match p {
            BumpParam::Height => &mut self.height_m,
            BumpParam::Length => &mut self.length_m,
            BumpParam::Speed => speed_m_per_s,
            BumpParam::SimulatedTime => duration_s,
        }
    }

    /// Builds a checked profile.
    pub fn new(shape: BumpShape, height_m: f64, length_m: f64) -> Result<Self, ParamError> {
        Ok(Self {
            shape,
            height_m: BumpParam::Height.spec().check(height_m)?,
            length_m: BumpParam::Length.spec().check(length_m)?,
        })
    }

    /// Distances (m) where the profile or its slope may jump: the segment boundaries.
    pub fn break_points_m(&self) -> [f64; 2] {
        [0.0, self.length_m]
    }

    /// The segment that contains x, right-continuous: 0 before the profile, 1 on it, 2 after.
    pub fn segment_of(&self, x_m: f64) -> usize {
        if x_m < 0.0 {
            0
        } else if x_m < self.length_m {
            1
        } else {
            2
        }
    }

    /// Height z0 (m) and slope dz0/dx evaluated with the formula of `segment` (also at and
    /// slightly beyond its ends, as an integration step pinned to that segment needs).
    pub fn eval_on(&self, segment: usize, x_m: f64) -> (f64, f64) {
        let (h, l) = (self.height_m, self.length_m);
        match segment {
            0 => (0.0, 0.0),
            1 => {
                let u = x_m / l;
                match self.shape {
                    BumpShape::HalfSine => (h * (PI * u).sin(), h * PI / l * (PI * u).cos()),
                    BumpShape::Haversine => (0.5 * h * (1.0 - (2.0 * PI * u).cos()), h * PI / l * (2.0 * PI * u).sin()),
                    BumpShape::Pothole => (-0.5 * h * (1.0 - (2.0 * PI * u).cos()), -h * PI / l * (2.0 * PI * u).sin()),
                    BumpShape::StepUp => (0.5 * h * (1.0 - (PI * u).cos()), 0.5 * h * PI / l * (PI * u).sin()),
                    BumpShape::StepDown => (-0.5 * h * (1.0 - (PI * u).cos()), -0.5 * h * PI / l * (PI * u).sin()),
                    BumpShape::Ramp => (h * u, h / l),
                }
            }
            _ => (self.final_height_m(), 0.0),
        }
    }

    /// Height and slope at x on the segment that contains it.
    pub fn eval(&self, x_m: f64) -> (f64, f64) {
        self.eval_on(self.segment_of(x_m), x_m)
    }

    /// The road height after the profile, m.
    pub fn final_height_m(&self) -> f64 {
        match self.shape {
            BumpShape::StepUp | BumpShape::Ramp => self.height_m,
            BumpShape::StepDown => -self.height_m,
            BumpShape::HalfSine | BumpShape::Haversine | BumpShape::Pothole => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slopes_are_the_derivatives() {
        // Independent check of every closed-form slope: a central difference (error ~ δ² z0''').
        for shape in BumpShape::ALL {
            let road = Bump::new(shape, 0.07, 1.95).expect("valid");
            for i in 1..40 {
                let x = 1.95 * i as f64 / 40.0;
                let d = 1e-6;
                let fd = (road.eval_on(1, x + d).0 - road.eval_on(1, x - d).0) / (2.0 * d);
                let (_, slope) = road.eval_on(1, x);
                assert!((fd - slope).abs() < 1e-7, "{shape:?} at x={x}: {fd} vs {slope}");
            }
        }
    }

    #[test]
    fn profiles_are_continuous_and_end_where_they_should() {
        for shape in BumpShape::ALL {
            let road = Bump::new(shape, 0.05, 2.0).expect("valid");
            assert_eq!(road.eval_on(1, 0.0).0.abs(), 0.0, "{shape:?} starts at 0");
            let (end_on, _) = road.eval_on(1, 2.0);
            assert!((end_on - road.final_height_m()).abs() < 1e-15, "{shape:?} is continuous at L");
            assert_eq!(road.eval(5.0).0, road.final_height_m());
            assert_eq!(road.eval(-1.0), (0.0, 0.0));
        }
        let half = Bump::new(BumpShape::HalfSine, 0.07, 1.95).expect("valid");
        assert!((half.eval(0.975).0 - 0.07).abs() < 1e-15, "peak mid-way");
        assert_eq!(half.segment_of(1.95), 2, "right-continuous");
    }

    #[test]
    fn shape_keys_round_trip_and_bad_ones_name_the_choices() {
        for s in BumpShape::ALL {
            assert_eq!(BumpShape::from_key(s.key()), Ok(s));
        }
        let err = BumpShape::from_key("bumpy").expect_err("unknown");
        assert!(err.to_string().contains("allowed half-sine, haversine, step-up, step-down, ramp, pothole"));
        assert!(Bump::new(BumpShape::Ramp, 0.07, 0.0).is_err());
    }
}
