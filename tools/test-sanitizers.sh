#!/usr/bin/env bash
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (preset `asan`, gcc): builds
# the library, the binary and the unit-test executables (benchmarks are off in that preset) and
# runs every test labelled `unit`. Any ASan/UBSan report (UBSan does not recover) or leak fails
# the test it happens in. Run by .ci/run after tools/test.sh and tools/fuzz.sh.
# The preset compiles at -O1 -g1 (line tables for the reports) with precompiled Eigen, GoogleTest
# and standard headers (MPSFSI_PRECOMPILED_HEADERS) to keep a cold build short; ccache does not
# cache those compilations (they fall back to the compiler).
# Usage: tools/test-sanitizers.sh [ctest arguments...]
# Environment: MPSFSI_ASAN_BUILD_DIR (default build/asan, the preset's own directory).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MPSFSI_ASAN_BUILD_DIR:-build/asan}

cmake --preset asan -B "$build"
cmake --build "$build" -j "${CMAKE_BUILD_PARALLEL_LEVEL:-2}"
# The same environment as the asan test preset. Open MPI / hypre start-up allocations are excluded
# from leak checking in src/fluid/ppe_amg_preconditioner.cpp, not here.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" -L unit --output-on-failure -j "${MPSFSI_CTEST_JOBS:-2}" "$@"
