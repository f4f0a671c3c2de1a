#!/usr/bin/env bash
# Installs the Debian packages demcp builds, tests, fuzzes and plots with (used by setup_and_run.sh,
# test.sh and CI). Does nothing when they are all installed already.
set -euo pipefail
packages=(
  build-essential cmake libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libbenchmark-dev python3-matplotlib python3-numpy python3-scipy
  # The Python module (python/) and its tests.
  pybind11-dev python3-pybind11 python3-dev python3-pytest
  # clang, its sanitizer runtimes and LLVM's OpenMP with the Archer tool: the ThreadSanitizer build
  # (scripts/test_sanitizers.sh) and the libFuzzer targets (scripts/run_fuzzers.sh).
  clang libclang-rt-dev libomp-dev
)
if dpkg -s "${packages[@]}" > /dev/null 2>&1; then exit 0; fi
sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -o DPkg::Lock::Timeout=600
$sudo_cmd apt-get install -y -o DPkg::Lock::Timeout=600 --no-install-recommends "${packages[@]}"
