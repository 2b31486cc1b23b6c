#!/usr/bin/python3
"""Loading curves of example 1 against the continuum prediction.

usage: plot_shear_bands.py OUT.png BIFURCATION.csv LABEL=RUN_FOLDER [LABEL=RUN_FOLDER ...]

BIFURCATION.csv comes from `build/bin/shear_bands_study bifurcation FILE`: the scene's
material on the homogeneous plane-strain biaxial path, with the platen force of a
homogeneous 1 m x 2 m specimen and the least acoustic-tensor determinant. Each run
folder holds the top_platen_history.csv of `periporo run examples/shear_bands/shear_bands.xml`.
The plot marks where the homogeneous material first allows a band (determinant <= 0).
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
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    if len(sys.argv) < 4 or any("=" not in a for a in sys.argv[3:]):
        sys.exit(__doc__)
    out, bifurcation = pathlib.Path(sys.argv[1]), read(sys.argv[2])
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for arg in sys.argv[3:]:
        label, folder = arg.split("=", 1)
        run = read(pathlib.Path(folder) / "top_platen_history.csv")
        ax.plot([-u for u in run["mean_uy"]], [-r / 1e3 for r in run["reaction_y"]], label=label)
    ax.plot(bifurcation["platen_displacement"], [f / 1e3 for f in bifurcation["platen_force"]], "k--",
            label="homogeneous specimen (material point)")
    onset = next((u for u, d in zip(bifurcation["platen_displacement"], bifurcation["acoustic_determinant"])
                  if d <= 0), None)
    if onset is not None:
        ax.axvline(onset, color="grey", linestyle=":", label=f"continuum bifurcation, u = {onset:.3f} m")
    ax.set_xlabel("platen displacement u_y (m)")
    ax.set_ylabel("platen reaction (kN per m thickness)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
