#!/usr/bin/env bash
# Installs what raisc needs from Debian's packages (only what is missing),
# then configures and builds it in build/ (Release). Safe to run again.
#
#   scripts/setup.sh            # install missing packages, configure, build
#   RAISC_BUILD_DIR=dir scripts/setup.sh
#   RAISC_EXTRA_PACKAGES="a b" scripts/setup.sh   # and these too (fuzz.sh, sanitize.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make git pkg-config libeigen3-dev libnlopt-cxx-dev libceres-dev
          catch2 libyaml-cpp-dev libcli11-dev libboost-math-dev libboost-random-dev nlohmann-json3-dev libpagmo-dev python3 python3-matplotlib
          python3-scipy python3-pywt libopenmpi-dev openmpi-bin clang
          pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas  # the Python package (docs/python.md)
          chromium chromium-driver python3-selenium)                             # the report tested in a browser (docs/report.md)
read -r -a extra <<< "${RAISC_EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "raisc setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

build="${RAISC_BUILD_DIR:-build}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >&2
cmake --build "$build" -j"$(nproc)" >&2
