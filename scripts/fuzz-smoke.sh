#!/usr/bin/env bash
# Fuzz smoke run (CI): build the libFuzzer target over the mission reader with clang and run it
# for SECONDS (default 30) from a seed corpus copied from data/ into a temp dir (the repo is never
# written to). Exits non-zero when the fuzzer finds a crash, a sanitizer report, a leak, a timeout
# or an exception other than mission::InputError; the reproducer is kept under BUILD/fuzz-artifacts.
#   bash scripts/fuzz-smoke.sh [SECONDS]      (UAVPLAN_FUZZ_BUILD_DIR overrides build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build=${UAVPLAN_FUZZ_BUILD_DIR:-build-fuzz}

cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DUAVPLAN_FUZZ=ON -DUAVPLAN_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target fuzz_mission_reader

corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
find data -name '*.json' -type f -exec cp {} "$corpus"/ \;
mkdir -p "$build/fuzz-artifacts"
echo "fuzz-smoke: $(ls "$corpus" | wc -l) seed files, ${seconds} s"
set +e
"$build/fuzz/fuzz_mission_reader" "$corpus" -dict=fuzz/mission.dict -max_total_time="$seconds" \
  -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
  -artifact_prefix="$build/fuzz-artifacts/" 2>&1 | tail -n 25
status=${PIPESTATUS[0]}
set -e
if [ "$status" -ne 0 ]; then
  echo "fuzz-smoke: FAILED (exit $status); reproducer in $build/fuzz-artifacts/" >&2
  exit "$status"
fi
echo "fuzz-smoke: no crash in ${seconds} s"
