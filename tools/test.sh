#!/usr/bin/env bash
# Install dependencies (idempotent), build the release preset and run the whole test suite.
# Usage: tools/test.sh [ctest arguments...]   e.g. tools/test.sh -L unit
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake --preset release
cmake --build --preset release
ctest --preset release "$@"
