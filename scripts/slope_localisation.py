#!/usr/bin/env python3
"""Does a slope run's layer localise? Reads the last point table of each run folder
(points/points_*.csv with x, y, Xx, Xy and equivalent_plastic_shear_strain) and prints:

- along the top row of the lattice: the largest gap between neighbours (m and dx) and the
  largest height step between them (a crack or a band through the layer opens one);
- over the lattice columns that moved by more than 1 m: the largest ratio of a column's
  mean equivalent plastic shear strain (over its height, the two rows next to the base
  left out) to the mean over the 10 m of columns around it (1.0: uniform thinning).

usage: slope_localisation.py RUN_FOLDER...   (docs/examples/sainte_monique.md, rounds 3-4)
"""
import pathlib
import sys

import numpy as np


def last_table(run):
    tables = sorted(pathlib.Path(run, "points").glob("points_*.csv"))
    if not tables:
        sys.exit(f"{run}: no points/points_*.csv")
    return np.genfromtxt(tables[-1], delimiter=",", names=True)


def top_row(d, dx):
    top = np.isclose(d["Xy"], d["Xy"].max())
    order = np.argsort(d["Xx"][top])
    x, y = d["x"][top][order], d["y"][top][order]
    return np.diff(x).max(), np.abs(np.diff(y)).max()


def column_ratio(d, dx):
    columns = np.unique(d["Xx"])
    means, moved = [], []
    for c in columns:
        in_column = d["Xx"] == c
        above_base = in_column & (d["Xy"] > 2 * dx)
        means.append(d["equivalent_plastic_shear_strain"][above_base].mean() if above_base.any() else np.nan)
        moved.append(np.abs(d["x"][in_column] - c).max() > 1)
    means, moved = np.array(means), np.array(moved)
    keep = moved & ~np.isnan(means)
    values = means[keep]
    half = int(round(5 / dx))
    if len(values) <= 2 * half:
        return float("nan")
    around = np.convolve(values, np.ones(2 * half + 1) / (2 * half + 1), mode="same")
    return (values[half:-half] / around[half:-half]).max()


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for run in sys.argv[1:]:
        d = last_table(run)
        dx = np.min(np.diff(np.unique(d["Xx"])))
        gap, step = top_row(d, dx)
        print(f"{run}: dx {dx:g} m; top row: largest gap {gap:.2f} m ({gap / dx:.2f} dx), largest height step "
              f"{step:.2f} m; largest column strain / 10 m mean {column_ratio(d, dx):.2f}")


if __name__ == "__main__":
    main()
