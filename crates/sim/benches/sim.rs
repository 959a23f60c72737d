//! Native benchmarks (divan): `cargo bench -p qcar-sim`. Figures and machine: docs/performance.md.
//! Native only: on wasm32 the file compiles to an empty `main` (the browser has its own timing
//! script, tests/e2e/bench.mjs).
#![allow(missing_docs)]

fn main() {
    #[cfg(not(target_arch = "wasm32"))]
    divan::main();
}

#[cfg(not(target_arch = "wasm32"))]
mod benches {
    use qcar_sim::FrequencyGrid;
    use qcar_sim::quarter_car::{LinearModel, QuarterCar, analyse, preset, simulate};

    #[divan::bench]
    fn modal_analysis() -> qcar_sim::quarter_car::ModalAnalysis {
        analyse(divan::black_box(&LinearModel::from_car(&QuarterCar::report_car())))
    }

    #[divan::bench]
    fn frf_1000_points_all_outputs(bencher: divan::Bencher) {
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let grid = FrequencyGrid::log_hz(0.1, 100.0, 1000).expect("valid grid");
        bencher.bench(|| divan::black_box(&lin).frequency_response(&grid));
    }

    #[divan::bench(args = ["report-symmetric", "report-asymmetric"])]
    fn bump_default_2s(bencher: divan::Bencher, key: &str) {
        let input = preset(key).expect("preset").input;
        bencher.bench(|| simulate(divan::black_box(&input)));
    }

    /// The half car's bump (Jazar's car, the default bump, 2 s: the rear lifts off).
    #[divan::bench]
    fn half_car_bump_default_2s(bencher: divan::Bencher) {
        let input = qcar_sim::half_car::HalfCarBumpInput::default();
        bencher.bench(|| qcar_sim::half_car::simulate(divan::black_box(&input)));
    }

