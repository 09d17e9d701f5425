#!/usr/bin/env bash
# The whole toolkit built with clang (Debian's default clang and its OpenMP
# runtime, libomp) in a build of its own, then the whole test suite
# (docs/hardening.md, "clang"). The release build and the README's commands
# use GCC; this keeps the code portable, and a second compiler finds what one
# hides (a struct's padding copied into message bytes, 2026-12-18).
# Not part of scripts/test.sh (a second full build); run it before a release.
#   scripts/clang_test.sh                  # build build-clang/ and run every test
#   scripts/clang_test.sh -R tuning_test   # extra ctest arguments pass through
set -euo pipefail
cd "$(dirname "$0")/.."
# Installs the packages (clang among them; libomp-dev is the default clang's
# OpenMP) and builds the release tree.
RAISC_EXTRA_PACKAGES="libomp-dev" RAISC_BUILD_DIR=build scripts/setup.sh >/dev/null
build="${RAISC_CLANG_BUILD_DIR:-build-clang}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ >&2
cmake --build "$build" -j"$(nproc)" >&2
cd "$build"
ctest --output-on-failure -j"$(nproc)" "$@"
