// A rigid plane with Coulomb friction, treated kinematically (docs/theory.md 6.3, in the
// style of Bardenhagen et al. 2000): a point whose gap g = (x - x_b).n - r0 closes is
// put back on the plane, its approaching normal velocity is removed (Delta v_n = -v_n)
// and its tangential velocity is reduced by at most mu |Delta v_n|: it sticks when
// |v_t| <= mu |Delta v_n|, otherwise it slides with the Coulomb bound on the tangential
// impulse. A receding point separates freely. Applied after the drift (to v_{n+1/2},
// taking back the part of the drift that the removed velocity made, so that a sticking
// point does not creep) and after the second kick (to v_{n+1}); no penalty stiffness,
// so the stable time step is unchanged.
//
// Slip weakening (residual_friction, weakening_slip): mu falls linearly from `friction`
// to the residual over a slip d_r, mu(s) = mu_r + (mu - mu_r) max(0, 1 - s/d_r), the
// plane standing for a thin weak layer whose strength is lost by shearing (the
// quasi-horizontal band of a spread). The slip s of a point is its tangential
// displacement from the reference configuration, |u - (u.n) n|: the plane keeps no
// history, so checkpoints and restarts need nothing more, but a point that slides back
// regains strength (the slip of a slide's base is monotone).
#include <algorithm>
#include <cmath>

#include "periporo/base/parallel.hpp"
#include "periporo/base/registry.hpp"
#include "periporo/interfaces/boundary_condition.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo {
namespace {

class FrictionalPlane final : public BoundaryCondition {
 public:
  explicit FrictionalPlane(const Parameters& p)
      : parameters_(p),
        friction_(p.real("friction")),
        residual_friction_(p.has("residual_friction") ? p.real("residual_friction") : friction_),
        weakening_slip_(p.has("weakening_slip") ? p.real("weakening_slip") : 0) {
    if (p.has("residual_friction") != p.has("weakening_slip"))
      p.fail(p.has("residual_friction") ? "weakening_slip" : "residual_friction",
             "missing: residual_friction and weakening_slip go together");
    if (residual_friction_ > friction_)
      p.fail("residual_friction", "must not exceed friction (the plane weakens with slip)");
    normal_ = to_vector(p.real_list("normal"));
    if (normal_.norm() == 0) p.fail("normal", "must not be the zero vector");
    normal_.normalize();
    origin_ = to_vector(p.real_list("point"));
  }
  static ParameterSchema schema() {
    ParameterSchema s;
    s.real_list("point", "m", "A point of the plane.").length_is_dimension();
    s.real_list("normal", "", "Unit normal of the plane pointing into the body (normalised if not unit).")
        .length_is_dimension();
    s.real("friction", "", "Coulomb friction coefficient mu (0: smooth).").non_negative();
    s.real("residual_friction", "", "Slip weakening: mu falls linearly with a point's slip from friction to "
                                    "this residual value, reached after weakening_slip (default: no weakening).")
        .non_negative()
        .optional();
    s.real("weakening_slip", "m", "Slip over which mu falls to residual_friction; the slip of a point is "
                                  "its tangential displacement from the reference configuration.")
        .positive()
        .optional();
    s.real("offset", "m", "Contact distance r0 of a point from the plane (default: half the spacing, "
                          "the half-cell the point stands for).")
        .non_negative()
        .optional();
    return s;
  }
  static const char* summary() {
    return "Rigid plane with Coulomb friction (kinematic contact): points can slide, stick or separate.";
  }

  void bind(const SetupContext& context) override {
    points_ = context.region(parameters_).points;
    dimension_ = context.model().dimension;
    offset_ = parameters_.has("offset") ? parameters_.real("offset") : 0.5 * context.model().spacing;
    tolerance_ = 1e-9 * context.model().spacing;
  }
  bool prescribes_motion() const override { return true; }

