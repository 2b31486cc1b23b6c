#include "modules/pore_fluid/pore_fluid.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <sstream>

#include "modules/pore_fluid/bond_coupling.hpp"
#include "modules/pore_fluid/mirror_face.hpp"
#include "modules/pore_fluid/permeability.hpp"
#include "periporo/base/error.hpp"
#include "periporo/base/parallel.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/mechanics/bond_deformation_gradient.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo::pore_fluid {

namespace {
// cof(F) = J F^-T: the columns of F crossed pairwise.
Mat3 cofactor(const Mat3& F) {
  Mat3 C;
  C.col(0) = F.col(1).cross(F.col(2));
  C.col(1) = F.col(2).cross(F.col(0));
  C.col(2) = F.col(0).cross(F.col(1));
  return C;
}
}  // namespace

double biot_modulus(double porosity, double biot_coefficient, double fluid_bulk_modulus, double grain_bulk_modulus) {
  const double grains = std::isfinite(grain_bulk_modulus) ? (biot_coefficient - porosity) / grain_bulk_modulus : 0.0;
  return 1.0 / (porosity / fluid_bulk_modulus + grains);
}

PoreFluid::PoreFluid(const Parameters& p)
    : parameters_(p),
      mobility_(p.real("permeability") / p.real("fluid_viscosity")),
      alpha_(p.real("biot_coefficient")),
      fluid_density_(p.real("fluid_density")),
      safety_(p.real("safety_factor")) {
  if (p.is_auto("biot_modulus")) {
    if (!p.has("porosity")) p.fail("porosity", "is needed to compute biot_modulus = auto (or give biot_modulus)");
    const double n = p.real("porosity");
    const double Ks = p.has("grain_bulk_modulus") ? p.real("grain_bulk_modulus") : std::numeric_limits<double>::infinity();
    if (std::isfinite(Ks) && alpha_ < n)
      p.fail("biot_coefficient", "must be at least the porosity with compressible grains (1/M = n/K_f + (alpha - n)/K_s > 0)");
    biot_modulus_ = pore_fluid::biot_modulus(n, alpha_, p.real("fluid_bulk_modulus"), Ks);
  } else {
    if (p.has("grain_bulk_modulus")) p.fail("grain_bulk_modulus", "is not used when biot_modulus is given (it sets M directly)");
    if (p.has("porosity") && p.string("permeability_law") == "constant")
      p.fail("porosity", "is used only by biot_modulus = auto and permeability_law = kozeny_carman; here it would do nothing");
    biot_modulus_ = p.real("biot_modulus");
  }
  if (p.string("permeability_law") == "kozeny_carman") {
    if (!p.has("porosity")) p.fail("permeability_law", "kozeny_carman needs the initial porosity (attribute porosity)");
    kozeny_carman_porosity_ = p.real("porosity");
  }
}

ParameterSchema PoreFluid::schema() {
  ParameterSchema s;
  s.real("permeability", "m^2", "Intrinsic permeability k (hydraulic conductivity K = k rho_f g / mu_f); 0: no flow "
                                "(undrained everywhere).")
      .non_negative();
  s.real("fluid_viscosity", "Pa s", "Dynamic viscosity mu_f of the pore fluid (water at 20 C: 1e-3).")
      .positive()
      .default_value("1e-3");
  s.real("biot_coefficient", "", "Biot coefficient alpha in sigma = sigma' - alpha p 1 (1: incompressible grains).")
      .greater_than(0)
      .at_most(1)
      .default_value("1");
  s.real_or_auto("biot_modulus", "Pa", "Biot modulus M (p = -alpha M ln J with no flow); auto: from "
                                       "1/M = n/K_f + (alpha - n)/K_s.")
      .positive()
      .default_value("auto");
  s.real("porosity", "", "Initial porosity n0, for biot_modulus = auto and permeability_law = kozeny_carman.")
      .greater_than(0)
      .less_than(1)
      .optional();
  s.choice("permeability_law", {"constant", "kozeny_carman"},
           "constant: k everywhere; kozeny_carman: k (n/n0)^3 ((1 - n0)/(1 - n))^2 with the porosity "
           "n = 1 - (1 - n0)/J of incompressible grains, J the volume ratio the fluid sees (needs porosity).")
      .default_value("constant");
  s.real("fluid_bulk_modulus", "Pa", "Bulk modulus K_f of the fluid, for biot_modulus = auto (water: 2.2e9).")
      .positive()
      .default_value("2.2e9");
  s.real("grain_bulk_modulus", "Pa", "Bulk modulus K_s of the solid grains, for biot_modulus = auto (absent: "
                                     "incompressible grains).")
      .positive()
      .optional();
  s.real("fluid_density", "kg/m^3", "Density rho_f of the fluid, in the driving head p - rho_f g . x.")
      .non_negative()
      .default_value("1000");
  s.real_list("gravity", "m/s^2", "Gravity g in the driving head (for instance '0 -9.81'); absent: the flow "
                                  "ignores gravity. The solid's weight is a body_force condition.")
      .length_is_dimension()
      .optional();
  s.string("initial_pressure", "Pore pressure at t = 0 (Pa) as an expression of the reference position x, y "
                               "(, z), for instance '1000 * 9.81 * (10 - y)' below a water table at y = 10.")
      .default_value("0");
  s.real("safety_factor", "", "Fraction of the flow's stable step (the Gershgorin bound of the explicit update) "
                              "used for its sub-steps.")
      .greater_than(0)
      .at_most(1)
      .default_value("0.8");
  return s;
}

