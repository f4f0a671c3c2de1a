#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Validation study of plasticity.model slip (docs/crystal_validation.md).

Runs demcp tensile tests of single crystals and polycrystals and prints, per study, the measured
figures against their criterion:
  schmid    FCC and BCC single crystals along [001], [011], [111]: flow stress times the Schmid
            factor the same within 5 %; each at the loading velocity and at half of it
            (quasi-static: the flow stress changes by < 1 %).
  rotation  a single crystal oriented for single slip: its tensile axis after the run against the
            single-slip relation L sin(lambda) = L0 sin(lambda0); writes a stereographic-triangle PNG.
  isochoric examples/crystal/al_polycrystal.yaml scaled: lateral over axial strain increments of the
            gauge between 2 % and 5 % against 0.5.
  taylor    a random polycrystal, h0 = 0: flow stress over xi0 in [2.6, 3.1].
  unloading examples/crystal/al_polycrystal.yaml scaled, unloaded at 2 % and 5 %: each unloading
            modulus within 3 % of the initial Young's modulus.
The yield measure is the flow stress, the mean stress over 0.80-0.95 % strain: with h0 = 0 the
plateau; the 0.2 % offset yield of these short-ramp runs is off (docs/crystal_validation.md).

  scripts/crystal_validation.py BINARY WORKDIR [--study schmid,rotation,isochoric,taylor,unloading] [--velocity V]
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

# One crystal direction d along the sample's z: Bunge (phi1, Phi, phi2) with g e_z = d, where
# g e_z = (sin Phi sin phi2, sin Phi cos phi2, cos Phi) for the passive matrix g (sample -> crystal).
AXES = {
    "001": (0.0, 0.0, 0.0),
    "011": (0.0, 45.0, 0.0),
    "111": (0.0, math.degrees(math.acos(1 / math.sqrt(3))), 45.0),
}
SCHMID = {"001": 1 / math.sqrt(6), "011": 1 / math.sqrt(6), "111": 2 / (3 * math.sqrt(6))}


def euler_of_axis(d):
    d = np.asarray(d, float) / np.linalg.norm(d)
    Phi = math.acos(d[2])
    phi2 = math.atan2(d[0], d[1])
    return (0.0, math.degrees(Phi), math.degrees(phi2))


# Passes of the neighbourhood smoothing of the slip's driving stress and plastic deformation
# (plasticity.smoothing_passes) written into every config (--smoothing-passes); None: the default.
SMOOTHING_PASSES = None


def config_text(name, lattice, euler, velocity, crss, rate_exponent, grains=1, diameter=4.6e-3,
                length=0.0, max_strain=0.01, hardening=0.0, vtk=False, ramp=3e-6, density=7800.0, radius=(1.5e-4, 2.5e-4)):
    smoothing = "" if SMOOTHING_PASSES is None else f"  smoothing_passes: {SMOOTHING_PASSES}\n"
    orientation = ("  orientation: fixed\n  euler_deg: [%.10g, %.10g, %.10g]\n" % euler) if euler else ""
    return f"""name: {name}
seed: 1
material:
  density: {density}
packing:
  type: random
  radius_min: {radius[0]}
  radius_max: {radius[1]}
specimen:
  shape: cylinder
  gauge_diameter: {diameter}
  gauge_length: {length}
grains:
  count: {grains}
{orientation}bonds:
  modulus: 200.0e9
  tensile_strength: 1.0e12
  shear_strength: 1.0e12
plasticity:
  model: slip
  lattice: {lattice}
  crss: {crss}
  saturation_crss: {crss}
  hardening_modulus: {hardening}
  rate_exponent: {rate_exponent}
  reference_rate: 0
{smoothing}loading:
  velocity: {velocity}
  max_strain: {max_strain}
  ramp_time: {ramp}
output:
  record_every: 10
  vtk: {'true' if vtk else 'false'}
  plot: false
"""


