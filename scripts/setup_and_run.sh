#!/usr/bin/env bash
# Installs the Debian packages demcp needs, builds it, and runs the default simulation
# (a dog-bone tensile test) into results/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target demcp
build/apps/demcp run examples/default.yaml
