#!/usr/bin/env bash
# Installs the Debian packages demcp needs, builds it, and runs the default simulation
# (a dog-bone tensile test) into results/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
$sudo_cmd apt-get update -o DPkg::Lock::Timeout=600
DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -o DPkg::Lock::Timeout=600 --no-install-recommends \
  build-essential cmake libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev \
  libgtest-dev libbenchmark-dev python3-matplotlib python3-numpy
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target demcp
build/apps/demcp run examples/default.yaml
