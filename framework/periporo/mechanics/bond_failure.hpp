// Optional bond failure by critical stretch (the prototype microelastic brittle
// criterion of Silling and Askari 2005, applied to the bonds of the correspondence
// families): a bond whose stretch |y| / |xi| - 1 exceeds s_c breaks for good. A broken
// bond gets weight 0, so the shape tensor, the deformation gradient, the force state
// and the stabilisation of both its points no longer see it; the shape tensors of the
// points that lost bonds are recomputed in the same step. Both directions of a pair
// break together (their stretch is the same number).
#pragma once

#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Model;

// Breaks the bonds stretched beyond model.bond_failure.critical_stretch at the current
// positions and returns how many bond directions broke. A point left without bonds in
// enough directions for a shape tensor is detached: all its bonds break, its F and
// stress freeze, it carries no internal force and moves on as a free particle (under
// body forces, and frictional_plane if its region holds it). Shape tensors of the
// points that lost bonds are recomputed.
Size break_stretched_bonds(Model& m);

// Takes these points out of the body (an excavation, a block eroded away; a scene event):
// all their bonds break in both directions and they are marked removed, with zero
// velocity and acceleration, so that they stay where they were and carry nothing. Their
// neighbours' shape tensors are recomputed; a neighbour left without a usable family is
// detached as by bond failure. Returns how many bond directions broke here. Collective.
Size remove_points(Model& m, const std::vector<Index>& points);

// Peridynamic damage of point i: the share of its family's neighbour volume whose bond
// broke, sum of V_j over broken bonds / sum of V_j over the family (0: no bond broke,
// 1: every bond broke; 0 for a point without neighbours). Broken bonds stay in the
// family with weight 0; a family never holds a bond of weight 0 that did not break
// (discretization/bond_families.cpp drops them).
double damage(const Model& m, Size i);

// After a restart: model.detached from the bond weights (a point with no intact bond),
// judged by the owners (collective on several ranks).
void mark_detached_points(Model& m);

}  // namespace periporo
