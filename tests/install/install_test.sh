#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# demcp finds its scripts and data from wherever it is: installed (`cmake --install` into a new
# prefix, run from another folder) the prefix's own copies, and as a binary of a build folder that is
# not inside the source tree the source tree's. Usage: install_test.sh BUILD_DIR PYTHON
set -euo pipefail
build=$(realpath "$1") python=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/demcp_install.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }
unset DEMCP_DATA_DIR DEMCP_SCRIPTS_DIR DEMCP_PYTHON
plots=0
small=(--set specimen.shape=cylinder --set specimen.gauge_diameter=3e-3 --set specimen.gauge_length=6e-3)
"$python" -c 'import numpy, matplotlib' 2>/dev/null && plots=1

prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
cd "$work"  # neither the source nor the build folder
"$prefix/bin/demcp" run --max-steps 50 --quiet --out run >/dev/null || fail "run from the prefix failed"
[[ -s run/stress_strain.csv ]] || fail "run wrote no stress_strain.csv"
if [[ $plots == 1 && ! -s run/stress_strain.png ]]; then fail "run drew no stress_strain.png"; fi
"$prefix/bin/demcp" fit --material cr --quiet --set elastic.cell_elements=300 --out fit >/dev/null || fail "fit --material cr failed"
[[ -s fit/fit.json ]] || fail "fit wrote no fit.json"

# The prefix's copies are the ones read: a material added there is known, and a plot script
# replaced there is the one that runs (and fails, which the run reports and survives).
sed -n '/^cr,/{s/^cr,/prefixonly,/;p}' "$prefix/share/demcp/data/cubic_elastic_constants.csv" \
  >>"$prefix/share/demcp/data/cubic_elastic_constants.csv"
out=$("$prefix/bin/demcp" fit --material nosuch --out nosuch 2>&1) && fail "fit --material nosuch succeeded"
[[ $out == *prefixonly* ]] || fail "fit did not read the prefix's data: $out"
if [[ $plots == 1 ]]; then
  echo 'raise SystemExit(7)' >"$prefix/share/demcp/scripts/plot_stress_strain.py"
  out=$("$prefix/bin/demcp" run --max-steps 20 "${small[@]}" --out run2 2>&1) || fail "run with a failing plot script failed"
  [[ $out == *"$prefix/share/demcp/scripts/plot_stress_strain.py exited with status 7"* ]] ||
    fail "run did not use the prefix's plot script: $out"
fi

# A build folder anywhere: the binary alone in another folder finds the source tree's data and scripts.
mkdir -p elsewhere/apps
cp "$build/apps/demcp" elsewhere/apps/demcp
out=$(elsewhere/apps/demcp fit --material nosuch --out nosuch2 2>&1) && fail "fit --material nosuch succeeded"
[[ $out == *"allowed: "*cr* ]] || fail "a binary outside the source tree did not find the data: $out"
elsewhere/apps/demcp run --max-steps 20 "${small[@]}" --quiet --out run3 >/dev/null || fail "run from elsewhere failed"
if [[ $plots == 1 && ! -s run3/stress_strain.png ]]; then fail "run from elsewhere drew no stress_strain.png"; fi
echo "install_test: ok"
