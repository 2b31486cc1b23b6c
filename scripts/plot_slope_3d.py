#!/usr/bin/python3
"""Figures of a 3D slope-failure run (examples/sainte_monique/sainte_monique_3d.xml):
the profiles and histories of plot_slope.py (from the landslide output, the slab seen
from the side), and the point fields of the VTK snapshots in two views: the vertical
section at the middle of the width (the points whose reference y lies within dx/2 of
it) and the ground seen from above (each point drawn in its deformed x-y position, the
highest last).

usage: plot_slope_3d.py RUN_FOLDER [--out PREFIX] [--window X0 X1] [--title TEXT]
                        [--field RETROGRESSION RUN_OUT] [--snapshots NAME]

Reads NAME.pvd (default: snapshots) and the .vtu or .pvtu files it lists, with the
fields displacement and equivalent_plastic_shear_strain. Writes PREFIX_profiles.png,
PREFIX_history.png, PREFIX_section_FIELD.png and PREFIX_plan_displacement_magnitude.png
(default PREFIX: RUN_FOLDER/slope).
"""
import pathlib
import xml.etree.ElementTree as ET

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

import plot_slope  # noqa: E402


def read_snapshot(path):
    reader = vtk.vtkXMLPUnstructuredGridReader() if path.suffix == ".pvtu" else vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    x = vtk_to_numpy(grid.GetPoints().GetData())
    u = vtk_to_numpy(data.GetArray("displacement"))
    strain = data.GetArray("equivalent_plastic_shear_strain")
    return {"x": x, "X": x - u, "u": u,
            "equivalent_plastic_shear_strain": vtk_to_numpy(strain) if strain else np.zeros(len(x))}


def snapshots(folder, name):
    tree = ET.parse(folder / f"{name}.pvd")
    return [(float(d.get("timestep")), folder / d.get("file")) for d in tree.iter("DataSet")]


def plot_section(snaps, prefix, window, title):
    first = snaps[0][1]
    ys = np.unique(np.round(first["X"][:, 1], 6))
    dx = float(np.min(np.diff(ys))) if len(ys) > 1 else 1.0
    middle = ys[len(ys) // 2]
    for field, label, cap in plot_slope.FIELDS:
        panels = []
        for t, s in snaps:
            keep = np.abs(s["X"][:, 1] - middle) < 0.5 * dx
            v = np.linalg.norm(s["u"], axis=1) if field == "displacement_magnitude" else s[field]
            panels.append((t, s["x"][keep, 0], s["x"][keep, 2], v[keep]))
        plot_slope.draw_panels(panels, dx, window, label, f"{title}: {label}, section at y = {middle:.4g} m",
                               f"{prefix}_section_{field}.png", cap)


def plot_plan(snaps, prefix, window, title):
    t, s = snaps[-1]
    order = np.argsort(s["x"][:, 2])  # the highest drawn last: the ground seen from above
    x, u = s["x"][order], np.linalg.norm(s["u"][order], axis=1)
    width = float(np.ptp(s["X"][:, 1])) or 1.0
    ys = np.unique(np.round(s["X"][:, 1], 6))
    dx = float(np.min(np.diff(ys))) if len(ys) > 1 else 1.0
    marker = (0.9 * dx * 720.0 / (window[1] - window[0])) ** 2  # one cell wide at this figure's scale
    fig, ax = plt.subplots(figsize=(11, 1.2 + 9.0 * width / (window[1] - window[0])))
    sc = ax.scatter(x[:, 0], x[:, 1], c=u, s=marker, marker="s", cmap="viridis", linewidths=0)
    ax.set_xlim(*window)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.colorbar(sc, ax=ax, label="displacement magnitude (m)")
    ax.set_title(f"{title}: the ground seen from above at t = {t:.3g} s", fontsize=10)
    fig.tight_layout()
    out = f"{prefix}_plan_displacement_magnitude.png"
    fig.savefig(out, dpi=130)
    print("wrote", out)


def main():
    ap = plot_slope.argument_parser(__doc__, "3D slope")
    ap.add_argument("--snapshots", default="snapshots")
    args = ap.parse_args()
    prefix, collapses, field, window = plot_slope.frame(args)
    plot_slope.plot_profiles(args.folder, prefix, window, args.title, field)
    plot_slope.plot_history(args.folder, prefix, args.title, collapses, energy_unit="kJ")
    snaps = [(t, read_snapshot(path)) for t, path in snapshots(args.folder, args.snapshots)]
    plot_section(snaps, prefix, window, args.title)
    plot_plan(snaps, prefix, window, args.title)


if __name__ == "__main__":
    main()
