//! The half car's parameter table and [`HalfCar`]: one side of a car in its pitch plane, a
//! body (half the vehicle's sprung mass M, half its pitch inertia Iy about the centre of
//! gravity, the CG a behind the front axle and b ahead of the rear) on two corners, each the
//! quarter car's corner exactly ([`crate::corner`]: spring, two-stage damper, stops, tire, its
//! own unsprung mass).
//!
//! The table ([`half_car_params`]) is the body's four rows and, for each axle, the quarter car's
//! corner rows (every row of [`crate::quarter_car::CAR_PARAMS`] but Ms, and
//! [`crate::SUSPENSION_PARAMS`]) with the axle as
//! suffix: `ks-front`, `cr-rear`, `stop-gap-compression-front`. Their ranges, units, defaults
//! and help are the quarter car's, stated once there.

use std::sync::LazyLock;

use serde::{Deserialize, Serialize};

use crate::corner::CornerParams;
use crate::corner::suspension::{Suspension, SuspensionParam};
use crate::params::{GRAVITY_M_PER_S2, ParamError, ParamSpec};
use crate::quarter_car::CarParam;

/// An axle of the half car: its front and rear, each one corner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Axle {
    /// The front axle.
    Front,
    /// The rear axle.
    Rear,
}

impl Axle {
    /// Both, front first.
    pub const ALL: [Axle; 2] = [Axle::Front, Axle::Rear];

    /// `front` / `rear`: the suffix of parameter keys (`ks-front`) and JSON keys.
    pub fn key(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }

    /// Its index: 0 front, 1 rear (the element index of its corner in a run's events).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The axle of an element index (`None`: not an axle).
    pub fn of_part(part: Option<crate::solve::PartIndex>) -> Option<Axle> {
        match part {
            Some(0) => Some(Axle::Front),
            Some(1) => Some(Axle::Rear),
            _ => None,
        }
    }

    /// Its element index in a run's events.
    pub fn part(self) -> Option<crate::solve::PartIndex> {
        Some(self as u8)
    }
}

/// The body's part of the table: M, Iy, a, b. Defaults: one side of Jazar's example car
/// ([`super::presets`]: M 840 kg and Iy 1100 kg·m² for the whole car, halved).
pub const BODY_PARAMS: [ParamSpec; 4] = [
    ParamSpec {
        key: "mass",
        field: "mass_kg",
        label: "Body mass (one side)",
        symbol: "M",
        unit: "kg",
        min: 50.0,
        max: 5000.0,
        default: 420.0,
        step: 1.0,
        help: "Half the vehicle's sprung mass: the side of the body this half car carries.",
    },
    ParamSpec {
        key: "iy",
        field: "pitch_inertia_kg_m2",
        label: "Pitch inertia (one side)",
        symbol: "Iy",
        unit: "kg·m²",
        min: 10.0,
        max: 20_000.0,
        default: 550.0,
        step: 1.0,
        help: "Half the body's moment of inertia in pitch, about its centre of gravity.",
    },
    ParamSpec {
        key: "a",
        field: "cg_to_front_m",
        label: "CG to front axle",
        symbol: "a",
        unit: "m",
        min: 0.2,
        max: 5.0,
        default: 1.4,
        step: 0.01,
        help: "Distance from the centre of gravity forward to the front axle.",
    },
    ParamSpec {
        key: "b",
        field: "cg_to_rear_m",
        label: "CG to rear axle",
        symbol: "b",
        unit: "m",
        min: 0.2,
        max: 5.0,
        default: 1.47,
        step: 0.01,
        help: "Distance from the centre of gravity back to the rear axle.",
    },
];

/// A body parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BodyParam {
    /// M, kg.
    Mass = 0,
    /// Iy, kg·m².
    PitchInertia = 1,
    /// a, m.
    CgToFront = 2,
    /// b, m.
    CgToRear = 3,
}

impl BodyParam {
    /// All, in table order.
    pub const ALL: [BodyParam; 4] =
        [BodyParam::Mass, BodyParam::PitchInertia, BodyParam::CgToFront, BodyParam::CgToRear];

