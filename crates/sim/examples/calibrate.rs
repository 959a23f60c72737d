//! A CPU calibration figure for the benchmarks (scripts/bench.sh prints it beside every timing):
//! the time of a fixed floating-point loop, single-threaded, fastest of five. A machine that
//! runs it in twice the time runs the app's own work about twice as slowly.
//!
//!   cargo run --release -p qcar-sim --example calibrate

use std::hint::black_box;
use std::time::Instant;

fn work() -> f64 {
    // 20 million steps of a damped oscillator (multiplies, adds, one division a step).
    let (mut x, mut v) = (1.0f64, 0.0f64);
    let (k, c, dt) = (black_box(400.0), black_box(2.0), black_box(1e-4));
    for i in 0..20_000_000u32 {
        let a = -k * x - c * v;
        v += a * dt;
        x += v * dt;
        if i % 1_000_000 == 0 {
            x /= 1.0 + 1e-9;
        }
    }
    x + v
}

fn main() {
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        black_box(work());
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
    }
    println!("calibration: {best:.1} ms (a fixed loop, fastest of 5; lower is a faster machine)");
}
