#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Time to solution (docs/performance.md): examples/performance/dogbone_50k_exponential.yaml pulled to
# 10 % strain on all cores and timed, then again at half the loading rate (the quasi-static check of
# docs/model.md §6: the curve must not change). Prints each run's wall time and the difference of the two
# curves' mean stress over 0.75-1.25 times 1, 2, 5 and 10 % extensometer strain (calibrate_curve.py's
# rate check).
# Usage: bench/time_to_solution.sh [OUT_DIR [--set KEY=VALUE ...]]   (DEMCP=path/to/demcp to choose the binary)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/python.sh
out=${1:-results/time_to_solution}
shift || true
demcp=${DEMCP:-build/apps/demcp}
config=examples/performance/dogbone_50k_exponential.yaml

start=$SECONDS
"$demcp" run "$config" --quiet --out "$out/rate_1" "$@"
echo "rate_1: $((SECONDS - start)) s from the command to its results, set-up included"
velocity=$(sed -n 's/^ *velocity: *//p' "$out/rate_1/config.yaml" | head -n 1)
half=$("$python" -c "print($velocity / 2)")
start=$SECONDS
"$demcp" run "$config" --quiet --out "$out/rate_half" --set loading.velocity="$half" "$@"
echo "rate_half: $((SECONDS - start)) s from the command to its results, set-up included"

"$python" - "$out" <<'PY'
import json, os, sys
sys.path.insert(0, "scripts")
from calibrate_curve import read_curve, mean_stress_near, REPORT_STRAINS
out = sys.argv[1]
curves = {name: read_curve(os.path.join(out, name)) for name in ("rate_1", "rate_half")}
for name, (strain, stress, summary, _) in curves.items():
    print(f"{name}: {summary['n_elements']} elements, {summary['steps']} steps, wall {summary['wall_s']:.0f} s (loop {summary['loop_wall_s']:.0f} s), "
          f"{summary['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s, final strain {summary['final_strain']:.4f}, fractured {summary['fractured']}")
(s1, f1, _, _), (s2, f2, _, _) = curves["rate_1"], curves["rate_half"]
for eps in REPORT_STRAINS:
    a, b = mean_stress_near(s1, f1, eps), mean_stress_near(s2, f2, eps)
    if a is None or b is None:
        print(f"strain {eps:.0%}: not reached by both runs")
    else:
        print(f"mean stress around {eps:.0%} strain: {a / 1e6:.1f} MPa, at half the rate {b / 1e6:.1f} MPa ({(b - a) / a:+.2%})")
PY
