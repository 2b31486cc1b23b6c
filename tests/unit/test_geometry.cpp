// Lattice generation from shapes: counts follow from areas that are exact multiples of
// the cell, unions and differences combine as sets.
#include <catch2/catch.hpp>

#include "periporo/geometry/lattice.hpp"

using namespace periporo;

TEST_CASE("a box holds exactly its cells, in 2D and 3D") {
  LatticeSpec spec;
  spec.spacing = 0.1;
  auto box = make_box(Vec3(0, 0, 0), Vec3(1, 0.5, 0.3));
  spec.dimension = 2;
  CHECK(generate_lattice(spec, {box.get()}).size() == 50);
  spec.dimension = 3;
  CHECK(generate_lattice(spec, {box.get()}).size() == 150);
}

TEST_CASE("polygon, union and difference select the expected cells") {
  LatticeSpec spec;
  spec.dimension = 2;
  spec.spacing = 0.1;
  // Right triangle with legs 1: the diagonal x + y = 1 passes through no cell centre;
  // cells below it: 0 + 1 + ... + 9 = 45 ... centres (i+.5, j+.5)/10 with i + j + 1 < 10.
  auto triangle = make_polygon({{0, 0}, {1, 0}, {0, 1}});
  CHECK(generate_lattice(spec, {triangle.get()}).size() == 45);

  std::vector<ShapePtr> parts;
  parts.push_back(make_box(Vec3(0, 0, 0), Vec3(1, 1, 0)));
  parts.push_back(make_box(Vec3(0.5, 0.5, 0), Vec3(1.5, 1.5, 0)));
  auto both = make_union(std::move(parts));
  CHECK(generate_lattice(spec, {both.get()}).size() == 100 + 100 - 25);

  std::vector<ShapePtr> holes;
  holes.push_back(make_box(Vec3(0.2, 0.2, 0), Vec3(0.4, 0.4, 0)));
  auto frame = make_difference(make_box(Vec3(0, 0, 0), Vec3(1, 1, 0)), std::move(holes));
  CHECK(generate_lattice(spec, {frame.get()}).size() == 96);
}

TEST_CASE("the first body owns overlapping cells") {
  LatticeSpec spec;
  spec.dimension = 2;
  spec.spacing = 0.1;
  auto a = make_box(Vec3(0, 0, 0), Vec3(1, 1, 0));
  auto b = make_box(Vec3(0.5, 0, 0), Vec3(1.5, 1, 0));
  const auto points = generate_lattice(spec, {a.get(), b.get()});
  CHECK(points.size() == 150);
  CHECK(std::count(points.body.begin(), points.body.end(), 0) == 100);
}

TEST_CASE("an extrusion is its x-z section repeated along y") {
  LatticeSpec spec;
  spec.dimension = 3;
  spec.spacing = 0.1;
  // The triangle of the test above, now in the x-z plane, 0.3 deep in y: its 45 cells in
  // each of the 3 layers; none lies in the mirror triangle, which only x-y would fill.
  auto prism = make_extrusion(make_polygon({{0, 0}, {1, 0}, {0, 1}}), 0.0, 0.3);
  const auto points = generate_lattice(spec, {prism.get()});
  CHECK(points.size() == 3 * 45);
  CHECK(prism->contains(Vec3(0.2, 0.15, 0.7)));
  CHECK_FALSE(prism->contains(Vec3(0.2, 0.35, 0.7)));   // beyond 'to'
  CHECK_FALSE(prism->contains(Vec3(0.2, -0.05, 0.7)));  // before 'from'
  CHECK_FALSE(prism->contains(Vec3(0.7, 0.15, 0.7)));   // (x, z) outside the section
  const Bounds b = prism->bounds();
  CHECK(b.lower.isApprox(Vec3(0, 0, 0)));
  CHECK(b.upper.isApprox(Vec3(1, 0.3, 1)));
}
