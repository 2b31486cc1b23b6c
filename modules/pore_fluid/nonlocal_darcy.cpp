#include "modules/pore_fluid/nonlocal_darcy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "modules/pore_fluid/mirror_face.hpp"
#include "periporo/base/error.hpp"
#include "periporo/base/parallel.hpp"
#include "periporo/base/tensor.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo::pore_fluid {

namespace {
double distance_squared(const Model& m, Index i, Index j) {
  double r2 = 0;
  for (int d = 0; d < m.dimension; ++d) {
    const double x = m.reference_position[static_cast<Size>(m.dimension) * j + static_cast<Size>(d)] -
                     m.reference_position[static_cast<Size>(m.dimension) * i + static_cast<Size>(d)];
    r2 += x * x;
  }
  return r2;
}
}  // namespace

void NonlocalDarcy::prepare(const Model& m, double mobility, const std::vector<const MirrorFace*>& faces) {
  mobility_ = mobility;
  const auto& bonds = m.bonds;
  const Size n = m.point_count();
  std::vector<double> mirror_weight(n, 0.0);  // sum_j' w_ij' per point
  add_mirror_bonds(m, faces, mirror_weight);
  calibration_.assign(n, 0.0);
  reverse_.assign(bonds.bond_count(), 0);
  inverse_length2_.assign(bonds.bond_count(), 0.0);
  parallel_for_chunks(n, [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double family = mirror_weight[i];  // sum_j w_ij, the mirror bonds' included
      for (Size b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b) {
        const Index j = bonds.neighbor[b];
        family += bonds.weight[b];
        inverse_length2_[b] = 1.0 / distance_squared(m, static_cast<Index>(i), j);
        // Families are symmetric and sorted: j's entry for i by bisection.
        const auto first = bonds.neighbor.begin() + static_cast<std::ptrdiff_t>(bonds.offset[j]);
        const auto last = bonds.neighbor.begin() + static_cast<std::ptrdiff_t>(bonds.offset[j + 1]);
        const auto it = std::lower_bound(first, last, static_cast<Index>(i));
        if (it == last || *it != static_cast<Index>(i)) throw std::logic_error("pore_fluid: bond families are not symmetric");
        reverse_[b] = static_cast<Size>(it - bonds.neighbor.begin());
      }
      calibration_[i] = family > 0 ? 2.0 * m.dimension / family : 0.0;
    }
  });
  // g_ij of the intact bonds, once: the step then costs one multiply-add per bond.
  conductance_.assign(bonds.bond_count(), 0.0);
  parallel_for_chunks(n, [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i)
      for (Size b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b) {
        const Index j = bonds.neighbor[b];
        conductance_[b] = mobility_ * 0.25 * (calibration_[i] + calibration_[j]) *
                          (bonds.weight[b] * m.volume[i] + bonds.weight[reverse_[b]] * m.volume[j]) * inverse_length2_[b];
      }
  });
  // The mirror bond i -> j' is weighed like a real one, with V_j' = V_j and c_j' = c_j.
  mirror_conductance_.assign(mirror_image_.size(), 0.0);
  for (Size i = 0; i < n; ++i)
    for (Size k = mirror_offset_[i]; k < mirror_offset_[i + 1]; ++k) {
      const Index j = images_[mirror_image_[k]].source;
      const double w = mirror_factor_[k], r2 = mirror_length2_[k];
      mirror_conductance_[k] = mobility_ * 0.25 * (calibration_[i] + calibration_[j]) *
                               (w * m.volume[j] * m.volume[i] + w * m.volume[i] * m.volume[j]) / r2;
    }
  check_broken_ = m.bonds_can_break();
}

