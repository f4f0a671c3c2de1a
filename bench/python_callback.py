#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""What a Python callback costs a run: the paper's small cylinder (about 2 300 elements) run to a
fixed step with no callback and with one every N steps that reads the record, interleaved, medians.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_callback.py [--steps 3000] [--every 100] [--reps 5]
"""
import argparse
import os
import statistics
import sys
import time

import demcp

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def timed(config, steps, every, callback, threads):
    sim = demcp.Simulation(config, threads=threads)
    start = time.perf_counter()
    sim.run(max_steps=steps, every=every, callback=callback)
    return time.perf_counter() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--every", type=int, default=100)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    config = demcp.load_config(os.path.join(ROOT, "examples/paper/hardening_exponential_cylinder.yaml"),
                               {"output.vtk": False, "output.plot": False})
    seen = []
    plain, watched = [], []
    for _ in range(a.reps):  # interleaved, so drifts of the machine's speed hit both alike
        plain.append(timed(config, a.steps, a.every, None, a.threads))
        watched.append(timed(config, a.steps, a.every, lambda sim: seen.append(sim.record()["stress_Pa"]), a.threads))
    p, w = statistics.median(plain), statistics.median(watched)
    print(f"{a.steps} steps, {a.threads} thread(s): no callback {p:.3f} s, a callback every {a.every} steps "
          f"{w:.3f} s (medians of {a.reps}); overhead {100 * (w / p - 1):+.2f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
