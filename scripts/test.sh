#!/usr/bin/env bash
# Sets up (if needed) and runs every check: formatting, clippy (native and wasm32), native
# tests, headless-browser component tests, the release build with its size budget, and the
# end-to-end tests in Chromium. Exits non-zero on the first failure.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$QCAR_ROOT/scripts/setup.sh"
cd "$QCAR_ROOT"

WASM_GZIP_BUDGET_BYTES=$((300 * 1024))

step "cargo fmt --check"
cargo fmt --all -- --check

step "no import cycle between a crate's top-level modules"
node scripts/module-cycles.mjs

step "clippy, native"
cargo clippy --workspace --all-targets --locked -- -D warnings

step "clippy, wasm32"
cargo clippy --workspace --all-targets --locked --target wasm32-unknown-unknown -- -D warnings

step "native tests"
cargo test --workspace --locked

step "headless-browser component tests (wasm-bindgen-test, Chromium)"
cargo test -p qcar-web --locked --target wasm32-unknown-unknown --features inline-jobs

step "release build (trunk build --release)"
trunk build --release --offline
# Every wasm the browser may load, each in budget: each model's page (its own bundle, loaded
# when the link names it: model=half-car …) and the worker's (loaded for a long run): every
# dist/*.wasm, however many there are.
for wasm in dist/*.wasm; do
  gz=$(gzip -9 -c "$wasm" | wc -c)
  printf 'release wasm %s: %s bytes, %s bytes gzip (budget %s)\n' "$(basename "$wasm")" "$(wc -c <"$wasm")" "$gz" "$WASM_GZIP_BUDGET_BYTES"
  if [ "$gz" -gt "$WASM_GZIP_BUDGET_BYTES" ]; then
    echo "release wasm $wasm is over the gzip budget" >&2
    exit 1
  fi
done
# No page's bundle carries Rust's float parser (its table of powers of five, 10 KB that does not
# compress, starts with 0xeef453d6923bd65a): pages read numbers with qcar_sim::number. The
# worker's profile reader keeps it.
for wasm in dist/*.wasm; do
  case "$wasm" in *qcar-worker*) continue ;; esac
  if LC_ALL=C grep -qaF "$(printf '\x5a\xd6\x3b\x92\xd6\x53\xf4\xee')" "$wasm"; then
    echo "release wasm $wasm carries f64::from_str (str::parse::<f64>): read numbers with qcar_sim::number::parse_number" >&2
    exit 1
  fi
done

step "end-to-end tests (Playwright, Chromium)"
node --test tests/e2e/
