#!/usr/bin/python3
"""Renders point fields of point_table snapshots as PNG contour pictures.

usage: plot_fields.py RUN_FOLDER FIELD [FIELD...] [--name points] [--out PREFIX]
                      [--titles "a,b,c"] [--symmetric]

Draws, for each FIELD, one panel per snapshot listed in NAME_index.csv: every point
as its cell in the deformed configuration (the square of side dx mapped by the point's
F when the snapshot has deformation_gradient columns), coloured by the field (same
colour scale across snapshots). FIELD may be a column of the snapshot CSV or
displacement_magnitude. Writes PREFIX_FIELD.png (default PREFIX: RUN_FOLDER/NAME).
"""
import argparse
import csv
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def column(table, field):
    if field == "displacement_magnitude":
        return [math.sqrt(x * x + y * y) for x, y in zip(table["displacement_x"], table["displacement_y"])]
    return table[field]


def spacing(table):
    xs = sorted(set(round(v, 9) for v in table["Xx"]))
    return min(b - a for a, b in zip(xs, xs[1:])) if len(xs) > 1 else 1.0


def cells(table, dx):
    """The deformed cell of every point: corners X +- dx/2 mapped by F (or a square)."""
    has_F = "deformation_gradient_xx" in table
    out = []
    for k, (x, y) in enumerate(zip(table["x"], table["y"])):
        if has_F:
            F = [[table["deformation_gradient_xx"][k], table["deformation_gradient_xy"][k]],
                 [table["deformation_gradient_yx"][k], table["deformation_gradient_yy"][k]]]
        else:
            F = [[1, 0], [0, 1]]
        corners = []
        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            dX, dY = a * dx / 2, b * dx / 2
            corners.append((x + F[0][0] * dX + F[0][1] * dY, y + F[1][0] * dX + F[1][1] * dY))
        out.append(Polygon(corners, closed=True))
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("folder")
    parser.add_argument("fields", nargs="+")
    parser.add_argument("--name", default="points")
    parser.add_argument("--out")
    parser.add_argument("--titles")
    parser.add_argument("--symmetric", action="store_true", help="colour scale symmetric about 0")
    args = parser.parse_args()
    folder = pathlib.Path(args.folder)
    with open(folder / f"{args.name}_index.csv", newline="") as f:
        index = list(csv.DictReader(f))
    tables = [read_table(folder / row["file"]) for row in index]
    titles = args.titles.split(",") if args.titles else [f"t = {float(r['time']):.3g} s" for r in index]
    dx = spacing(tables[0])
    prefix = pathlib.Path(args.out) if args.out else folder / args.name
    for field in args.fields:
        values = [column(t, field) for t in tables]
        finite = [v for vs in values for v in vs if math.isfinite(v)]
        lo, hi = min(finite), max(finite)
        if args.symmetric:
            lim = max(abs(lo), abs(hi))
            lo, hi = -lim, lim
        fig, axes = plt.subplots(1, len(tables), figsize=(3.2 * len(tables), 5.2), squeeze=False)
        for ax, table, vals, title in zip(axes[0], tables, values, titles):
            squares = cells(table, dx)
            patches = PatchCollection(squares, cmap="RdBu_r" if args.symmetric else "viridis",
                                      edgecolor="face", linewidth=0.2)
            patches.set_array([v if math.isfinite(v) else lo for v in vals])
            patches.set_clim(lo, hi)
            ax.add_collection(patches)
            ax.set_xlim(min(table["x"]) - dx, max(table["x"]) + dx)
            ax.set_ylim(min(table["y"]) - dx, max(table["y"]) + dx)
            ax.set_aspect("equal")
            ax.set_title(title, fontsize=9)
            ax.tick_params(labelsize=7)
        fig.colorbar(patches, ax=axes[0].tolist(), shrink=0.8, label=field)
        out = pathlib.Path(f"{prefix}_{field}.png")
        fig.savefig(out, dpi=110)
        plt.close(fig)
        print("wrote", out)


if __name__ == "__main__":
    main()
