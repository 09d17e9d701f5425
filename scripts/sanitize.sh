#!/usr/bin/env bash
# The whole test suite under the sanitizers (docs/hardening.md), in a build of
# its own (RelWithDebInfo, every report fatal), then ctest.
#   default: AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/
#   RAISC_SANITIZER=thread: ThreadSanitizer in build-tsan/, OpenMP from
#     LLVM's libomp with its Archer tool (GCC's libgomp is not instrumented,
#     so its barriers would read as races), without MPI (the MPI tests say
#     they are skipped)
# Not part of scripts/test.sh (3-10x slower); run it before a release.
#   scripts/sanitize.sh                 # build and run every test
#   RAISC_SANITIZER=thread scripts/sanitize.sh
#   RAISC_FUZZ_CASES=5000 scripts/sanitize.sh -R fuzz   # extra ctest arguments pass through
set -euo pipefail
cd "$(dirname "$0")/.."
sanitizer="${RAISC_SANITIZER:-address}"
case "$sanitizer" in
  address | thread) ;;
  *) echo "scripts/sanitize.sh: RAISC_SANITIZER=$sanitizer: must be address (the default: ASan + UBSan) or thread" >&2; exit 2 ;;
esac
# The thread mode needs LLVM's OpenMP runtime and Archer: libomp-dev, the
# default clang's (setup.sh installs that clang).
extra=""; [ "$sanitizer" = thread ] && extra="libomp-dev"
# Installs the packages (and builds the release tree).
RAISC_EXTRA_PACKAGES="$extra" RAISC_BUILD_DIR=build scripts/setup.sh >/dev/null
if [ "$sanitizer" = thread ]; then
  llvm_lib=/usr/lib/llvm-$(clang -dumpversion | cut -d. -f1)/lib
  build="${RAISC_TSAN_BUILD_DIR:-build-tsan}"
  # GCC's OpenMP calls resolved by LLVM's libomp (it implements libgomp's
  # entry points), whose OMPT events Archer turns into TSan's happens-before.
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRAISC_SANITIZE=thread -DRAISC_WITH_MPI=OFF \
    -DOpenMP_gomp_LIBRARY="$llvm_lib/libomp.so.5" >&2
  cmake --build "$build" -j"$(nproc)" >&2
  export OMP_TOOL_LIBRARIES="$llvm_lib/libarcher.so"
  # The first report fails its test; the uninstrumented libraries (libomp's
  # own internals among them) are not reported on.
  export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1 ignore_noninstrumented_modules=1}"
else
  build="${RAISC_ASAN_BUILD_DIR:-build-asan}"
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRAISC_SANITIZE=address,undefined >&2
  cmake --build "$build" -j"$(nproc)" >&2
  # Leaks are reported too; the first report of any kind fails its test.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
fi
cd "$build"
ctest --output-on-failure -j"$(nproc)" "$@"
