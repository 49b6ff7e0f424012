#!/usr/bin/env bash
# Fuzz smoke run (CI): build the five libFuzzer targets (fuzz/) with clang and run each for
# SECONDS (default 30; CI's `fuzz-smoke.sh 30` takes about 2 min plus the build) from its seed
# corpus and dictionary:
#   fuzz_mission_reader  data/**/*.json + fuzz/corpus/mission/   fuzz/mission.dict
#   fuzz_station_file    fuzz/corpus/station_file/                fuzz/station.dict
#   fuzz_plan_reader     fuzz/corpus/plan/                        fuzz/plan.dict
#   fuzz_update_reader   fuzz/corpus/update/                      fuzz/update.dict
#   fuzz_replan_state    fuzz/corpus/replan_state/                (binary: no dictionary)
# The corpora are copied into a temp dir (libFuzzer adds its finds there; the repo is never
# written to). Every fuzzer runs even when an earlier one fails; the script exits non-zero when
# any found a crash, a sanitizer report, a leak, a timeout or an exception other than its reader's
# input-error type. Reproducers and logs are kept under BUILD/fuzz-artifacts (NAME-crash-..., NAME.log).
#   bash scripts/fuzz-smoke.sh [SECONDS [NAME...]]   (NAME: e.g. replan_state, to run only those;
#                                                    UAVPLAN_FUZZ_BUILD_DIR overrides build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build=${UAVPLAN_FUZZ_BUILD_DIR:-build-fuzz}
fuzzers=(mission_reader station_file plan_reader update_reader replan_state)
if [ "$#" -gt 1 ]; then
  shift
  fuzzers=("$@")
fi

cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DUAVPLAN_FUZZ=ON -DUAVPLAN_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target "${fuzzers[@]/#/fuzz_}"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
failed=()
for name in "${fuzzers[@]}"; do
  corpus="$work/$name"
  mkdir -p "$corpus"
  case $name in
    mission_reader)
      find data -name '*.json' -type f -exec cp {} "$corpus"/ \;
      cp fuzz/corpus/mission/* "$corpus"/
      dict=fuzz/mission.dict ;;
    station_file) cp fuzz/corpus/station_file/* "$corpus"/; dict=fuzz/station.dict ;;
    plan_reader) cp fuzz/corpus/plan/* "$corpus"/; dict=fuzz/plan.dict ;;
    update_reader) cp fuzz/corpus/update/* "$corpus"/; dict=fuzz/update.dict ;;
    replan_state) cp fuzz/corpus/replan_state/* "$corpus"/; dict= ;;
    *) echo "fuzz-smoke: no fuzzer fuzz_$name" >&2; exit 2 ;;
  esac
  # A complete state is larger than a JSON seed (the corpus's tiny.state: 32 KB).
  max_len=8192
  [ "$name" = replan_state ] && max_len=65536
  echo "fuzz-smoke: fuzz_$name: $(ls "$corpus" | wc -l) seed files, ${seconds} s"
  set +e
  "$build/fuzz/fuzz_$name" "$corpus" ${dict:+-dict="$dict"} -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 \
    -artifact_prefix="$artifacts/$name-" >"$artifacts/$name.log" 2>&1
  status=$?
  set -e
  if [ "$status" -ne 0 ]; then
    tail -n 40 "$artifacts/$name.log"
    echo "fuzz-smoke: fuzz_$name FAILED (exit $status); reproducer in $artifacts/" >&2
    failed+=("$name")
  else
    grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added)' \
      "$artifacts/$name.log" | tr '\n' ' '
    echo
  fi
done
if [ "${#failed[@]}" -ne 0 ]; then
  echo "fuzz-smoke: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz-smoke: no crash in ${#fuzzers[@]} × ${seconds} s"