def run(binary, workdir, name, text, threads, reuse=False):
    cfg = os.path.join(workdir, name + ".yaml")
    out = os.path.join(workdir, name)
    if reuse and os.path.exists(os.path.join(out, "summary.json")) and open(cfg).read() == text:
        summary = json.load(open(os.path.join(out, "summary.json")))
        summary["_wall_s"] = summary["wall_s"]
        summary["_out"] = out
        return summary
    with open(cfg, "w") as f:
        f.write(text)
    shutil.rmtree(out, ignore_errors=True)
    t0 = time.time()
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    subprocess.run([binary, "run", cfg, "--out", out, "--quiet"], check=True, env=env)
    summary = json.load(open(os.path.join(out, "summary.json")))
    summary["_wall_s"] = time.time() - t0
    summary["_out"] = out
    return summary


def study_schmid(a):
    jobs = []
    for lattice in a.lattices.split(","):
        for axis, euler in AXES.items():
            for v in (a.velocity, a.velocity / 2):
                name = f"schmid_{lattice}_{axis}_v{v:g}"
                jobs.append((lattice, axis, v, name, config_text(name, lattice, euler, v, a.crss, a.rate_exponent,
                                                                 diameter=a.schmid_diameter)))
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        summaries = list(pool.map(lambda j: run(a.binary, a.workdir, j[3], j[4], a.threads, a.reuse), jobs))
    rows = {}
    for (lattice, axis, v, name, _), s in zip(jobs, summaries):
        fl = flow_stress(s["_out"])
        rows[lattice, axis, v] = fl
        print(f"{lattice} [{axis}] v {v:g} m/s: {s['n_elements']} elements, flow stress {fl/1e6:.1f} MPa, "
              f"flow*m/xi0 {fl*SCHMID[axis]/a.crss:.4f}, unbalanced-force ratio max {s['quasi_static_ratio_max']:.3f} "
              f"({s['_wall_s']:.0f} s)", flush=True)
    print("\nlattice axis  m      flow(v) MPa  flow(v/2) MPa  change   flow*m/xi0 (v/2)")
    for lattice in a.lattices.split(","):
        tm = {}
        for axis in AXES:
            fast, slow = rows[lattice, axis, a.velocity], rows[lattice, axis, a.velocity / 2]
            tm[axis] = slow * SCHMID[axis]
            print(f"{lattice}     [{axis}] {SCHMID[axis]:.3f}  {fast/1e6:11.1f}  {slow/1e6:13.1f}  "
                  f"{(slow/fast-1)*100:+5.2f} %  {tm[axis]/a.crss:.4f}")
        spread = (max(tm.values()) - min(tm.values())) / np.mean(list(tm.values()))
        print(f"{lattice}: sigma[111]/sigma[001] {tm['111']/SCHMID['111']/(tm['001']/SCHMID['001']):.3f} "
              f"(1.50 +- 0.08), sigma[011]/sigma[001] {tm['011']/tm['001']:.3f} (1.00 +- 0.05), "
              f"spread of flow*m {spread*100:.2f} % (< 5 %)")


def flow_stress(out, lo=0.008, hi=0.0095):
    """Mean stress over the records with strain in [lo, hi): the plateau of a non-hardening crystal."""
    data = np.genfromtxt(os.path.join(out, "stress_strain.csv"), delimiter=",", names=True)
    sel = (data["strain"] >= lo) & (data["strain"] < hi)
    return float(np.mean(data["stress_Pa"][sel]))


def qu2om(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)],
        [2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)],
        [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)]])


def single_slip_axis(a0, s, strain):
    """Tensile axis (crystal frame) after `strain` of single slip on direction s: the axis turns
    toward s in the plane of a0 and s, with L sin(lambda) = L0 sin(lambda0)."""
    a0 = a0 / np.linalg.norm(a0)
    s = s / np.linalg.norm(s)
    lam0 = math.acos(np.clip(a0 @ s, -1, 1))
    lam = math.asin(min(1.0, math.sin(lam0) / (1 + strain)))
    perp = a0 - (a0 @ s) * s
    perp /= np.linalg.norm(perp)
    return math.cos(lam) * s + math.sin(lam) * perp, math.degrees(lam0), math.degrees(lam)