const char* PoreFluid::summary() {
  return "Saturated pore fluid (Biot): pore pressure per point, effective stress P' - alpha J p F^-T, nonlocal "
         "Darcy flow over the bonds, explicit and sub-cycled.";
}

void PoreFluid::bind(const SetupContext& context, Model& m) {
  (void)context;
  if (parameters_.has("gravity")) {
    const auto& g = parameters_.real_list("gravity");
    for (Size d = 0; d < g.size(); ++d) gravity_[d] = g[d];
  }
  const std::vector<std::string> variables =
      m.dimension == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
  try {
    initial_pressure_ = Expression::parse(parameters_.string("initial_pressure"), {}, variables);
  } catch (const ExpressionError& e) {
    parameters_.fail("initial_pressure", e.what());
  }
  const Size n = m.point_count();
  m.extra_fields[kPressure] = {1, std::vector<double>(n, 0.0), "pore pressure p (Pa), compression positive", true};
  m.extra_fields[kSource] = {1, std::vector<double>(n, 0.0),
                             "fluid source s of the conditions (volume per unit volume and time, 1/s)", false};
  m.extra_fields[kDarcyVelocity] = {3, std::vector<double>(3 * n, 0.0),
                                    "Darcy velocity -(k/mu_f) grad(p - rho_f g . x) (m/s), reference frame", false};
  m.extra_fields[kEffectiveStress] = {9, std::vector<double>(9 * n, 0.0),
                                      "effective Cauchy stress sigma' = sigma + alpha p 1 (Pa), tension positive",
                                      false};
}

void PoreFluid::prepare(Model& m) {
  // On bonds the fluid's shares must be both power-consistent and exact for a uniform
  // pressure (bond_coupling.hpp); with the consistent weights' pair factors a point's
  // shares no longer add up to its volume and no local choice is both (measured: a
  // uniform pressure left an interior force of 0.19 p / delta).
  if (m.on_bonds() && !m.bond_integration.pair_factor.empty())
    throw InputError(parameters_.where(), "the pore fluid does not work with <correspondence weights=\"consistent\">: "
                                          "its bond pressures would not be exact for a uniform pore pressure "
                                          "(docs/theory.md 9.1); use the default weights");
  // The fluid's content follows ln J_q of the bonds' F (bond_coupling.hpp). Where a
  // share of the volume from the ends can change (volume="yielding"; "points" with bond
  // failure), ln J_q also changes at a fixed configuration, by (a_new - a_old)(ln Jbar -
  // ln J_b), which the solid's force, exact at frozen shares, does no work on. The fluid
  // takes only the change at the step's share (theory 9.1): without that it was pumped
  // without motion (the saturated Sainte-Monique slope went unstable at 1.4 s at dx 0.75).
  if (m.formulation && m.formulation->volume_share_varies(m)) track_share_volume_changes(m.bond_integration);
  faces_.clear();
  for (const auto& bc : m.boundaries)
    if (const auto* face = dynamic_cast<const MirrorFace*>(bc.get())) faces_.push_back(face);
  darcy_.prepare(m, mobility_, faces_);
  // Broken bonds only lower the conductances: the step of the intact bonds stays stable.
  flow_step_ = darcy_.stable_time_step(m, biot_modulus_);
  if (kozeny_carman_porosity_ > 0) update_permeability(m);
  if (initialized_) return;  // re-referencing or a restored checkpoint: the values stay
  initialized_ = true;
  auto& p = m.extra_fields.at(kPressure).values;
  const Size D = static_cast<Size>(m.dimension);
  for (Size i = 0; i < m.point_count(); ++i) {
    try {
      p[i] = initial_pressure_.evaluate(m.reference_position.data() + D * i);
    } catch (const ExpressionError& e) {
      parameters_.fail("initial_pressure", e.what());
    }
  }
  impose_conditions(m, m.time);
  if (m.decomposition.distributed()) m.exchange_ghosts(p, 1);  // (a ghost's condition may lack its image)
}

