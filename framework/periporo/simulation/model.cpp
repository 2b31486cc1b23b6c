#include "periporo/simulation/model.hpp"

#include "periporo/mechanics/bond_failure.hpp"

#include <limits>

#include "periporo/base/parallel.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/distributed/reproducible_sum.hpp"
#include "periporo/mechanics/point_correspondence.hpp"
#include "periporo/mechanics/shape_tensor.hpp"

namespace periporo {

void Model::allocate(Size n) {
  if (decomposition.global_id.size() != n) decomposition = single_rank_decomposition(n);
  const Size nd = n * static_cast<Size>(dimension);
  position = reference_position;
  displacement.assign(nd, 0.0);
  velocity.assign(nd, 0.0);
  acceleration.assign(nd, 0.0);
  force_density.assign(nd, 0.0);
  body_force.assign(nd, 0.0);
  volume.resize(n, 0.0);
  density.resize(n, 0.0);
  material_of.resize(n, 0);
  shape_tensor_inverse.assign(n * dimension * dimension, 0.0);
  stabilization_modulus.assign(n, 0.0);
  deformation_gradient.assign(n, Mat3::Identity());
  previous_deformation_gradient.assign(n, Mat3::Identity());
  piola_stress.assign(n, Mat3::Zero());
  bond_operator.assign(n * dimension * dimension, 0.0);
}

namespace {
// Modulus of the stabilisation term for an isotropic full family (docs/theory.md 2.2):
// 9K/m in 3D, 4(lambda + mu)/m in plane strain, with m the weighted volume.
// 9K (3D) and 4(lambda + mu) (plane strain): the isotropic elastic tensor contracted with
// a full family's K^-1 (docs/theory.md 2.2). With shear_only, the same for lambda = 0.
double stabilization_stiffness(int dimension, const ElasticModuli& e, bool shear_only) {
  if (shear_only) return dimension == 3 ? 6.0 * e.shear : 4.0 * e.shear;
  return dimension == 3 ? 9.0 * e.bulk : 4.0 * (e.bulk + e.shear / 3.0);
}

// (elastic - shear) / shear stiffness: lambda/mu (2D), 1.5 lambda/mu (3D).
double stretch_ratio(int dimension, const ElasticModuli& e) {
  const double lambda = e.bulk - 2.0 * e.shear / 3.0;
  return (dimension == 3 ? 1.5 : 1.0) * lambda / e.shear;
}
}  // namespace

void Model::prepare() {
  reference_weighted_volume = compute_shape_tensors(*this);
  if (!formulation) formulation = std::make_unique<PointCorrespondence>();
  formulation->prepare(*this);
  if (!formulation->uses_stabilization()) stabilization.coefficient = 0;
  set_stabilization(stabilization);
  for (auto& mat : materials) {
    mat.state_stride = mat.model->state_size();
    const Size n = mat.integration_points.size();
    mat.state.assign(n * mat.state_stride, 0.0);
    if (mat.state_stride > 0) mat.model->initialize_state(mat.state.data(), n);
  }
  prepare_fields();
  classify_boundaries();
}

void Model::set_stabilization(const Stabilization& s) {
  stabilization = s;
  const bool shear_only = s.modulus != Stabilization::Modulus::elastic;
  for (Size i = 0; i < point_count(); ++i) {
    const auto& mat = materials[static_cast<Size>(material_of[i])];
    const bool free_particle = !detached.empty() && detached[i];
    stabilization_modulus[i] = free_particle ? 0.0
                                             : s.coefficient * stabilization_stiffness(dimension, mat.moduli, shear_only) /
                                                   reference_weighted_volume[i];
  }
  stabilization_stretch_ratio.clear();
  if (s.modulus == Stabilization::Modulus::split)
    for (Size i = 0; i < point_count(); ++i)
      stabilization_stretch_ratio.push_back(stretch_ratio(dimension, materials[static_cast<Size>(material_of[i])].moduli));
  elastic_stabilization_modulus = stabilization_modulus;
}

void Model::classify_boundaries() {
  boundary_names.resize(boundaries.size());
  has_force_boundaries_ = has_motion_boundaries_ = false;
  for (const auto& bc : boundaries) {
    has_force_boundaries_ = has_force_boundaries_ || bc->applies_force();
    has_motion_boundaries_ = has_motion_boundaries_ || bc->prescribes_motion();
  }
}

bool Model::remove_boundary(const std::string& name) {
  if (name.empty()) return false;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < boundaries.size(); ++k) {
    if (boundary_names[k] == name) continue;
    boundaries[kept] = std::move(boundaries[k]);
    boundary_names[kept] = boundary_names[k];
    ++kept;
  }
  const bool removed = kept < boundaries.size();
  boundaries.resize(kept);
  boundary_names.resize(kept);
  classify_boundaries();
  // Without force boundaries compute_body_force leaves b alone: clear what they added.
  if (!has_force_boundaries_) std::fill(body_force.begin(), body_force.end(), 0.0);
  return removed;
}

