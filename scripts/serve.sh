#!/usr/bin/env bash
# Sets up (if needed) and serves the app with live reload on http://127.0.0.1:8080.
# Extra arguments go to `trunk serve` (e.g. --release, --port 9000).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$QCAR_ROOT/scripts/setup.sh"
cd "$QCAR_ROOT"
step "serving on http://127.0.0.1:8080 (Ctrl-C stops)"
exec trunk serve --offline "$@"