def primary_system(axis):
    """The FCC {111}<110> system of largest Schmid factor for a tensile axis: (m, plane normal, slip
    direction), the direction taken on the side of the axis (the one the axis turns toward)."""
    best = None
    for n in ([1, 1, 1], [-1, 1, 1], [1, -1, 1], [1, 1, -1]):
        for d in ([0, 1, 1], [0, 1, -1], [1, 0, 1], [1, 0, -1], [1, 1, 0], [1, -1, 0]):
            n_, d_ = np.array(n, float) / math.sqrt(3), np.array(d, float) / math.sqrt(2)
            if abs(n_ @ d_) > 1e-9:
                continue
            m = (n_ @ axis) * (d_ @ axis) / (axis @ axis)
            if best is None or abs(m) > abs(best[0]) + 1e-12:
                best = (abs(m), n_, d_ if d_ @ axis > 0 else -d_)
    return best


def gauge_frames(out):
    """Per VTU frame of a run: (frame, positions x, initial positions x0, mask of the gauge's middle half
    by initial z, its axial strain: the slope of z against z0 there, less 1)."""
    from demcp_vtu import read_vtu
    pvd = open(os.path.join(out, "vtk", "series.pvd")).read()
    for name in re.findall(r'file="([^"]+)"', pvd):
        f = read_vtu(os.path.join(out, "vtk", name))
        x = f.points
        x0 = x - f.point_fields["displacement"]
        z0 = x0[:, 2]
        lo, hi = np.percentile(z0, 25), np.percentile(z0, 75)
        mid = (z0 > lo) & (z0 < hi)
        yield f, x, x0, mid, np.polyfit(z0[mid], x[mid, 2], 1)[0] - 1


def frame_axes(out):
    """(strain, mean tensile axis in the crystal frame) of the gauge's middle half in every VTU frame."""
    path = []
    for f, _, _, mid, strain in gauge_frames(out):
        axes = np.array([qu2om(q) @ np.array([0, 0, 1.0]) for q in f.point_fields["orientation"][mid]])
        mean = axes.mean(axis=0)
        path.append((strain, mean / np.linalg.norm(mean)))
    return path


def to_triangle(d):
    """A cubic direction into the standard triangle [001]-[011]-[111] (|x| <= |y| <= z)."""
    a = np.sort(np.abs(d))
    return np.array([a[0], a[1], a[2]])


def stereo(d):
    d = d / np.linalg.norm(d)
    return d[0] / (1 + d[2]), d[1] / (1 + d[2])


def plot_triangle(png, measured, predicted, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 4.4))
    edge = [np.array([0, 0, 1.0]) * (1 - t) + np.array([0, 1, 1.0]) * t for t in np.linspace(0, 1, 50)]
    edge += [np.array([0, 1, 1.0]) * (1 - t) + np.array([1, 1, 1.0]) * t for t in np.linspace(0, 1, 50)]
    edge += [np.array([1, 1, 1.0]) * (1 - t) + np.array([0, 0, 1.0]) * t for t in np.linspace(0, 1, 50)]
    e = np.array([stereo(d) for d in edge])
    ax.plot(e[:, 0], e[:, 1], "k-", lw=1)
    for d, label in (([0, 0, 1], "[001]"), ([0, 1, 1], "[011]"), ([1, 1, 1], "[111]")):
        u, v = stereo(np.array(d, float))
        ax.annotate(label, (u, v), textcoords="offset points", xytext=(4, -10))
    p = np.array([stereo(to_triangle(d)) for d in predicted])
    m = np.array([stereo(to_triangle(d)) for d in measured])
    ax.plot(p[:, 0], p[:, 1], "b-", label="single slip, L sin λ = L₀ sin λ₀")
    ax.plot(m[:, 0], m[:, 1], "ro", ms=3, label="demcp, gauge mean")
    ax.set_aspect("equal")
    ax.axis("off")
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(title, fontsize=9)
    fig.savefig(png, dpi=150, bbox_inches="tight")


