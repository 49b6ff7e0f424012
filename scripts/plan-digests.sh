#!/usr/bin/env bash
# Digests of everything uavplan writes, for checking that a change keeps outputs byte-identical:
# plans of every data/ mission under each method (full and coarse-only), the re-plan of the
# default mission, the studies' missions (the 100 random missions of planner_random_test with the
# study's methods, the small fixture), validate/verify text, rendered PNGs and a small sweep.
#   bash scripts/plan-digests.sh [BUILD_DIR] > digests.txt     (default BUILD_DIR: build)
# Compare two runs with diff; a line is "LABEL EXIT SHA256/16" (EXIT: the command's exit status).
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
uav="$build/app/uavplan"
cmake --build "$build" -j2 --target uavplan write_random_missions >/dev/null || exit 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/tests/planner/write_random_missions" "$work/missions" || exit 2

digest() { sha256sum "$1" 2>/dev/null | cut -c1-16 || echo missing; }
# plan LABEL MISSION [FLAGS...]: plan, verify, print digests of plan and verdict
plan() {
  local label=$1 mission=$2; shift 2
  local out="$work/$label.json"
  "$uav" plan "$mission" -o "$out" --quiet --threads 2 "$@" >/dev/null 2>&1
  echo "plan:$label $? $(digest "$out")"
  "$uav" verify "$mission" "$out" >"$work/$label.verify" 2>&1
  echo "verify:$label $? $(digest "$work/$label.verify")"
}
images() {  # images LABEL MISSION: render the plan of LABEL, one line per PNG
  local label=$1 mission=$2
  "$uav" render "$mission" "$work/$label.json" -o "$work/img-$label" >/dev/null 2>&1
  echo "render:$label $?"
  for f in "$work/img-$label"/*; do echo "image:$label/$(basename "$f") 0 $(digest "$f")"; done
}

for m in data/*.json data/fixtures/*.json; do
  case "$m" in *-update.json) continue ;; esac
  name=$(basename "$m" .json)
  "$uav" validate "$m" >"$work/$name.validate" 2>&1
  echo "validate:$name $? $(digest "$work/$name.validate")"
  plan "$name" "$m"
  if [ "$name" = fleet ]; then  # minutes a plan: the fleet's default method and its coarse level
    plan "$name-co" "$m" --coarse-only
    continue
  fi
  plan "$name-exact" "$m" --coarse exact
  plan "$name-finexact" "$m" --fine exact
  plan "$name-seed2" "$m" --seed 2
  plan "$name-co-energy" "$m" --coarse-only --coarse energy
  plan "$name-co-exact" "$m" --coarse-only --coarse exact
  plan "$name-co-paper" "$m" --coarse-only --coarse paper
done
images default data/default.json
images default-co-paper data/default.json
images coarse-only-co-energy data/fixtures/coarse-only.json

"$uav" replan data/default.json "$work/default.json" data/default-update.json --at-time 600 \
  -o "$work/replan.json" --quiet >/dev/null 2>&1
echo "replan:default 600 $? $(digest "$work/replan.json")"
"$uav" replan data/default.json "$work/default.json" data/default-update.json --at-time 600 \
  --cold -o "$work/replan-cold.json" --quiet >/dev/null 2>&1
echo "replan:default-cold 600 $? $(digest "$work/replan-cold.json")"

"$uav" sweep data/fig4.json --ps 0:4 --trials 6 -o "$work/sweep" --quiet >/dev/null 2>&1
echo "sweep:fig4 $? $(digest "$work/sweep/sweep.csv") $(digest "$work/sweep/sweep.png")"

plan small "$work/missions/small.json"
for seed in $(seq 1 100); do
  coarse=energy; fine=q
  [ $((seed % 3)) -eq 0 ] && coarse=exact
  [ $((seed % 2)) -eq 0 ] && fine=exact
  plan "random-$seed" "$work/missions/random-$seed.json" --coarse $coarse --fine $fine
done