    /// The table entry.
    pub fn spec(self) -> &'static ParamSpec {
        &BODY_PARAMS[self as usize]
    }
}

/// A corner parameter of one axle: a row of the quarter car's table (not Ms) or of the
/// suspension's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CornerParam {
    /// Mu, Ks, Kt, Ct, Cc or Cr.
    Car(CarParam),
    /// The two-stage damper and the stops.
    Suspension(SuspensionParam),
}

impl CornerParam {
    /// Every corner parameter, in table order.
    pub fn all() -> impl Iterator<Item = CornerParam> {
        CarParam::ALL
            .into_iter()
            .filter(|p| *p != CarParam::SprungMass)
            .map(CornerParam::Car)
            .chain(SuspensionParam::ALL.into_iter().map(CornerParam::Suspension))
    }

    /// The quarter car's table row it takes its range, unit and default from.
    pub fn base(self) -> &'static ParamSpec {
        match self {
            CornerParam::Car(p) => p.spec(),
            CornerParam::Suspension(p) => p.spec(),
        }
    }
}

/// A parameter of the half car: the body's, or an axle's corner parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HalfCarParam {
    /// M, Iy, a, b.
    Body(BodyParam),
    /// A corner parameter of one axle.
    Corner(Axle, CornerParam),
}

/// The whole table: the body's rows, then the front axle's and the rear axle's corner rows
/// (each the quarter car's row with `-front`/`-rear` on its key and ", front"/", rear" on its
/// label, its default the default half car's: [`jazar_corner`]), with the
/// parameter each row sets.
pub fn half_car_params() -> &'static [(HalfCarParam, ParamSpec)] {
    static TABLE: LazyLock<Vec<(HalfCarParam, ParamSpec)>> = LazyLock::new(|| {
        let mut rows: Vec<(HalfCarParam, ParamSpec)> =
            BodyParam::ALL.into_iter().map(|p| (HalfCarParam::Body(p), *p.spec())).collect();
        for axle in Axle::ALL {
            rows.extend(
                axle_rows(axle, &jazar_corner(axle), "").into_iter().map(|(p, s)| (HalfCarParam::Corner(axle, p), s)),
            );
        }
        rows
    });
    &TABLE
}

/// An axle's corner rows (any model with corners by axle: the half car's, the full car's):
/// each quarter-car row with `-front`/`-rear` on its key, ", front"/", rear" and `note` on its
/// label, f or r on its symbol, its default `defaults`'.
pub fn axle_rows(axle: Axle, defaults: &CornerParams, note: &str) -> Vec<(CornerParam, ParamSpec)> {
    let leak = |s: String| -> &'static str { Box::leak(s.into_boxed_str()) };
    CornerParam::all()
        .map(|p| {
            let base = p.base();
            let default = match p {
                CornerParam::Car(c) => slot(&mut defaults.clone(), c).map_or(base.default, |v| *v),
                CornerParam::Suspension(_) => base.default,
            };
            let spec = ParamSpec {
                key: leak(format!("{}-{}", base.key, axle.key())),
                label: leak(format!("{}, {}{note}", base.label, axle.key())),
                symbol: leak(format!("{}{}", base.symbol, if axle == Axle::Front { "f" } else { "r" })),
                default,
                ..*base
            };
            (p, spec)
        })
        .collect()
}

/// The value of a corner row in `c` (`None`: an optional suspension value unset).
pub fn corner_value(c: &CornerParams, p: CornerParam) -> Option<f64> {
    match p {
        CornerParam::Car(q) => slot(&mut c.clone(), q).map(|v| *v),
        CornerParam::Suspension(s) => c.suspension.get(s),
    }
}

/// Sets a corner row of `c` to `v` (already checked against its row).
pub fn set_corner_value(c: &mut CornerParams, p: CornerParam, v: f64) -> Result<(), ParamError> {
    match p {
        CornerParam::Car(q) => {
            if let Some(s) = slot(c, q) {
                *s = v;
            }
            Ok(())
        }
        CornerParam::Suspension(s) => c.suspension.set(s, Some(v)),
    }
}