    /// The seat car's bump (the report car with its seat, the default bump, 2 s) with a rigid
    /// occupant, Giacomin's one-mass body and a four-mass chain (a table of this bench's own:
    /// the seat model's largest occupant).
    #[divan::bench(args = ["rigid", "giacomin", "four-mass"])]
    fn seat_bump_default_2s(bencher: divan::Bencher, occupant: &str) {
        use qcar_sim::seat::{Lumped, OccupantKind, SeatBumpInput};
        let mut input = SeatBumpInput::default();
        match occupant {
            "giacomin" => input.car.occupant = OccupantKind::Giacomin,
            "four-mass" => {
                input.car.occupant = OccupantKind::Table;
                input.car.table = Lumped::from_json(
                    r#"{"masses_kg": [30, 20, 15, 6], "rigid_kg": 4,
                        "links": [[0, -1, 60000, 1200], [1, 0, 80000, 900], [2, 1, 90000, 700], [3, 2, 120000, 400]]}"#,
                )
                .expect("a valid table");
            }
            _ => {}
        }
        bencher.bench(|| qcar_sim::model::simulate(divan::black_box(&input)));
    }

    /// The full car's bump (the EoM.jl car, the default bump under both sides and under the
    /// left alone, 2 s).
    #[divan::bench(args = ["both", "left"])]
    fn full_car_bump_default_2s(bencher: divan::Bencher, side: &str) {
        let mut input = qcar_sim::full_car::FullCarBumpInput::default();
        input.car.side = qcar_sim::full_car::Side::from_key(side).expect("a side");
        bencher.bench(|| qcar_sim::model::simulate(divan::black_box(&input)));
    }

    /// The full car's frequency response: 1000 points × its twelve outputs at 20 m/s, in phase.
    #[divan::bench]
    fn full_car_frf_1000_points(bencher: divan::Bencher) {
        let car = qcar_sim::full_car::FullCar::default();
        let grid = FrequencyGrid::log_hz(0.1, 100.0, 1000).expect("valid grid");
        let input = qcar_sim::full_car::Input::InPhase;
        bencher
            .bench(|| qcar_sim::full_car::frequency_response(divan::black_box(&car), 20.0, input, (0.0, 0.35), &grid));
    }

    /// The full car's ride on a two-track road (isotropic coherence): every output's RMS.
    #[divan::bench]
    fn full_car_spectral_rms(bencher: divan::Bencher) {
        let car = qcar_sim::full_car::FullCar::default();
        let (class, coherence) = (qcar_sim::iso8608::RoadClass::C, qcar_sim::full_car::Coherence::Isotropic);
        bencher.bench(|| qcar_sim::full_car::spectral_rms(divan::black_box(&car), class, 20.0, coherence, (0.0, 0.35)));
    }

    /// The half car's frequency response: 1000 points × its nine outputs at 20 m/s.
    #[divan::bench]
    fn half_car_frf_1000_points(bencher: divan::Bencher) {
        let car = qcar_sim::half_car::HalfCar::default();
        let grid = FrequencyGrid::log_hz(0.1, 100.0, 1000).expect("valid grid");
        bencher.bench(|| qcar_sim::half_car::frequency_response(divan::black_box(&car), 20.0, 0.0, &grid));
    }

    /// What the half car's page draws on a slider move: the curves without the resonances.
    #[divan::bench]
    fn half_car_frf_curves_1000_points(bencher: divan::Bencher) {
        let car = qcar_sim::half_car::HalfCar::default();
        let grid = FrequencyGrid::log_hz(0.1, 100.0, 1000).expect("valid grid");
        bencher
            .bench(|| qcar_sim::frf::curves(&qcar_sim::half_car::frf_system(divan::black_box(&car), 20.0, 0.0), &grid));
    }

    /// The half car's four modes, named, and the flat-ride card.
    #[divan::bench]
    fn half_car_modal_and_flat_ride(bencher: divan::Bencher) {
        let car = qcar_sim::half_car::HalfCar::default();
        bencher.bench(|| {
            let car = divan::black_box(&car);
            (qcar_sim::half_car::half_car_modes(car), qcar_sim::half_car::flat_ride(car))
        });
    }

    /// The LQR's gains for the report car (the Riccati equation: sign function, Newton–Kleinman).
    #[divan::bench]
    fn lqr_design(bencher: divan::Bencher) {
        use qcar_sim::control::{Control, Law, lqr};
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let control = Control::with_law(Law::Lqr);
        bencher.bench(|| lqr::design(divan::black_box(&lin), &control));
    }

    /// The trade-off chart: five laws × 15 designs (15 LQR designs among them), six variances
    /// and a covariance each, over the ISO 8608 band at 20 m/s.
    #[divan::bench(sample_count = 10)]
    fn control_tradeoff_15_points(bencher: divan::Bencher) {
        use qcar_sim::control::{Control, tradeoff};
        use qcar_sim::iso8608::RoadClass;
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        bencher.bench(|| tradeoff::fronts(divan::black_box(&lin), &Control::passive(), RoadClass::C, 20.0, 15));
    }

    /// The Wk-weighted LQR's front: 15 designs of twelve states (a Riccati solution and the
    /// closed loop's Hessenberg form each), three variances over the ISO 8608 band at 20 m/s.
    #[divan::bench(sample_count = 10)]
    fn control_wk_lqr_front_15_points(bencher: divan::Bencher) {
        use qcar_sim::control::{Control, Law, lqr_wk};
        use qcar_sim::iso8608::RoadClass;
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let control = Control::with_law(Law::Lqr);
        bencher.bench(|| lqr_wk::front(divan::black_box(&lin), &control, RoadClass::C, 20.0, 15));
    }

    /// The design map: 40 dampers and 12 springs (plus the optima and the current design),
    /// four variances each, over the ISO 8608 band at 10 m/s.
    #[divan::bench]
    fn design_map_40_points(bencher: divan::Bencher) {
        use qcar_sim::iso8608::RoadClass;
        use qcar_sim::random_road::design_map;
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        bencher.bench(|| design_map(divan::black_box(&lin), RoadClass::C, 10.0, 40));
    }

    /// A 20 s random-road record (class C at 10 m/s: the web page's default run, 5 s shorter) through the nonlinear model.
    #[divan::bench(sample_count = 10)]
    fn random_road_20_s(bencher: divan::Bencher) {
        use qcar_sim::iso8608::RoadClass;
        let car = QuarterCar::report_car();
        bencher.bench(|| qcar_sim::random_road::time_domain_run(&car, RoadClass::C, 1, 10.0, 20.0, &mut |_| {}));
    }

    /// The IRI of 100 km of profile at 0.25 m (400 001 samples): the recursion alone.
    #[divan::bench]
    fn iri_100_km_at_0_25_m(bencher: divan::Bencher) {
        use qcar_sim::profile::iri::{IriOptions, iri_of_channel};
        let z: Vec<f64> =
            (0..400_001).map(|i| 0.003 * (i as f64 * 0.0713).sin() + 0.001 * (i as f64 * 0.41).cos()).collect();
        bencher.bench(|| iri_of_channel("p", divan::black_box(&z), 0.0, 0.25, &IriOptions::default()));
    }

    /// Parsing 10 km of two-channel CSV at 25 mm (400 001 lines, ~9 MB), from memory.
    #[divan::bench]
    fn parse_csv_10_km_at_25_mm(bencher: divan::Bencher) {
        use qcar_sim::profile::parse::{ReadOptions, read_profile};
        let mut text = String::from("distance_m,left_mm,right_mm\n");
        for i in 0..400_001 {
            let x = i as f64 * 0.025;
            text.push_str(&format!("{x:.3},{:.3},{:.3}\n", 3.0 * (x / 2.1).sin(), 2.0 * (x / 0.7).cos()));
        }
        bencher.bench(|| read_profile(divan::black_box(text.as_bytes()), &ReadOptions::default()));
    }
}
