#!/usr/bin/python3
"""Tables and work-precision plots from the CSV of benchmarks/verification/verification_study.

usage: plot_verification.py VERIFICATION.csv OUTPUT_DIR
Writes OUTPUT_DIR/verification_tables.md and OUTPUT_DIR/work_precision_<problem>.png.
"""
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    by_problem = defaultdict(list)
    for r in rows:
        by_problem[r["problem"]].append(r)
    lines = []
    for problem, runs in by_problem.items():
        lines.append(f"### {problem}\n")
        lines.append("| sweep | resolution | m | influence | C_s | yielding factor | jitter | computed | analytic | error | points | steps | wall (s) | rate |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        previous = None
        for r in runs:
            rate = ""
            if r["sweep"] == "resolution" and previous is not None:
                e0, e1 = float(previous["error"]), float(r["error"])
                n0, n1 = float(previous["resolution"]), float(r["resolution"])
                if e0 > 0 and e1 > 0:
                    rate = f"{math.log(e0 / e1) / math.log(n1 / n0):.2f}"
            if r["sweep"] == "resolution":
                previous = r
            lines.append(f"| {r['sweep']} | {r['resolution']} | {r['ratio']} | {r['influence']} | {r['stabilization']} | {r['yielding_factor']} | "
                         f"{r['jitter']} | {float(r['computed']):.5g} | {float(r['analytic']):.5g} | {float(r['error']):.3g} | "
                         f"{r['points']} | {r['steps']} | {float(r['wall_s']):.2f} | {rate} |")
        lines.append("")
        fig, ax = plt.subplots(figsize=(5.5, 4))
        groups = defaultdict(list)
        for r in runs:
            if r["sweep"] in ("resolution", "influence", "unstabilized", "yielding_factor_0"):
                groups[(r["influence"], r["stabilization"], r["yielding_factor"])].append(r)
        for (influence, cs, yf), g in sorted(groups.items()):
            g.sort(key=lambda r: float(r["wall_s"]))
            ax.loglog([float(r["wall_s"]) for r in g], [float(r["error"]) for r in g], "o-",
                      label=f"{influence}, C_s={cs}" + ("" if yf == "1" else f", yielding factor {yf}"))
        others = [r for r in runs if r["sweep"] in ("ratio", "stabilization")]
        for r in others:
            ax.loglog(float(r["wall_s"]), float(r["error"]), "kx")
            ax.annotate(f"m={float(r['ratio']):.0f}" if r["sweep"] == "ratio" else f"Cs={r['stabilization']}",
                        (float(r["wall_s"]), float(r["error"])), fontsize=6)
        ax.set_xlabel("wall time (s), 2-vCPU EPYC, 2 threads")
        ax.set_ylabel("relative error")
        ax.set_title(f"{problem}: work-precision")
        ax.legend(fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"work_precision_{problem}.png"), dpi=110)
        plt.close(fig)
    open(os.path.join(out, "verification_tables.md"), "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
