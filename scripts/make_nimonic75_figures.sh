#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates the Nimonic 75 figures of the README ("Calibrating to a curve") from our own runs of
# examples/paper/nimonic75.yaml, against data/nimonic75_600C_estimate.csv (an ESTIMATE of the 600 C
# curve, not measured data; the plots say so):
#   nimonic75_calibration.png  to 10 % strain at the shipped rate, twice it and half it (the
#                              quasi-static check: the curves must agree)
#   nimonic75_fracture.png     at twice the shipped rate, on to fracture
#
#   scripts/make_nimonic75_figures.sh [RESULTS_DIR [IMAGES_DIR]]
#
# RESULTS_DIR (default results/nimonic75) gets one run folder per curve; a folder that already holds
# a summary.json is reused, so a second call only re-plots. IMAGES_DIR defaults to docs/images.
# DEMCP (default build/apps/demcp) chooses the binary. About 30 minutes on one core (measured: the
# specimen is small enough to run serially).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/python.sh"
results="${1:-results/nimonic75}"
images="${2:-$root/docs/images}"
demcp="${DEMCP:-$root/build/apps/demcp}"
mkdir -p "$results" "$images"

run() {  # run NAME [--set ...]: examples/paper/nimonic75.yaml into RESULTS_DIR/NAME
  local dir="$results/$1"
  shift
  if [[ -f "$dir/summary.json" ]]; then
    echo "make_nimonic75_figures: $dir done already, reused"
    return
  fi
  rm -rf "$dir"
  echo "make_nimonic75_figures: running $(basename "$dir")"
  "$demcp" run "$root/examples/paper/nimonic75.yaml" --out "$dir" --quiet --set output.vtk=false \
    --set output.plot=false "$@"
}

run shipped_rate --set loading.max_strain=0.102
run twice_the_rate --set loading.max_strain=0.102 --set loading.velocity=0.125
run half_the_rate --set loading.max_strain=0.102 --set loading.velocity=0.03125
run to_fracture --set loading.velocity=0.125

plot=("$python" "$root/scripts/plot_stress_strain.py" --reference "$root/data/nimonic75_600C_estimate.csv"
      --reference-label "Nimonic 75, 600 C")
"${plot[@]}" "$results/twice_the_rate" "$results/shipped_rate" "$results/half_the_rate" \
  --label "0.125 m/s" --label "0.0625 m/s (shipped)" --label "0.03125 m/s" --no-grip --xmax 0.105 \
  -o "$images/nimonic75_calibration.png"
"${plot[@]}" "$results/to_fracture" --label "0.125 m/s, to fracture" -o "$images/nimonic75_fracture.png"
echo "make_nimonic75_figures: wrote $images/nimonic75_calibration.png and $images/nimonic75_fracture.png"
