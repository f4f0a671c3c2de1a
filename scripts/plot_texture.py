#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Draw the pole figures and inverse pole figure of `demcp texture` (its texture.json; docs/texture.md).

Four panels: the {100}, {110} and {111} pole figures (equal-area projection of the upper hemisphere,
the tensile axis at the centre, the sample axes named on the rim) and the inverse pole figure of the
tensile axis on the standard triangle [001]-[101]-[111] (the same projection), each coloured by the
orientation density in multiples of a random distribution (m.r.d.), with the fibre fractions.

    python3 scripts/plot_texture.py TEXTURE.json [--out TEXTURE.png]

Exit code 2 (with a message) if the JSON is missing, unreadable or lacks a needed key.
"""
import argparse
import json
import math
import os
import sys

GRID_KEYS = ("nx", "ny", "x0", "x1", "y0", "y1", "mrd", "max_mrd")
FAMILIES = ("100", "110", "111")


class InputError(Exception):
    pass


def read_texture(path):
    try:
        with open(path, encoding="utf-8") as f:
            t = json.load(f)
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: not JSON: {e}") from None
    grids = [("pole_figures", t.get("pole_figures", {}).get(f)) for f in FAMILIES]
    grids.append(("inverse_pole_figure", t.get("inverse_pole_figure")))
    for name, g in grids:
        if not isinstance(g, dict) or any(k not in g for k in GRID_KEYS):
            raise InputError(f"{path}: no complete '{name}' grid (keys {', '.join(GRID_KEYS)}): "
                             "not written by demcp texture")
    for key in ("fibre_fractions", "random_fibre_fractions", "elements", "tensile_axis", "frame"):
        if key not in t:
            raise InputError(f"{path}: no '{key}': not written by demcp texture")
    return t


def density(np, g):
    """The m.r.d. grid (rows from the bottom). The cells outside the figure (null) next to it take the
    mean of their neighbours inside, so that the cells the outline cuts are drawn up to it."""
    a = np.array([[math.nan if v is None else v for v in row] for row in g["mrd"]], dtype=float)
    padded = np.pad(a, 1, constant_values=math.nan)
    inside = ~np.isnan(padded)
    total = np.zeros_like(a)
    count = np.zeros_like(a)
    for dj in (-1, 0, 1):
        for di in (-1, 0, 1):
            window = (slice(1 + dj, 1 + dj + a.shape[0]), slice(1 + di, 1 + di + a.shape[1]))
            total += np.where(inside[window], padded[window], 0.0)
            count += inside[window]
    edge = np.isnan(a) & (count > 0)
    a[edge] = total[edge] / count[edge]
    return np.ma.masked_invalid(a)


def equal_area(np, d):
    d = np.asarray(d, dtype=float)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    return d[..., :2] / np.sqrt(1.0 + d[..., 2:3])


def draw_grid(ax, np, g, vmax):
    return ax.imshow(density(np, g), origin="lower", extent=(g["x0"], g["x1"], g["y0"], g["y1"]),
                     cmap="viridis", vmin=0.0, vmax=vmax, interpolation="nearest")


def clip(ax, image, outline):
    """Shows the cells only inside the figure's outline (cells are drawn whole, the outline is exact)."""
    from matplotlib.patches import Polygon

    patch = Polygon(outline, closed=True, facecolor="none", edgecolor="none", transform=ax.transData)
    ax.add_patch(patch)
    image.set_clip_path(patch)


def pole_figure(ax, np, g, family, axes):
    image = draw_grid(ax, np, g, max(g["max_mrd"], 1.0))
    s = np.linspace(0, 2 * math.pi, 361)
    clip(ax, image, np.stack([np.cos(s), np.sin(s)], axis=1))
    ax.plot(np.cos(s), np.sin(s), "k-", lw=1)
    ax.plot([-1, 1], [0, 0], "k:", lw=0.5)
    ax.plot([0, 0], [-1, 1], "k:", lw=0.5)
    ax.text(1.04, 0, axes.get("horizontal", ""), ha="left", va="center")
    ax.text(0, 1.04, axes.get("vertical", ""), ha="center", va="bottom")
    ax.plot(0, 0, "k+", ms=8)
    ax.text(0.03, 0.03, axes.get("centre", ""), ha="left", va="bottom", fontsize=8)
    ax.set_title(f"{{{family}}} pole figure, max {g['max_mrd']:.3g} m.r.d.", fontsize=10)
    ax.set_xlim(-1.12, 1.12)
    ax.set_ylim(-1.12, 1.12)
    return image


