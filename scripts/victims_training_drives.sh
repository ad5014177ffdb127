#!/usr/bin/env bash
# Export the simulated drives the shipped victim models are trained on (and the validation drives),
# each named SCENARIO_SEED under OUT: `scripts/victims_training_drives.sh OUT [train|valid|heldout]`.
# A drive already exported (its summary OUT/NAME.json written, last) is kept; one cut short is exported
# again. One export is ~1 min on one core.
set -euo pipefail
out=${1:?usage: scripts/victims_training_drives.sh OUT [train|valid|heldout]}
which=${2:-train}
here=$(cd "$(dirname "$0")/.." && pwd)
sarbot=${SARBOT:-$here/.venv/bin/sarbot}
frames=${FRAMES:-150}
# the cascade's 38 drives, then seeds 101-124 and 74-79 taken in threes (field, rubble, passages), as
# victims_cnn.json's "datasets" record them
train=(field:11 rubble:12 passages:13 field:14 rubble:15 passages:16
       field:31 rubble:32 passages:33 field:34 rubble:35 passages:36 field:41 rubble:42 passages:43
       field:44 rubble:45 passages:46 field:47 rubble:48 field:51 rubble:52 passages:53 field:54
       rubble:55 passages:56 field:57 rubble:58 passages:59 field:61 rubble:62 passages:63
       field:64 rubble:65 passages:66 field:67 rubble:68 passages:69)
kinds=(field rubble passages)
for s in $(seq 101 124) $(seq 74 79); do
  base=$(( s >= 101 ? 101 : 74 ))
  train+=("${kinds[$(( (s - base) % 3 ))]}:$s")
done
valid=(field:71 rubble:72 passages:73)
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
