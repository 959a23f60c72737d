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
    use qcar_sim::{FrequencyGrid, LinearModel, QuarterCar, analyse, frequency_response, preset, simulate};

    #[divan::bench]
    fn modal_analysis() -> qcar_sim::ModalAnalysis {
        analyse(divan::black_box(&LinearModel::from_car(&QuarterCar::report_car())))
    }

    #[divan::bench]
    fn frf_1000_points_all_outputs(bencher: divan::Bencher) {
        let lin = LinearModel::from_car(&QuarterCar::report_car());
        let grid = FrequencyGrid::log_hz(0.1, 100.0, 1000).expect("valid grid");
        bencher.bench(|| frequency_response(divan::black_box(&lin), &grid));
    }

    #[divan::bench(args = ["report-symmetric", "report-asymmetric"])]
    fn bump_default_2s(bencher: divan::Bencher, key: &str) {
        let input = preset(key).expect("preset").input;
        bencher.bench(|| simulate(divan::black_box(&input)));
    }
}
