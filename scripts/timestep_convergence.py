#!/usr/bin/env python3
"""Time-step and rate convergence of a plastic curve (docs/validation.md).

Runs a config at the default time step, at half of it (dynamics.safety_factor halved) and at half the
loading rate, over several seeds, and prints the stress at given extensometer strains: per setting the
mean and standard deviation over the seeds, and the change against the default step, seed by seed.

    scripts/timestep_convergence.py build/apps/demcp examples/paper/hardening_exponential_cylinder.yaml \
        --set specimen.gauge_diameter=2.0e-3 --set specimen.gauge_length=4.0e-3 --seeds 1 2 3 4 5
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile


def stress_at(path, strains):
    """Stress (Pa) at the first crossing of each extensometer strain, linearly interpolated."""
    with open(path, newline="") as f:
        rows = [(float(r["strain"]), float(r["stress_Pa"])) for r in csv.DictReader(f)]
    out = []
    for target in strains:
        value = float("nan")
        for (e0, s0), (e1, s1) in zip(rows, rows[1:]):
            if e0 < target <= e1:
                value = s0 + (target - e0) / (e1 - e0) * (s1 - s0)
                break
        out.append(value)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("demcp")
    p.add_argument("config")
    p.add_argument("--set", action="append", default=[], help="override passed to every run")
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    p.add_argument("--strains", type=float, nargs="+", default=[0.01, 0.02])
    p.add_argument("--safety", type=float, default=0.5, help="the default dynamics.safety_factor")
    p.add_argument("--velocity", type=float, default=5.0, help="the default loading.velocity (m/s)")
    args = p.parse_args()
    settings = {
        "dt": [f"dynamics.safety_factor={args.safety}", f"loading.velocity={args.velocity}"],
        "dt/2": [f"dynamics.safety_factor={args.safety / 2}", f"loading.velocity={args.velocity}"],
        "dt/4": [f"dynamics.safety_factor={args.safety / 4}", f"loading.velocity={args.velocity}"],
        "rate/2": [f"dynamics.safety_factor={args.safety}", f"loading.velocity={args.velocity / 2}"],
    }
    top = max(args.strains)
    stress = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, extra in settings.items():
            for seed in args.seeds:
                out = os.path.join(tmp, f"{name.replace('/', '_')}_{seed}")
                cmd = [args.demcp, "run", args.config, "--out", out, "--quiet", "--threads", "1", "--seed", str(seed),
                       "--set", "output.vtk=false", "--set", "output.plot=false", "--set", "output.record_every=5",
                       "--set", f"loading.max_strain={1.25 * top}"]
                for s in args.set + extra:
                    cmd += ["--set", s]
                subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                stress[name, seed] = stress_at(os.path.join(out, "stress_strain.csv"), args.strains)
    print("| setting | " + " | ".join(f"σ at {100 * e:g} % (MPa), mean ± std" for e in args.strains) + " | "
          + " | ".join(f"change at {100 * e:g} % vs dt, mean ± std (max)" for e in args.strains) + " |")
    print("|---" * (1 + 2 * len(args.strains)) + "|")
    for name in settings:
        cells = []
        for k in range(len(args.strains)):
            v = [stress[name, s][k] / 1e6 for s in args.seeds]
            cells.append(f"{statistics.mean(v):.0f} ± {statistics.stdev(v):.0f}")
        for k in range(len(args.strains)):
            d = [100 * (stress[name, s][k] / stress["dt", s][k] - 1) for s in args.seeds]
            cells.append("—" if name == "dt" else
                         f"{statistics.mean(d):+.2f} ± {statistics.stdev(d):.2f} % ({max(d, key=abs):+.2f} %)")
        print(f"| {name} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