/// The table row of a parameter.
pub fn spec_of(p: HalfCarParam) -> &'static ParamSpec {
    let rows = half_car_params();
    // Every parameter has a row: the table is built from the same enumerations.
    &rows.iter().find(|(q, _)| *q == p).unwrap_or(&rows[0]).1
}

/// Looks a parameter up by its key (`mass`, `ks-front`, `stop-gap-rebound-rear`).
pub fn param_of_key(key: &str) -> Option<HalfCarParam> {
    half_car_params().iter().find(|(_, s)| s.key == key).map(|(p, _)| *p)
}

/// One axle's corner, in SI units: the seam's corner parameters.
pub type AxleCorner = CornerParams;

/// The value of one quarter-car row in a corner (`None`: the body's mass, not a corner's).
pub(crate) fn slot(c: &mut CornerParams, p: CarParam) -> Option<&mut f64> {
    match p {
        CarParam::SprungMass => None,
        CarParam::UnsprungMass => Some(&mut c.unsprung_mass_kg),
        CarParam::SpringRate => Some(&mut c.spring_rate_n_per_m),
        CarParam::TireRate => Some(&mut c.tire_rate_n_per_m),
        CarParam::TireDamping => Some(&mut c.tire_damping_n_s_per_m),
        CarParam::CompressionDamping => Some(&mut c.compression_damping_n_s_per_m),
        CarParam::ReboundDamping => Some(&mut c.rebound_damping_n_s_per_m),
    }
}

/// The corners of Jazar's example car (R. N. Jazar, *Vehicle Dynamics: Theory and Application*,
/// Springer 2008, the example of a vehicle's vibration modes: front and rear unsprung masses 53
/// and 76 kg, spring rates 10 and 13 kN/m, tire rates 200 kN/m). The example is undamped and
/// gives no tire damping: the dampers, 1000 N·s/m front and rear (a body damping ratio near
/// 0.3), are this app's choice.
pub fn jazar_corner(axle: Axle) -> AxleCorner {
    let (mu, ks) = match axle {
        Axle::Front => (53.0, 10_000.0),
        Axle::Rear => (76.0, 13_000.0),
    };
    AxleCorner {
        unsprung_mass_kg: mu,
        spring_rate_n_per_m: ks,
        tire_rate_n_per_m: 200_000.0,
        tire_damping_n_s_per_m: 0.0,
        compression_damping_n_s_per_m: 1000.0,
        rebound_damping_n_s_per_m: 1000.0,
        suspension: Suspension::default(),
    }
}

/// The half car, in SI units. Build it with [`HalfCar::set`] (each value checked against its
/// row) or check a deserialised one with [`HalfCar::validate`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HalfCar {
    /// M, kg: half the vehicle's sprung mass.
    pub mass_kg: f64,
    /// Iy, kg·m²: half its pitch inertia about the CG.
    pub pitch_inertia_kg_m2: f64,
    /// a, m: CG to the front axle.
    pub cg_to_front_m: f64,
    /// b, m: CG to the rear axle.
    pub cg_to_rear_m: f64,
    /// The front corner.
    pub front: AxleCorner,
    /// The rear corner.
    pub rear: AxleCorner,
}

impl Default for HalfCar {
    /// The default half car: one side of Jazar's example car ([`super::presets`]).
    fn default() -> Self {
        let b = |p: BodyParam| p.spec().default;
        Self {
            mass_kg: b(BodyParam::Mass),
            pitch_inertia_kg_m2: b(BodyParam::PitchInertia),
            cg_to_front_m: b(BodyParam::CgToFront),
            cg_to_rear_m: b(BodyParam::CgToRear),
            front: jazar_corner(Axle::Front),
            rear: jazar_corner(Axle::Rear),
        }
    }
}

impl HalfCar {
    /// The corner of an axle.
    pub fn corner(&self, axle: Axle) -> &AxleCorner {
        match axle {
            Axle::Front => &self.front,
            Axle::Rear => &self.rear,
        }
    }

