#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The paper's figures from demcp runs (scripts/make_paper_figures.sh runs them and calls this).

RESULTS holds one run folder per config of examples/paper/: case1, case2, case3 and
hardening_self, hardening_neighbour, hardening_exponential. Writes into --out:
  paper_fig6a_cases.png            Cases 1-3 stress-strain curves (paper Fig. 6a)
  paper_fig7_hardening.png         the hardening schemes with the Nimonic 75 600 C curve, which is an
                                   ESTIMATE (data/nimonic75_600C_estimate.csv), not measured data
  paper_cross_sections_case1.png   D2min and shear strain in a slab through the axis, last frame
  paper_cross_sections_case3.png   (paper Figs. 6b, 6c)
and prints one line per run: strain at fracture, ultimate stress, bonds broken in tension and shear.

    python3 scripts/plot_paper_figures.py RESULTS [--out DIR] [--caption TEXT]

Exit code 2 (with a message) for a missing run, CSV, summary or frame.
"""
import argparse
import json
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import plot_cross_section  # noqa: E402
from demcp_vtu import read_vtu  # noqa: E402
from plot_stress_strain import InputError, read_columns, reference_label, save_png  # noqa: E402

CASES = [("case1", "Case 1: tension-dominated"), ("case2", "Case 2: mixed"), ("case3", "Case 3: shear-dominated")]
SCHEMES = [("hardening_self", "self"), ("hardening_neighbour", "neighbour"), ("hardening_exponential", "exponential")]
REFERENCE = os.path.join(here, "..", "data", "nimonic75_600C_estimate.csv")


def load_run(results, name):
    d = os.path.join(results, name)
    curve = read_columns(os.path.join(d, "stress_strain.csv"), ("strain", "stress_Pa"))[0]
    try:
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{d}/summary.json: {e}") from None
    return d, curve, summary


def describe(summary):
    fracture = summary.get("strain_at_fracture")
    where = f"fracture at {100 * fracture:.2f} %" if fracture is not None else "no fracture"
    return f"{where}, {summary['bonds_broken_tension']} tension / {summary['bonds_broken_shear']} shear breaks"


def curves(ax, runs):
    for (name, label), (_, curve, summary) in runs:
        (line,) = ax.plot(curve["strain"], [s * 1e-6 for s in curve["stress_Pa"]], linewidth=1.5,
                          label=f"{label}\n({describe(summary)})")
        fracture = summary.get("strain_at_fracture")
        if fracture is not None:
            ax.axvline(fracture, color=line.get_color(), linestyle=":", linewidth=1)
    ax.set_xlabel("engineering strain, extensometer (-)")
    ax.set_ylabel("engineering stress (MPa)")
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    ax.grid(True, alpha=0.3)


def last_frame(run_dir):
    pvd = os.path.join(run_dir, "vtk", "series.pvd")
    try:
        with open(pvd) as f:
            files = re.findall(r'file="([^"]+)"', f.read())
    except OSError as e:
        raise InputError(f"{pvd}: {e.strerror}") from None
    if not files:
        raise InputError(f"{pvd}: no frames")
    return os.path.join(run_dir, "vtk", files[-1])


def cross_sections(plt, run_dir, label, caption):
    path = last_frame(run_dir)
    frame = read_vtu(path)
    fig, axes = plt.subplots(1, 2, figsize=(8, 7), dpi=120)
    for ax, field in zip(axes, ("d2min", "shear_strain")):
        mappable = plot_cross_section.draw(ax, frame, field, "x")
        fig.colorbar(mappable, ax=ax, label=plot_cross_section.LABELS[field], shrink=0.7)
    fig.suptitle(f"{label}: slab x = middle, {os.path.basename(path)} (last frame), against the initial state\n{caption}",
                 fontsize=8)
    fig.tight_layout()
    return fig


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("results", metavar="RESULTS")
    p.add_argument("--out", default=".", help="folder for the PNGs (default: here)")
    p.add_argument("--caption", default="demcp, examples/paper/*.yaml as shipped (grips at 5 m/s: fast, not quasi-static)")
    args = p.parse_args(argv)
    try:
        cases = [(c, load_run(args.results, c[0])) for c in CASES]
        schemes = [(s, load_run(args.results, s[0])) for s in SCHEMES]
        reference, comments = read_columns(REFERENCE, ("strain", "stress_MPa"))
        ref_label = reference_label("Nimonic 75, 600 °C", comments)

        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        os.makedirs(args.out, exist_ok=True)
        fig, ax = plt.subplots(figsize=(7.5, 5), dpi=120)
        curves(ax, cases)
        ax.set_title(f"Fig. 6a: Cases 1-3 (dotted: strain at fracture)\n{args.caption}", fontsize=8)
        ax.legend(fontsize=7)
        fig.tight_layout()
        save_png(fig, os.path.join(args.out, "paper_fig6a_cases.png"))
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(7.5, 5), dpi=120)
        ax.fill_between(reference["strain"], reference["band_low_MPa"], reference["band_high_MPa"], color="0.85",
                        label=f"{ref_label}: band")
        ax.plot(reference["strain"], reference["stress_MPa"], color="k", marker="o", markersize=3, label=ref_label)
        curves(ax, [((n, f"hardening: {s}"), r) for (n, s), r in schemes])
        ax.set_title("Fig. 7: hardening schemes (shear-only failure) and the Nimonic 75 600 °C curve, an ESTIMATE "
                     f"(not measured data)\n{args.caption}", fontsize=8)
        ax.legend(fontsize=7)
        fig.tight_layout()
        save_png(fig, os.path.join(args.out, "paper_fig7_hardening.png"))
        plt.close(fig)

        for (name, label), (run_dir, _, _) in (cases[0], cases[2]):
            fig = cross_sections(plt, run_dir, label, args.caption)
            save_png(fig, os.path.join(args.out, f"paper_cross_sections_{name}.png"))
            plt.close(fig)

        for (name, _), (_, _, s) in cases + schemes:
            fracture = s.get("strain_at_fracture")
            print(f"{name}: strain_at_fracture {'none' if fracture is None else f'{fracture:.5f}'}, "
                  f"ultimate_stress {s['ultimate_stress_Pa'] * 1e-6:.0f} MPa at strain {s['strain_at_ultimate']:.5f}, "
                  f"bonds_broken_tension {s['bonds_broken_tension']}, bonds_broken_shear {s['bonds_broken_shear']}, "
                  f"bonds_reformed {s['bonds_reformed']}, bonds_failed_permanently {s['bonds_failed_permanently']}")
    except InputError as e:
        print(f"plot_paper_figures: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
