//! The seat car's named starting points, each with where its numbers come from.

use super::car::{Seat, SeatCar};
use super::occupant::OccupantKind;
use crate::model::{BumpTest, Preset};

const REPORT_SEAT_SOURCE: &str = "The source report's quarter car (Ms = 240 kg, Mu = 42 kg, Ks = 20 kN/m, Kt = 180 kN/m, \
     Ct = 200 N·s/m, Cs = 500 N·s/m) with a 15 kg seat on 20 kN/m and 800 N·s/m and a rigid 75 kg occupant: this app's \
     choice of a suspended seat (docs/model.md, \"The driver's seat\"), whose undamped frequencies 1.1303, 2.8904 and \
     10.9927 Hz and SEAT 70.33 % on class C at 20 m/s are the seat model's public check.";

const GIACOMIN_SOURCE: &str = "The same car and seat with a 75 kg occupant as one moving mass on the seat: Giacomin's \
     allometric fit of seated bodies (m1 = 0.6949 M^1.0485, k1 = 6701.58 M^0.47, c1 = 63.45 M^0.74), as the GRAVI-SH \
     evaluator gives it; the rest of the body rigid on the seat.";

const STOPS_SOURCE: &str = "The report car with a softer seat (12 kN/m, 400 N·s/m) and end stops 30 mm from its static \
     position each way (200 kN/m): this app's choice, to watch a seat reach its stops over a pothole.";

const CITATION: &str = "docs/model.md, \"The driver's seat\"";

fn with(seat: Seat, occupant: OccupantKind) -> BumpTest<SeatCar> {
    BumpTest { car: SeatCar { seat, occupant, ..SeatCar::default() }, ..BumpTest::default() }
}

/// All presets, in menu order.
pub fn presets() -> Vec<Preset<SeatCar>> {
    let soft = Seat {
        spring_n_per_m: 12_000.0,
        damping_n_s_per_m: 400.0,
        stop_gap_compression_m: Some(0.03),
        stop_gap_rebound_m: Some(0.03),
        ..Seat::default()
    };
    vec![
        Preset {
            key: "report-seat",
            name: "Report car, suspended seat, rigid 75 kg occupant",
            input: with(Seat::default(), OccupantKind::Rigid),
            source: REPORT_SEAT_SOURCE,
            citation: CITATION,
        },
        Preset {
            key: "report-seat-body",
            name: "Report car, suspended seat, one-mass 75 kg body",
            input: with(Seat::default(), OccupantKind::Giacomin),
            source: GIACOMIN_SOURCE,
            citation: CITATION,
        },
        Preset {
            key: "soft-seat-stops",
            name: "Report car, soft seat on its end stops",
            input: with(soft, OccupantKind::Rigid),
            source: STOPS_SOURCE,
            citation: CITATION,
        },
    ]
}
