#!/usr/bin/env bash
# usage: numbers.sh EXE SOURCE_DIR
# Runs the two shipped entry points a new user runs first and checks numbers they wrote
# against references that the program does not compute:
#  - the tutorial (elastic block between platens, undamped): the energy ledger balances
#    (kinetic + stored = work of the platens, a conserved quantity), the
#    two platens carry equal and opposite reactions (quasi-static: the 0.2 s ramp is six
#    P-wave transits), and the platen stress lies between the smooth-platen plane-strain
#    stiffness E' eps (less 10 % for the nonlocal surface softening of the free sides)
#    and the laterally confined one M eps, the bounds of a block between rough platens;
#  - the drained triaxial path (`periporo drive`): on the cone q = (a2 c + a1 p0) /
#    (1 - a1/3) with c = c0 + h zeta (outer cone, docs/theory.md 4.4), the reported
#    equivalent plastic shear strain equals zeta (coaxial path), and ln J^p = ln J - p/K.
set -u
exe=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$exe" run "$src/examples/tutorial/compression_block.xml" -o "$work/tutorial" --quiet || fail "tutorial run"
# The last rows: energy (kinetic stored stabilization external_work balance), reactions.
read -r kinetic stored stab external balance < <(tail -n 1 "$work/tutorial/energy.csv" | awk -F, '{print $3, $4, $5, $6, $7}')
read -r uy_top ry_top < <(tail -n 1 "$work/tutorial/top_platen_history.csv" | awk -F, '{print $4, $6}')
read -r ry_bottom < <(tail -n 1 "$work/tutorial/bottom_platen_history.csv" | awk -F, '{print $6}')
echo "tutorial: kinetic $kinetic, stored $stored, stabilisation $stab, work $external J/m, balance $balance"
echo "tutorial: top platen u_y $uy_top m, reactions $ry_top and $ry_bottom N/m"
awk -v k="$kinetic" -v s="$stored" -v g="$stab" -v w="$external" -v b="$balance" 'BEGIN {
  if (w <= 0) { print "no work done"; exit 1 }
  e = k + s - w;  # stored includes the stabilisation part g if (e < 0) e = -e;
  if (e > 1e-6 * w) { printf "energy does not balance: %g of %g\n", e, w; exit 1 }
  if (b < 0) b = -b; if (b > 1e-6 * w) { printf "reported balance %g of %g\n", b, w; exit 1 } }' ||
  fail "tutorial energy ledger"
awk -v u="$uy_top" -v t="$ry_top" -v r="$ry_bottom" 'BEGIN {
  K = 3.8e6; G = 2.2e6; M = K + 4 * G / 3; E = 4 * G * (K + G / 3) / M;  # plane strain
  eps = -u / 2; sigma = r / 1;                        # height 2 m, width 1 m
  if ((t + r) * (t + r) > 1e-4 * r * r) { printf "reactions differ: %g, %g\n", t, r; exit 1 }
  printf "platen stress / strain %g Pa: bounds %g (E'"'"' less 10 %%) .. %g (M)\n", sigma / eps, 0.9 * E, M;
  if (sigma / eps < 0.9 * E || sigma / eps > M) exit 1 }' || fail "tutorial platen stiffness outside its bounds"

"$exe" drive "$src/examples/material_point/triaxial_drucker_prager.xml" -o "$work/triaxial.csv" > /dev/null ||
  fail "triaxial drive"
# Columns by name, so a reordering of the output is caught as a missing column, not misread.
awk -F, 'NR == 1 { for (c = 1; c <= NF; ++c) col[$c] = c; next }
  { for (k in col) last[k] = $col[k] }
  END {
    split("p q log_strain_xx log_strain_yy log_strain_zz equivalent_plastic_shear_strain plastic_volumetric_strain softening_variable yielded", need, " ");
    for (n in need) if (!(need[n] in col)) { print "missing column " need[n]; exit 1 }
    pi = atan2(0, -1); phi = 35 * pi / 180; psi = 15 * pi / 180; p0 = 1e5; K = 3.8e6;
    a1 = 6 * sin(phi) / (3 - sin(phi)); a2 = 6 * cos(phi) / (3 - sin(phi));
    zeta = last["softening_variable"]; c = 2e4 - 2e4 * zeta; if (c < 8e3) c = 8e3;
    q = (a2 * c + a1 * p0) / (1 - a1 / 3);
    lnJ = last["log_strain_xx"] + last["log_strain_yy"] + last["log_strain_zz"];
    printf "triaxial: q %g against %g; eq. plastic shear strain %g, zeta %g; ln Jp %g against %g\n",
           last["q"], q, last["equivalent_plastic_shear_strain"], zeta, last["plastic_volumetric_strain"],
           lnJ - last["p"] / K;
    if (last["yielded"] != 1 || zeta < 0.1) { print "the path did not reach softening"; exit 1 }
    d = last["q"] - q; if (d < 0) d = -d; if (d > 1e-6 * q) exit 1;
    d = last["equivalent_plastic_shear_strain"] - zeta; if (d < 0) d = -d; if (d > 1e-8) exit 1;
    d = last["plastic_volumetric_strain"] - (lnJ - last["p"] / K); if (d < 0) d = -d; if (d > 1e-8) exit 1 }' \
  "$work/triaxial.csv" || fail "triaxial numbers"
echo "numbers: ok"
