#include "periporo/geometry/shape.hpp"

#include <algorithm>

namespace periporo {

void Bounds::include(const Bounds& other) {
  lower = lower.cwiseMin(other.lower);
  upper = upper.cwiseMax(other.upper);
}

namespace {

class Box final : public Shape {
 public:
  Box(const Vec3& lower, const Vec3& upper) : lower_(lower), upper_(upper) {}
  bool contains(const Vec3& p) const override {
    return (p.array() >= lower_.array()).all() && (p.array() <= upper_.array()).all();
  }
  Bounds bounds() const override { return {lower_, upper_}; }

 private:
  Vec3 lower_, upper_;
};

class Polygon final : public Shape {
 public:
  explicit Polygon(std::vector<Eigen::Vector2d> vertices) : v_(std::move(vertices)) {}
  // Even-odd crossing rule.
  bool contains(const Vec3& p) const override {
    bool inside = false;
    const std::size_t n = v_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const auto& a = v_[i];
      const auto& b = v_[j];
      if ((a.y() > p.y()) != (b.y() > p.y())) {
        const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        if (p.x() < x_cross) inside = !inside;
      }
    }
    return inside;
  }
  Bounds bounds() const override {
    Bounds b;
    for (const auto& v : v_) {
      const Vec3 p(v.x(), v.y(), 0.0);
      b.include({p, p});
    }
    return b;
  }

 private:
  std::vector<Eigen::Vector2d> v_;
};

class Ball final : public Shape {
 public:
  Ball(const Vec3& centre, double radius) : c_(centre), r_(radius) {}
  bool contains(const Vec3& p) const override { return (p - c_).squaredNorm() <= r_ * r_; }
  Bounds bounds() const override {
    return {c_ - Vec3::Constant(r_), c_ + Vec3::Constant(r_)};
  }

 private:
  Vec3 c_;
  double r_;
};

class Union final : public Shape {
 public:
  explicit Union(std::vector<ShapePtr> parts) : parts_(std::move(parts)) {}
  bool contains(const Vec3& p) const override {
    for (const auto& s : parts_)
      if (s->contains(p)) return true;
    return false;
  }
  Bounds bounds() const override {
    Bounds b;
    for (const auto& s : parts_) b.include(s->bounds());
    return b;
  }

 private:
  std::vector<ShapePtr> parts_;
};

class Difference final : public Shape {
 public:
  Difference(ShapePtr base, std::vector<ShapePtr> removed)
      : base_(std::move(base)), removed_(std::move(removed)) {}
  bool contains(const Vec3& p) const override {
    if (!base_->contains(p)) return false;
    for (const auto& s : removed_)
      if (s->contains(p)) return false;
    return true;
  }
  Bounds bounds() const override { return base_->bounds(); }

 private:
  ShapePtr base_;
  std::vector<ShapePtr> removed_;
};

// The section sees (x, z) as its (x, y).
class Extrusion final : public Shape {
 public:
  Extrusion(ShapePtr section, double y0, double y1) : section_(std::move(section)), y0_(y0), y1_(y1) {}
  bool contains(const Vec3& p) const override {
    return p.y() >= y0_ && p.y() <= y1_ && section_->contains(Vec3(p.x(), p.z(), 0.0));
  }
  Bounds bounds() const override {
    const Bounds s = section_->bounds();
    return {Vec3(s.lower.x(), y0_, s.lower.y()), Vec3(s.upper.x(), y1_, s.upper.y())};
  }

 private:
  ShapePtr section_;
  double y0_, y1_;
};

}  // namespace

ShapePtr make_box(const Vec3& lower, const Vec3& upper) {
  return std::make_unique<Box>(lower, upper);
}
namespace {
class Strip final : public Shape {
 public:
  Strip(std::vector<Eigen::Vector2d> v, double half_width) : vertices_(std::move(v)), half_width_(half_width) {
    for (const auto& p : vertices_) {
      bounds_.lower = bounds_.lower.cwiseMin(Vec3(p.x() - half_width_, p.y() - half_width_, 0));
      bounds_.upper = bounds_.upper.cwiseMax(Vec3(p.x() + half_width_, p.y() + half_width_, 0));
    }
  }
  bool contains(const Vec3& p) const override {
    const Eigen::Vector2d q(p.x(), p.y());
    for (std::size_t k = 0; k + 1 < vertices_.size(); ++k) {
      const Eigen::Vector2d a = vertices_[k], ab = vertices_[k + 1] - a;
      const double s = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((a + s * ab - q).norm() <= half_width_) return true;
    }
    return false;
  }
  Bounds bounds() const override { return bounds_; }

 private:
  std::vector<Eigen::Vector2d> vertices_;
  double half_width_;
  Bounds bounds_;
};
}  // namespace

ShapePtr make_strip(std::vector<Eigen::Vector2d> vertices, double half_width) {
  return std::make_unique<Strip>(std::move(vertices), half_width);
}

ShapePtr make_polygon(std::vector<Eigen::Vector2d> vertices) {
  return std::make_unique<Polygon>(std::move(vertices));
}
ShapePtr make_ball(const Vec3& centre, double radius) {
  return std::make_unique<Ball>(centre, radius);
}
ShapePtr make_extrusion(ShapePtr section, double y0, double y1) {
  return std::make_unique<Extrusion>(std::move(section), y0, y1);
}
ShapePtr make_union(std::vector<ShapePtr> parts) { return std::make_unique<Union>(std::move(parts)); }
ShapePtr make_difference(ShapePtr base, std::vector<ShapePtr> removed) {
  return std::make_unique<Difference>(std::move(base), std::move(removed));
}

}  // namespace periporo