def study_rotation(a):
    axis = np.array(a.rotation_axis if a.rotation_axis else [1.0, 2.0, 3.0], float)
    euler = euler_of_axis(axis)
    name = "rotation_fcc_" + "".join(str(int(c)) for c in axis)
    s = run(a.binary, a.workdir, name,
            config_text(name, "fcc", euler, a.velocity, a.crss, a.rate_exponent, diameter=a.rotation_diameter,
                        max_strain=a.rotation_strain, vtk=True) + "  vtk_every: %d\n" % a.vtk_every, a.threads,
            a.reuse)
    m, n_, d_ = primary_system(axis)
    path = frame_axes(s["_out"])
    strain, final = path[-1]
    expected, lam0, lam = single_slip_axis(axis, d_, strain)
    err = math.degrees(math.acos(np.clip(final @ expected, -1, 1)))
    lam_meas = math.degrees(math.acos(np.clip(final @ d_, -1, 1)))
    g = qu2om(s["gauge_orientation"])
    final_summary = g @ np.array([0, 0, 1.0])
    err_summary = math.degrees(math.acos(np.clip(final_summary @ expected, -1, 1)))
    print(f"rotation {axis} ({s['n_elements']} elements): primary system m {m:.3f}, plane {n_*math.sqrt(3)}, "
          f"direction {d_*math.sqrt(2)}; gauge strain {strain:.4f} (grips: {s['final_strain']:.4f}); "
          f"lambda0 {lam0:.2f} deg, lambda single-slip {lam:.2f} deg, measured {lam_meas:.2f} deg; "
          f"axis off the single-slip axis by {err:.2f} deg (< 1.5), summary gauge_orientation {err_summary:.2f} deg "
          f"({s['_wall_s']:.0f} s)")
    for e_, d in path:
        print(f"  strain {e_:.4f}: axis {d}, off single slip by "
              f"{math.degrees(math.acos(np.clip(d @ single_slip_axis(axis, d_, e_)[0], -1, 1))):.2f} deg")
    predicted = [single_slip_axis(axis, d_, e_)[0] for e_ in np.linspace(0, max(strain, 0), 40)]
    png = os.path.join(a.workdir, name + ".png")
    plot_triangle(png, [d for _, d in path], predicted,
                  f"tensile axis of an FCC [{''.join(str(int(c)) for c in axis)}] crystal to {strain*100:.1f} % strain")
    print("  wrote", png)


def run_al_example(a, name, overrides):
    """Runs examples/crystal/al_polycrystal.yaml at the gauge diameter --iso-diameter with the overrides
    into WORKDIR/name (emptied first), without a plot; returns the output folder."""
    here = os.path.dirname(os.path.abspath(__file__))
    cfg = os.path.join(here, "..", "examples", "crystal", "al_polycrystal.yaml")
    out = os.path.join(a.workdir, name)
    shutil.rmtree(out, ignore_errors=True)
    command = [a.binary, "run", cfg, "--out", out, "--quiet"]
    for o in [f"specimen.gauge_diameter={a.iso_diameter}", "output.plot=false"] + overrides:
        command += ["--set", o]
    subprocess.run(command, check=True, env=dict(os.environ, OMP_NUM_THREADS=str(a.threads)))
    return out


def study_isochoric(a):
    """examples/crystal/al_polycrystal.yaml, scaled: lateral over axial strain increments of the gauge's
    middle half between 2 % and 5 % (surface elements: radial strain)."""
    t0 = time.time()
    out = run_al_example(a, "isochoric_al", ["loading.max_strain=0.055", f"output.vtk_every={a.vtk_every}"])
    wall = time.time() - t0
    rows = []
    for f, x, x0, mid, axial in gauge_frames(out):
        r0 = np.hypot(x0[:, 0], x0[:, 1])
        r = np.hypot(x[:, 0], x[:, 1])
        surface = mid & (r0 > r0[mid].max() - 2 * f.point_fields["radius"].max())
        lateral = np.mean(r[surface] / r0[surface] - 1)
        vol = np.mean(f.point_fields["volumetric_strain"][mid]) if "volumetric_strain" in f.point_fields else float("nan")
        rows.append((axial, lateral, vol))
    rows.sort()
    for axial, lateral, vol in rows:
        print(f"  axial {axial:.4f}  lateral {lateral:+.5f}")
    A = np.array(rows)
    i2 = int(np.argmin(abs(A[:, 0] - 0.02)))
    i5 = int(np.argmin(abs(A[:, 0] - 0.05)))
    ratio = -(A[i5, 1] - A[i2, 1]) / (A[i5, 0] - A[i2, 0])
    print(f"isochoric: axial {A[i2,0]:.4f} -> {A[i5,0]:.4f}, lateral {A[i2,1]:+.5f} -> {A[i5,1]:+.5f}: "
          f"-dlateral/daxial {ratio:.3f} (0.5 +- 0.05) ({wall:.0f} s)")


