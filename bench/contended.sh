#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Threads on a shared machine (docs/performance.md): `demcp bench` on 1 thread, 2 threads and the
# default thread count, alone and beside a competing single-threaded process, REPS runs of each,
# interleaved (every configuration once per round, so drifting load hits all alike), medians; the
# 1-minute load average is printed, since "no competitor" only means none started here.
# The competitor is a second `demcp bench --threads 1` on a larger problem (20 000 elements): another
# run of the same kind, as in a parameter study or `ctest -j`. It is started before and stopped after
# each contended round, by its process id.
# Several DEMCP binaries (e.g. before and after a change) are interleaved in the same rounds; the
# competitor is always the first one. The environment's OMP_* and GOMP_* settings are cleared, so each
# binary runs with its own defaults.
# With -c CONFIG the timed job is `demcp run CONFIG --max-steps STEPS` (no VTK, no plot) instead, and
# the time is the run loop's (loop_wall_s of its summary.json).
# Usage: bench/contended.sh [-r REPS] [-n ELEMENTS] [-s STEPS] [-c CONFIG] [DEMCP ...]
#        (default: 3 rounds, 2 500 elements, 4 000 steps, build/apps/demcp)
set -euo pipefail
reps=3 elements=2500 steps=4000 config=""
while getopts "r:n:s:c:" opt; do
  case $opt in
    r) reps=$OPTARG ;;
    n) elements=$OPTARG ;;
    s) steps=$OPTARG ;;
    c) config=$(realpath "$OPTARG") ;;
    *) echo "usage: $0 [-r REPS] [-n ELEMENTS] [-s STEPS] [-c CONFIG] [DEMCP ...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
cd "$(dirname "$0")/.."
source scripts/python.sh
binaries=("$@")
[[ ${#binaries[@]} -gt 0 ]] || binaries=(build/apps/demcp)
unset OMP_NUM_THREADS OMP_WAIT_POLICY GOMP_SPINCOUNT OMP_DYNAMIC OMP_PROC_BIND KMP_BLOCKTIME

out=$(mktemp)
runs=$(mktemp -d)
competitor=""
stop_competitor() {
  if [[ -n $competitor ]]; then
    kill "$competitor" 2>/dev/null || true
    wait "$competitor" 2>/dev/null || true
    competitor=""
  fi
}
trap 'stop_competitor; rm -rf "$out" "$runs"' EXIT

# One timed job; prints its figures as one JSON object (elements, bonds, steps, threads, wall_s).
timed() {
  local bin=$1 threads=$2 args=()
  [[ $threads == default ]] || args+=(--threads "$threads")
  if [[ -z $config ]]; then
    "$bin" bench --elements "$elements" --steps "$steps" --json "${args[@]}" | tail -1
  else
    rm -rf "$runs/run"
    "$bin" run "$config" --max-steps "$steps" --quiet --set output.vtk=false --set output.plot=false \
      --out "$runs/run" "${args[@]}" >/dev/null
    "$python" -c 'import json, sys; d = json.load(open(sys.argv[1])); print(json.dumps({"elements": d["n_elements"],
      "bonds": d["n_bonds"], "steps": d["steps"], "threads": d["threads"], "wall_s": d["loop_wall_s"]}))' "$runs/run/summary.json"
  fi
}

for round in $(seq "$reps"); do
  for load in "no competitor" competitor; do
    if [[ $load == competitor ]]; then
      "${binaries[0]}" bench --threads 1 --elements 20000 --steps 100000000 >/dev/null &
      competitor=$!
      sleep 2  # past its set-up, into its time steps
    fi
    for bin in "${binaries[@]}"; do
      for threads in 1 2 default; do
        json=$(timed "$bin" "$threads")
        loadavg=$(cut -d' ' -f1 /proc/loadavg)
        echo "{\"binary\": \"$bin\", \"load\": \"$load\", \"asked\": \"$threads\", \"round\": $round, \"loadavg\": $loadavg, \"run\": $json}" >> "$out"
      done
    done
    stop_competitor
  done
done

"$python" - "$out" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
first = rows[0]["run"]
loads = sorted(r["loadavg"] for r in rows)
print(f"{first['elements']} elements, {first['bonds']} bonds, {first['steps']} steps; wall time of the steps (s), "
      f"median of {max(r['round'] for r in rows)} interleaved runs (min-max); 1-minute load average "
      f"{loads[0]:.1f}-{loads[-1]:.1f} during the runs")
print("| binary | beside | --threads 1 | --threads 2 | default (threads used) | 2 threads / 1 thread |")
print("|---|---|---|---|---|---|")
for b in dict.fromkeys(r["binary"] for r in rows):
    for load in ("no competitor", "competitor"):
        cells, med = [], {}
        for asked in ("1", "2", "default"):
            sel = [r["run"] for r in rows if r["binary"] == b and r["load"] == load and r["asked"] == asked]
            w = [r["wall_s"] for r in sel]
            med[asked] = statistics.median(w)
            used = "" if asked != "default" else f" ({'/'.join(sorted({str(r['threads']) for r in sel}))})"
            cells.append(f"{med[asked]:.2f} ({min(w):.2f}-{max(w):.2f}){used}")
        print(f"| {b} | {load} | {' | '.join(cells)} | {med['2'] / med['1']:.2f} |")
PY
