//! The full car's parameter table and [`FullCar`]: the whole body (its sprung mass M, its roll
//! and pitch inertias Ix, Iy about the CG, which is on the centre line) on four corners, each
//! the quarter car's corner exactly ([`crate::corner`]), left and right of an axle alike; an
//! anti-roll bar per axle.
//!
//! The table is the body's rows ([`BODY_PARAMS`]: M, Ix, Iy, a, b, the tracks, the bars) and,
//! for each axle, the half car's corner rows with the axle as suffix (`ks-front`, `cr-rear`:
//! [`crate::half_car::CornerParam`], the quarter car's rows stated once there).

use std::sync::LazyLock;

use serde::{Deserialize, Serialize};

use crate::corner::CornerParams;
use crate::corner::suspension::Suspension;
use crate::half_car::car::{Axle, CornerParam, axle_rows, corner_value, set_corner_value};
use crate::params::{GRAVITY_M_PER_S2, ParamError, ParamSpec};

/// A corner of the full car.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Wheel {
    /// Front left.
    Fl,
    /// Front right.
    Fr,
    /// Rear left.
    Rl,
    /// Rear right.
    Rr,
}

impl Wheel {
    /// All four, in order FL, FR, RL, RR (the degrees of freedom's and the road inputs').
    pub const ALL: [Wheel; 4] = [Wheel::Fl, Wheel::Fr, Wheel::Rl, Wheel::Rr];

    /// `fl`, `fr`, `rl`, `rr`: the suffix of per-corner keys.
    pub fn key(self) -> &'static str {
        match self {
            Wheel::Fl => "fl",
            Wheel::Fr => "fr",
            Wheel::Rl => "rl",
            Wheel::Rr => "rr",
        }
    }

    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            Wheel::Fl => "front left",
            Wheel::Fr => "front right",
            Wheel::Rl => "rear left",
            Wheel::Rr => "rear right",
        }
    }

    /// Its index 0–3 (its element index in a run's events).
    pub fn index(self) -> usize {
        self as usize
    }

    /// Its axle.
    pub fn axle(self) -> Axle {
        match self {
            Wheel::Fl | Wheel::Fr => Axle::Front,
            Wheel::Rl | Wheel::Rr => Axle::Rear,
        }
    }

    /// Whether it is on the left (y > 0).
    pub fn is_left(self) -> bool {
        matches!(self, Wheel::Fl | Wheel::Rl)
    }

    /// The wheel of an element index.
    pub fn of_part(part: Option<crate::solve::PartIndex>) -> Option<Wheel> {
        part.and_then(|p| Wheel::ALL.get(p as usize).copied())
    }
}

/// Which side of the car meets a bump.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Both tracks (the half car's test).
    #[default]
    Both,
    /// The left wheels only (the right track flat).
    Left,
    /// The right wheels only.
    Right,
}

impl Side {
    /// All, in menu order.
    pub const ALL: [Side; 3] = [Side::Both, Side::Left, Side::Right];

    /// `both`, `left`, `right` (`--side`, `side=`).
    pub fn key(self) -> &'static str {
        match self {
            Side::Both => "both",
            Side::Left => "left",
            Side::Right => "right",
        }
    }

    /// The side of a key.
    pub fn from_key(key: &str) -> Option<Side> {
        Self::ALL.into_iter().find(|s| s.key() == key)
    }

    /// Whether the wheels on the left (`left`) or right meet the bump.
    pub fn meets(self, left: bool) -> bool {
        match self {
            Side::Both => true,
            Side::Left => left,
            Side::Right => !left,
        }
    }
}

const fn row(
    key: &'static str,
    field: &'static str,
    label: &'static str,
    symbol: &'static str,
    unit: &'static str,
    (min, max, default, step): (f64, f64, f64, f64),
    help: &'static str,
) -> ParamSpec {
    ParamSpec { key, field, label, symbol, unit, min, max, default, step, help }
}

