#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A parameter study in one process: the paper's small cylinder (shear-only failure, exponential
hardening) at several bond shear strengths, the 0.2 % offset yield of each against it, and a plot.
No run writes files; the figure and a JSON of the points go to --out.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/strength_sweep.py --out results/sweep
"""
import argparse
import json
import os

import demcp

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--strengths", default="250e6,300e6,350e6,400e6", help="bonds.shear_strength values (Pa)")
    ap.add_argument("--max-strain", type=float, default=0.02)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="also override this key")
    ap.add_argument("--out", default="results/strength_sweep")
    a = ap.parse_args()
    base = os.path.join(ROOT, "examples", "paper", "hardening_exponential_cylinder.yaml")
    fixed = dict(s.split("=", 1) for s in a.set)
    points = []
    for tau in (float(v) for v in a.strengths.split(",")):
        # Slower grips and denser records than the base config, so each run has an elastic line to
        # offset (Young's modulus is fitted after the start-up ramp only).
        config = demcp.load_config(base, {"bonds.shear_strength": tau, "loading.max_strain": a.max_strain,
                                          "loading.velocity": 2.0, "output.record_every": 10,
                                          "output.vtk": False, "output.plot": False, **fixed})
        summary = demcp.Simulation(config).run()
        points.append({"shear_strength_Pa": tau, "yield_stress_0p2_Pa": summary["yield_stress_0p2_Pa"],
                       "ultimate_stress_Pa": summary["ultimate_stress_Pa"]})
        y = summary["yield_stress_0p2_Pa"]
        print(f"shear strength {tau / 1e6:7.1f} MPa: 0.2 % yield "
              f"{'n/a' if y is None else f'{y / 1e6:7.1f} MPa'}, ultimate {summary['ultimate_stress_Pa'] / 1e6:7.1f} MPa")
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "sweep.json"), "w") as f:
        json.dump(points, f, indent=2)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    shown = [p for p in points if p["yield_stress_0p2_Pa"] is not None]
    ax.plot([p["shear_strength_Pa"] / 1e6 for p in shown], [p["yield_stress_0p2_Pa"] / 1e6 for p in shown], "o-",
            label="0.2 % offset yield")
    ax.plot([p["shear_strength_Pa"] / 1e6 for p in points], [p["ultimate_stress_Pa"] / 1e6 for p in points], "s--",
            label=f"highest stress to {100 * a.max_strain:g} %")
    ax.set_xlabel("bond shear strength (MPa)")
    ax.set_ylabel("stress (MPa)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "sweep.png"), dpi=120)
    print(f"wrote {os.path.join(a.out, 'sweep.png')} and sweep.json")


if __name__ == "__main__":
    main()
