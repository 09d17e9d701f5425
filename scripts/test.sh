#!/usr/bin/env bash
# Builds raisc (installing missing packages) and runs the whole test suite.
#   scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build="${RAISC_BUILD_DIR:-build}"
cd "$build"
ctest --output-on-failure -j"$(nproc)"
