#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates the paper's figures from our own runs (README "Paper figures"):
#   Fig. 6a  Cases 1-3 stress-strain curves            (examples/paper/case1..3.yaml)
#   Fig. 7   the three hardening schemes with the Nimonic 75 600 C curve, an ESTIMATE
#            (examples/paper/hardening_*.yaml)
#   Fig. 6b/6c  D2min and shear-strain cross sections of Case 1 and Case 3 (their last VTU frame)
#
#   scripts/make_paper_figures.sh [RESULTS_DIR [IMAGES_DIR]]
#
# RESULTS_DIR (default results/paper) gets one run folder per config; a folder that already holds a
# summary.json is reused, so a second call only re-plots. IMAGES_DIR defaults to docs/images.
# DEMCP (default build/apps/demcp) and THREADS (default: all cores) choose the binary and threads.
# The configs run as they are (no --set shortening): about 3 min in all on one thread of the 2-core
# machine (measured; README "Paper figures"). Only Cases 1 and 3 write
# VTU frames (every 1000 steps); the others need only their curves.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/python.sh"
results="${1:-results/paper}"
images="${2:-$root/docs/images}"
demcp="${DEMCP:-$root/build/apps/demcp}"
threads=()
[[ -n "${THREADS:-}" ]] && threads=(--threads "$THREADS")
mkdir -p "$results" "$images"

run() {  # run NAME [--set ...]: examples/paper/NAME.yaml into RESULTS_DIR/NAME
  local name="$1"
  shift
  local dir="$results/$name"
  if [[ -f "$dir/summary.json" ]]; then
    echo "make_paper_figures: $dir done already, reused"
    return
  fi
  rm -rf "$dir"
  echo "make_paper_figures: running $name"
  "$demcp" run "$root/examples/paper/$name.yaml" --out "$dir" --quiet "${threads[@]}" "$@"
}

run case1 --set output.vtk_every=1000
run case2 --set output.vtk=false
run case3 --set output.vtk_every=1000
for scheme in self neighbour exponential; do
  run "hardening_$scheme" --set output.vtk=false
done

"$python" "$root/scripts/plot_paper_figures.py" "$results" --out "$images"
