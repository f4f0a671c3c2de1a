#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Draw the reachable elastic domain of the pair-bond model (DIR/domain.csv from `demcp map`).

The (C12/C11, C44/C11) plane (the paper's Fig. 5a; docs/model.md §4): one marker per swept point,
coloured by distribution (normal lobes along <100> or <111>), open for the affine estimate and filled
for the probe-measured points; the reference materials of data/cubic_elastic_constants.csv, labelled;
the Zener = 1 line C44/C11 = (1 - C12/C11)/2 and the Cauchy line C12 = C44 (pair bonds lie on or
above it in the affine limit, docs/derivations.md §1.4).

    python3 scripts/plot_domain.py DIR [--materials FILE.csv] [-o DIR/domain.png]

Exit code 2 (with a message) if a CSV is missing or lacks a needed column.
"""
import argparse
import csv
import os
import sys

DOMAIN_COLUMNS = ("normal_axes", "method", "C12_over_C11", "C44_over_C11")
MATERIAL_COLUMNS = ("id", "C11_GPa", "C12_GPa", "C44_GPa")


class InputError(Exception):
    pass


def read_rows(path, required):
    """Rows of a CSV with a header line as dicts; lines starting with # are comments."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from None
    reader = csv.DictReader(lines)
    if reader.fieldnames is None:
        raise InputError(f"{path}: empty, no header line")
    missing = [c for c in required if c not in reader.fieldnames]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)}")
    rows = list(reader)
    return rows


def default_materials():
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.join(here, "..", "data", "cubic_elastic_constants.csv")


def plot(domain_rows, material_rows, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 7))
    colours = {"100": "tab:blue", "111": "tab:red"}
    for axes in ("100", "111"):
        for method, filled in (("affine", False), ("probe", True)):
            pts = [r for r in domain_rows if r["normal_axes"] == axes and r["method"] == method]
            if not pts:
                continue
            x = [float(r["C12_over_C11"]) for r in pts]
            y = [float(r["C44_over_C11"]) for r in pts]
            shear = "111" if axes == "100" else "100"
            ax.scatter(x, y, s=36 if filled else 18, marker="o" if filled else "s",
                       facecolors=colours[axes] if filled else "none", edgecolors=colours[axes],
                       label=f"normal <{axes}>, shear <{shear}> lobes ({method})", zorder=3)
    for r in material_rows:
        c11, c12, c44 = float(r["C11_GPa"]), float(r["C12_GPa"]), float(r["C44_GPa"])
        x, y = c12 / c11, c44 / c11
        ax.plot(x, y, "k*", ms=7, zorder=4)
        ax.annotate(r["id"], (x, y), xytext=(3, 3), textcoords="offset points", fontsize=7)
    xs = [-0.2, 1.0]
    ax.plot(xs, [(1 - x) / 2 for x in xs], "g--", lw=1, label="Zener = 1: C44 = (C11 - C12)/2")
    ax.plot(xs, xs, "k:", lw=1, label="Cauchy: C12 = C44")
    ax.set_xlim(-0.2, 1.0)
    ax.set_ylim(0.0, 1.3)
    ax.set_xlabel("C12 / C11")
    ax.set_ylabel("C44 / C11")
    ax.set_title("Reachable domain of the pair-bond model vs cubic materials (stars)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir", help="folder holding domain.csv")
    p.add_argument("--materials", default=default_materials(), help="cubic_elastic_constants.csv")
    p.add_argument("-o", "--output", help="output PNG (default DIR/domain.png)")
    a = p.parse_args(argv)
    try:
        domain = read_rows(os.path.join(a.dir, "domain.csv"), DOMAIN_COLUMNS)
        materials = read_rows(a.materials, MATERIAL_COLUMNS)
    except InputError as e:
        print(f"plot_domain.py: {e}", file=sys.stderr)
        return 2
    plot(domain, materials, a.output or os.path.join(a.dir, "domain.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
