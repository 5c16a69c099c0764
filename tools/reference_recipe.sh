#!/usr/bin/env bash
# The shipped CaAD checkpoint from nothing (docs/training.md, "The recipe"): expert data on the
# generated training routes, two DAgger rounds, each checkpoint selected by closed-loop DS on the
# held-out training routes. Run from the repository root with caad-sim installed:
#     bash tools/reference_recipe.sh [WORK_DIR] [TRAINING_SEED]
# CONFIG=NAME|FILE.yaml trains another configuration (default caad-small), e.g. the layout-1 control.
# About 80 minutes on 2 cores. Nothing here reads an evaluation route. Interrupted, it is run
# again with the same arguments: a collection or held-out run resumes (one that finished has
# nothing left to do) and a training whose checkpoint exists is skipped.
set -euo pipefail
W=${1:-work}
SEED=${2:-0}
J=${JOBS:-2}
C=${CONFIG:-caad-small}
mkdir -p "$W"
heldout() { python -c "import json,sys; print(' '.join(json.load(open(sys.argv[1]))['provenance']['heldout_routes']))" "$1/config.json"; }
select_on_heldout() {  # closed-loop DS of checkpoint $1 on its held-out training routes
  caad-sim run --routes train --route-ids $(heldout "$1") --policy caad --checkpoint "$1" \
    --out "$W/heldout_$(basename "$1")" --jobs "$J" --quiet --resume
}
caad-sim collect --routes train --out "$W/expert" --jobs "$J" --resume
[ -f "$W/g1/config.json" ] || caad-sim train --data "$W/expert" --config "$C" --seed "$SEED" --out "$W/g1"
select_on_heldout "$W/g1"
caad-sim collect --routes train --student "$W/g1" --max-steps 600 --out "$W/dagger1" --jobs "$J" --resume
[ -f "$W/g2/config.json" ] || caad-sim train --data "$W/expert" "$W/dagger1" --config "$C" --seed "$SEED" \
  --epochs 8 --init "$W/g1" --out "$W/g2"
select_on_heldout "$W/g2"
caad-sim collect --routes train --student "$W/g2" --max-steps 600 --out "$W/dagger2" --jobs "$J" --resume
[ -f "$W/g3/config.json" ] || caad-sim train --data "$W/expert" "$W/dagger1" "$W/dagger2" --config "$C" \
  --seed "$SEED" --epochs 6 --init "$W/g2" --out "$W/g3"
select_on_heldout "$W/g3"
for g in g1 g2 g3; do
  python -c "import json,sys; s=json.load(open(sys.argv[1])); print(sys.argv[2], 'held-out DS', s['driving_score'], 'SR', s['success_rate'])" \
    "$W/heldout_$g/summary.json" "$g"
done
