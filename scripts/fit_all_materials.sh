#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Fits the pair model (`demcp fit --model pair`) to every material of data/cubic_elastic_constants.csv
# on the default probe cell and prints target vs achieved, relative errors and, for the unreachable
# ones, the reason (about 20-30 minutes on one core). It runs the disabled test
# Anisotropy.DISABLED_FitAllMaterials of tests/physics/test_anisotropy.cpp.
# Usage: scripts/fit_all_materials.sh [BUILD_DIR]   (default: build; build the test_anisotropy target first)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
bin="$build/tests/test_anisotropy"
if [ ! -x "$bin" ]; then
  echo "fit_all_materials.sh: $bin not found; build it with: cmake --build $build --target test_anisotropy" >&2
  exit 2
fi
DEMCP_DATA_DIR="$root/data" OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" \
  "$bin" --gtest_also_run_disabled_tests --gtest_filter='Anisotropy.DISABLED_FitAllMaterials'