  // End of step: the velocity alone (the positions are final).
  void impose_motion(Model& m, double /*t*/) const override { correct(m, 0.0); }
  void correct_drift(Model& m, double /*t*/, double dt) const override { correct(m, dt); }
  // A point on the plane is held in every direction (normal force, friction).
  void mark_supported(const Model& m, std::vector<char>& supported) const override {
    for (Index i : points_)
      if (gap(m, i) <= tolerance_)
        for (int d = 0; d < dimension_; ++d) supported[static_cast<Size>(dimension_) * i + static_cast<Size>(d)] = 1;
  }

 private:
  // The points' impulses summed over the owners (reproducibly, on any number of ranks).
  Vec3 support_force(const Model& m) const override {
    if (!(step_ > 0)) return Vec3::Zero();
    return m.region_sum(points_, [&](Index i) { return impulse_[static_cast<Size>(i)]; }) / step_;
  }

  // dt > 0 (after the drift): also put penetrating points back on the plane and take
  // back the tangential drift dt * (removed tangential velocity). The velocity changes of
  // both corrections of a step, times the points' masses, are the impulse of the plane.
  void correct(Model& m, double dt) const {
    impulse_.resize(m.point_count(), Vec3::Zero());
    if (dt > 0) step_ = dt;  // the first correction of a step
    // Each point changes only its own entries: a parallel loop (the plane often holds
    // every point of the body, region="all").
    parallel_for_chunks(points_.size(), [&](Size begin, Size end) {
      for (Size k = begin; k < end; ++k) correct_point(m, points_[k], dt);
    });
  }

  void correct_point(Model& m, Index i, double dt) const {
    const Size D = static_cast<Size>(dimension_);
    if (dt > 0) impulse_[static_cast<Size>(i)] = Vec3::Zero();
    const double gap = this->gap(m, i);
    if (gap > tolerance_) return;
    Vec3 u = m.point_vector(m.displacement, i);
    if (gap < 0 && dt > 0) u -= gap * normal_;  // back onto the plane
    Vec3 v = m.point_vector(m.velocity, i);
    const double vn = v.dot(normal_);
    if (vn < 0) {
      const Vec3 tangential = v - vn * normal_;
      const double slip = tangential.norm();
      const double bound = friction_at(u) * (-vn);
      const Vec3 kept = tangential * (slip > bound ? (slip - bound) / slip : 0.0);
      u -= dt * (tangential - kept);
      impulse_[static_cast<Size>(i)] += (m.density[static_cast<Size>(i)] * m.volume[static_cast<Size>(i)]) * (kept - v);
      v = kept;
    }
    for (Size d = 0; d < D; ++d) {
      m.displacement[D * i + d] = u[static_cast<Eigen::Index>(d)];
      m.velocity[D * i + d] = v[static_cast<Eigen::Index>(d)];
    }
  }

  // mu after the slip s = |u_t|, the tangential displacement from the reference.
  double friction_at(const Vec3& u) const {
    if (weakening_slip_ == 0) return friction_;
    const double slip = (u - u.dot(normal_) * normal_).norm();
    return residual_friction_ + (friction_ - residual_friction_) * std::max(0.0, 1 - slip / weakening_slip_);
  }

  double gap(const Model& m, Index i) const {
    const Vec3 x = m.point_vector(m.reference_position, i) + m.point_vector(m.displacement, i);
    return (x - origin_).dot(normal_) - offset_;
  }

  static Vec3 to_vector(const std::vector<double>& v) {
    Vec3 r = Vec3::Zero();
    for (std::size_t d = 0; d < v.size(); ++d) r[static_cast<Eigen::Index>(d)] = v[d];
    return r;
  }

  Parameters parameters_;
  double friction_, residual_friction_, weakening_slip_;  // weakening_slip_ 0: no weakening
  Vec3 normal_ = Vec3::Zero(), origin_ = Vec3::Zero();
  std::vector<Index> points_;
  int dimension_ = 2;
  double offset_ = 0, tolerance_ = 0;
  // The last step's impulse on each point (all the model's points, zero outside the
  // region) and the step's length, kept by the const corrections.
  mutable std::vector<Vec3> impulse_;
  mutable double step_ = 0;
};

const BuiltinRegistration registration([](Registry& r) {
  r.boundary.add<FrictionalPlane>("frictional_plane", Ranks::several);
});

}  // namespace
}  // namespace periporo