/// The body's rows. Defaults: the EoM.jl full-car sample's (B. P. Minaker's
/// `input_ex_full_car.jl`: weight 16 975 N, Ix 818, Iy 3267 kg·m², a 1.189 m, wheelbase 2.885 m,
/// tracks 1.595 and 1.631 m; no anti-roll bar).
pub const BODY_PARAMS: [ParamSpec; 9] = [
    row(
        "mass",
        "mass_kg",
        "Body mass",
        "M",
        "kg",
        (100.0, 10_000.0, 16_975.0 / GRAVITY_M_PER_S2, 1.0),
        "The whole sprung mass: the body on its four corners.",
    ),
    row(
        "ix",
        "roll_inertia_kg_m2",
        "Roll inertia",
        "Ix",
        "kg·m²",
        (10.0, 50_000.0, 818.0, 1.0),
        "The body's moment of inertia in roll, about the axis through its centre of gravity (on the centre line).",
    ),
    row(
        "iy",
        "pitch_inertia_kg_m2",
        "Pitch inertia",
        "Iy",
        "kg·m²",
        (10.0, 50_000.0, 3267.0, 1.0),
        "The body's moment of inertia in pitch, about its centre of gravity.",
    ),
    row(
        "a",
        "cg_to_front_m",
        "CG to front axle",
        "a",
        "m",
        (0.2, 5.0, 1.189, 0.001),
        "Distance from the centre of gravity forward to the front axle.",
    ),
    row(
        "b",
        "cg_to_rear_m",
        "CG to rear axle",
        "b",
        "m",
        (0.2, 5.0, 1.696, 0.001),
        "Distance from the centre of gravity back to the rear axle.",
    ),
    row(
        "track-front",
        "track_front_m",
        "Front track",
        "tf",
        "m",
        (0.5, 3.0, 1.595, 0.001),
        "The distance between the front wheels' centres.",
    ),
    row(
        "track-rear",
        "track_rear_m",
        "Rear track",
        "tr",
        "m",
        (0.5, 3.0, 1.631, 0.001),
        "The distance between the rear wheels' centres.",
    ),
    row(
        "arb-front",
        "arb_front_n_m_per_rad",
        "Front anti-roll bar",
        "k_arb,f",
        "N·m/rad",
        (0.0, 500_000.0, 0.0, 100.0),
        "The front bar's roll stiffness: it stores ½·k·((xL − xR)/tf)², acting only when the two sides' travels differ.",
    ),
    row(
        "arb-rear",
        "arb_rear_n_m_per_rad",
        "Rear anti-roll bar",
        "k_arb,r",
        "N·m/rad",
        (0.0, 500_000.0, 0.0, 100.0),
        "The rear bar's roll stiffness.",
    ),
];

/// A body parameter, indexing [`BODY_PARAMS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BodyParam {
    /// M.
    Mass = 0,
    /// Ix.
    RollInertia,
    /// Iy.
    PitchInertia,
    /// a.
    CgToFront,
    /// b.
    CgToRear,
    /// tf.
    TrackFront,
    /// tr.
    TrackRear,
    /// The front bar.
    ArbFront,
    /// The rear bar.
    ArbRear,
}

impl BodyParam {
    /// All, in table order.
    pub const ALL: [BodyParam; 9] = [
        BodyParam::Mass,
        BodyParam::RollInertia,
        BodyParam::PitchInertia,
        BodyParam::CgToFront,
        BodyParam::CgToRear,
        BodyParam::TrackFront,
        BodyParam::TrackRear,
        BodyParam::ArbFront,
        BodyParam::ArbRear,
    ];

    /// Its row.
    pub fn spec(self) -> &'static ParamSpec {
        &BODY_PARAMS[self as usize]
    }
}

/// A parameter of the full car: the body's, or an axle's corner parameter (both wheels).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FullCarParam {
    /// A body row.
    Body(BodyParam),
    /// A corner row of an axle, its two wheels alike.
    Corner(Axle, CornerParam),
}

