#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Fits every material of data/cubic_elastic_constants.csv on the default probe cell and prints target
# vs achieved, relative errors and, for the unreachable ones, the reason.
#   pair:     `demcp fit --model pair`, all 39 materials (about 2 minutes on one core); runs the
#             test Anisotropy.FitAllMaterials of tests/physics/test_anisotropy.cpp.
#   manybody: `demcp fit --model manybody`, every metal (about 10-20 s each on one core), with the stability
#             check's lambda_min/lambda_max; runs ManyBodyFit.EveryMetalOfTheTableWithinTwoPercent
#             of tests/physics/test_manybody_fit.cpp.
# Usage: scripts/fit_all_materials.sh [pair|manybody] [BUILD_DIR]   (default: pair, build)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
model="${1:-pair}"
build="${2:-$root/build}"
case "$model" in
  pair) target=test_anisotropy; filter='Anisotropy.FitAllMaterials' ;;
  manybody) target=test_manybody_fit; filter='ManyBodyFit.EveryMetalOfTheTableWithinTwoPercent' ;;
  *) echo "fit_all_materials.sh: model must be pair or manybody, not '$model'" >&2; exit 2 ;;
esac
bin="$build/tests/$target"
if [ ! -x "$bin" ]; then
  echo "fit_all_materials.sh: $bin not found; build it with: cmake --build $build --target $target" >&2
  exit 2
fi
DEMCP_DATA_DIR="$root/data" OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" \
  "$bin" --gtest_filter="$filter"
