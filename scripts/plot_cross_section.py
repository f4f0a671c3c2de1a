#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Cross-section map of one element field of a demcp VTU frame (paper Figs. 6b, 6c).

The elements of a thin slab through the specimen's middle, normal to --axis, drawn as discs coloured
by the field (scalar fields; a vector or tensor field is shown by its magnitude). The specimen axis is
z, so --axis x or y cuts along it and --axis z across it. The colour scale stops at the 99th
percentile so that a few broken-off elements do not wash out the map (--vmax overrides).

    python3 scripts/plot_cross_section.py FRAME.vtu [--field d2min] [--axis x]
        [--thickness METRES] [--vmax V] [--log] [--title TEXT] [--out PNG]

Fields: those of the frame (d2min, d2min_affine, shear_strain, volumetric_strain, coordination, ...;
`demcp fields` output adds cage_size, cage_broken). Exit code 2 for a missing or foreign frame or
an unknown field.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from demcp_vtu import InputError, read_vtu  # noqa: E402
from plot_stress_strain import save_png  # noqa: E402

AXES = {"x": 0, "y": 1, "z": 2}
LABELS = {
    "d2min": "D$^2_{min}$, local best fit (m$^2$)",
    "d2min_affine": "D$^2_{min}$ against the macroscopic F (m$^2$)",
    "shear_strain": "von Mises shear strain of the cage (-)",
    "volumetric_strain": "volumetric strain tr(E)/3 (-)",
}


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("frame", metavar="FRAME.vtu")
    p.add_argument("--field", default="d2min")
    p.add_argument("--axis", choices=AXES, default="x", help="normal of the slab (default x: the x=middle plane)")
    p.add_argument("--thickness", type=float, help="slab thickness in m (default: 2 mean element radii)")
    p.add_argument("--vmax", type=float, help="top of the colour scale (default: 99th percentile)")
    p.add_argument("--log", action="store_true", help="logarithmic colour scale")
    p.add_argument("--title", help="figure title (default: the frame and field)")
    p.add_argument("--out", help="PNG to write (default: FRAME_<field>_<axis>.png beside the frame)")
    return p.parse_args(argv)


def slab(frame, field, axis, thickness=None):
    """(in-plane coordinates (k, 2), radii (k,), values (k,), plane labels) of the slab's elements."""
    if field not in frame.point_fields:
        raise InputError(f"no field '{field}' in the frame (has: {', '.join(sorted(frame.point_fields))})")
    values = np.asarray(frame.point_fields[field], dtype=float)
    if values.ndim > 1:
        values = np.linalg.norm(values, axis=1)
    x = frame.points
    radius = frame.point_fields.get("radius", np.full(len(x), 1.0))
    a = AXES[axis]
    middle = 0.5 * (x[:, a].min() + x[:, a].max())
    half = 0.5 * (thickness if thickness else 2.0 * float(np.mean(radius)))
    keep = np.abs(x[:, a] - middle) <= half
    plane = [k for k in range(3) if k != a]
    if a == 2:
        plane = [0, 1]
    else:
        plane = [plane[0], 2]  # the specimen axis z upwards
    return x[keep][:, plane], radius[keep], values[keep], ["xyz"[k] for k in plane]


def draw(ax, frame, field, axis, thickness=None, vmax=None, log=False):
    """Draws the slab on ax and returns the mappable for a colour bar."""
    from matplotlib.collections import EllipseCollection
    from matplotlib.colors import LogNorm, Normalize

    xy, r, v, names = slab(frame, field, axis, thickness)
    if len(v) == 0:
        raise InputError("the slab holds no elements")
    top = vmax if vmax else float(np.percentile(v, 99)) or float(v.max()) or 1.0
    if log:
        positive = v[v > 0]
        low = float(np.percentile(positive, 1)) if len(positive) else top * 1e-6
        norm = LogNorm(vmin=min(low, top / 10), vmax=top, clip=True)
        v = np.where(v > 0, v, norm.vmin)
    else:
        norm = Normalize(vmin=min(0.0, float(v.min())), vmax=top, clip=True)
    mm = 1e3
    discs = EllipseCollection(2 * r * mm, 2 * r * mm, 0, units="xy", offsets=xy * mm, offset_transform=ax.transData,
                              cmap="viridis", norm=norm)
    discs.set_array(v)
    ax.add_collection(discs)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel(f"{names[0]} (mm)")
    ax.set_ylabel(f"{names[1]} (mm)")
    return discs


def main(argv):
    args = parse_args(argv)
    try:
        frame = read_vtu(args.frame)
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(4.5, 7) if args.axis != "z" else (6, 5), dpi=120)
        mappable = draw(ax, frame, args.field, args.axis, args.thickness, args.vmax, args.log)
        fig.colorbar(mappable, ax=ax, label=LABELS.get(args.field, args.field), shrink=0.8)
        ax.set_title(args.title or f"{os.path.basename(args.frame)}: {args.field}, slab normal to {args.axis}", fontsize=9)
        fig.tight_layout()
        out = args.out or f"{os.path.splitext(args.frame)[0]}_{args.field}_{args.axis}.png"
        save_png(fig, out)
        plt.close(fig)
    except InputError as e:
        print(f"plot_cross_section: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