/// The EoM.jl sample's corner of an axle: unsprung 35/30 kg, springs 17/19 kN/m, dampers
/// 1000/1200 N·s/m, tires 180 kN/m undamped.
pub fn eom_corner(axle: Axle) -> CornerParams {
    let (mu, ks, cs) = match axle {
        Axle::Front => (35.0, 17_000.0, 1000.0),
        Axle::Rear => (30.0, 19_000.0, 1200.0),
    };
    CornerParams {
        unsprung_mass_kg: mu,
        spring_rate_n_per_m: ks,
        tire_rate_n_per_m: 180_000.0,
        tire_damping_n_s_per_m: 0.0,
        compression_damping_n_s_per_m: cs,
        rebound_damping_n_s_per_m: cs,
        suspension: Suspension::default(),
    }
}

/// The whole table: the body's rows, then each axle's corner rows (the quarter car's with
/// `-front`/`-rear`, defaulting to [`eom_corner`]).
pub fn full_car_params() -> &'static [(FullCarParam, ParamSpec)] {
    static TABLE: LazyLock<Vec<(FullCarParam, ParamSpec)>> = LazyLock::new(|| {
        let mut rows: Vec<(FullCarParam, ParamSpec)> =
            BodyParam::ALL.into_iter().map(|p| (FullCarParam::Body(p), *p.spec())).collect();
        for axle in Axle::ALL {
            let corner = axle_rows(axle, &eom_corner(axle), " (both wheels)");
            rows.extend(corner.into_iter().map(|(p, s)| (FullCarParam::Corner(axle, p), s)));
        }
        rows
    });
    &TABLE
}

/// Looks a parameter up by key.
pub fn param_of_key(key: &str) -> Option<FullCarParam> {
    full_car_params().iter().find(|(_, s)| s.key == key).map(|(p, _)| *p)
}

/// The row of a parameter.
pub fn spec_of(p: FullCarParam) -> &'static ParamSpec {
    let rows = full_car_params();
    &rows.iter().find(|(q, _)| *q == p).unwrap_or(&rows[0]).1
}

/// The full car, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FullCar {
    /// M, kg: the whole sprung mass.
    pub mass_kg: f64,
    /// Ix, kg·m².
    pub roll_inertia_kg_m2: f64,
    /// Iy, kg·m².
    pub pitch_inertia_kg_m2: f64,
    /// a, m.
    pub cg_to_front_m: f64,
    /// b, m.
    pub cg_to_rear_m: f64,
    /// tf, m.
    pub track_front_m: f64,
    /// tr, m.
    pub track_rear_m: f64,
    /// The front anti-roll bar, N·m/rad.
    pub arb_front_n_m_per_rad: f64,
    /// The rear anti-roll bar, N·m/rad.
    pub arb_rear_n_m_per_rad: f64,
    /// Each front corner.
    pub front: CornerParams,
    /// Each rear corner.
    pub rear: CornerParams,
    /// Which wheels a bump test's bump is under (not a parameter of the car: of its test).
    #[serde(default)]
    pub side: Side,
}

impl Default for FullCar {
    /// The EoM.jl full-car sample's car ([`super::presets`]).
    fn default() -> Self {
        let b = |p: BodyParam| p.spec().default;
        Self {
            mass_kg: b(BodyParam::Mass),
            roll_inertia_kg_m2: b(BodyParam::RollInertia),
            pitch_inertia_kg_m2: b(BodyParam::PitchInertia),
            cg_to_front_m: b(BodyParam::CgToFront),
            cg_to_rear_m: b(BodyParam::CgToRear),
            track_front_m: b(BodyParam::TrackFront),
            track_rear_m: b(BodyParam::TrackRear),
            arb_front_n_m_per_rad: 0.0,
            arb_rear_n_m_per_rad: 0.0,
            front: eom_corner(Axle::Front),
            rear: eom_corner(Axle::Rear),
            side: Side::Both,
        }
    }
}

