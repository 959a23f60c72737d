#!/usr/bin/env bash
# Writes the CLI's JSON for every preset of every model (modal, frf, bump, random, and a
# nonlinear random-road run) and every control law into DIR, one file per command: the record
# a change that must leave every number as it was is checked against
# (`node scripts/compare-numbers.mjs BEFORE AFTER`). Uses the release build of qcar.
#   ./scripts/numbers.sh DIR [QCAR]
set -euo pipefail
out=${1:?usage: numbers.sh DIR [QCAR]}
cd "$(dirname "$0")/.."
qcar=${2:-}
if [ -z "$qcar" ]; then
  cargo build --release --locked -q -p qcar-cli
  qcar=target/release/qcar
fi
mkdir -p "$out"
run() { # name, then the command's arguments
  local name=$1
  shift
  "$qcar" "$@" --json > "$out/$name.json"
}
for p in report-symmetric report-asymmetric report-released golden-car; do
  for c in modal frf bump random; do run "quarter-car.$p.$c" "$c" --preset "$p"; done
done
run quarter-car.time-domain random --time-domain --seed 3
for law in skyhook-ideal groundhook-ideal hybrid-ideal lqr; do
  for c in frf bump random; do run "control.$law.$c" "$c" --control "$law"; done
done
# The semi-active laws have no linear response: their bump and their random-road run.
for law in skyhook skyhook-on-off groundhook add; do
  run "control.$law.bump" bump --control "$law"
  run "control.$law.time-domain" random --control "$law" --time-domain --seed 3
done
models=(half-car seat full-car)
presets_half_car=(jazar report-corners)
presets_seat=(report-seat report-seat-body soft-seat-stops)
presets_full_car=(eom eom-sample half-car-twice eom-bars)
for m in "${models[@]}"; do
  list="presets_${m//-/_}[@]"
  for p in "${!list}"; do
    for c in modal frf bump random; do run "$m.$p.$c" "$m" "$c" --preset "$p"; done
  done
  if [ "$m" != seat ]; then run "$m.time-domain" "$m" random --time-domain --seed 3; fi
done
run seat.giacomin.bump seat bump --occupant giacomin
run full-car.left.bump full-car bump --side left
echo "numbers: $(ls "$out" | wc -l) files in $out"