    /// One axle's corner, to edit (its values unchecked: [`HalfCar::validate`] after).
    pub fn corner_mut(&mut self, axle: Axle) -> &mut AxleCorner {
        match axle {
            Axle::Front => &mut self.front,
            Axle::Rear => &mut self.rear,
        }
    }

    /// The value of one parameter (`None`: an optional suspension value unset).
    pub fn get(&self, p: HalfCarParam) -> Option<f64> {
        match p {
            HalfCarParam::Body(BodyParam::Mass) => Some(self.mass_kg),
            HalfCarParam::Body(BodyParam::PitchInertia) => Some(self.pitch_inertia_kg_m2),
            HalfCarParam::Body(BodyParam::CgToFront) => Some(self.cg_to_front_m),
            HalfCarParam::Body(BodyParam::CgToRear) => Some(self.cg_to_rear_m),
            HalfCarParam::Corner(axle, p) => corner_value(self.corner(axle), p),
        }
    }

    /// Sets one parameter after checking it against its row; on error the car is unchanged.
    pub fn set(&mut self, p: HalfCarParam, value: f64) -> Result<(), ParamError> {
        let v = spec_of(p).check(value)?;
        match p {
            HalfCarParam::Body(BodyParam::Mass) => self.mass_kg = v,
            HalfCarParam::Body(BodyParam::PitchInertia) => self.pitch_inertia_kg_m2 = v,
            HalfCarParam::Body(BodyParam::CgToFront) => self.cg_to_front_m = v,
            HalfCarParam::Body(BodyParam::CgToRear) => self.cg_to_rear_m = v,
            HalfCarParam::Corner(axle, p) => set_corner_value(self.corner_mut(axle), p, v)?,
        }
        Ok(())
    }

    /// Checks every value against its row (values that arrived by deserialisation).
    pub fn validate(&self) -> Result<(), ParamError> {
        for (p, spec) in half_car_params() {
            if let Some(v) = self.get(*p) {
                spec.check(v)?;
            }
        }
        Ok(())
    }

    /// The wheelbase L = a + b, m.
    pub fn wheelbase_m(&self) -> f64 {
        self.cg_to_front_m + self.cg_to_rear_m
    }

    /// The body mass an axle carries statically: M·b/L (front) or M·a/L (rear), kg.
    pub fn axle_body_mass_kg(&self, axle: Axle) -> f64 {
        let lever = match axle {
            Axle::Front => self.cg_to_rear_m,
            Axle::Rear => self.cg_to_front_m,
        };
        self.mass_kg * lever / self.wheelbase_m()
    }

    /// The quarter car of one axle: its corner under the body mass it carries, M·b/L (front) or
    /// M·a/L (rear). At dynamic index 1 the half car is these two quarter cars, uncoupled; beside
    /// the half car's response they show what the coupling through pitch changes.
    pub fn axle_quarter_car(&self, axle: Axle) -> crate::quarter_car::QuarterCar {
        crate::quarter_car::QuarterCar::of_corner(self.axle_body_mass_kg(axle), self.corner(axle))
    }

    /// The static tire load of an axle's corner: (M·b/L + Muf)·g front, (M·a/L + Mur)·g rear, N.
    pub fn static_tire_load_n(&self, axle: Axle) -> f64 {
        (self.axle_body_mass_kg(axle) + self.corner(axle).unsprung_mass_kg) * GRAVITY_M_PER_S2
    }

    /// The dynamic index Iy/(M·a·b): 1 splits the half car into two independent quarter cars.
    pub fn dynamic_index(&self) -> f64 {
        self.pitch_inertia_kg_m2 / (self.mass_kg * self.cg_to_front_m * self.cg_to_rear_m)
    }

    /// Whether either axle's damper is asymmetric (the linear analyses use each mean).
    pub fn is_asymmetric(&self) -> bool {
        Axle::ALL.into_iter().any(|a| self.corner(a).is_asymmetric())
    }

