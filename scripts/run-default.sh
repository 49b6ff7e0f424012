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
build/app/uavplan plan data/default.json --coarse-only --coarse paper -o out/plan-coarse-paper.json \
  --images out/images-coarse-paper --quiet || echo "run-default: the paper learner's coarse route is infeasible (see README)"
echo "run-default: outputs in out/:"
find out -type f | sort
