// Regular lattice generation: one material point at the centre of every cell of side dx
// whose centre lies inside a body. Bodies are tried in order; the first that contains a
// cell centre owns the point.
#pragma once

#include <vector>

#include "periporo/geometry/shape.hpp"

namespace periporo {

struct LatticeSpec {
  int dimension = 2;
  double spacing = 0;  // dx
  Vec3 origin = Vec3::Zero();  // a lattice node: cell centres sit at origin + (k + 1/2) dx
  double jitter = 0;           // random offset of each point, as a fraction of dx (tests)
  unsigned seed = 1;
};

struct LatticePoints {
  std::vector<double> position;  // dimension components per point
  std::vector<int> body;         // index of the owning body
  Size size() const { return body.size(); }
};

LatticePoints generate_lattice(const LatticeSpec& spec, const std::vector<const Shape*>& bodies);

}  // namespace periporo
