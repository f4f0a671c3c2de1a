#!/usr/bin/env python3
"""Fit bond and hardening parameters of a demcp config to a target stress-strain curve.

Each trial is one run of BASE with KEY=VALUE overrides through the demcp Python module, in this process
and without files (to 1.3 times the fitted strain in grip strain, which runs ahead of the
extensometer's); its engineering curve (stress_Pa against the
extensometer strain) is compared with the target at the target's strain points. The objective is the
root-mean-square of ln(stress / target stress) over those points (symmetric in over- and
under-prediction, and never saturating, so the search always has a slope); a point the specimen did
not reach (it fractured first) counts as 1, a factor e, so the search is pushed towards ductility as
well as the flow stress. Nelder-Mead (scipy) over the logarithms of the parameters, inside the given bounds.

Usage (docs/calibration.md has the Nimonic 75 example):
  scripts/calibrate_curve.py --base examples/paper/hardening_exponential_cylinder.yaml \
      --target data/nimonic75_600C_estimate.csv \
      --param bonds.modulus=100e9:400e9 --param bonds.shear_strength=0.1e9:1e9 \
      --param hardening.h0=0.005:0.1 --trials 24 --out results/calibration

The search can only trust a curve that does not depend on the loading rate (docs/model.md §6): a trial
that runs too fast lets inertia and damping carry load, and the fit then matches a rate effect, not a
material. So the best parameters run once more at half the loading velocity (the quasi-static check;
--no-rate-check skips it), and the relative difference of the mean stress over 0.75-1.25 times 1, 2,
5 and 10 % strain (as far as the curve goes) is reported.

Writes OUT/calibration.json (best parameters, objective, error at 1, 2, 5 and 10 % strain, strain at
fracture, the quasi-static check, every trial) and OUT/calibration.png (target, labelled with its
first comment line, the best curve and the same at half the rate). The target CSV has columns strain,stress_MPa[,band_low_MPa,band_high_MPa].
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np
from scipy.optimize import minimize

try:
    import demcp
except ImportError:  # run from a source checkout: the module of its build/
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "python"))
    try:
        import demcp
    except ImportError as e:
        sys.exit(f"calibrate_curve: the demcp Python module is not found ({e}): build demcp (it builds the "
                 "module in build/python), install it (cmake --install), or put its folder on PYTHONPATH")

REPORT_STRAINS = (0.01, 0.02, 0.05, 0.10)


def read_target(path):
    label, rows = None, []
    with open(path) as f:
        lines = [l for l in f if l.strip()]
    for l in lines:
        if l.startswith("#") and label is None:
            label = l.lstrip("# ").strip()
    reader = csv.DictReader(l for l in lines if not l.startswith("#"))
    for r in reader:
        rows.append((float(r["strain"]), float(r["stress_MPa"]) * 1e6,
                     float(r.get("band_low_MPa") or "nan") * 1e6, float(r.get("band_high_MPa") or "nan") * 1e6))
    return label or os.path.basename(path), np.array(rows)


def run_trial(config, threads):
    """Extensometer strain, stress (Pa), the summary and the loading velocity (m/s) of one run."""
    sim = demcp.Simulation(config, threads=threads)
    summary = sim.run()
    curve = sim.curve()
    return curve["strain"], curve["stress_Pa"], summary, config["loading.velocity"]


def stress_at(strain, stress, eps):
    """Stress where the curve first reaches strain eps (linear between records); None if it never does."""
    reached = np.nonzero(strain >= eps)[0]
    if len(reached) == 0:
        return None
    k = reached[0]
    if k == 0:
        return stress[0]
    t = (eps - strain[k - 1]) / (strain[k] - strain[k - 1])
    return stress[k - 1] + t * (stress[k] - stress[k - 1])


def mean_stress_near(strain, stress, eps):
    """Mean stress over the records with strain in [0.75 eps, 1.25 eps] before the largest strain (a
    window averages out the scatter of single records that bond events cause); None if the curve
    never reaches eps."""
    last = int(np.argmax(strain))
    strain, stress = strain[:last + 1], stress[:last + 1]
    inside = (strain >= 0.75 * eps) & (strain <= 1.25 * eps)
    if strain[-1] < eps or not inside.any():
        return None
    return float(stress[inside].mean())


def relative_errors(strain, stress, target, points):
    out = []
    for eps in points:
        s = stress_at(strain, stress, eps)
        ref = np.interp(eps, target[:, 0], target[:, 1])
        out.append(None if s is None else (s - ref) / ref)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--base", required=True, help="config to start from")
    ap.add_argument("--target", required=True, help="target curve CSV (strain,stress_MPa,...)")
    ap.add_argument("--param", action="append", required=True, metavar="KEY=LO:HI",
                    help="a parameter to fit, searched on a log scale between LO and HI (> 0)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="fixed override for every trial")
    ap.add_argument("--trials", type=int, default=24, help="number of demcp runs (default 24)")
    ap.add_argument("--max-strain", type=float, default=None,
                    help="fit up to this strain (default: the target's last point)")
    ap.add_argument("--threads", type=int, default=None, help="threads per run (default: by the problem size)")
    ap.add_argument("--no-rate-check", action="store_true",
                    help="do not run the best parameters again at half the loading velocity")
    ap.add_argument("--out", default="results/calibration")
    a = ap.parse_args()

    names, lo, hi = [], [], []
    for p in a.param:
        key, _, bounds = p.partition("=")
        l, _, h = bounds.partition(":")
        if not key or not l or not h or float(l) <= 0 or float(h) <= float(l):
            sys.exit(f"calibrate_curve: --param {p!r}: expected KEY=LO:HI with 0 < LO < HI")
        names.append(key)
        lo.append(math.log(float(l)))
        hi.append(math.log(float(h)))
    lo, hi = np.array(lo), np.array(hi)
    label, target = read_target(a.target)
    max_strain = a.max_strain if a.max_strain is not None else target[-1, 0]
    points = [e for e in target[:, 0] if 0 < e <= max_strain + 1e-12]
    os.makedirs(a.out, exist_ok=True)
    trials = []

    fixed = {}
    for s in a.set:
        key, eq, value = s.partition("=")
        if not eq:
            sys.exit(f"calibrate_curve: --set {s!r}: expected KEY=VALUE")
        fixed[key] = value

    def run(values, extra=None):
        overrides = {"loading.max_strain": f"{1.3 * max_strain:.6g}", "output.vtk": False, "output.plot": False,
                     **fixed, **{k: f"{v:.6g}" for k, v in zip(names, values)}, **(extra or {})}
        try:
            return run_trial(demcp.load_config(a.base, overrides), a.threads)
        except (demcp.ConfigError, demcp.NumericalError) as e:
            sys.exit(f"calibrate_curve: demcp refused or failed the trial {overrides}:\n{e}")

    def objective(z):
        z = np.clip(z, lo, hi)
        values = np.exp(z)
        strain, stress, summary, _ = run(values)
        errs = relative_errors(strain, stress, target, points)
        f = math.sqrt(np.mean([1.0 if e is None or e <= -1 else math.log1p(e) ** 2 for e in errs]))
        trials.append({"parameters": dict(zip(names, values.tolist())), "objective": f,
                       "strain_at_fracture": summary.get("strain_at_fracture")})
        print(f"trial {len(trials):3d}: objective {f:.4f} " +
              " ".join(f"{k}={v:.4g}" for k, v in zip(names, values)), flush=True)
        return f

    z0 = 0.5 * (lo + hi)
    simplex = [z0] + [z0 + np.eye(len(names))[k] * 0.25 * (hi - lo)[k] for k in range(len(names))]
    minimize(objective, z0, method="Nelder-Mead",
             options={"maxfev": a.trials, "initial_simplex": np.array(simplex), "xatol": 1e-3, "fatol": 1e-4})
    best = min(trials, key=lambda t: t["objective"])
    best_values = np.array([best["parameters"][k] for k in names])
    strain, stress, summary, velocity = run(best_values)
    errs = relative_errors(strain, stress, target, REPORT_STRAINS)
    rate_check, half = None, None
    if not a.no_rate_check:
        half = run(best_values, {"loading.velocity": f"{0.5 * velocity:.6g}"})
        differences = []
        for eps in REPORT_STRAINS:
            full_s, half_s = mean_stress_near(strain, stress, eps), mean_stress_near(half[0], half[1], eps)
            differences.append(None if full_s is None or half_s is None else (half_s - full_s) / full_s)
        rate_check = {"velocity": velocity, "half_velocity": 0.5 * velocity,
                      "rel_difference_at_strain": {f"{e:g}": d for e, d in zip(REPORT_STRAINS, differences)}}
    result = {
        "base": a.base, "target": a.target, "target_label": label, "fixed": a.set,
        "best": best["parameters"], "objective": best["objective"],
        "rel_error_at_strain": {f"{e:g}": err for e, err in zip(REPORT_STRAINS, errs)},
        "strain_at_fracture": summary.get("strain_at_fracture"),
        "rate_check": rate_check,
        "set_options": " ".join(f"--set {k}={v:.6g}" for k, v in best["parameters"].items()),
        "trials": trials,
    }
    tmp = os.path.join(a.out, "calibration.json.tmp")
    with open(tmp, "w") as f:
        json.dump(result, f, indent=2)
    os.replace(tmp, os.path.join(a.out, "calibration.json"))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    if not np.all(np.isnan(target[:, 2])):
        ax.fill_between(100 * target[:, 0], target[:, 2] / 1e6, target[:, 3] / 1e6, color="0.85", label="target band")
    ax.plot(100 * target[:, 0], target[:, 1] / 1e6, "k--", label=label[:60])
    ax.plot(100 * strain, stress / 1e6, "C0", label=f"demcp, best fit ({velocity:g} m/s)")
    if half is not None:
        ax.plot(100 * half[0], half[1] / 1e6, "C1:", label=f"the same at half the rate ({0.5 * velocity:g} m/s)")
    ax.set_xlabel("engineering strain (%)")
    ax.set_ylabel("engineering stress (MPa)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "calibration.png.tmp.png"), dpi=120)
    os.replace(os.path.join(a.out, "calibration.png.tmp.png"), os.path.join(a.out, "calibration.png"))
    print(f"best: {result['set_options']}  objective {best['objective']:.4f}")
    print("relative error at 1/2/5/10 % strain: " +
          ", ".join("n/a (not reached)" if e is None else f"{100 * e:+.1f} %" for e in errs))
    if rate_check is not None:
        print("at half the loading velocity the mean stress around 1/2/5/10 % strain differs by: " +
              ", ".join("n/a" if d is None else f"{100 * d:+.1f} %"
                        for d in rate_check["rel_difference_at_strain"].values()) +
              " (large differences: the fit is not quasi-static, lower loading.velocity)")


if __name__ == "__main__":
    main()