const std::vector<double>& PoreFluid::driving_head(const Model& m) const {
  const auto& p = m.extra_fields.at(kPressure).values;
  if (gravity_[0] == 0 && gravity_[1] == 0 && gravity_[2] == 0) return p;  // phi = p: no pass over the points
  const Size D = static_cast<Size>(m.dimension);
  phi_.resize(m.point_count());
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double gx = 0;
      for (Size d = 0; d < D; ++d) gx += gravity_[d] * m.position[D * i + d];
      phi_[i] = p[i] - fluid_density_ * gx;
    }
  });
  return phi_;
}

// The head of the image j' of j across a face (the image moves with its source):
//   drained:    phi_j' = 2 phi_b - phi_j, phi_b = p_b - rho_f g . x_foot at the foot
//               x_foot = x_j + (X_foot - X_j): the odd reflection through the face value;
//   impervious: phi_j' = phi_j, the even reflection of the head (not of p), so that no
//               flow crosses the face and a hydrostatic pressure stays at rest however
//               gravity meets the face.
void PoreFluid::image_heads(const Model& m, double t, const std::vector<double>& phi, std::vector<double>& head) const {
  const auto& images = darcy_.images();
  const Size D = static_cast<Size>(m.dimension);
  head.resize(images.size());
  for (Size k = 0; k < images.size(); ++k) {
    const MirrorImage& image = images[k];
    const MirrorFace& face = *faces_[image.face];
    const Size j = static_cast<Size>(image.source);
    if (face.kind() == MirrorFace::Kind::impervious) {
      head[k] = phi[j];
      continue;
    }
    double gx = 0;  // g . x_foot = g . x_j - d_j g . n
    for (Size d = 0; d < D; ++d) gx += gravity_[d] * (m.position[D * j + d] - image.distance * face.normal()[d]);
    head[k] = 2 * (face.pressure(image.foot, t) - fluid_density_ * gx) - phi[j];
  }
}

void PoreFluid::impose_conditions(Model& m, double t) const {
  for (const auto& bc : m.boundaries) bc->impose_field(m, t);
}

void PoreFluid::advance(Model& m, double dt) {
  const Size n = m.point_count();
  auto& p = m.extra_fields.at(kPressure).values;
  auto& source = m.extra_fields.at(kSource).values;
  // The step's volume change, taken in full: with no flow p follows -alpha M ln J exactly
  // (on bonds, the J the fluid sees: bond_coupling.hpp).
  fluid_volume_change(m, ln_j_change_, pair_scratch_);
  if (kozeny_carman_porosity_ > 0) update_permeability(m);
  const long n_sub = substeps(dt);
  const double h = dt / static_cast<double>(n_sub);
  const double share = 1.0 / static_cast<double>(n_sub);
  rate_.assign(n, 0.0);
  for (long s = 0; s < n_sub; ++s) {
    if (mobility_ > 0) {
      const std::vector<double>& phi = driving_head(m);
      image_heads(m, m.time + static_cast<double>(s) * h, phi, image_head_);
      darcy_.inflow_rate(m, phi, image_head_, rate_, kozeny_carman_porosity_ > 0 ? &permeability_factor_ : nullptr);
    }
    std::fill(source.begin(), source.end(), 0.0);
    for (const auto& bc : m.boundaries) bc->add_field_source(m, m.time + (static_cast<double>(s) + 0.5) * h);
    parallel_for_chunks(n, [&](Size begin, Size end) {
      for (Size i = begin; i < end; ++i)
        p[i] += biot_modulus_ * (h * (rate_[i] + source[i]) - alpha_ * share * ln_j_change_[i]);
    });
    impose_conditions(m, m.time + static_cast<double>(s + 1) * h);
    // The next sub-step's flow into an owned point reads its neighbours' p: the ghosts
    // take their owners' (a ghost's own update lacks the flow from beyond the layer).
    if (m.decomposition.distributed()) m.exchange_ghosts(p, 1);
  }
}

