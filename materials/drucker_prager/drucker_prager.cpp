#include "materials/drucker_prager/drucker_prager.hpp"

#include <cmath>

#include "materials/drucker_prager/return_map.hpp"
#include "periporo/base/multiversion.hpp"
#include "periporo/constitutive/hencky.hpp"

namespace periporo::drucker_prager {

namespace {

Mat3 load_be(const double* s) {
  Mat3 b;
  b << s[be_xx], s[be_xy], s[be_xz], s[be_xy], s[be_yy], s[be_yz], s[be_xz], s[be_yz], s[be_zz];
  return b;
}

void store_be(const Mat3& b, double* s) {
  s[be_xx] = b(0, 0);
  s[be_yy] = b(1, 1);
  s[be_zz] = b(2, 2);
  s[be_xy] = 0.5 * (b(0, 1) + b(1, 0));
  s[be_yz] = 0.5 * (b(1, 2) + b(2, 1));
  s[be_xz] = 0.5 * (b(0, 2) + b(2, 0));
}

PERIPORO_MULTIVERSION void update_batch(const StressUpdate& batch, const Parameters& p) {
  for (Size k = 0; k < batch.count; ++k) {
    const Index i = batch.points[k];
    double* s = batch.state + k * batch.state_stride;
    const Mat3& F = batch.F_new[i];
    const Mat3 f = F * batch.F_old[i].inverse();  // relative deformation gradient
    Mat3 trial = f * load_be(s) * f.transpose();
    trial = 0.5 * (trial + trial.transpose());
    const hencky::Principal pr = hencky::decompose(trial);
    const ReturnResult r = return_map(pr.log_strain, s[zeta], p);
    store_be(hencky::assemble((2.0 * r.elastic_log_strain).array().exp().matrix(), pr.axes), s);
    s[zeta] += r.plastic_multiplier;
    s[volumetric] += r.plastic_volumetric;
    s[yielded] = r.kind == Return::elastic ? 0.0 : 1.0;
    batch.P[i] = hencky::assemble(r.kirchhoff, pr.axes) * F.inverse().transpose();
  }
}

// sqrt(2/3) |dev E^p| with E^p = ln(C^p)/2, C^p = F^T (b^e)^-1 F: the path-independent
// equivalent plastic shear strain (numerics.md 3.8).
double equivalent_plastic_shear_strain(const Mat3& F, const Mat3& be) {
  const Mat3 Cp = F.transpose() * be.inverse() * F;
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
          {"yielded", 1, "1 if the last step was plastic"}};
}

void DruckerPrager::initialize_state(double* state, Size count) const {
  for (Size k = 0; k < count; ++k) {
    double* s = state + k * state_slots;
    s[be_xx] = s[be_yy] = s[be_zz] = 1.0;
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

std::vector<StateVariable> DruckerPrager::output_fields() const {
  return {{"equivalent_plastic_shear_strain", 1, "sqrt(2/3) |dev E^p|, E^p = ln(C^p)/2"},
          {"plastic_volumetric_strain", 1, "ln J^p, positive = dilation"},
          {"softening_variable", 1, "zeta (accumulated plastic multiplier)"},
          {"cohesion", 1, "current cohesion c(zeta), Pa"},
          {"yielded", 1, "1 if the last step was plastic, else 0"}};
}

void DruckerPrager::evaluate_output(const StressUpdate& batch, std::size_t field, double* values) const {
  for (Size k = 0; k < batch.count; ++k) {
    const double* s = batch.state + k * batch.state_stride;
    switch (field) {
      case 0: values[k] = equivalent_plastic_shear_strain(batch.F_new[batch.points[k]], load_be(s)); break;
      case 1: values[k] = s[volumetric]; break;
      case 2: values[k] = s[zeta]; break;
      case 3: values[k] = parameters_.cohesion(s[zeta]); break;
      default: values[k] = s[yielded]; break;
    }
  }
}

}  // namespace periporo::drucker_prager