    /// The lever of an axle's body point from the CG: +a (front), −b (rear), m.
    pub fn lever_m(&self, axle: Axle) -> f64 {
        match axle {
            Axle::Front => self.cg_to_front_m,
            Axle::Rear => -self.cg_to_rear_m,
        }
    }

    /// The parameters that matter as (key, value): every body and corner value, the two-stage
    /// damper and stop values only where they are on (what a link or a JSON parameter list shows).
    pub fn active_params(&self) -> Vec<(&'static str, f64)> {
        half_car_params()
            .iter()
            .filter(|(p, _)| match p {
                HalfCarParam::Corner(axle, CornerParam::Suspension(s)) => {
                    self.corner(*axle).suspension.active_params().iter().any(|(q, _)| q == s)
                }
                _ => true,
            })
            .filter_map(|(p, spec)| self.get(*p).map(|v| (spec.key, v)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_row_sets_its_field_and_takes_the_quarter_cars_range() {
        let rows = half_car_params();
        // 4 body rows, 6 corner rows and 7 suspension rows per axle.
        assert_eq!(rows.len(), 4 + 2 * (6 + crate::SUSPENSION_PARAMS.len()));
        crate::testutil::check_rows_name_their_fields(
            &rows.iter().map(|(_, s)| *s).collect::<Vec<_>>(),
            &HalfCar::default(),
            |car, i, v| car.set(rows[i].0, v).expect("in range"),
        );
        let ks_front = param_of_key("ks-front").expect("a key");
        assert_eq!(ks_front, HalfCarParam::Corner(Axle::Front, CornerParam::Car(CarParam::SpringRate)));
        let spec = spec_of(ks_front);
        let base = CarParam::SpringRate.spec();
        assert_eq!((spec.min, spec.max, spec.unit, spec.symbol), (base.min, base.max, base.unit, "Ksf"));
        assert_eq!(spec_of(param_of_key("stop-gap-rebound-rear").expect("a key")).label, "Rebound-stop gap, rear");
        assert_eq!(param_of_key("ms-front"), None, "the body has one mass, M");
        crate::testutil::check_rows_documented(&BODY_PARAMS);
    }

    #[test]
    fn one_meaning_per_symbol_on_the_half_cars_page() {
        // A lecturer's note: L was the wheelbase and the bump's length on one page. Every row
        // the half car's page shows (the car's and the bump's) has its own symbol, none of them
        // the wheelbase's L = a + b nor ISO 2631-1's MTVV window τ.
        let mut symbols: Vec<&str> = half_car_params().iter().map(|(_, s)| s.symbol).collect();
        symbols.extend(crate::bump_test::BUMP_PARAMS.iter().map(|s| s.symbol));
        symbols.push(super::super::linear::SEAT_POSITION.symbol);
        for reserved in ["L", "τ"] {
            assert!(!symbols.contains(&reserved), "{reserved} is a parameter's symbol: {symbols:?}");
        }
        let n = symbols.len();
        symbols.sort_unstable();
        symbols.dedup();
        assert_eq!(symbols.len(), n, "a symbol names two rows");
    }

    #[test]
    fn static_loads_share_the_body_by_the_levers() {
        let car = HalfCar::default();
        let total = car.static_tire_load_n(Axle::Front) + car.static_tire_load_n(Axle::Rear);
        let weight = (car.mass_kg + car.front.unsprung_mass_kg + car.rear.unsprung_mass_kg) * GRAVITY_M_PER_S2;
        assert!((total - weight).abs() < 1e-9 * weight);
        // Moments about the CG: M·b/L·a = M·a/L·b.
        let (mf, mr) = (car.axle_body_mass_kg(Axle::Front), car.axle_body_mass_kg(Axle::Rear));
        assert!((mf * car.cg_to_front_m - mr * car.cg_to_rear_m).abs() < 1e-9);
        let err = car.clone().set(HalfCarParam::Body(BodyParam::Mass), -1.0).expect_err("negative mass");
        assert!(err.to_string().contains("Body mass (one side) (mass) = -1 kg is out of range"), "{err}");
    }
}