// Checked at set-up; a re-referenced body may have moved through the fixed plane. Every
// rank stops at the lowest such point of any rank (the owners judge their points), so no
// rank goes on alone to the next collective call.
void NonlocalDarcy::check_inside(const Model& m, const MirrorFace& face) {
  const Size D = static_cast<Size>(m.dimension), none = static_cast<Size>(-1);
  Size outside = none;
  for (Index i : face.points())
    if (m.decomposition.owns(static_cast<Size>(i)) &&
        !(face.signed_distance(m.reference_position.data() + D * static_cast<Size>(i)) < 0))
      outside = std::min(outside, static_cast<Size>(m.global_id(static_cast<Size>(i))));
  outside = Communicator::world().lowest(outside);
  if (outside != none)
    throw RunError(face.where() + ": point " + std::to_string(outside) + " is no longer inside the face (after "
                   "re-referencing its reference position lies on the face's outer side)");
}

void NonlocalDarcy::add_mirror_bonds(const Model& m, const std::vector<const MirrorFace*>& faces,
                                     std::vector<double>& mirror_weight) {
  const Size n = m.point_count();
  const Size D = static_cast<Size>(m.dimension);
  const double cutoff = m.bond_weight_rule.cutoff();
  images_.clear();
  // (i, image, omega beta, |X_i - X_j'|^2) of every mirror bond, then grouped by i.
  struct Bond {
    Index i;
    Size image;
    double factor, length2;
  };
  std::vector<Bond> found;
  for (const MirrorFace* face : faces) check_inside(m, *face);
  for (Size f = 0; f < faces.size(); ++f) {
    const MirrorFace& face = *faces[f];
    std::vector<long long> image_of(n, -1);  // per point: its image across this face
    std::vector<char> in_region(n, 0);
    for (Index i : face.points()) in_region[i] = 1;
    const auto image_index = [&](Index j) {
      if (image_of[j] < 0) {
        MirrorImage image;
        image.source = j;
        image.face = f;
        image.distance = face.signed_distance(m.reference_position.data() + D * static_cast<Size>(j));
        for (Size d = 0; d < D; ++d) image.foot[d] = m.reference_position[D * j + d] - image.distance * face.normal()[d];
        image_of[j] = static_cast<long long>(images_.size());
        images_.push_back(image);
      }
      return static_cast<Size>(image_of[j]);
    };
    for (Index i : face.points()) {
      const double* X = m.reference_position.data() + D * static_cast<Size>(i);
      const double di = face.signed_distance(X);
      // |X_i - X_j'| >= |d_i| + |d_j| and >= |X_i - X_j| for i and j on the same side: the
      // images near i are those of i itself and of its neighbours, and none beyond the cutoff.
      if (-di >= cutoff) continue;
      std::vector<Index> candidates = {i};
      for (Size b = m.bonds.offset[i]; b < m.bonds.offset[i + 1]; ++b) candidates.push_back(m.bonds.neighbor[b]);
      for (Index j : candidates) {
        if (!in_region[j]) continue;
        const double* Xj = m.reference_position.data() + D * static_cast<Size>(j);
        const double dj = face.signed_distance(Xj);
        double r2 = 0;
        for (Size d = 0; d < D; ++d) r2 += std::pow(Xj[d] - 2 * dj * face.normal()[d] - X[d], 2);
        const double factor = m.bond_weight_rule.factor(std::sqrt(r2));
        if (!(factor > 0)) continue;
        found.push_back({i, image_index(j), factor, r2});
      }
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const Bond& a, const Bond& b) { return a.i < b.i; });
  mirror_offset_.assign(n + 1, 0);
  mirror_image_.clear();
  mirror_factor_.clear();
  mirror_length2_.clear();
  for (const Bond& bond : found) {
    ++mirror_offset_[static_cast<Size>(bond.i) + 1];
    mirror_image_.push_back(bond.image);
    mirror_factor_.push_back(bond.factor);
    mirror_length2_.push_back(bond.length2);
    mirror_weight[bond.i] += bond.factor * m.volume[images_[bond.image].source];
  }
  for (Size i = 0; i < n; ++i) mirror_offset_[i + 1] += mirror_offset_[i];
}

