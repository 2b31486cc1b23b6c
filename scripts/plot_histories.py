#!/usr/bin/python3
"""Plots the CSV histories of a periporo run folder as PNG files beside them.

usage: plot_histories.py RUN_FOLDER | PATH.csv

- every *_history.csv (region_history output): reaction force against mean displacement,
  one panel per component (the loading curve);
- energy.csv (energy_history output): kinetic, stored and external work against time,
  and the balance kinetic + stored - external work;
- a *_path.csv of `periporo drive`: q and the volumetric strain against the axial strain.
"""
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def plot_region(path):
    data = read(path)
    # Only the components that move (a platen pushed along y has u_x = 0 throughout).
    axes = [k[-1] for k in data if k.startswith("reaction_")
            and max(data["mean_u" + k[-1]]) - min(data["mean_u" + k[-1]]) > 0]
    axes = axes or [k[-1] for k in data if k.startswith("reaction_")]
    fig, panels = plt.subplots(1, len(axes), figsize=(5 * len(axes), 4), squeeze=False)
    for panel, a in zip(panels[0], axes):
        panel.plot(data["mean_u" + a], [r / 1e3 for r in data["reaction_" + a]], "-")
        panel.set_xlabel(f"mean displacement u_{a} (m)")
        panel.set_ylabel(f"reaction R_{a} (kN, per m thickness in 2D)")
        panel.grid(True, alpha=0.3)
    fig.suptitle(path.stem.replace("_history", ""))
    fig.tight_layout()
    out = path.with_suffix(".png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_energy(path):
    data = read(path)
    fig, ax = plt.subplots(figsize=(6, 4))
    for key in ("kinetic", "stored", "external_work", "balance"):
        ax.plot(data["time"], data[key], label=key)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("energy (J, per m thickness in 2D)")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    out = path.with_suffix(".png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_path(path):
    data = read(path)
    axial = [-e for e in data["log_strain_xx"]]
    volumetric = [a + b + c for a, b, c in zip(data["log_strain_xx"], data["log_strain_yy"],
                                               data["log_strain_zz"])]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 7), sharex=True)
    top.plot(axial, [q / 1e3 for q in data["q"]])
    top.set_ylabel("q (kPa)")
    bottom.plot(axial, volumetric)
    bottom.set_ylabel("volumetric log strain (dilation > 0)")
    bottom.set_xlabel("axial log strain (compression > 0)")
    for a in (top, bottom):
        a.grid(True, alpha=0.3)
    fig.suptitle(path.stem)
    fig.tight_layout()
    out = path.with_suffix(".png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    target = pathlib.Path(sys.argv[1])
    if target.suffix == ".csv":
        print("wrote", plot_path(target))
        return
    folder = target
    made = [plot_region(p) for p in sorted(folder.glob("*_history.csv"))]
    if (folder / "energy.csv").exists():
        made.append(plot_energy(folder / "energy.csv"))
    for m in made:
        print("wrote", m)


if __name__ == "__main__":
    main()
