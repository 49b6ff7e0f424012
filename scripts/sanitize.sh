#!/usr/bin/env bash
# A second build with AddressSanitizer + UBSan that runs the unit tests again (statistical studies
# labelled `slow` are skipped: they run in the normal build).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DUAVPLAN_SANITIZE=ON -DUAVPLAN_BENCH=OFF \
      -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g"
cmake --build build-asan -j2
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan -j2 -LE slow --output-on-failure
