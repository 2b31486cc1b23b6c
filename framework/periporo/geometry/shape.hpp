// Solid geometry for building lattices and selecting regions: boxes, polygons,
// strips along polylines, circles (spheres in 3D), extrusions of a 2D section into 3D,
// and their unions and differences.
#pragma once

#include <memory>
#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

// Axis-aligned bounds in up to 3 dimensions (unused components are zero).
struct Bounds {
  Vec3 lower = Vec3::Constant(1e300);
  Vec3 upper = Vec3::Constant(-1e300);
  void include(const Bounds& other);
  bool empty() const { return lower.x() > upper.x(); }
};

class Shape {
 public:
  virtual ~Shape() = default;
  // p has `dimension` meaningful components (the rest zero).
  virtual bool contains(const Vec3& p) const = 0;
  virtual Bounds bounds() const = 0;
};

using ShapePtr = std::unique_ptr<Shape>;

ShapePtr make_box(const Vec3& lower, const Vec3& upper);
// Closed polygon in the x-y plane (2D only); vertices in order, either orientation.
ShapePtr make_polygon(std::vector<Eigen::Vector2d> vertices);
// Points within half_width of an open polyline in the x-y plane (2D only): a skin along
// a surface, e.g. the face of a slope.
ShapePtr make_strip(std::vector<Eigen::Vector2d> vertices, double half_width);
// Disk (2D) or ball (3D).
ShapePtr make_ball(const Vec3& centre, double radius);
// A 3D prism: the points (x, y, z) with y0 <= y <= y1 whose (x, z) lies in `section`, a
// 2D shape read in the x-z plane (its second coordinate is z). A plane-strain section
// (x horizontal, second axis up) becomes a 3D body of finite width along y, with z up.
ShapePtr make_extrusion(ShapePtr section, double y0, double y1);
ShapePtr make_union(std::vector<ShapePtr> parts);
// The first shape minus all the others.
ShapePtr make_difference(ShapePtr base, std::vector<ShapePtr> removed);

}  // namespace periporo
