#!/usr/bin/python3
"""The stages of retrogression of slope runs for several pauses: how much the count of
collapses on the scarp depends on the `landslide` output's stage_pause
(docs/examples/sainte_monique.md, sixth round). A transcription of retrogression_stages
(modules/landslide/landslide_measures.cpp), written apart from it, so that a run's
landslide.csv can be recounted without a rerun.

usage: retrogression_stages.py RUN_FOLDER... --min-retreat M [--pause S...]
  --min-retreat: the output's stage_min_retreat, by default the horizon (3.015 dx)
"""
import argparse
import csv
import math
import pathlib


def stages(times, retrogression, pause, min_retreat):
    """[(start, end, from, to)]: the advances of the scarp, one stage while each follows
    the one before within `pause`; stages retreating less than min_retreat left out. The
    first value opens the first stage, from itself."""
    found = []
    scarp = math.nan
    last = 0.0
    for t, r in zip(times, retrogression):
        if math.isnan(r):
            continue
        if math.isnan(scarp):
            found.append([t, t, r, r])
        elif r > scarp:
            if t - last >= pause:
                found.append([t, t, scarp, r])
            found[-1][1], found[-1][3] = t, r
        else:
            continue
        scarp, last = r, t
    return [tuple(s) for s in found if s[3] - s[2] >= min_retreat]


def history(folder):
    with open(pathlib.Path(folder) / "landslide.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return [float(r["time"]) for r in rows], [float(r["retrogression"]) for r in rows]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+")
    ap.add_argument("--min-retreat", type=float, required=True, help="m")
    ap.add_argument("--pause", type=float, nargs="+", default=[1, 1.5, 2, 3, 4], help="s")
    args = ap.parse_args()
    print("| run | " + " | ".join(f"{p:g} s" for p in args.pause) + " |")
    print("|---" * (len(args.pause) + 1) + "|")
    runs = [(pathlib.Path(folder).name, *history(folder)) for folder in args.folders]
    for name, t, r in runs:
        counts = [len(stages(t, r, p, args.min_retreat)) for p in args.pause]
        print(f"| {name} | " + " | ".join(str(c) for c in counts) + " |")
    shown = 2.0 if 2.0 in args.pause else args.pause[0]
    for name, t, r in runs:
        print(f"\n{name}, pause {shown:g} s:")
        for start, end, a, b in stages(t, r, shown, args.min_retreat):
            print(f"  {start:.2f}-{end:.2f} s: retrogression {a:.2f} -> {b:.2f} m")

if __name__ == "__main__":
    main()