def inverse_pole_figure(ax, np, g, axis):
    image = draw_grid(ax, np, g, max(g["max_mrd"], 1.0))
    # The triangle: [001]-[101] and [001]-[111] are straight through the centre, [101]-[111] is the
    # great circle z = x.
    y = np.linspace(0, 1 / math.sqrt(3), 100)
    c = np.sqrt((1 - y * y) / 2)
    arc = equal_area(np, np.stack([c, y, c], axis=1))
    corners = {"001": (0, 0, 1), "101": (1, 0, 1), "111": (1, 1, 1)}
    p = {k: equal_area(np, v) for k, v in corners.items()}
    clip(ax, image, np.vstack([p["001"], arc]))
    ax.plot([p["001"][0], p["101"][0]], [p["001"][1], p["101"][1]], "k-", lw=1)
    ax.plot([p["001"][0], p["111"][0]], [p["001"][1], p["111"][1]], "k-", lw=1)
    ax.plot(arc[:, 0], arc[:, 1], "k-", lw=1)
    for k, (va, ha) in {"001": ("top", "right"), "101": ("top", "left"), "111": ("bottom", "left")}.items():
        ax.text(p[k][0], p[k][1], f"[{k}]", va=va, ha=ha)
    ax.set_title(f"inverse pole figure of {axis}, max {g['max_mrd']:.3g} m.r.d.", fontsize=10)
    ax.set_xlim(-0.06, g["x1"] + 0.08)
    ax.set_ylim(-0.06, g["y1"] + 0.06)
    return image


def plot(t, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axs = plt.subplots(1, 4, figsize=(17, 4.6), gridspec_kw={"width_ratios": [1, 1, 1, 1.1]})
    axes = t["pole_figures"].get("axes", {})
    for ax, family in zip(axs[:3], FAMILIES):
        image = pole_figure(ax, np, t["pole_figures"][family], family, axes)
        fig.colorbar(image, ax=ax, shrink=0.8, label="m.r.d.")
    image = inverse_pole_figure(axs[3], np, t["inverse_pole_figure"], t["tensile_axis"])
    fig.colorbar(image, ax=axs[3], shrink=0.8, label="m.r.d.")
    for ax in axs:
        ax.set_aspect("equal")
        ax.axis("off")
    f, r = t["fibre_fractions"], t["random_fibre_fractions"]
    tol = t.get("fibre_tolerance_deg", 15)
    fractions = ", ".join(f"<{k}> {f[k]:.3f} (random {r[k]:.3f})" for k in FAMILIES)
    gauge = t.get("gauge", {})
    fig.suptitle(f"{os.path.basename(t['frame'])}: {t['elements']} gauge elements "
                 f"({gauge.get('from_m', math.nan):.3g} to {gauge.get('to_m', math.nan):.3g} m along "
                 f"{t['tensile_axis']}); tensile axis within {tol:g}°: {fractions}", fontsize=10)
    fig.tight_layout()
    temp = f"{out}.tmp.{os.getpid()}"
    try:
        fig.savefig(temp, format="png", dpi=120)
        os.replace(temp, out)
    finally:
        if os.path.exists(temp):
            os.remove(temp)
    plt.close(fig)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("json", help="texture.json written by demcp texture")
    p.add_argument("--out", help="output PNG (default: the JSON's name with .png)")
    a = p.parse_args(argv)
    try:
        t = read_texture(a.json)
    except InputError as e:
        print(f"plot_texture.py: {e}", file=sys.stderr)
        return 2
    plot(t, a.out or os.path.splitext(a.json)[0] + ".png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
