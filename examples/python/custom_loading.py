#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A loading program written as a callback: pull to a strain, hold the grips still for a while, push
back until the stress is gone, then pull on. The callback watches the record every N steps and turns
the grips (Simulation.turn_grips: 1 pulls, 0 holds, -1 pushes back, each turn as smooth as the
start-up ramp). The run's files (stress_strain.csv, frames, checkpoints, summary.json) go to --out,
with a plot of the curve coloured by phase.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/custom_loading.py --out results/load_hold_unload
"""
import argparse
import os

import demcp

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default=os.path.join(ROOT, "examples", "paper", "hardening_exponential_cylinder.yaml"))
    ap.add_argument("--hold-at", type=float, default=0.01, help="extensometer strain where the grips stop")
    ap.add_argument("--hold-steps", type=int, default=3000, help="steps the grips stand still")
    ap.add_argument("--every", type=int, default=50, help="steps between two looks at the record")
    ap.add_argument("--max-steps", type=int, default=40000)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="also override this key")
    ap.add_argument("--out", default="results/load_hold_unload")
    a = ap.parse_args()
    # Slower grips and denser records than the base config: the hold and the unloading are then
    # close to static, and the curve shows them.
    config = demcp.load_config(a.config, {"output.plot": False, "loading.velocity": 1.0, "output.record_every": 20,
                                          **dict(s.split("=", 1) for s in a.set)})
    sim = demcp.Simulation(config, out=a.out)
    phase = {"name": "load", "since": 0, "peak": 0.0}
    phases = []  # (step, phase name) at each change

    def program(sim):
        r = sim.record()
        phase["peak"] = max(phase["peak"], r["stress_Pa"])
        step = sim.step_number
        if phase["name"] == "load" and r["strain"] >= a.hold_at:
            sim.turn_grips(0.0)
            phase.update(name="hold", since=step)
        elif phase["name"] == "hold" and step - phase["since"] >= a.hold_steps:
            sim.turn_grips(-1.0)
            phase.update(name="unload", since=step)
        elif phase["name"] == "unload" and r["stress_Pa"] <= 0.02 * phase["peak"]:
            sim.turn_grips(1.0)
            phase.update(name="reload", since=step)
        elif phase["name"] == "reload" and r["strain"] >= 2 * a.hold_at:
            return True  # the program is done
        if not phases or phases[-1][1] != phase["name"]:
            phases.append((step, phase["name"]))
        return False

    summary = sim.run(max_steps=a.max_steps, every=a.every, callback=program)
    print("phases (step, name):", phases)
    print(f"stopped at step {summary['steps']} ({summary['stop_reason']}), highest stress "
          f"{summary['ultimate_stress_Pa'] / 1e6:.1f} MPa; files in {a.out}")
    curve = sim.curve()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    starts = [s for s, _ in phases] + [curve["step"][-1] + 1]
    for (start, name), end in zip(phases, starts[1:]):
        sel = (curve["step"] >= start) & (curve["step"] <= end)
        ax.plot(100 * curve["strain"][sel], curve["stress_Pa"][sel] / 1e6, label=name)
    ax.set_xlabel("extensometer strain (%)")
    ax.set_ylabel("stress (MPa)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "load_hold_unload.png"), dpi=120)


if __name__ == "__main__":
    main()
