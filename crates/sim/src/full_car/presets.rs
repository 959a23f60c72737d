//! Named full cars, each with its source.

use super::car::FullCar;
use crate::model::{BumpTest, Preset};

/// The EoM.jl sample's car as its driver script `full_car.jl` runs it: M 2000 kg, a 1.537 m,
/// b 1.113 m, tracks 1.71 m, dampers 100 N·s/m, Iy 2000 kg·m² (the rest the model's defaults).
fn eom_sample_run() -> FullCar {
    let mut car = FullCar {
        mass_kg: 2000.0,
        cg_to_front_m: 2.65 * 0.58,
        cg_to_rear_m: 2.65 * 0.42,
        track_front_m: 1.71,
        track_rear_m: 1.71,
        pitch_inertia_kg_m2: 2000.0,
        ..FullCar::default()
    };
    for c in [&mut car.front, &mut car.rear] {
        c.compression_damping_n_s_per_m = 100.0;
        c.rebound_damping_n_s_per_m = 100.0;
    }
    car
}

/// The half car's default on both sides: body 840 kg and Iy 1100 kg·m² (twice the half car's),
/// the same corners, a track of 1.5 m, Ix 500 kg·m²: in phase it is the half car exactly.
fn half_car_twice() -> FullCar {
    let h = crate::half_car::HalfCar::default();
    FullCar {
        mass_kg: 2.0 * h.mass_kg,
        pitch_inertia_kg_m2: 2.0 * h.pitch_inertia_kg_m2,
        roll_inertia_kg_m2: 500.0,
        cg_to_front_m: h.cg_to_front_m,
        cg_to_rear_m: h.cg_to_rear_m,
        track_front_m: 1.5,
        track_rear_m: 1.5,
        front: h.front,
        rear: h.rear,
        ..FullCar::default()
    }
}

/// With anti-roll bars: the EoM.jl car with a front bar of 30 kN·m/rad and a rear of
/// 10 kN·m/rad (this app's choice: roughly doubling its springs' roll stiffness of 47 kN·m/rad,
/// more at the front, as a road car's bars do).
fn with_bars() -> FullCar {
    FullCar { arb_front_n_m_per_rad: 30_000.0, arb_rear_n_m_per_rad: 10_000.0, ..FullCar::default() }
}

/// Every preset, in menu order.
pub fn presets() -> Vec<Preset<FullCar>> {
    vec![
        Preset {
            key: "eom",
            name: "EoM.jl full car (its model's defaults)",
            input: BumpTest::of(FullCar::default()),
            source: "The full-car model of B. P. Minaker's EoM.jl samples (input_ex_full_car.jl): weight 16 975 N, Ix 818 and \
                     Iy 3267 kg·m², a 1.189 m, wheelbase 2.885 m, tracks 1.595 and 1.631 m, springs 17 and 19 kN/m, dampers 1000 \
                     and 1200 N·s/m, tires 180 kN/m, unsprung 35 and 30 kg per wheel; no anti-roll bar.",
            citation: "B. P. Minaker, EoM.jl and its samples (EoM_samples, models/input_ex_full_car.jl)",
        },
        Preset {
            key: "eom-sample",
            name: "EoM.jl full car as its sample script runs it",
            input: BumpTest::of(eom_sample_run()),
            source: "The same model as the sample script full_car.jl sets it: M 2000 kg, a 1.537 m, b 1.113 m, tracks 1.71 m, \
                     dampers 100 N·s/m, Iy 2000 kg·m².",
            citation: "B. P. Minaker, EoM.jl and its samples (EoM_samples, full_car.jl)",
        },
        Preset {
            key: "half-car-twice",
            name: "The half car on both sides",
            input: BumpTest::of(half_car_twice()),
            source: "The half car's default (one side of Jazar's example car) on both sides: body 840 kg, Iy 1100 kg·m², its \
                     corners; a track of 1.5 m and Ix 500 kg·m² are this app's choice. On identical tracks it is the half car.",
            citation: "R. N. Jazar, *Vehicle Dynamics: Theory and Application*, Springer 2008 (the half car's example)",
        },
        Preset {
            key: "eom-bars",
            name: "EoM.jl full car with anti-roll bars",
            input: BumpTest::of(with_bars()),
            source: "The EoM.jl car with a front bar of 30 kN·m/rad and a rear of 10 kN·m/rad (this app's choice: about doubling \
                     the springs' roll stiffness, 47 kN·m/rad, more at the front).",
            citation: "B. P. Minaker, EoM.jl and its samples (EoM_samples, models/input_ex_full_car.jl)",
        },
    ]
}
