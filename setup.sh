#!/usr/bin/env bash
# setup.sh — set up a fresh Debian 12 machine, build viper, and run it or its tests.
#
#   ./setup.sh run [viper arguments]   install packages, build `viper` alone (release: no tests,
#                                      no benchmarks), run it (default: `run`, the embedded scene)
#   ./setup.sh test                    install packages, build with -Werror (ci preset) and
#                                      with ASan+UBSan (asan preset), run every test in both,
#                                      then fuzz each reader of outside input for half a minute
#                                      (fuzz preset: clang + libFuzzer, fails on a finding)
#   ./setup.sh deps                    only install the Debian packages (as root)
#   ./setup.sh build [preset]          only configure and build (default preset: release)
#
# Idempotent: packages already present are not reinstalled, builds are incremental.
set -euo pipefail
cd "$(dirname "$0")"

# Debian packages the build and the viper command need (docs/building.md).
PACKAGES=(
  cmake ninja-build g++ git pkg-config
  pocl-opencl-icd ocl-icd-opencl-dev opencl-clhpp-headers opencl-c-headers clinfo
  libgtest-dev libgmock-dev libbenchmark-dev
  libglm-dev libglfw3-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
  libglew-dev libstb-dev libgl-dev libgl1-mesa-dri xvfb xauth
  libpocketsphinx-dev pocketsphinx-en-us
)
# ... and only the test command: the pyopencl worked example (docs/kernels.md), the fuzzers, and
# the voice that speaks the speech test's commands (docs/speech.md).
TEST_PACKAGES=(python3-pyopencl clang libclang-rt-14-dev espeak-ng sox)

# install_deps PACKAGE...: apt-get install those not installed yet.
install_deps() {
  local missing=()
  for package in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "setup.sh: installing ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup.sh: run as root to install packages" >&2; exit 1; }
    sudo="sudo"
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
}

# build PRESET [TARGET...]: configure and build the preset (only TARGETs, if given).
build() {
  local preset="$1"
  shift
  local targets=()
  if [ $# -gt 0 ]; then targets=(--target "$@"); fi
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" --parallel "$(nproc)" "${targets[@]}"
}

# Kernels compiled by PoCL are cached here instead of the shared ~/.cache/pocl.
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}"
mkdir -p "$POCL_CACHE_DIR"

command="${1:-run}"
shift || true
case "$command" in
  deps)
    install_deps "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"
    ;;
  build)
    install_deps "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"
    build "${1:-release}"
    ;;
  run)
    install_deps "${PACKAGES[@]}"
    build release viper  # the tests and benchmarks are the test command's to build
    if [ $# -eq 0 ]; then set -- run; fi
    exec build/release/bin/viper "$@"
    ;;
  test)
    install_deps "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"
    build ci
    ctest --preset ci
    build asan
    ctest --preset asan
    build fuzz
    ctest --preset fuzz --verbose  # each fuzzer prints its libFuzzer statistics
    ;;
  *)
    echo "usage: $0 run [viper args] | test | deps | build [preset]" >&2
    exit 2
    ;;
esac