// g_ij of the directed bond b = i -> j; the same number, bit for bit, from j's side (the
// products and sums of prepare() are commutative term by term).
double NonlocalDarcy::conductance(const Model& m, Size b) const {
  // A broken bond carries no flow either way.
  if (check_broken_ && (m.bonds.weight[b] == 0.0 || m.bonds.weight[reverse_[b]] == 0.0)) return 0.0;
  return conductance_[b];
}

void NonlocalDarcy::inflow_rate(const Model& m, const std::vector<double>& phi, const std::vector<double>& image_head,
                                std::vector<double>& rate, const std::vector<double>* factor) const {
  const auto& bonds = m.bonds;
  rate.resize(m.point_count());
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double inflow = 0;
      if (factor == nullptr) {  // the constant permeability: one multiply-add per bond
        for (Size b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b)
          inflow += conductance(m, b) * (phi[bonds.neighbor[b]] - phi[i]);
        for (Size k = mirror_offset_[i]; k < mirror_offset_[i + 1]; ++k)
          inflow += mirror_conductance_[k] * (image_head[mirror_image_[k]] - phi[i]);
      } else {
        const auto& f = *factor;
        for (Size b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b) {
          const Index j = bonds.neighbor[b];
          inflow += 0.5 * (f[i] + f[j]) * conductance(m, b) * (phi[j] - phi[i]);
        }
        for (Size k = mirror_offset_[i]; k < mirror_offset_[i + 1]; ++k)
          inflow += 0.5 * (f[i] + f[images_[mirror_image_[k]].source]) * mirror_conductance_[k] *
                    (image_head[mirror_image_[k]] - phi[i]);
      }
      rate[i] = inflow / m.volume[i];
    }
  });
}

double NonlocalDarcy::stable_time_step(const Model& m, double biot_modulus) const {
  if (mobility_ == 0) return std::numeric_limits<double>::infinity();
  const auto& bonds = m.bonds;
  // max_i a_i over the owned points, then over the ranks: a ghost's family is cut at the
  // ghost layer's edge, and each point is owned by one rank (the one-rank value).
  double largest = 0;
  for (Size i = m.decomposition.owned_begin; i < m.decomposition.owned_end; ++i) {
    double sum = 0;
    for (Size b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b) sum += conductance(m, b);
    for (Size k = mirror_offset_[i]; k < mirror_offset_[i + 1]; ++k) sum += mirror_conductance_[k];
    largest = std::max(largest, biot_modulus * sum / m.volume[i]);
  }
  largest = Communicator::world().max(largest);
  return largest > 0 ? 1.0 / largest : std::numeric_limits<double>::infinity();
}

void NonlocalDarcy::darcy_velocity(const Model& m, const std::vector<double>& phi, std::vector<double>& velocity) const {
  const auto& bonds = m.bonds;
  const int D = m.dimension;
  velocity.assign(3 * m.point_count(), 0.0);
  parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
    for (Size i = begin; i < end; ++i) {
      double moment[3] = {0, 0, 0};  // sum_j w_ij (phi_j - phi_i) xi_ij
      for (Size b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b) {
        const Index j = bonds.neighbor[b];
        const double dphi = bonds.weight[b] * (phi[j] - phi[i]);
        for (int d = 0; d < D; ++d)
          moment[d] += dphi * (m.reference_position[static_cast<Size>(D) * j + static_cast<Size>(d)] -
                               m.reference_position[static_cast<Size>(D) * i + static_cast<Size>(d)]);
      }
      const double* K_inv = m.shape_tensor_inverse.data() + static_cast<Size>(D * D) * i;  // symmetric
      for (int r = 0; r < D; ++r) {
        double gradient = 0;
        for (int c = 0; c < D; ++c) gradient += K_inv[r + D * c] * moment[c];
        velocity[3 * i + static_cast<Size>(r)] = -mobility_ * gradient;
      }
    }
  });
}

}  // namespace periporo::pore_fluid
