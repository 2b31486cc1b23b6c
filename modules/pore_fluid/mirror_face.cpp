#include "modules/pore_fluid/mirror_face.hpp"

#include <cmath>
#include <sstream>

#include "modules/pore_fluid/fluid_boundaries.hpp"
#include "periporo/base/error.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo::pore_fluid {

namespace {
ParameterSchema plane_schema() {
  ParameterSchema s;
  s.real_list("face_point", "m", "A point of the plane face. The face belongs just outside the body: half a "
                                 "spacing beyond the outermost points, where the body's cells end.")
      .length_is_dimension();
  s.real_list("face_normal", "", "Outward normal of the face (need not be of unit length).").length_is_dimension();
  return s;
}
}  // namespace

ParameterSchema DrainedFace::schema() {
  ParameterSchema s = plane_schema();
  s.string("pressure", "Pore pressure p_b (Pa) on the face, an expression of the reference position x, y (, z) "
                       "and the time t; '0' for a face drained at atmospheric pressure.")
      .default_value("0");
  return s;
}

const char* DrainedFace::summary() {
  return "A plane drained face just outside the body, p = p_b on it: the region's points near it complete "
         "their flow families with mirror images (odd reflection, second order; no layer of held points).";
}

ParameterSchema ImperviousFace::schema() { return plane_schema(); }

const char* ImperviousFace::summary() {
  return "A plane face with no flow across it (a symmetry plane of the flow): the region's points near it "
         "complete their flow families with mirror images (even reflection).";
}

MirrorFace::MirrorFace(const Parameters& p, Kind kind) : parameters_(p), kind_(kind) {}

void MirrorFace::bind(const SetupContext& context) {
  points_ = fluid_region(context, parameters_);
  const Model& m = context.model();
  dimension_ = m.dimension;
  const Size D = static_cast<Size>(dimension_);
  const auto& X0 = parameters_.real_list("face_point");
  const auto& n = parameters_.real_list("face_normal");
  double length = 0;
  for (Size d = 0; d < D; ++d) length += n[d] * n[d];
  length = std::sqrt(length);
  if (!(length > 0)) parameters_.fail("face_normal", "must not be zero");
  for (Size d = 0; d < D; ++d) {
    point_[d] = X0[d];
    normal_[d] = n[d] / length;
  }
  if (kind_ == Kind::drained) pressure_ = space_time_expression(parameters_, "pressure", dimension_);
  // The images are outside the body only if every point is inside the face; a face that
  // no point reaches would do nothing, which is a mistake in the scene, not a default.
  double nearest = HUGE_VAL;
  for (Index i : points_) {
    const double distance = signed_distance(m.reference_position.data() + D * static_cast<Size>(i));
    if (!(distance < 0)) {
      std::ostringstream why;
      why << "point " << context.model().global_id(static_cast<Size>(i)) << " of region '" << parameters_.string("region")
          << "' lies " << distance
          << " m outside the face (on the side of face_normal): the face must lie outside the region's points, "
             "half a spacing beyond the outermost ones";
      parameters_.fail("face_point", why.str());
    }
    nearest = std::min(nearest, -distance);
  }
  if (!(nearest < 0.5 * m.bond_weight_rule.cutoff())) {
    std::ostringstream why;
    why << "the nearest point of region '" << parameters_.string("region") << "' is " << nearest
        << " m inside the face, so no point has a mirror image within its horizon; the face belongs half a "
           "spacing ("
        << 0.5 * m.spacing << " m) beyond the outermost points";
    parameters_.fail("face_point", why.str());
  }
}

double MirrorFace::signed_distance(const double* X) const {
  double distance = 0;
  for (int d = 0; d < dimension_; ++d) distance += (X[d] - point_[d]) * normal_[d];
  return distance;
}

double MirrorFace::pressure(const double* foot, double t) const {
  if (kind_ == Kind::impervious) return 0.0;
  double arguments[4] = {0, 0, 0, 0};
  for (int d = 0; d < dimension_; ++d) arguments[d] = foot[d];
  arguments[dimension_] = t;
  try {
    return pressure_.evaluate(arguments);
  } catch (const ExpressionError& e) {
    throw RunError(parameters_.where().describe() + ": pressure: " + e.what());
  }
}

std::string MirrorFace::where() const { return parameters_.where().describe(); }

}  // namespace periporo::pore_fluid
