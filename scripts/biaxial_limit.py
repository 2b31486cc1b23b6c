#!/usr/bin/env python3
"""The plane-strain biaxial benchmark (benchmarks/biaxial/mohr_coulomb_biaxial.xml)
against the Mohr-Coulomb limit and the homogeneous material-point path.

usage: python3 scripts/biaxial_limit.py RUN_FOLDER [DRIVE_CSV]
  RUN_FOLDER: the output of `periporo run` (top_platen, left_side and right_side
  histories); DRIVE_CSV: the output of `periporo drive` for the same material
  (default RUN_FOLDER/drive.csv). Prints, against the axial log strain, the axial
  stress F / W (platen force over the current width from the sides' mean displacement),
  its error against the Mohr-Coulomb limit sigma_1 = N sigma_3 + 2 c sqrt(N), and the
  material point's axial Cauchy stress at the same strain; then the peak.
"""
import csv
import math
import os
import sys

COHESION, FRICTION_DEG, CELL_PRESSURE, WIDTH, HEIGHT = 2e4, 30.0, 1e5, 0.5, 1.0


def mohr_coulomb_limit(sigma3):
    n = math.tan(math.pi / 4 + math.radians(FRICTION_DEG) / 2) ** 2
    return n * sigma3 + 2 * COHESION * math.sqrt(n)


def history(folder, region):
    with open(os.path.join(folder, region + "_history.csv")) as f:
        return list(csv.DictReader(f))


def drive_path(path):
    """(axial log strain, axial Cauchy stress, lateral Cauchy stress), compression positive."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    axial = "xx" if abs(float(rows[-1]["log_strain_xx"])) > abs(float(rows[-1]["log_strain_yy"])) else "yy"
    lateral = "yy" if axial == "xx" else "xx"
    out = []
    for r in rows:
        J = float(r["F_xx"]) * float(r["F_yy"]) * float(r["F_zz"])
        out.append((float(r["log_strain_" + axial]), -float(r["tau_" + axial]) / J, -float(r["tau_" + lateral]) / J))
    return out


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    drive = drive_path(sys.argv[2] if len(sys.argv) > 2 else os.path.join(folder, "drive.csv"))
    loading = [p for p in drive if p[2] >= 0.999 * CELL_PRESSURE]  # after the consolidation
    limit = mohr_coulomb_limit(CELL_PRESSURE)
    print(f"Mohr-Coulomb limit sigma_1 = {limit / 1e3:.2f} kPa at sigma_3 = {CELL_PRESSURE / 1e3:g} kPa")
    rows = []
    for top, left, right in zip(history(folder, "top_platen"), history(folder, "left_side"),
                                history(folder, "right_side")):
        width = WIDTH + float(right["mean_ux"]) - float(left["mean_ux"])
        strain = math.log(1 + float(top["mean_uy"]) / HEIGHT)
        stress = abs(float(top["reaction_y"])) / width
        point = min(loading, key=lambda p: abs(p[0] - strain)) if strain < 0 else None
        rows.append((float(top["time"]), strain, stress, point))
    print("time_s,log_axial_strain,axial_stress_kPa,error_vs_limit,material_point_kPa,its_limit_kPa")
    for t, e, s, p in rows[:: max(1, len(rows) // 20)] + [rows[-1]]:
        mp = f"{p[1] / 1e3:.1f},{mohr_coulomb_limit(p[2]) / 1e3:.1f}" if p else ","
        print(f"{t:.3f},{e:.4f},{s / 1e3:.1f},{s / limit - 1:+.4f},{mp}")
    peak = max(rows, key=lambda r: r[2])
    print(f"peak {peak[2] / 1e3:.1f} kPa at log axial strain {peak[1]:.4f}: {100 * (peak[2] / limit - 1):+.2f} % "
          f"against the limit")


if __name__ == "__main__":
    main()