impl FullCar {
    /// An axle's corner (both its wheels').
    pub fn corner(&self, axle: Axle) -> &CornerParams {
        match axle {
            Axle::Front => &self.front,
            Axle::Rear => &self.rear,
        }
    }

    /// An axle's corner, to edit.
    pub fn corner_mut(&mut self, axle: Axle) -> &mut CornerParams {
        match axle {
            Axle::Front => &mut self.front,
            Axle::Rear => &mut self.rear,
        }
    }

    /// A wheel's corner.
    pub fn wheel(&self, w: Wheel) -> &CornerParams {
        self.corner(w.axle())
    }

    /// The track of an axle, m.
    pub fn track_m(&self, axle: Axle) -> f64 {
        match axle {
            Axle::Front => self.track_front_m,
            Axle::Rear => self.track_rear_m,
        }
    }

    /// The anti-roll bar of an axle, N·m/rad.
    pub fn arb(&self, axle: Axle) -> f64 {
        match axle {
            Axle::Front => self.arb_front_n_m_per_rad,
            Axle::Rear => self.arb_rear_n_m_per_rad,
        }
    }

    /// The bar's rate between an axle's two travels, k_arb/t², N/m: the force on each side is
    /// this times xL − xR.
    pub fn arb_link_n_per_m(&self, axle: Axle) -> f64 {
        self.arb(axle) / (self.track_m(axle) * self.track_m(axle))
    }

    /// A wheel's body point (x forward, y left) from the CG, m.
    pub fn position_m(&self, w: Wheel) -> (f64, f64) {
        let x = match w.axle() {
            Axle::Front => self.cg_to_front_m,
            Axle::Rear => -self.cg_to_rear_m,
        };
        let half = 0.5 * self.track_m(w.axle());
        (x, if w.is_left() { half } else { -half })
    }

    /// The wheelbase L = a + b, m.
    pub fn wheelbase_m(&self) -> f64 {
        self.cg_to_front_m + self.cg_to_rear_m
    }

    /// The mean track B, m: the two road tracks' distance.
    pub fn mean_track_m(&self) -> f64 {
        0.5 * (self.track_front_m + self.track_rear_m)
    }

    /// The body mass one wheel of an axle carries statically: M·b/L/2 front, M·a/L/2 rear, kg.
    pub fn wheel_body_mass_kg(&self, axle: Axle) -> f64 {
        let lever = match axle {
            Axle::Front => self.cg_to_rear_m,
            Axle::Rear => self.cg_to_front_m,
        };
        0.5 * self.mass_kg * lever / self.wheelbase_m()
    }

    /// A wheel's static tire load, (M·b/L/2 + Mu_f)·g front, (M·a/L/2 + Mu_r)·g rear, N.
    pub fn static_tire_load_n(&self, axle: Axle) -> f64 {
        (self.wheel_body_mass_kg(axle) + self.corner(axle).unsprung_mass_kg) * GRAVITY_M_PER_S2
    }

    /// The value of one parameter (`None`: an optional suspension value unset).
    pub fn get(&self, p: FullCarParam) -> Option<f64> {
        match p {
            FullCarParam::Body(b) => Some(match b {
                BodyParam::Mass => self.mass_kg,
                BodyParam::RollInertia => self.roll_inertia_kg_m2,
                BodyParam::PitchInertia => self.pitch_inertia_kg_m2,
                BodyParam::CgToFront => self.cg_to_front_m,
                BodyParam::CgToRear => self.cg_to_rear_m,
                BodyParam::TrackFront => self.track_front_m,
                BodyParam::TrackRear => self.track_rear_m,
                BodyParam::ArbFront => self.arb_front_n_m_per_rad,
                BodyParam::ArbRear => self.arb_rear_n_m_per_rad,
            }),
            FullCarParam::Corner(axle, p) => corner_value(self.corner(axle), p),
        }
    }

