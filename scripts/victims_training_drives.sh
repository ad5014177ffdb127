#!/usr/bin/env bash
# Export the simulated drives the shipped victim models are trained on (and the simulator drives among its
# validation sets: none for the shipped pair, whose validation is real photos), as the shipped network's
# victims_cnn.json names them, each named SCENARIO_SEED under OUT; heldout: seeds 21-26 for the evaluations:
# `scripts/victims_training_drives.sh OUT [train|valid|heldout]`.
# A drive already exported (its summary OUT/NAME.json written, last) is kept; one cut short is exported
# again. One export is 16-60 s on one core.
set -euo pipefail
out=${1:?usage: scripts/victims_training_drives.sh OUT [train|valid|heldout]}
which=${2:-train}
here=$(cd "$(dirname "$0")/.." && pwd)
sarbot=${SARBOT:-$here/.venv/bin/sarbot}
frames=${FRAMES:-150}
model=$here/src/sarbot/victims/models/victims_cnn.json
# the simulator drives the shipped network's .json names ("datasets", "validation": [DIR/][PREFIX_]SCENARIO_SEED), as
# SCENARIO:SEED; the real datasets it also names (build/real/...) are made by `sarbot victims prepare`, not here
drives() {
  "$here/.venv/bin/python" -c 'import json, re, sys
seen = set()
for name in json.load(open(sys.argv[1]))[sys.argv[2]]:
    m = re.search(r"(?:^|_)(field|rubble|passages)_([0-9]+)$", name.rstrip("/").rsplit("/", 1)[-1])
    if m and m.groups() not in seen:
        seen.add(m.groups())
        print(f"{m[1]}:{m[2]}")' "$model" "$1"
}
mapfile -t train < <(drives datasets)
mapfile -t valid < <(drives validation)
heldout=(field:21 rubble:22 passages:23 field:24 rubble:25 passages:26)
case $which in
  train) list=("${train[@]}") ;; valid) list=("${valid[@]}") ;; heldout) list=("${heldout[@]}") ;;
  *) echo "victims_training_drives.sh: unknown set '$which'; expected train, valid or heldout" >&2; exit 2 ;;
esac
mkdir -p "$out"
n=0
failed=()
for item in "${list[@]}"; do
  n=$((n + 1))
  scn=${item%%:*} seed=${item##*:} name=${item%%:*}_${item##*:}
  if [ -s "$out/$name.json" ]; then continue; fi
  echo "[$n/${#list[@]}] $name" >&2
  # a scenario whose free space cannot hold the drive (the robot boxed in by rubble) is named at the
  # end and the others are still exported
  if "$sarbot" sim export-victims "$out/$name" --scenario "$scn" --seed "$seed" --frames "$frames" --overwrite --json \
      > "$out/$name.json.tmp"; then
    mv "$out/$name.json.tmp" "$out/$name.json"
  else
    rm -f "$out/$name.json.tmp"
    failed+=("$name")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "victims_training_drives.sh: $(( ${#list[@]} - ${#failed[@]} )) of ${#list[@]} drives in $out; not exported: ${failed[*]}" >&2
  exit 1
fi
echo "victims_training_drives.sh: ${#list[@]} drives in $out" >&2