namespace {
StressUpdate batch_of(Model& m, MaterialBinding& mat, Size begin, Size end, double dt) {
  StressUpdate u;
  u.points = mat.integration_points.data() + begin;
  u.count = end - begin;
  auto& b = m.bond_integration;
  const bool bonds = m.on_bonds();
  u.F_old = bonds ? b.previous_deformation_gradient.data() : m.previous_deformation_gradient.data();
  u.F_new = bonds ? b.deformation_gradient.data() : m.deformation_gradient.data();
  u.P = bonds ? b.piola_stress.data() : m.piola_stress.data();
  u.state = mat.state.data() + begin * mat.state_stride;
  u.state_stride = mat.state_stride;
  u.dt = dt;
  return u;
}
}  // namespace

double Model::sum_over_points(const std::function<double(Size)>& term) const {
  return reproducible_sum(decomposition, Communicator::world(), term);
}

void Model::exchange_ghosts(std::vector<double>& field, int components) {
  periporo::exchange_ghosts(decomposition, Communicator::world(), field.data(), components);
}

void Model::compute_internal_force(double dt) {
  // The ghosts take their owners' displacement of this step; everything below is then
  // computed on every held point, and is exact on the owned ones and on the ghosts within
  // depth - 1 cutoffs of them (distributed/decomposition.hpp). No kernel of an owned point
  // reads a neighbour's velocity, so velocities do not travel (one that does, contact for
  // one, must add them).
  if (decomposition.distributed()) {
    exchange_ghosts(displacement, dimension);
    update_positions();
  }
  if (bond_failure.critical_stretch > 0 && break_stretched_bonds(*this) > 0) formulation->bonds_changed(*this);
  formulation->compute_kinematics(*this);
  advance_fields(dt);
  update_stress(dt);
  if (stabilization.yielding_factor < 1 && stabilization.coefficient > 0) update_stabilization_moduli();
  formulation->compute_force(*this);
  if (!defer_point_stress) formulation->compute_point_stress(*this);
}

void Model::refresh_point_stress() { formulation->compute_point_stress(*this); }

void Model::update_stress(double dt) {
  for (auto& mat : materials) {
    parallel_for_chunks(mat.integration_points.size(), [&](Size begin, Size end) {
      mat.model->update_stress(batch_of(*this, mat, begin, end, dt));
    });
  }
  for (const auto& field : fields) field->add_stress(*this);
}

void Model::advance_fields(double dt) {
  if (dt > 0)
    for (const auto& field : fields) field->advance(*this, dt);
}

void Model::prepare_fields() {
  for (const auto& field : fields) field->prepare(*this);
}

void Model::update_stabilization_moduli() {
  const double reduction = 1.0 - stabilization.yielding_factor;
  for (auto& mat : materials) {
    parallel_for_chunks(mat.points.size(), [&](Size begin, Size end) {
      thread_local std::vector<double> indicator;  // scratch: allocated once per thread
      indicator.assign(end - begin, 0.0);
      StressUpdate batch = batch_of(*this, mat, begin, end, 0.0);
      mat.model->yielding_indicator(batch, indicator.data());
      for (Size k = begin; k < end; ++k) {
        const Index i = mat.points[k];
        stabilization_modulus[i] = elastic_stabilization_modulus[i] * (1.0 - reduction * indicator[k - begin]);
      }
    });
  }
}

