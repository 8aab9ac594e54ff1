#!/usr/bin/env bash
# The two commands of the README:
#   ./dev.sh demo   install what is missing, build, run `rotorbeam demo`
#   ./dev.sh test   install what is missing, build, run every test (CTest)
set -euo pipefail
cd "$(dirname "$0")"
BUILD=${BUILD:-build}
JOBS=${JOBS:-$(nproc)}

packages=(build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev
          libcli11-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libspectra-dev
          python3 python3-matplotlib python3-numpy python3-dev pybind11-dev python3-pytest)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "installing: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

build() {
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-}
  cmake --build "$BUILD" -j "$JOBS"
}

case "${1:-}" in
  demo) install_missing; build; "$BUILD/rotorbeam" demo --out "$BUILD/demo" ;;
  test) install_missing; build; ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS" ;;
  build) install_missing; build ;;
  *) echo "usage: ./dev.sh demo|test|build" >&2; exit 2 ;;
esac
