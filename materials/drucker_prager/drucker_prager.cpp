#include "materials/drucker_prager/drucker_prager.hpp"

#include <algorithm>
#include <cmath>

#include "materials/drucker_prager/plane_strain_trials.hpp"
#include "materials/drucker_prager/return_map.hpp"
#include "periporo/base/multiversion.hpp"
#include "periporo/base/tensor.hpp"
#include "periporo/constitutive/hencky.hpp"
#include "periporo/constitutive/plane_strain.hpp"

namespace periporo::drucker_prager {

namespace {

Mat3 load_be(const double* s) { return load_symmetric(s + be_xx); }
void store_be(const Mat3& b, double* s) { store_symmetric(b, s + be_xx); }

// The material's parameters at one integration point: scaled where its strength varies.
Parameters local_parameters(const Parameters& p, const double* s) {
  return s[strength] == 1.0 ? p : p.with_strength_factor(s[strength]);
}

// Writes the step's end of the return into the state: zeta, ln J^p and the yielded flag.
PERIPORO_ALWAYS_INLINE void store_return(const ReturnResult& r, double* s) {
  s[zeta] += r.plastic_multiplier;
  s[volumetric] += r.plastic_volumetric;
  s[yielded] = r.kind == Return::elastic ? 0.0 : 1.0;
}

// docs/theory.md 4.2: f = F F_old^-1, trial b^e = f b^e f^T, the return on its principal
// log strains, b^e and tau assembled on the trial axes, P = tau F^-T.
PERIPORO_ALWAYS_INLINE void update_point(const Mat3& F, const Mat3& F_old, double* s, const Parameters& p,
                                         double dt, Mat3& P) {
  const Mat3 f = F * F_old.inverse();  // relative deformation gradient
  Mat3 trial = f * load_be(s) * f.transpose();
  trial = 0.5 * (trial + trial.transpose());
  const hencky::Principal pr = hencky::decompose(trial);
  const ReturnResult r = return_map(pr.log_strain, s[zeta], p, dt);
  // An elastic step keeps the trial b^e as it is (no exponentials: most integration
  // points of a run, and most bonds, are elastic).
  store_be(r.kind == Return::elastic ? trial
                                     : hencky::assemble((2.0 * r.elastic_log_strain).array().exp().matrix(), pr.axes),
           s);
  store_return(r, s);
  P = hencky::assemble(r.kirchhoff, pr.axes) * F.inverse().transpose();
}

// A point of lane l outside the cone: the return from its trial, then b^e and P
// assembled on the trial axes (docs/theory.md 4.6, eq. 4.4).
void return_from_trial(const PlaneTrials& t, Size l, double* s, const Parameters& p, double dt, Mat3& P) {
  Trial trial;
  trial.tau = Vec3(t.tau[0][l], t.tau[1][l], t.tau[2][l]);
  trial.p = t.mean[l];
  trial.s = trial.tau - Vec3::Constant(trial.p);
  trial.q = std::sqrt(t.q_squared[l]);
  const Vec3 log_strain(t.log_strain[0][l], t.log_strain[1][l], t.log_strain[2][l]);
  const ReturnResult r = plastic_return(log_strain, trial, s[zeta], p, dt);
  plane_strain::Principal axes;
  axes.values = Vec3(t.values[0][l], t.values[1][l], t.values[2][l]);
  axes.cos_2theta = t.cos_2theta[l];
  axes.sin_2theta = t.sin_2theta[l];
  const plane_strain::Symmetric be =
      r.kind == Return::elastic ? plane_strain::Symmetric{t.trial[0][l], t.trial[1][l], t.trial[2][l], t.trial[3][l]}
                                : plane_strain::assemble((2.0 * r.elastic_log_strain).array().exp().matrix(), axes);
  s[be_xx] = be.xx;
  s[be_yy] = be.yy;
  s[be_zz] = be.zz;
  s[be_xy] = be.xy;
  store_return(r, s);
  plane_strain::Block F;
  F.in_plane << t.F[xx][l], t.F[xy][l], t.F[yx][l], t.F[yy][l];
  F.zz = t.F[zz][l];
  P = plane_strain::first_piola(plane_strain::assemble(r.kirchhoff, axes), F);
}

// A point of lane l inside the cone: the trial is the answer.
PERIPORO_ALWAYS_INLINE void keep_trial(const PlaneTrials& t, Size l, double* s, Mat3& P) {
  s[be_xx] = t.trial[0][l];
  s[be_yy] = t.trial[1][l];
  s[be_xy] = t.trial[2][l];
  s[be_zz] = t.trial[3][l];
  s[yielded] = 0.0;
  P << t.P[xx][l], t.P[xy][l], 0.0, t.P[yx][l], t.P[yy][l], 0.0, 0.0, 0.0, t.P[zz][l];
}

bool is_plane(const Mat3& F, const Mat3& F_old, const double* s) {
  return plane_strain::is_block_diagonal(F) && plane_strain::is_block_diagonal(F_old) && s[be_yz] == 0 &&
         s[be_xz] == 0;
}

// Points first .. first + n of the batch into the lanes: plane[l] says whether lane l
// holds a plane-strain point (the others hold the identity). Returns whether any does.
PERIPORO_ALWAYS_INLINE bool load_run(const StressUpdate& batch, Size first, Size n, const Parameters& material,
                                     PlaneTrials& t, bool* plane) {
  bool any_plane = false;
  for (Size l = 0; l < trial_lanes; ++l) {
    const Size k = first + l;
    const double* s = batch.state + k * batch.state_stride;
    plane[l] = l < n && is_plane(batch.F_new[batch.points[k]], batch.F_old[batch.points[k]], s);
    if (plane[l]) load_lane(t, l, batch.F_new[batch.points[k]], batch.F_old[batch.points[k]], s, material);
    else load_identity(t, l, material);
    any_plane = any_plane || plane[l];
  }
  return any_plane;
}

// The points in runs of trial_lanes: the plane-strain ones take the vectorised trial
// (plane_strain_trials.hpp) and, outside the cone, the return from it; the others, and
// any whose trial b^e is not positive and finite, the general 3x3 update.
PERIPORO_MULTIVERSION void update_batch(const StressUpdate& batch, const Parameters& material) {
  PlaneTrials t;
  bool plane[trial_lanes];
  for (Size first = 0; first < batch.count; first += trial_lanes) {
    const Size n = std::min(trial_lanes, batch.count - first);
    if (load_run(batch, first, n, material, t, plane)) compute_trials(t, material);
    for (Size l = 0; l < n; ++l) {
      const Index i = batch.points[first + l];
      double* s = batch.state + (first + l) * batch.state_stride;
      const bool from_trial = plane[l] && t.regular[l] != 0;
      if (from_trial && t.inside[l] != 0) keep_trial(t, l, s, batch.P[i]);
      else if (from_trial) return_from_trial(t, l, s, local_parameters(material, s), batch.dt, batch.P[i]);
      else update_point(batch.F_new[i], batch.F_old[i], s, local_parameters(material, s), batch.dt, batch.P[i]);
    }
  }
}

// sqrt(2/3) |dev E^p| with E^p = ln(C^p)/2, C^p = F^T (b^e)^-1 F: the path-independent
// equivalent plastic shear strain (docs/theory.md 4.5). Relative to an initial state
// F^p_0 = (b^e_0)^-1/2: C^p = (b^e_0)^1/2 F^T (b^e)^-1 F (b^e_0)^1/2.
double equivalent_plastic_shear_strain(const Mat3& F, const Mat3& be, const Mat3& be0) {
  Mat3 Cp = F.transpose() * be.inverse() * F;
  if (!be0.isIdentity(0.0)) {
    Eigen::SelfAdjointEigenSolver<Mat3> initial(be0);
    const Mat3 root = initial.operatorSqrt();
    Cp = root * Cp * root;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (Cp + Cp.transpose()), Eigen::EigenvaluesOnly);
  const Vec3 E = 0.5 * eig.eigenvalues().array().log().matrix();
  return std::sqrt(2.0 / 3.0) * (E - Vec3::Constant(E.mean())).norm();
}

}  // namespace

DruckerPrager::DruckerPrager(const periporo::Parameters& p) : parameters_(parameters_from(p)) {}

const char* DruckerPrager::summary() {
  return "Finite-strain non-associated Drucker-Prager plasticity with linear cohesion softening "
         "to a residual value; Hencky elasticity, exponential-map return in principal log strains.";
}

std::vector<StateVariable> DruckerPrager::state_layout() const {
  return {{"elastic_left_cauchy_green", 6, "b^e (xx yy zz xy yz xz)"},
          {"softening_variable", 1, "zeta, accumulated plastic multiplier"},
          {"plastic_volumetric_strain", 1, "ln J^p accumulated, positive = dilation"},
          {"yielded", 1, "1 if the last step was plastic"},
          {"initial_elastic_left_cauchy_green", 6, "b^e_0 of the initial stress (identity if none)"},
          {"strength_factor", 1, "factor on the cohesion law of a spatially variable soil (1 if none)"}};
}

void DruckerPrager::initialize_state(double* state, Size count) const {
  for (Size k = 0; k < count; ++k) {
    double* s = state + k * state_slots;
    s[be_xx] = s[be_yy] = s[be_zz] = 1.0;
    s[be0_xx] = s[be0_yy] = s[be0_zz] = 1.0;
    s[strength] = 1.0;
  }
}

// b^e_0 of the elastic strain that carries tau_0 (hencky::strain_of_stress, docs/theory.md
// 6.4); the stress must lie inside the initial cone.
std::string DruckerPrager::set_initial_stress(double* s, const Mat3& kirchhoff) const {
  const hencky::ElasticStrain elastic = hencky::strain_of_stress(kirchhoff, parameters_.elastic);
  if (return_map(elastic.log_strain, s[zeta], local_parameters(parameters_, s)).kind != Return::elastic) {
    const Vec3& tau = elastic.principal_stress;
    return "the initial stress (principal " + std::to_string(tau[0]) + ", " + std::to_string(tau[1]) +
           ", " + std::to_string(tau[2]) + " Pa) lies outside the yield surface";
  }
  const Mat3 be = elastic.left_cauchy_green();
  store_be(be, s);
  store_symmetric(be, s + be0_xx);
  return {};
}

// The stress in the state is kept: set after an initial stress, a weak integration point
// may start outside its yield surface, and then yields in its first update.
std::string DruckerPrager::set_strength_factor(double* s, double factor) const {
  s[strength] = factor;
  return {};
}

// b^e is kept (it holds the stress); plastic strains are reported from here on:
// b^e_0 <- b^e, so that C^p = (b^e_0)^1/2 F^T (b^e)^-1 F (b^e_0)^1/2 = 1 at F = 1.
void DruckerPrager::re_reference_state(double* state, Size count) const {
  for (Size k = 0; k < count; ++k) {
    double* s = state + k * state_slots;
    for (Size c = 0; c < 6; ++c) s[be0_xx + c] = s[be_xx + c];
  }
}

void DruckerPrager::update_stress(const StressUpdate& batch) const { update_batch(batch, parameters_); }

bool DruckerPrager::stored_energy(const StressUpdate& batch, double* energy) const {
  for (Size k = 0; k < batch.count; ++k) {
    const Mat3 be = load_be(batch.state + k * batch.state_stride);
    energy[k] = hencky::energy(hencky::decompose(be).log_strain, parameters_.elastic);
  }
  return true;
}

// min(1, zeta / zeta_y) with zeta_y = c0 / G, the order of the elastic shear strain at
// yield: a point that has flowed by more than its elastic range counts as plastic, and
// stays so on elastic unloading (a flag of the last step alone chatters).
void DruckerPrager::yielding_indicator(const StressUpdate& batch, double* indicator) const {
  const double zeta_y = parameters_.c0 / parameters_.elastic.shear;
  for (Size k = 0; k < batch.count; ++k)
    indicator[k] = std::min(1.0, batch.state[k * batch.state_stride + zeta] / zeta_y);
}

std::vector<StateVariable> DruckerPrager::output_fields() const {
  return {{"equivalent_plastic_shear_strain", 1, "sqrt(2/3) |dev E^p|, E^p = ln(C^p)/2"},
          {"plastic_volumetric_strain", 1, "ln J^p, positive = dilation"},
          {"softening_variable", 1, "zeta (accumulated plastic multiplier)"},
          {"cohesion", 1, "current cohesion c(zeta) (with the strength factor; without a rate factor), Pa"},
          {"yielded", 1, "1 if the last step was plastic, else 0"},
          {"strength_factor", 1, "factor on the cohesion law (spatial variability; 1 if none)"}};
}

void DruckerPrager::evaluate_output(const StressUpdate& batch, std::size_t field, double* values) const {
  for (Size k = 0; k < batch.count; ++k) {
    const double* s = batch.state + k * batch.state_stride;
    switch (field) {
      case 0: values[k] = equivalent_plastic_shear_strain(batch.F_new[batch.points[k]], load_be(s),
                                                        load_symmetric(s + be0_xx));
        break;
      case 1: values[k] = s[volumetric]; break;
      case 2: values[k] = s[zeta]; break;
      case 3: values[k] = s[strength] * parameters_.cohesion(s[zeta]); break;
      case 4: values[k] = s[yielded]; break;
      default: values[k] = s[strength]; break;
    }
  }
}

}  // namespace periporo::drucker_prager
