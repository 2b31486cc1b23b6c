#!/usr/bin/python3
"""Undrained (phi = 0) limit-equilibrium factor of safety of the Sainte-Monique slope
geometry (examples/sainte_monique/sainte_monique.xml) by the ordinary method of
circular slips: FS = c L R / M_w, with L the arc length in the soil, R the radius and
M_w the moment of the sliding mass's weight about the centre; the lowest FS over a grid
of circles that stay above the rigid base (y >= 0). An independent check on how
unstable the slope is, not a part of the program.

usage: slope_limit_equilibrium.py [--below-toe D] [c0 ...]   (default 35e3 30e3 25e3, D = 0)
"""
import math
import sys

H, angle, plateau, erosion, front = 17.0, 24.0, 335.0, 3.0, 60.0
below_toe = 0.0
if len(sys.argv) > 2 and sys.argv[1] == "--below-toe":
    below_toe = float(sys.argv[2])
    del sys.argv[1:3]
gamma = 1480 * 9.81
t = math.tan(math.radians(angle))
crest, foot = plateau, plateau + (H - erosion) / t


def surface(x):
    """Ground height at x (the layer under the toe, or 0, beyond the eroded face)."""
    if x <= crest:
        return below_toe + H
    if x <= foot:
        return below_toe + H - (x - crest) * t
    return below_toe if x <= foot + front else 0.0


def factor(c, xc, yc, R, n=300):
    # Circle intersects the ground: integrate over x the soil column between the arc
    # (lower branch) and the surface.
    x0, x1 = xc - R, xc + R
    moment, length = 0.0, 0.0
    dx = (x1 - x0) / n
    prev = None
    for k in range(n + 1):
        x = x0 + k * dx
        yb = yc - math.sqrt(max(R * R - (x - xc) ** 2, 0.0))
        top = surface(x)
        inside = yb < top
        if yb < -1e-9 and inside:
            return math.inf  # cuts into the rigid base
        if inside:
            h = top - yb
            w = 0.5 if k in (0, n) else 1.0
            moment += w * gamma * h * dx * (xc - x)  # the mass left of the centre drives (counterclockwise slide to the right)
            if prev is not None:
                length += math.hypot(dx, yb - prev)
        prev = yb if inside else None
    if moment <= 0 or length < 1.0:  # no driving moment, or a graze
        return math.inf
    return c * length * R / moment


def search(c):
    best = (math.inf, None)
    for xc in [crest - 20 + 1.0 * i for i in range(60)]:
        for yc in [below_toe + H + 2.0 * j for j in range(1, 40)]:
            for R in [yc - 0.01 * k * yc for k in range(0, 60)]:
                if R <= 0:
                    continue
                fs = factor(c, xc, yc, R)
                if fs < best[0]:
                    best = (fs, (xc, yc, R))
    return best


if __name__ == "__main__":
    print(f"layer below the toe: {below_toe} m")
    for c in [float(a) for a in sys.argv[1:]] or [35e3, 30e3, 25e3]:
        fs, circle = search(c)
        print(f"c0 = {c/1e3:.0f} kPa: FS = {fs:.3f} (circle centre {circle[0]:.1f}, {circle[1]:.1f} m, radius {circle[2]:.1f} m)")
