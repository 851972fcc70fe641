#!/usr/bin/env bash
# ThreadSanitizer on the OpenMP kernels: builds the core and fluid unit tests with clang 14,
# -fsanitize=thread and LLVM's OpenMP runtime (preset `tsan`; libgomp is not TSan-instrumented)
# and runs them with OMP_NUM_THREADS=2. Archer (LLVM's OMPT tool for TSan) tells TSan about
# OpenMP's barriers, reductions and tasks; tools/tsan-suppressions.txt silences libomp's own
# mutex hand-off (explained there). Any data race report fails the run.
# Usage: tools/tsan.sh [ctest arguments...]      e.g. tools/tsan.sh -R fluid.
# Environment: MPSFSI_TSAN_BUILD_DIR (default build/tsan), MPSFSI_TSAN_TESTS (ctest regex of the
# tests to run, default '^(core|fluid)\.').
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MPSFSI_TSAN_BUILD_DIR:-build/tsan}
tests=${MPSFSI_TSAN_TESTS:-'^(core|fluid)\.'}
archer=/usr/lib/llvm-14/lib/libarcher.so
[ -f "$archer" ] || { echo "tsan: $archer not found (apt-get install libomp-14-dev)" >&2; exit 1; }

cmake --preset tsan -B "$build"
cmake --build "$build" --target unit_core unit_fluid -j "${CMAKE_BUILD_PARALLEL_LEVEL:-2}"

export OMP_NUM_THREADS=2
export OMP_TOOL_LIBRARIES=$archer
export ARCHER_OPTIONS="verbose=0"
# exitcode=66 on any report; halt_on_error=0 lets one test list every race it has.
export TSAN_OPTIONS="suppressions=$PWD/tools/tsan-suppressions.txt exitcode=66 halt_on_error=0 second_deadlock_stack=1 history_size=4"
# One test at a time: each test process has two OpenMP threads.
ctest --test-dir "$build" -L unit -R "$tests" --output-on-failure "$@"
