#!/usr/bin/python3
"""Figures of a slope-failure run (examples/sainte_monique): ground surface profiles,
the kinetic energy with the detected collapses and the retrogression / run-out
histories, and the point fields at the snapshot times in the deformed configuration.

usage: plot_slope.py RUN_FOLDER [--out PREFIX] [--window X0 X1] [--title TEXT]
                     [--field RETROGRESSION RUN_OUT]

--field marks the field's extent on the profiles: the back scarp RETROGRESSION m behind
the initial crest and the front RUN_OUT m beyond the initial front (default: the 1994
Sainte-Monique spread, about 100 m and 50 m; "0 0" leaves them out).

Reads surface_profiles.csv, landslide.csv, landslide_summary.txt and the point_table
snapshots (points_index.csv, points/*.csv) that the scene writes. Writes
PREFIX_profiles.png, PREFIX_history.png, PREFIX_equivalent_plastic_shear_strain.png and
PREFIX_displacement_magnitude.png (default PREFIX: RUN_FOLDER/slope).
"""
import argparse
import csv
import math
import pathlib
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def summary_values(folder):
    text = (folder / "landslide_summary.txt").read_text()
    crest = float(re.search(r"initial crest x = ([-\d.e+]+)", text).group(1))
    front = float(re.search(r"initial front x = ([-\d.e+]+)", text).group(1))
    collapses = [float(t) for t in re.findall(r"^  t = ([-\d.e+]+) s, kinetic", text, re.M)]
    return crest, front, collapses


def plot_profiles(folder, prefix, window, title, field=None):
    data = rows(folder / "surface_profiles.csv")
    times = sorted({float(r["time"]) for r in data})
    fig, ax = plt.subplots(figsize=(11, 3.6))
    for t in times:
        pts = [(float(r["x"]), float(r["height"])) for r in data if float(r["time"]) == t]
        pts = [p for p in pts if window[0] <= p[0] <= window[1]]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], label=f"t = {t:.3g} s", lw=1.2)
    if field:
        for x, what in ((field[0], "field back scarp"), (field[1], "field front")):
            ax.axvline(x, color="grey", ls="--", lw=0.8)
            ax.text(x, ax.get_ylim()[0], " " + what, fontsize=7, va="bottom", color="grey")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("ground surface (m)")
    ax.set_xlim(*window)
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=8, ncol=3)
    ax.set_title(title + ": ground surface profiles")
    fig.tight_layout()
    out = f"{prefix}_profiles.png"
    fig.savefig(out, dpi=130)
    print("wrote", out)


def plot_history(folder, prefix, title, collapses, energy_unit="kJ/m"):
    data = rows(folder / "landslide.csv")
    t = [float(r["time"]) for r in data]
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    a.plot(t, [float(r["kinetic_energy"]) / 1e3 for r in data], color="k", lw=1)
    for c in collapses:
        a.axvline(c, color="tab:red", lw=0.8, ls="--")
    a.set_ylabel(f"kinetic energy ({energy_unit})")
    a.set_title(title + ": kinetic energy (dashed: detected collapses)")
    retro = [float(r["retrogression"]) if r["retrogression"] not in ("nan", "-nan") else math.nan for r in data]
    b.plot(t, retro, label="retrogression (crest to back scarp)")
    b.plot(t, [float(r["run_out"]) for r in data], label="run-out (front advance)")
    b.set_xlabel("time (s)")
    b.set_ylabel("m")
    b.legend(fontsize=8)
    fig.tight_layout()
    out = f"{prefix}_history.png"
    fig.savefig(out, dpi=130)
    print("wrote", out)


def plot_fields(folder, prefix, window, title):
    index = rows(folder / "points_index.csv")
    snaps = []
    for r in index:
        table = rows(folder / r["file"])
        snaps.append((float(r["time"]), table))
    for field, label in (("equivalent_plastic_shear_strain", "equivalent plastic shear strain"),
                         ("displacement_magnitude", "displacement magnitude (m)")):
        values = []
        for _, table in snaps:
            if field == "displacement_magnitude":
                values.append([math.hypot(float(p["displacement_x"]), float(p["displacement_y"])) for p in table])
            else:
                values.append([float(p[field]) for p in table])
        # The lattice spacing from the reference positions, for a marker one cell wide.
        xs = sorted({round(float(p["Xx"]), 6) for p in snaps[0][1]})
        dx = min(b - a for a, b in zip(xs, xs[1:])) if len(xs) > 1 else 1.0
        marker = (0.9 * dx * 560.0 / (window[1] - window[0])) ** 2
        top = max(max(v) for v in values) or 1.0
        if field == "equivalent_plastic_shear_strain":
            top = min(top, 1.0)
        fig, axes = plt.subplots(len(snaps), 1, figsize=(11, 1.6 * len(snaps) + 0.8), sharex=True)
        axes = axes if len(snaps) > 1 else [axes]
        for ax, (t, table), v in zip(axes, snaps, values):
            x = [float(p["x"]) for p in table]
            y = [float(p["y"]) for p in table]
            sc = ax.scatter(x, y, c=v, s=marker, vmin=0, vmax=top, cmap="viridis", marker="s", linewidths=0)
            ax.set_xlim(*window)
            ax.set_ylim(-1, 20)
            ax.set_aspect("equal")
            ax.set_ylabel(f"t = {t:.3g} s", fontsize=8)
            ax.tick_params(labelsize=7)
        axes[-1].set_xlabel("x (m)")
        fig.colorbar(sc, ax=axes, shrink=0.8, label=label)
        fig.suptitle(f"{title}: {label}", fontsize=10)
        out = f"{prefix}_{field}.png"
        fig.savefig(out, dpi=130)
        print("wrote", out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder", type=pathlib.Path)
    ap.add_argument("--out")
    ap.add_argument("--window", nargs=2, type=float)
    ap.add_argument("--title", default="slope")
    ap.add_argument("--field", nargs=2, type=float, default=(100.0, 50.0))
    args = ap.parse_args()
    prefix = args.out or str(args.folder / "slope")
    crest, front, collapses = summary_values(args.folder)
    field = (crest - args.field[0], front + args.field[1]) if any(args.field) else None
    window = args.window or (crest - max(100, 1.2 * args.field[0]), front + max(50, 1.2 * args.field[1]))
    plot_profiles(args.folder, prefix, window, args.title, field)
    plot_history(args.folder, prefix, args.title, collapses)
    plot_fields(args.folder, prefix, window, args.title)


if __name__ == "__main__":
    main()
