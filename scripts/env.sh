# Sourced by the other scripts: PATH and environment for this project's tools.
# shellcheck shell=bash
QCAR_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export QCAR_ROOT
export PATH="$QCAR_ROOT/node_modules/.bin:$HOME/.cargo/bin:$PATH"
# Trunk: never download tools; fail with a clear message on a version mismatch instead.
export TRUNK_OFFLINE=true
export TRUNK_SKIP_VERSION_CHECK=true
export CHROMEDRIVER="${CHROMEDRIVER:-/usr/bin/chromedriver}"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
step() { printf '\n==> %s\n' "$*"; }
