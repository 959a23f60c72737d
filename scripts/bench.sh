#!/usr/bin/env bash
# Benchmarks (not tests): native (divan) and in the browser (Playwright timing script against
# the release build). Results: stdout, target/bench/browser.json; keep docs/performance.md true.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$QCAR_ROOT/scripts/setup.sh"
cd "$QCAR_ROOT"
step "CPU calibration (every figure below is for this machine)"
cargo run --release --locked -q -p qcar-sim --example calibrate
step "native benchmarks (cargo bench -p qcar-sim)"
cargo bench -p qcar-sim --locked
step "the solver in headless Chromium (cargo bench --bench browser, wasm32)"
WASM_BINDGEN_TEST_TIMEOUT=300 cargo bench -p qcar-sim --locked --bench browser --target wasm32-unknown-unknown
step "release build"
trunk build --release --offline
step "browser benchmark (tests/e2e/bench.mjs)"
node tests/e2e/bench.mjs
step "drag benchmark (tests/e2e/drag.mjs): trusted pointer input every 8 ms, three rounds, the worst"
node tests/e2e/drag.mjs
MODEL=half-car node tests/e2e/drag.mjs
MODEL=seat node tests/e2e/drag.mjs
MODEL=full-car node tests/e2e/drag.mjs
# An exercise (Ms hidden, the default panels) and the mystery car (the bump panel alone).
cargo build -q --locked -p qcar-cli
EXERCISE="$(target/debug/qcar exercise --ask ms --hide ms --json | node -e 'let s = ""; process.stdin.on("data", (d) => (s += d)).on("end", () => process.stdout.write(JSON.parse(s).query))')"
MYSTERY="$(target/debug/qcar exercise --ask ms,ks,cs --hide ms,ks,cs --show bump --json | node -e 'let s = ""; process.stdin.on("data", (d) => (s += d)).on("end", () => process.stdout.write(JSON.parse(s).query))')"
QUERY="$EXERCISE" node tests/e2e/drag.mjs
step "cold start (tests/e2e/coldstart.mjs): to the first chart, unthrottled and on a throttled phone profile"
node tests/e2e/coldstart.mjs
node tests/e2e/coldstart.mjs '?model=half-car'
node tests/e2e/coldstart.mjs '?model=control'
node tests/e2e/coldstart.mjs '?model=seat'
node tests/e2e/coldstart.mjs '?model=full-car'
node tests/e2e/coldstart.mjs "$MYSTERY"
step "real-road benchmark (tests/e2e/iri-bench.mjs): 100 km of profile in the page"
node tests/e2e/iri-bench.mjs
step "long fuzz run: 10 000 random actions on each page (tests/e2e/fuzz.test.mjs)"
FUZZ_ACTIONS=10000 FUZZ_PAGE_ACTIONS=10000 node --test tests/e2e/fuzz.test.mjs