    /// Sets one parameter after checking it against its row; on error the car is unchanged.
    pub fn set(&mut self, p: FullCarParam, value: f64) -> Result<(), ParamError> {
        let v = spec_of(p).check(value)?;
        match p {
            FullCarParam::Body(b) => {
                let field = match b {
                    BodyParam::Mass => &mut self.mass_kg,
                    BodyParam::RollInertia => &mut self.roll_inertia_kg_m2,
                    BodyParam::PitchInertia => &mut self.pitch_inertia_kg_m2,
                    BodyParam::CgToFront => &mut self.cg_to_front_m,
                    BodyParam::CgToRear => &mut self.cg_to_rear_m,
                    BodyParam::TrackFront => &mut self.track_front_m,
                    BodyParam::TrackRear => &mut self.track_rear_m,
                    BodyParam::ArbFront => &mut self.arb_front_n_m_per_rad,
                    BodyParam::ArbRear => &mut self.arb_rear_n_m_per_rad,
                };
                *field = v;
            }
            FullCarParam::Corner(axle, p) => set_corner_value(self.corner_mut(axle), p, v)?,
        }
        Ok(())
    }

    /// Checks every value against its row.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (p, spec) in full_car_params() {
            if let Some(v) = self.get(*p) {
                spec.check(v)?;
            }
        }
        Ok(())
    }

    /// Whether any damper is asymmetric.
    pub fn is_asymmetric(&self) -> bool {
        Axle::ALL.into_iter().any(|a| self.corner(a).is_asymmetric())
    }

    /// The parameters that matter as (key, value).
    pub fn active_params(&self) -> Vec<(&'static str, f64)> {
        full_car_params()
            .iter()
            .filter(|(p, _)| match p {
                FullCarParam::Corner(axle, CornerParam::Suspension(s)) => {
                    self.corner(*axle).suspension.active_params().iter().any(|(q, _)| q == s)
                }
                _ => true,
            })
            .filter_map(|(p, spec)| self.get(*p).map(|v| (spec.key, v)))
            .collect()
    }

    /// The half car of one side: half the body (M/2, Iy/2) on the same corners. With identical
    /// tracks under a symmetric car the full car moves as it does (no roll).
    pub fn half_car(&self) -> crate::half_car::HalfCar {
        crate::half_car::HalfCar {
            mass_kg: 0.5 * self.mass_kg,
            pitch_inertia_kg_m2: 0.5 * self.pitch_inertia_kg_m2,
            cg_to_front_m: self.cg_to_front_m,
            cg_to_rear_m: self.cg_to_rear_m,
            front: self.front,
            rear: self.rear,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_row_sets_its_field_and_the_loads_share_the_weight() {
        let rows = full_car_params();
        assert_eq!(rows.len(), 9 + 2 * (6 + crate::SUSPENSION_PARAMS.len()));
        crate::testutil::check_rows_name_their_fields(
            &rows.iter().map(|(_, s)| *s).collect::<Vec<_>>(),
            &FullCar::default(),
            |car, i, v| car.set(rows[i].0, v).expect("in range"),
        );
        crate::testutil::check_rows_documented(&BODY_PARAMS);
        let car = FullCar::default();
        let total: f64 = Wheel::ALL.iter().map(|w| car.static_tire_load_n(w.axle())).sum();
        let weight =
            (car.mass_kg + 2.0 * car.front.unsprung_mass_kg + 2.0 * car.rear.unsprung_mass_kg) * GRAVITY_M_PER_S2;
        assert!((total - weight).abs() < 1e-9 * weight);
        assert!((car.mass_kg * GRAVITY_M_PER_S2 - 16_975.0).abs() < 1e-9);
        let err = car.clone().set(FullCarParam::Body(BodyParam::RollInertia), -1.0).expect_err("negative");
        assert!(err.to_string().contains("Roll inertia (ix) = -1 kg·m² is out of range"), "{err}");
        assert_eq!(spec_of(param_of_key("ks-rear").expect("a key")).default, 19_000.0);
    }
}
