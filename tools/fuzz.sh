#!/usr/bin/env bash
# Build the libFuzzer target on the scene parser/validator (preset `fuzz`: clang 14,
# -fsanitize=fuzzer,address,undefined) and run it for a bounded time. Any crash, hang (> 10 s on
# one input), sanitizer report, exception other than SceneError or broken round trip of the
# resolved TOML fails the run; the input that caused it is left in BUILD_DIR/artifacts/.
# Usage: tools/fuzz.sh [seconds]      (default 60)
# Environment: MPSFSI_FUZZ_BUILD_DIR (default build/fuzz), MPSFSI_FUZZ_JOBS (parallel fuzzing
# processes, default 1).
# Replay one input: BUILD_DIR/tests/fuzz/fuzz_scene_parser FILE
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${MPSFSI_FUZZ_BUILD_DIR:-build/fuzz}
jobs=${MPSFSI_FUZZ_JOBS:-1}

cmake --preset fuzz -B "$build"
cmake --build "$build" --target fuzz_scene_parser -j "${CMAKE_BUILD_PARALLEL_LEVEL:-2}"

# New inputs the fuzzer finds go to a scratch corpus in the build tree; tests/fuzz/corpus is only read.
mkdir -p "$build/corpus" "$build/artifacts"
args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384
      -dict=tests/fuzz/scene.dict -artifact_prefix="$build/artifacts/" -print_final_stats=1)
if [ "$jobs" -gt 1 ]; then args+=(-jobs="$jobs" -workers="$jobs"); fi
echo "fuzz: running fuzz_scene_parser for ${seconds} s"
"$build/tests/fuzz/fuzz_scene_parser" "${args[@]}" "$build/corpus" tests/fuzz/corpus
