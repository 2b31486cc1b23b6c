// Loads on a surface layer, applied as a body force in the outermost layer of points
// (numerics.md 5.2): b = t / h with h the layer thickness (default dx), plus a body
// force such as gravity.
//  - traction: dead load per reference area;
//  - pressure: follows the deformed surface; by Nanson's formula n da = J F^-T N dA, the
//    force per reference area is -p J F^-T N, with N the reference outward normal and F
//    the point's deformation gradient.
#include <cmath>
#include <sstream>

#include "periporo/base/registry.hpp"
#include "periporo/base/tensor.hpp"
#include "periporo/base/time_function.hpp"
#include "periporo/interfaces/boundary_condition.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo {
namespace {

class SurfaceLoad : public BoundaryCondition {
 public:
  explicit SurfaceLoad(const Parameters& p) : parameters_(p), function_(TimeFunction::from(p)) {}

  static ParameterSchema layer_schema() {
    ParameterSchema s;
    s.real("layer_thickness", "m", "Thickness h of the loaded layer (default: the spacing).")
        .positive()
        .optional();
    s.merge(TimeFunction::schema());
    return s;
  }

  void bind(const SetupContext& context) override {
    points_ = context.region(parameters_).points;
    dimension_ = context.model().dimension;
    thickness_ = parameters_.has("layer_thickness") ? parameters_.real("layer_thickness")
                                                    : context.model().spacing;
  }
  bool applies_force() const override { return true; }

 protected:
  Parameters parameters_;
  TimeFunction function_;
  std::vector<Index> points_;
  int dimension_ = 2;
  double thickness_ = 0;
};

class Traction final : public SurfaceLoad {
 public:
  explicit Traction(const Parameters& p) : SurfaceLoad(p), traction_(p.real_list("traction")) {}
  static ParameterSchema schema() {
    ParameterSchema s;
    s.real_list("traction", "Pa", "Force per reference area (dead load), one per dimension.")
        .length_is_dimension();
    s.merge(layer_schema());
    return s;
  }
  static const char* summary() {
    return "Dead traction on a surface layer, as the body force t/h.";
  }
  void add_force_density(Model& m, double t) const override {
    const double scale = function_.value(t) / thickness_;
    for (Index i : points_)
      for (int d = 0; d < dimension_; ++d)
        m.body_force[static_cast<Size>(dimension_) * i + static_cast<Size>(d)] += scale * traction_[static_cast<Size>(d)];
  }

 private:
  std::vector<double> traction_;
};

class Pressure final : public SurfaceLoad {
 public:
  explicit Pressure(const Parameters& p) : SurfaceLoad(p), pressure_(p.real("pressure")) {
    const auto& n = p.real_list("normal");
    normal_ = Vec3::Zero();
    for (std::size_t d = 0; d < n.size(); ++d) normal_[static_cast<Eigen::Index>(d)] = n[d];
    if (normal_.norm() == 0) p.fail("normal", "must not be the zero vector");
    normal_.normalize();
  }
  static ParameterSchema schema() {
    ParameterSchema s;
    s.real("pressure", "Pa", "Pressure (positive pushes into the body).");
    s.real_list("normal", "", "Outward unit normal of the surface in the reference "
                              "configuration (normalised if not unit).")
        .length_is_dimension();
    s.merge(layer_schema());
    return s;
  }
  static const char* summary() {
    return "Pressure on a surface layer that follows the deformed normal (J F^-T N).";
  }
  // The layer must be as thick as layer_thickness, or the total force would be wrong by
  // the ratio: a region two points deep with the default thickness dx doubles it.
  void bind(const SetupContext& context) override {
    SurfaceLoad::bind(context);
    const Model& m = context.model();
    double lo = 1e300, hi = -1e300;
    for (Index i : points_) {
      const double s = m.point_vector(m.reference_position, i).dot(normal_);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    const double layers = std::round((hi - lo) / m.spacing) + 1;
    if (std::abs(layers * m.spacing - thickness_) > 0.5 * m.spacing) {
      std::ostringstream msg;
      msg << "region '" << parameters_.string("region") << "' is " << layers
          << " point layers deep along the normal but the load is spread over a layer_thickness of "
          << thickness_ << " m: select one layer of points, or set layer_thickness = " << layers * m.spacing;
      parameters_.fail("region", msg.str());
    }
  }
  void add_force_density(Model& m, double t) const override {
    const double scale = -pressure_ * function_.value(t) / thickness_;
    for (Index i : points_) {
      const Vec3 area = cofactor(m.deformation_gradient[i]) * normal_;
      for (int d = 0; d < dimension_; ++d)
        m.body_force[static_cast<Size>(dimension_) * i + static_cast<Size>(d)] += scale * area[d];
    }
  }

 private:
  double pressure_;
  Vec3 normal_;
};

class BodyForce final : public BoundaryCondition {
 public:
  explicit BodyForce(const Parameters& p)
      : parameters_(p), acceleration_(p.real_list("acceleration")), function_(TimeFunction::from(p)) {}
  static ParameterSchema schema() {
    ParameterSchema s;
    s.real_list("acceleration", "m/s^2", "Body force per unit mass, e.g. '0 -9.81' for gravity.")
        .length_is_dimension();
    s.merge(TimeFunction::schema());
    return s;
  }
  static const char* summary() { return "Body force rho g on a region (gravity); region 'all' for the whole body."; }
  void bind(const SetupContext& context) override {
    points_ = context.region(parameters_).points;
    dimension_ = context.model().dimension;
  }
  bool applies_force() const override { return true; }
  void add_force_density(Model& m, double t) const override {
    const double scale = function_.value(t);
    for (Index i : points_)
      for (int d = 0; d < dimension_; ++d)
        m.body_force[static_cast<Size>(dimension_) * i + static_cast<Size>(d)] +=
            scale * m.density[i] * acceleration_[static_cast<Size>(d)];
  }

 private:
  Parameters parameters_;
  std::vector<double> acceleration_;
  TimeFunction function_;
  std::vector<Index> points_;
  int dimension_ = 2;
};

const BuiltinRegistration registration([](Registry& r) {
  r.boundary.add<Traction>("traction");
  r.boundary.add<Pressure>("pressure");
  r.boundary.add<BodyForce>("body_force");
});

}  // namespace
}  // namespace periporo
