#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Plot the stress-strain curve of one or more demcp runs (DIR/stress_strain.csv).

Stress (MPa) against specimen strain, solid, and against grip strain, dashed. An optional reference
curve (columns strain,stress_MPa[,band_low_MPa,band_high_MPa]; lines starting with # are comments)
is drawn with its band shaded. The Nimonic 75 600 C curve in data/ is an engineering
ESTIMATE, not measured data: a reference file whose comments say "estimate" gets that word added to
its label unless --reference-label already has it.

    python3 scripts/plot_stress_strain.py RUN_DIR [RUN_DIR ...] [--label NAME ...]
        [--reference FILE.csv] [--reference-label TEXT] [--xmax STRAIN] [--no-grip] [-o out.png]

Exit code 2 (with a message) if a CSV is missing or lacks a needed column.
"""
import argparse
import csv
import os
import sys

RUN_COLUMNS = ("strain", "grip_strain", "stress_Pa")
REFERENCE_COLUMNS = ("strain", "stress_MPa")


class InputError(Exception):
    pass


def read_columns(path, required):
    """Columns of a CSV with a header line, as lists of floats, and its '#' comment lines."""
    try:
        with open(path, newline="") as f:
            text = [line for line in f if line.strip()]
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from None
    comments = [line for line in text if line.lstrip().startswith("#")]
    lines = [line for line in text if not line.lstrip().startswith("#")]
    rows = list(csv.reader(lines))
    if not rows:
        raise InputError(f"{path}: empty, no header line")
    header = [name.strip() for name in rows[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)} (header: {','.join(header)})")
    columns = {name: [] for name in header}
    for number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            continue  # a row cut short when a run was killed
        try:
            values = [float(v) for v in row]
        except ValueError:
            raise InputError(f"{path}: row {number} is not numeric: {','.join(row)}") from None
        for name, value in zip(header, values):
            columns[name].append(value)
    return columns, comments


def reference_label(label, comments):
    """The legend label; a reference whose comments call it an estimate is never shown as data."""
    if any("estimate" in c.lower() for c in comments) and "estimate" not in label.lower():
        return f"{label} (ESTIMATE, not measured)"
    return label


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("dirs", nargs="+", metavar="DIR", help="run output folder holding stress_strain.csv")
    p.add_argument("--label", action="append", default=[], help="legend label of each DIR, in order")
    p.add_argument("--reference", metavar="FILE.csv", help="reference curve: strain,stress_MPa[,band_low_MPa,band_high_MPa]")
    p.add_argument("--reference-label", default="reference", help="legend label of the reference curve")
    p.add_argument("--xmax", type=float, help="right end of the strain axis (default: all of every curve)")
    p.add_argument("--no-grip", action="store_true", help="leave out the grip-strain curves")
    p.add_argument("-o", "--output", help="PNG to write (default: DIR/stress_strain.png of the first DIR)")
    args = p.parse_args(argv)
    if len(args.label) > len(args.dirs):
        p.error("more --label than DIRs")
    return args


def plot(args):
    runs = [read_columns(os.path.join(d, "stress_strain.csv"), RUN_COLUMNS)[0] for d in args.dirs]
    reference, ref_label = None, args.reference_label
    if args.reference:
        reference, comments = read_columns(args.reference, REFERENCE_COLUMNS)
        ref_label = reference_label(args.reference_label, comments)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    if reference is not None:
        if "band_low_MPa" in reference and "band_high_MPa" in reference:
            ax.fill_between(reference["strain"], reference["band_low_MPa"], reference["band_high_MPa"],
                            color="0.85", label=f"{ref_label} band")
        ax.plot(reference["strain"], reference["stress_MPa"], color="k", marker="o", markersize=3,
                linewidth=1.2, label=ref_label)
    for i, (d, run) in enumerate(zip(args.dirs, runs)):
        label = args.label[i] if i < len(args.label) else os.path.basename(os.path.normpath(d))
        stress_mpa = [s * 1e-6 for s in run["stress_Pa"]]
        (line,) = ax.plot(run["strain"], stress_mpa, linewidth=1.5, label=label)
        if not args.no_grip:
            ax.plot(run["grip_strain"], stress_mpa, linestyle="--", linewidth=1.0, color=line.get_color(),
                    label=f"{label} (grip strain)")
    ax.set_xlabel("engineering strain (-)")
    ax.set_ylabel("engineering stress (MPa)")
    ax.set_xlim(left=0.0, right=args.xmax)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()

    output = args.output or os.path.join(args.dirs[0], "stress_strain.png")
    save_png(fig, output)
    plt.close(fig)
    return output


def save_png(fig, output):
    """Save beside the target and rename, so a reader never sees a half-written PNG."""
    temp = f"{output}.tmp.{os.getpid()}"
    try:
        fig.savefig(temp, format="png")
        os.replace(temp, output)
    finally:
        if os.path.exists(temp):
            os.remove(temp)


def main(argv):
    args = parse_args(argv)
    try:
        plot(args)
    except InputError as e:
        print(f"plot_stress_strain: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
