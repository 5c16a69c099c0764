#!/usr/bin/env bash
# The shipped CaAD checkpoint from nothing (docs/training.md, "The recipe"): expert data on the
# generated training routes, two DAgger rounds, each checkpoint selected by closed-loop DS on the
# held-out training routes. Run from the repository root with caad-sim installed:
#     bash tools/reference_recipe.sh [WORK_DIR] [TRAINING_SEED]
# CONFIG=NAME|FILE.yaml trains another configuration (default layout-1, the shipped model; caad-small
# is the Observation v2 model);
# ROUNDS=N runs N DAgger rounds (default 2).
# About 80 minutes on 2 cores. Nothing here reads an evaluation route. Interrupted, it is run
# again with the same arguments: a collection or held-out run resumes (one that finished has
# nothing left to do) and a training whose checkpoint exists is skipped.
set -euo pipefail
W=${1:-work}
SEED=${2:-0}
J=${JOBS:-2}
C=${CONFIG:-layout-1}
R=${ROUNDS:-2}  # DAgger rounds after the expert's data: R + 1 checkpoints, g1 ... g<R+1>
EPOCHS=(12 8 6)  # epochs of g1, g2, g3; later rounds train the last of them
mkdir -p "$W"
heldout() { python -c "import json,sys; print(' '.join(json.load(open(sys.argv[1]))['provenance']['heldout_routes']))" "$1/config.json"; }
select_on_heldout() {  # closed-loop DS of checkpoint $1 on its held-out training routes
  caad-sim run --routes train --route-ids $(heldout "$1") --policy caad --checkpoint "$1" \
    --out "$W/heldout_$(basename "$1")" --jobs "$J" --quiet --resume
}
caad-sim collect --routes train --out "$W/expert" --jobs "$J" --resume
data=("$W/expert")
for ((k = 1; k <= R + 1; k++)); do  # round k trains g<k> on the expert's data and the k-1 DAgger rounds before it
  g="$W/g$k"
  e=${EPOCHS[$((k - 1 < ${#EPOCHS[@]} ? k - 1 : ${#EPOCHS[@]} - 1))]}
  init=()
  [ "$k" = 1 ] || init=(--init "$W/g$((k - 1))")
  [ -f "$g/config.json" ] || caad-sim train --data "${data[@]}" --config "$C" --seed "$SEED" --epochs "$e" \
    "${init[@]}" --out "$g"
  select_on_heldout "$g"
  if [ "$k" -le "$R" ]; then  # the student drives, the expert labels
    caad-sim collect --routes train --student "$g" --max-steps 600 --out "$W/dagger$k" --jobs "$J" --resume
    data+=("$W/dagger$k")
  fi
done
for ((k = 1; k <= R + 1; k++)); do
  python -c "import json,sys; s=json.load(open(sys.argv[1])); print(sys.argv[2], 'held-out DS', s['driving_score'], 'SR', s['success_rate'])" \
    "$W/heldout_g$k/summary.json" "g$k"
done
echo "keep the round with the best held-out DS, then: caad-sim export $W/g<k> (its plan.onnx runs about twice as fast)"