void PoreFluid::add_stress(Model& m) const {
  const auto& p = m.extra_fields.at(kPressure).values;
  const bool on_bonds = m.on_bonds();
  auto& b = m.bond_integration;
  if (on_bonds) bond_pressures(m, p, bond_pressure_, share_sum_);
  for (const auto& mat : m.materials) {
    parallel_for_chunks(mat.integration_points.size(), [&](Size begin, Size end) {
      for (Size k = begin; k < end; ++k) {
        const Index q = mat.integration_points[k];
        const Mat3& F = on_bonds ? b.deformation_gradient[q] : m.deformation_gradient[q];
        Mat3& P = on_bonds ? b.piola_stress[q] : m.piola_stress[q];
        // A bond carries the share-weighted mean pressure of its ends (bond_coupling.hpp).
        const double pressure = on_bonds ? bond_pressure_[q] : p[q];
        P -= (alpha_ * pressure) * cofactor(F);  // J F^-T, without a division
      }
    });
  }
}

void PoreFluid::update_outputs(Model& m) const {
  darcy_.darcy_velocity(m, driving_head(m), m.extra_fields.at(kDarcyVelocity).values);
  const auto& p = m.extra_fields.at(kPressure).values;
  auto& effective = m.extra_fields.at(kEffectiveStress).values;
  for (Size i = 0; i < m.point_count(); ++i) {
    const Mat3& F = m.deformation_gradient[i];
    const Mat3 sigma = m.piola_stress[i] * F.transpose() / F.determinant() + alpha_ * p[i] * Mat3::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) effective[9 * i + static_cast<Size>(3 * r + c)] = sigma(r, c);
  }
}

double PoreFluid::added_p_wave_modulus(const Model& /*m*/, Index /*i*/) const { return alpha_ * alpha_ * biot_modulus_; }

// k_i / k0 from the volume ratio at the end of the step, and its largest value, which
// bounds how far the conductances (and the Gershgorin bound of the flow) grew.
void PoreFluid::update_permeability(const Model& m) {
  fluid_volume_ratio(m, volume_ratio_);
  permeability_factor_.resize(volume_ratio_.size());
  largest_factor_ = 0;
  for (Size i = 0; i < volume_ratio_.size(); ++i) {
    permeability_factor_[i] = kozeny_carman_factor(kozeny_carman_porosity_, volume_ratio_[i]);
    if (m.decomposition.owns(i)) largest_factor_ = std::max(largest_factor_, permeability_factor_[i]);
  }
  // Every rank takes the same number of sub-steps: the largest over all owned points.
  largest_factor_ = Communicator::world().max(largest_factor_);
}

double PoreFluid::flow_limit() const {
  return largest_factor_ > 0 ? flow_step_ / largest_factor_ : std::numeric_limits<double>::infinity();
}

double PoreFluid::stable_time_step(const Model& /*m*/) const { return flow_limit(); }

long PoreFluid::substeps(double dt) const {
  const double limit = safety_ * flow_limit();
  return std::isfinite(limit) ? std::max(1L, static_cast<long>(std::ceil(dt / limit - 1e-12))) : 1L;
}

std::string PoreFluid::describe(const Model& /*m*/, double time_step) const {
  std::ostringstream s;
  s << "pore_fluid: M = " << biot_modulus_ << " Pa, alpha = " << alpha_ << ", k/mu_f = " << mobility_
    << " m^2/(Pa s); ";
  if (kozeny_carman_porosity_ > 0) s << "Kozeny-Carman permeability (n0 = " << kozeny_carman_porosity_ << "); ";
  if (std::isfinite(flow_limit()))
    s << "flow step " << flow_limit() << " s: " << substeps(time_step) << " sub-step(s) per step";
  else
    s << "no flow (undrained)";
  return s.str();
}

}  // namespace periporo::pore_fluid
