#!/usr/bin/env python3
"""scripts/retrogression_stages.py on a scarp history built by hand, so that its stages
are known: sampled every 0.05 s, nothing moves before 1 s; the first block fails 5 m in
front of the crest at 1 s and the scarp steps back 0.75 m every 0.3 s until 4 s; a
standstill of 4 s with ringing 0.5 m below the scarp; steps from 8 s to 9.8 s; a single
0.75 m step at 13 s; steps from 16 s to 17.5 s. Read back from a landslide.csv."""
import math
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import retrogression_stages as rs  # noqa: E402

failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def scarp(t):
    def steps(start, stop):  # 0.75 m at start, start + 0.3, ... up to stop
        return 0.0 if t < start - 1e-9 else 0.75 * (1 + math.floor((min(t, stop) - start) / 0.3 + 1e-9))
    if t < 1 - 1e-9:
        return math.nan
    value = -5 + steps(1.3, 4.0) + steps(8.0, 10.0) + (0.75 if t >= 13 - 1e-9 else 0) + steps(16.0, 17.5)
    return value - 0.5 if 5 < t < 6 or 11 < t < 12 else value


times = [0.05 * k for k in range(401)]
with tempfile.TemporaryDirectory() as folder:
    with open(pathlib.Path(folder) / "landslide.csv", "w") as f:
        f.write("step,time,kinetic_energy,retrogression,run_out,max_displacement\n")
        for k, t in enumerate(times):
            f.write(f"{k},{t!r},0,{scarp(t)!r},0,0\n")
    t, r = rs.history(folder)

found = rs.stages(t, r, 2.0, 2.25)
expected = [(1.0, 4.0, -5.0, 2.5), (8.0, 9.8, 2.5, 7.75), (16.0, 17.5, 8.5, 13.0)]
check(len(found) == 3 and all(all(abs(a - b) < 1e-9 for a, b in zip(f, e)) for f, e in zip(found, expected)),
      f"three stages with their times and retreats: {found}")
check(len(rs.stages(t, r, 2.0, 0)) == 4, "the single step counts once no minimum retreat is asked")
check(len(rs.stages(t, r, 3.5, 2.25)) == 2, "a pause of 3.5 s: only the 4 s standstill separates")
check(len(rs.stages(t, r, 5.0, 2.25)) == 1, "a pause of 5 s: one stage")
check(rs.stages(t, [math.nan] * len(t), 2.0, 2.25) == [], "no movement, no stage")
sys.exit(1 if failures else 0)