void Model::integration_point_yielding(std::vector<double>& indicator) {
  indicator.assign(on_bonds() ? bond_integration.size() : point_count(), 0.0);
  for (auto& mat : materials) {
    parallel_for_chunks(mat.integration_points.size(), [&](Size begin, Size end) {
      thread_local std::vector<double> batch_indicator;  // scratch: allocated once per thread
      batch_indicator.assign(end - begin, 0.0);
      const StressUpdate batch = batch_of(*this, mat, begin, end, 0.0);
      mat.model->yielding_indicator(batch, batch_indicator.data());
      for (Size k = begin; k < end; ++k) indicator[mat.integration_points[k]] = batch_indicator[k - begin];
    });
  }
}

void Model::compute_body_force(double t) {
  if (!has_force_boundaries_) return;
  std::fill(body_force.begin(), body_force.end(), 0.0);
  for (const auto& bc : boundaries)
    if (bc->applies_force()) bc->add_force_density(*this, t);
  // The points an event removed carry no load: their weight leaves the supports'
  // reactions with them (their bonds are broken, so they exert no internal force either).
  if (!removed.empty())
    for (Size i = 0; i < point_count(); ++i)
      if (removed[i])
        for (Size d = static_cast<Size>(dimension) * i; d < static_cast<Size>(dimension) * (i + 1); ++d) body_force[d] = 0.0;
}

void Model::assemble_acceleration(double t) {
  const Size D = static_cast<Size>(dimension);
  parallel_for_chunks(point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      const double inv_rho = 1.0 / density[i];
      for (Size d = D * i; d < D * (i + 1); ++d)
        acceleration[d] = (force_density[d] + body_force[d] +
                           (damping_force.empty() ? 0.0 : damping_force[d])) * inv_rho;
    }
  });
  if (!has_motion_boundaries_) return;
  for (const auto& bc : boundaries)
    if (bc->prescribes_motion()) bc->impose_acceleration(*this, t);
}

void Model::update_positions() {
  parallel_for_chunks(position.size(), [&](Size begin, Size end) {
    for (Size k = begin; k < end; ++k) position[k] = reference_position[k] + displacement[k];
  }, 4096);
}

double Model::kinetic_energy() const {
  const Size D = static_cast<Size>(dimension);
  return sum_over_points([&](Size i) {
    double v2 = 0;
    for (Size d = D * i; d < D * (i + 1); ++d) v2 += velocity[d] * velocity[d];
    return 0.5 * density[i] * volume[i] * v2;
  });
}

StressUpdate Model::material_batch(Size material) const {
  // The batch type carries writable pointers for update_stress; read-only users
  // (outputs, energies) receive it through const member functions of the model.
  auto& self = const_cast<Model&>(*this);
  return batch_of(self, self.materials[material], 0, materials[material].integration_points.size(), 0.0);
}

void Model::material_output(Size material, std::size_t field, std::vector<double>& out) const {
  const auto& mat = materials[material];
  std::vector<double> local(mat.integration_points.size());
  mat.model->evaluate_output(material_batch(material), field, local.data());
  if (!on_bonds()) {
    for (Size k = 0; k < mat.points.size(); ++k) out[mat.points[k]] = local[k];
    return;
  }
  const auto& b = bond_integration;
  for (const Index i : mat.points) {
    double sum = 0;
    for (Size e = bonds.offset[i]; e < bonds.offset[i + 1]; ++e) sum += bonds.weight[e] * local[b.slot[b.ip_of[e]]];
    out[i] = b.family_volume[i] > 0 ? sum / b.family_volume[i] : 0.0;
  }
}

Vec3 Model::integration_point_position(Size material, Size q) const {
  const Index ip = materials[material].integration_points[q];
  if (!on_bonds()) return point_vector(reference_position, ip);
  const Size p = bond_integration.pair[ip];
  return 0.5 * (point_vector(reference_position, bond_integration.first[p]) +
                point_vector(reference_position, bond_integration.second[p]));
}

