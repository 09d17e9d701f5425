#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (docs/hardening.md): a separate build in build-asan/ (RelWithDebInfo,
# -DRAISC_SANITIZE=address,undefined, every report fatal), then ctest.
# Not part of scripts/test.sh (about 3x slower); run it before a release.
#   scripts/sanitize.sh                 # build and run every test
#   RAISC_FUZZ_CASES=5000 scripts/sanitize.sh -R fuzz   # extra ctest arguments pass through
set -euo pipefail
cd "$(dirname "$0")/.."
RAISC_BUILD_DIR=build scripts/setup.sh >/dev/null  # installs the packages (and builds the release tree)
build="${RAISC_ASAN_BUILD_DIR:-build-asan}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRAISC_SANITIZE=address,undefined >&2
cmake --build "$build" -j"$(nproc)" >&2
# Leaks are reported too; the first report of any kind fails its test.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cd "$build"
ctest --output-on-failure -j"$(nproc)" "$@"
