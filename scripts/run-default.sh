#!/usr/bin/env bash
# README command (1): install what the project needs, build `uavplan`, and run the main job on the
# embedded default mission (data/default.json): validation summary, the full two-level plan, its
# independent verification and its images, all under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target uavplan
mkdir -p out
build/app/uavplan validate data/default.json | tee out/validate.txt
build/app/uavplan plan data/default.json -o out/plan.json --images out/images
build/app/uavplan verify data/default.json out/plan.json | tee out/verify.txt
# The map changes at T = 600 s (an aerial station moves, a zone appears): re-plan from the UAV's
# state then, and check the new part on the changed map, the flown part on the original one.
build/app/uavplan replan data/default.json out/plan.json data/default-update.json --at-time 600 \
  -o out/replanned.json --images out/images-replanned --quiet
{ build/app/uavplan verify data/default.json out/replanned.json --update data/default-update.json \
    --from-time 600 && build/app/uavplan verify data/default.json out/replanned.json --until-time 600; } \
  | tee out/verify-replanned.txt
build/app/uavplan plan data/default.json --coarse-only --coarse paper -o out/plan-coarse-paper.json \
  --images out/images-coarse-paper --quiet || echo "run-default: the paper learner's coarse route is infeasible (see README)"
echo "run-default: outputs in out/:"
find out -type f | sort