double Model::stored_energy() const {
  // Energy per unit reference volume at every integration point, times its weight: V_i
  // for points, c_q for bonds (docs/theory.md 3.2).
  const std::vector<double>& weight = on_bonds() ? bond_integration.weight : volume;
  std::vector<double> energy(weight.size(), 0.0);
  for (Size k = 0; k < materials.size(); ++k) {
    const auto& mat = materials[k];
    std::vector<double> local(mat.integration_points.size());
    if (!mat.model->stored_energy(material_batch(k), local.data())) return std::numeric_limits<double>::quiet_NaN();
    for (Size s = 0; s < local.size(); ++s) energy[mat.integration_points[s]] = local[s];
  }
  if (!on_bonds()) return sum_over_points([&](Size i) { return energy[i] * weight[i]; }) + stabilization_energy();
  // On bonds: pair p counted at its first end, in the order of the pairs (sorted by it).
  const auto& b = bond_integration;
  std::vector<double> at_point(point_count(), 0.0);
  for (Size q = 0; q < energy.size(); ++q) at_point[b.first[b.pair[q]]] += energy[q] * weight[q];
  return sum_over_points([&](Size i) { return at_point[i]; }) + stabilization_energy();
}

namespace {
template <int D>
double stabilization_energy_of(const Model& m) {
  const double* X = m.reference_position.data();
  const double* x = m.position.data();
  return m.sum_over_points([&](Size i) {
    if (m.elastic_stabilization_modulus[i] == 0.0) return 0.0;
    const Mat<D> F = m.deformation_gradient[i].template topLeftCorner<D, D>();
    const double r = m.stabilization_stretch_ratio.empty() ? 0.0 : m.stabilization_stretch_ratio[i];
    double sum = 0;
    for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) {
      const Index j = m.bonds.neighbor[b];
      const Vec<D> xi = vec_at<D>(X, j) - vec_at<D>(X, i);
      const Vec<D> Y = vec_at<D>(x, j) - vec_at<D>(x, i);
      const Vec<D> z = Y - F * xi;
      const double mismatch = r > 0 ? Y.norm() - (F * xi).norm() : 0.0;  // the split term's e
      sum += m.bonds.weight[b] * (m.stabilization_modulus[i] * z.squaredNorm() +
                                  r * m.elastic_stabilization_modulus[i] * mismatch * mismatch);
    }
    return 0.5 * sum * m.volume[i];
  });
}
}  // namespace

double Model::stabilization_energy() const {
  if (stabilization.coefficient <= 0) return 0.0;
  return dimension == 2 ? stabilization_energy_of<2>(*this) : stabilization_energy_of<3>(*this);
}

double Model::reaction_density(Size k) const {
  const Size i = k / static_cast<Size>(dimension);
  return density[i] * acceleration[k] - force_density[k] - body_force[k] -
         (damping_force.empty() ? 0.0 : damping_force[k]);
}

Vec3 Model::region_sum(const std::vector<Index>& points, const std::function<Vec3(Index)>& value) const {
  std::vector<char> in(point_count(), 0);
  for (Index i : points) in[i] = 1;
  const Size D = static_cast<Size>(dimension);
  const std::vector<double> sums =
      reproducible_sums(decomposition, Communicator::world(), D, [&](Size i, double* out) {
        if (!in[i]) return;
        const Vec3 v = value(static_cast<Index>(i));
        for (Size d = 0; d < D; ++d) out[d] += v[static_cast<Eigen::Index>(d)];
      });
  Vec3 total = Vec3::Zero();
  for (Size d = 0; d < D; ++d) total[static_cast<Eigen::Index>(d)] = sums[d];
  return total;
}

Size Model::region_size(const std::vector<Index>& points) const {
  long long owned = 0;
  for (Index i : points) owned += decomposition.owns(i) ? 1 : 0;
  return static_cast<Size>(Communicator::world().sum(owned));
}

Vec3 Model::reaction_force(const std::vector<Index>& points) const {
  const Size D = static_cast<Size>(dimension);
  return region_sum(points, [&](Index i) {
    Vec3 r = Vec3::Zero();
    for (Size d = 0; d < D; ++d) r[static_cast<Eigen::Index>(d)] = reaction_density(D * i + d) * volume[i];
    return r;
  });
}

Vec3 Model::point_vector(const std::vector<double>& field, Index i) const {
  Vec3 v = Vec3::Zero();
  for (int d = 0; d < dimension; ++d) v[d] = field[static_cast<Size>(dimension) * i + d];
  return v;
}

}  // namespace periporo