def study_unloading(a):
    """examples/crystal/al_polycrystal.yaml, scaled, unloaded at 2 % and 5 %: each unloading modulus
    against the initial Young's modulus (summary.json)."""
    t0 = time.time()
    out = run_al_example(a, "unloading_al", ["loading.unload_at=[0.02,0.05]", "loading.max_strain=0.06",
                                             f"loading.velocity={a.velocity}", "output.record_every=20",
                                             "output.vtk=false"])
    s = json.load(open(os.path.join(out, "summary.json")))
    E = s["youngs_modulus_Pa"]
    for at, m in zip((0.02, 0.05), s["unloading_moduli_Pa"]):
        print(f"unloading at {at:.0%}: {m/1e9:.2f} GPa against E {E/1e9:.2f} GPa: {(m/E-1)*100:+.2f} % (within 3 %)")
    print(f"({s['n_elements']} elements, {time.time() - t0:.0f} s)")


def study_taylor(a):
    name = "taylor_fcc"
    s = run(a.binary, a.workdir, name,
            config_text(name, "fcc", None, a.velocity, a.crss, a.rate_exponent, grains=a.grains,
                        diameter=a.taylor_diameter, radius=(a.taylor_radius * 0.75, a.taylor_radius * 1.25)),
            a.threads, a.reuse)
    fl = flow_stress(s["_out"])
    print(f"taylor: {s['n_elements']} elements, {s['n_grains']} grains: flow stress at 0.80-0.95 % {fl/1e6:.1f} MPa, "
          f"flow/xi0 {fl/a.crss:.3f} ([2.6, 3.1]; Taylor 3.06, Sachs 2.24) ({s['_wall_s']:.0f} s)")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("binary")
    p.add_argument("workdir")
    p.add_argument("--study", default="schmid")
    p.add_argument("--velocity", type=float, default=1.0)
    p.add_argument("--crss", type=float, default=100e6)
    p.add_argument("--rate-exponent", type=float, default=50)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--reuse", action="store_true", help="keep the runs of WORKDIR made from the same config")
    p.add_argument("--rotation-axis", type=float, nargs=3)
    p.add_argument("--rotation-strain", type=float, default=0.1)
    p.add_argument("--grains", type=int, default=100)
    p.add_argument("--lattices", default="fcc,bcc")
    p.add_argument("--rotation-diameter", type=float, default=3e-3)
    p.add_argument("--iso-diameter", type=float, default=4e-3)
    p.add_argument("--vtk-every", type=int, default=1000)
    p.add_argument("--taylor-diameter", type=float, default=12e-3)
    p.add_argument("--taylor-radius", type=float, default=2e-4)
    p.add_argument("--smoothing-passes", type=int, default=None,
                   help="plasticity.smoothing_passes of every run (default: the parameter table's)")
    p.add_argument("--schmid-diameter", type=float, default=4.6e-3)
    a = p.parse_args()
    global SMOOTHING_PASSES
    SMOOTHING_PASSES = a.smoothing_passes
    os.makedirs(a.workdir, exist_ok=True)
    for study in a.study.split(","):
        {"schmid": study_schmid, "rotation": study_rotation, "taylor": study_taylor, "isochoric": study_isochoric,
         "unloading": study_unloading}[study](a)


if __name__ == "__main__":
    sys.exit(main())
