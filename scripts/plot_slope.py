#!/usr/bin/python3
"""Figures of a slope-failure run (examples/sainte_monique): ground surface profiles,
the kinetic energy with the detected collapses and the retrogression / run-out
histories (the stages of retrogression shaded), and the point fields at the snapshot
times in the deformed configuration.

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
    # The stages of retrogression (the scarp's retreats between standstills), shaded.
    summary = (folder / "landslide_summary.txt").read_text()
    stages = re.findall(r"^  from t = ([-\d.e+]+) s to ([-\d.e+]+) s", summary, re.M)
    for k, (start, end) in enumerate(stages):
        b.axvspan(float(start), float(end), color="tab:green", alpha=0.15, lw=0,
                  label="retrogression stages" if k == 0 else None)
    b.set_xlabel("time (s)")
    b.set_ylabel("m")
    b.legend(fontsize=8)
    fig.tight_layout()
    out = f"{prefix}_history.png"
    fig.savefig(out, dpi=130)
    print("wrote", out)


def draw_panels(panels, dx, window, label, suptitle, out, cap=None):
    """One panel per snapshot (t, x, height, value), each point a square one cell wide,
    on one colour scale (capped at `cap`)."""
    marker = (0.9 * dx * 560.0 / (window[1] - window[0])) ** 2
    top = max(max(v) for _, _, _, v in panels) or 1.0
    if cap is not None:
        top = min(top, cap)
    fig, axes = plt.subplots(len(panels), 1, figsize=(11, 1.6 * len(panels) + 0.8), sharex=True)
    axes = list(axes) if len(panels) > 1 else [axes]
    for ax, (t, x, height, v) in zip(axes, panels):
        sc = ax.scatter(x, height, c=v, s=marker, vmin=0, vmax=top, cmap="viridis", marker="s", linewidths=0)
        ax.set_xlim(*window)
        ax.set_ylim(-1, 20)
        ax.set_aspect("equal")
        ax.set_ylabel(f"t = {t:.3g} s", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[-1].set_xlabel("x (m)")
    fig.colorbar(sc, ax=axes, shrink=0.8, label=label)
    fig.suptitle(suptitle, fontsize=10)
    fig.savefig(out, dpi=130)
    print("wrote", out)


FIELDS = (("equivalent_plastic_shear_strain", "equivalent plastic shear strain", 1.0),
          ("displacement_magnitude", "displacement magnitude (m)", None))


def plot_fields(folder, prefix, window, title):
    index = rows(folder / "points_index.csv")
    snaps = [(float(r["time"]), rows(folder / r["file"])) for r in index]
    # The lattice spacing from the reference positions, for a marker one cell wide.
    xs = sorted({round(float(p["Xx"]), 6) for p in snaps[0][1]})
    dx = min(b - a for a, b in zip(xs, xs[1:])) if len(xs) > 1 else 1.0
    for field, label, cap in FIELDS:
        panels = []
        for t, table in snaps:
            if field == "displacement_magnitude":
                v = [math.hypot(float(p["displacement_x"]), float(p["displacement_y"])) for p in table]
            else:
                v = [float(p[field]) for p in table]
            panels.append((t, [float(p["x"]) for p in table], [float(p["y"]) for p in table], v))
        draw_panels(panels, dx, window, label, f"{title}: {label}", f"{prefix}_{field}.png", cap)


def argument_parser(doc, title):
    """The options plot_slope.py and plot_slope_3d.py share."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder", type=pathlib.Path)
    ap.add_argument("--out")
    ap.add_argument("--window", nargs=2, type=float)
    ap.add_argument("--title", default=title)
    ap.add_argument("--field", nargs=2, type=float, default=(100.0, 50.0))
    return ap


def frame(args):
    """The output prefix, the collapse times, the field's extent and the plotted x window."""
    prefix = args.out or str(args.folder / "slope")
    crest, front, collapses = summary_values(args.folder)
    field = (crest - args.field[0], front + args.field[1]) if any(args.field) else None
    window = args.window or (crest - max(100, 1.2 * args.field[0]), front + max(50, 1.2 * args.field[1]))
    return prefix, collapses, field, window


def main():
    args = argument_parser(__doc__, "slope").parse_args()
    prefix, collapses, field, window = frame(args)
    plot_profiles(args.folder, prefix, window, args.title, field)
    plot_history(args.folder, prefix, args.title, collapses)
    plot_fields(args.folder, prefix, window, args.title)


if __name__ == "__main__":
    main()
