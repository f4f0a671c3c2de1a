#!/usr/bin/env bash
# The scaling table of docs/performance.md: `demcp bench` at 1e4, 1e5 and 1e6 elements on 1 and 2
# threads, REPS runs each (one at 1e6, whose set-up takes minutes), and the median of each.
# Usage: bench/scaling.sh [BUILD_DIR] [REPS]   (run it on an otherwise idle machine)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/python.sh
demcp="${1:-build}/apps/demcp"
reps="${2:-3}"
out=$(mktemp)
for n in 10000 100000 1000000; do
  steps=200; r=$reps
  if [ "$n" -ge 1000000 ]; then steps=50; r=1; fi
  for t in 1 2; do
    for k in $(seq "$r"); do
      "$demcp" bench --elements "$n" --steps "$steps" --threads "$t" --json | tail -1 >> "$out"
    done
  done
done
"$python" - "$out" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
print("| elements | bonds | set-up (s) | 1 thread (M ps/s) | 2 threads (M ps/s) | speed-up | bytes/element |")
print("|---|---|---|---|---|---|---|")
for n in sorted({r["elements"] for r in rows}):
    one = [r for r in rows if r["elements"] == n and r["threads"] == 1]
    two = [r for r in rows if r["elements"] == n and r["threads"] == 2]
    m1 = statistics.median(r["particle_steps_per_s"] for r in one) / 1e6
    m2 = statistics.median(r["particle_steps_per_s"] for r in two) / 1e6
    setup = statistics.median(r["setup_s"] for r in one + two)
    print(f"| {n} | {one[0]['bonds']} | {setup:.1f} | {m1:.2f} ({len(one)} runs) | {m2:.2f} ({len(two)} runs) "
          f"| {m2 / m1:.2f} | {one[0]['bytes_per_element']:.0f} |")
PY
rm -f "$out"
