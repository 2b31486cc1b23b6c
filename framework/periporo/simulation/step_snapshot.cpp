#include "periporo/simulation/step_snapshot.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include "periporo/base/error.hpp"
#include "periporo/base/parallel.hpp"
#include "periporo/distributed/first_bad_point.hpp"

namespace periporo {

namespace {

// to = from, split over the threads. The integration points' material states are the
// largest array a step writes (16 doubles per bond pair with Drucker-Prager on bonds: 18 MB
// in the Sainte-Monique slope at dx = 0.75); copied on one thread, they took a seventh of
// the step's wall time on two (docs/performance.md). Chunks of 16 384 doubles (128 kB):
// a task's overhead is a few microseconds against tens for its copy.
void copy_state(const std::vector<double>& from, std::vector<double>& to) {
  constexpr Size serial_below = Size(1) << 14;
  to.resize(from.size());
  if (from.size() < serial_below) {
    std::copy(from.begin(), from.end(), to.begin());
    return;
  }
  parallel_for_chunks(
      from.size(),
      [&](Size begin, Size end) {
        std::copy(from.begin() + std::ptrdiff_t(begin), from.begin() + std::ptrdiff_t(end),
                  to.begin() + std::ptrdiff_t(begin));
      },
      serial_below);
}

}  // namespace

void StepSnapshot::save(Model& m) {
  displacement_ = m.displacement;
  velocity_ = m.velocity;
  acceleration_ = m.acceleration;
  force_density_ = m.force_density;
  body_force_ = m.body_force;
  damping_force_ = m.damping_force;
  deformation_gradient_ = m.deformation_gradient;
  previous_deformation_gradient_ = m.previous_deformation_gradient;
  piola_stress_ = m.piola_stress;
  material_states_.resize(m.materials.size());
  for (std::size_t k = 0; k < m.materials.size(); ++k) copy_state(m.materials[k].state, material_states_[k]);
  for (const auto& [name, field] : m.extra_fields)
    if (field.state) field_states_[name] = field.values;
  if (m.bond_failure.critical_stretch > 0) {
    bond_weight_ = m.bonds.weight;
    shape_tensor_inverse_ = m.shape_tensor_inverse;
    stabilization_modulus_ = m.stabilization_modulus;
    elastic_stabilization_modulus_ = m.elastic_stabilization_modulus;
    detached_ = m.detached;
    broken_bonds_ = m.broken_bonds;
  }
  if (m.on_bonds()) {
    auto& b = m.bond_integration;
    std::swap(bond_piola_stress_, b.piola_stress);
    b.piola_stress.resize(bond_piola_stress_.size());  // allocates on the first step only
    bond_kinematics_count_ = b.kinematics_count;
    if (!b.volume_mismatch.empty()) {
      volume_share_ = b.volume_share;
      volume_mismatch_ = b.volume_mismatch;
    }
  }
  energy_ = m.energy;
  time_ = m.time;
  step_ = m.step;
}

void StepSnapshot::restore(Model& m) {
  m.displacement = displacement_;
  m.velocity = velocity_;
  m.acceleration = acceleration_;
  m.force_density = force_density_;
  m.body_force = body_force_;
  m.damping_force = damping_force_;
  m.deformation_gradient = deformation_gradient_;
  m.previous_deformation_gradient = previous_deformation_gradient_;
  m.piola_stress = piola_stress_;
  for (std::size_t k = 0; k < m.materials.size(); ++k) copy_state(material_states_[k], m.materials[k].state);
  for (const auto& [name, values] : field_states_) m.extra_fields.at(name).values = values;
  if (m.bond_failure.critical_stretch > 0) {
    m.bonds.weight = bond_weight_;
    m.shape_tensor_inverse = shape_tensor_inverse_;
    m.stabilization_modulus = stabilization_modulus_;
    m.elastic_stabilization_modulus = elastic_stabilization_modulus_;
    m.detached = detached_;
    m.broken_bonds = broken_bonds_;
  }
  if (m.on_bonds()) {
    auto& b = m.bond_integration;
    std::swap(bond_piola_stress_, b.piola_stress);
    if (b.kinematics_count != bond_kinematics_count_) {
      std::swap(b.previous_deformation_gradient, b.deformation_gradient);
      b.kinematics_count = bond_kinematics_count_;
    }
    if (!b.volume_mismatch.empty()) {
      b.volume_share = volume_share_;
      b.volume_mismatch = volume_mismatch_;
    }
  }
  m.energy = energy_;
  m.time = time_;
  m.step = step_;
  m.update_positions();
}

void check_motion(const Model& m, double max_speed) {
  const Size D = static_cast<Size>(m.dimension), n = m.point_count();
  std::atomic<Size> first{n};
  parallel_for_chunks(n, [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double v2 = 0;
      bool finite = true;
      for (Size d = D * i; d < D * (i + 1); ++d) {
        v2 += m.velocity[d] * m.velocity[d];
        finite = finite && std::isfinite(m.velocity[d]) && std::isfinite(m.acceleration[d]);
      }
      finite = finite && std::isfinite(v2);  // a finite speed whose kinetic energy overflows
      const bool bad = !finite || (max_speed > 0 && v2 > max_speed * max_speed);
      if (bad && m.decomposition.owns(i)) record_lowest(first, i);  // a ghost's motion is its owner's
    }
  });
  const BadPoint bad = first_bad_point(m, first.load());
  if (!bad.found) return;
  if (!bad.here) stop_every_rank("");
  const Index i = static_cast<Index>(bad.local);
  const Vec3 X = m.point_vector(m.reference_position, i), v = m.point_vector(m.velocity, i);
  const Vec3 a = m.point_vector(m.acceleration, i);
  std::ostringstream msg;
  msg << "during step " << m.step + 1 << " (from t = " << m.time << " s): point " << m.global_id(i) << " at reference ("
      << X[0] << ", " << X[1];
  if (m.dimension == 3) msg << ", " << X[2];
  msg << ") ";
  if (!(v.allFinite() && a.allFinite()))
    msg << "has a non-finite velocity or acceleration (v = " << v.transpose() << ", a = " << a.transpose()
        << "): the run went unstable";
  else if (!std::isfinite(v.squaredNorm()))
    msg << "moves so fast (v = " << v.transpose() << " m/s) that its kinetic energy is not finite: the run "
        << "went unstable, or a load is absurd";
  else
    msg << "moves at " << v.norm() << " m/s, above the bound max_speed = " << max_speed
        << " m/s of the integrator: the run went unstable (or raise the bound)";
  stop_every_rank(msg.str());
}

}  // namespace periporo
