// Short-range contact between points that are not bonded (never were, or whose bond
// broke): pieces that have separated neither stick together nor pass through each
// other. A penalty repulsion acts on every such pair closer than the contact radius r_c
// (Peridigm's short-range force, docs/theory.md 6.3):
//   b_i += (k / delta) (r_c - |y_ij|) (y_i - y_j)/|y_ij| V_j,   y = current positions,
// with k = stiffness_factor x the bond micromodulus c of the stable-time-step estimate
// (c = 8 M / (pi delta^3) in 2D, 10 M / (pi delta^4) in 3D): with factor 1 a contact
// pair is as stiff as the softest bond (length delta). That is too soft to stop an
// impact (two blocks meeting at 7 m/s interpenetrated by 3 dx, tests/verification/
// test_contact.cpp); the default 10 stops them at 0.3 dx, and a pair is then still
// softer than the ~28 bonds of a 2D family together (m = 3), so the estimated step
// (which is 2x conservative, docs/verification.md) holds when r_c < dx.
// Frictionless; the forces are pairwise equal and opposite (momentum is conserved).
// Bonded pairs are excluded: their interaction is the material's.
// The pairs are found each step on a uniform grid of cell size >= r_c over the current
// positions (counting sort, O(N)); each point gathers its own force, so the result does
// not depend on the number of threads, nor of ranks: on several, each rank receives the
// points of the others that can touch its own, found by their current positions (the
// ghosts of the reference configuration would miss pieces that moved far).
#include <algorithm>
#include <array>
#include <cmath>

#include "periporo/base/parallel.hpp"
#include "periporo/base/registry.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/interfaces/boundary_condition.hpp"
#include "periporo/mechanics/stable_time_step.hpp"
#include "periporo/simulation/model.hpp"
#include "periporo/simulation/setup_context.hpp"

namespace periporo {
namespace {

class ShortRangeContact final : public BoundaryCondition {
 public:
  explicit ShortRangeContact(const Parameters& p) : parameters_(p), factor_(p.real("stiffness_factor")) {}
  static ParameterSchema schema() {
    ParameterSchema s;
    s.string("region", "Points that take part ('all' for every point).").default_value("all");
    s.real("radius", "m", "Contact radius r_c: unbonded points closer than this repel (default 0.9 dx; "
                          "keep it below dx so that an intact lattice feels none).")
        .positive()
        .optional();
    s.real("stiffness_factor", "", "Penalty k as a multiple of the bond micromodulus c/delta of the time-step "
                                   "estimate (1: as stiff as the softest bond; much above 10 lower the safety factor).")
        .positive()
        .default_value("10");
    return s;
  }
  static const char* summary() {
    return "Penalty repulsion between unbonded points closer than a contact radius (separated pieces collide).";
  }

  void bind(const SetupContext& context) override {
    const Model& m = context.model();
    points_ = context.region(parameters_).points;
    for (Index i : points_)
      if (m.decomposition.owns(i)) owned_.push_back(i);
    region_count_ = m.region_size(points_);
    dimension_ = m.dimension;
    radius_ = parameters_.has("radius") ? parameters_.real("radius") : 0.9 * m.spacing;
    // The stiffest material sets k (a conservative bound for the time step).
    double modulus = 0;
    for (const auto& mat : m.materials) modulus = std::max(modulus, mat.moduli.p_wave());
    stiffness_ = factor_ * bond_micromodulus(dimension_, modulus, m.horizon) / m.horizon;
  }
  bool applies_force() const override { return true; }

  // On the owned points (ghosts take no force: their motion comes from their owners).
  void add_force_density(Model& m, double /*t*/) const override {
    gather_candidates(m);
    sort_into_cells();
    const Size D = static_cast<Size>(dimension_);
    parallel_for_chunks(owned_.size(), [&](Size begin, Size end) {
      for (Size k = begin; k < end; ++k) {
        const Index i = owned_[k];
        const Vec3 f = force_on(m, i, first_owned_ + k);
        for (Size d = 0; d < D; ++d) m.body_force[D * i + d] += f[static_cast<Eigen::Index>(d)];
      }
    });
  }

 private:
  Vec3 position(const Model& m, Index i) const { return m.point_vector(m.position, i); }
  // The volume a point repels with: none once an event removed it (the force on it is
  // dropped with its body force, Model::compute_body_force).
  static double contact_volume(const Model& m, Index i) { return m.is_removed(i) ? 0.0 : m.volume[i]; }

  // The region's points that can touch an owned one, in increasing global id: on one rank
  // all of them; on several, every rank's owned points within r_c of this rank's owned
  // points' bounding box, by their current positions (collective: the pieces move).
  // Also the bounding box of the whole region, which sets the cell grid, so that every
  // rank sorts into the cells of a one-rank run and sums each force in its order.
  void gather_candidates(const Model& m) const {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (Index i : owned_) {
      lo = lo.cwiseMin(position(m, i));
      hi = hi.cwiseMax(position(m, i));
    }
    candidates_.clear();
    const auto add_owned = [&] {
      first_owned_ = candidates_.size();
      for (Index i : owned_) candidates_.push_back({m.global_id(i), position(m, i), contact_volume(m, i)});
    };
    const Communicator& comm = Communicator::world();
    if (!comm.distributed()) {
      lower_ = lo;
      upper_ = hi;
      add_owned();
      return;
    }
    const std::vector<double> boxes = comm.all_gather({lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()});
    const auto box = [&](int r, int corner) { return Vec3(&boxes[static_cast<Size>(6 * r + 3 * corner)]); };
    lower_ = Vec3::Constant(1e300);
    upper_ = Vec3::Constant(-1e300);
    std::vector<int> peers;
    std::vector<std::vector<double>> outgoing;
    for (int r = 0; r < comm.size(); ++r) {
      lower_ = lower_.cwiseMin(box(r, 0));
      upper_ = upper_.cwiseMax(box(r, 1));
      if (r == comm.rank()) continue;
      peers.push_back(r);
      outgoing.emplace_back();
      const Vec3 reach_lo = box(r, 0) - Vec3::Constant(radius_), reach_hi = box(r, 1) + Vec3::Constant(radius_);
      for (Index i : owned_) {
        const Vec3 x = position(m, i);
        if ((x.array() < reach_lo.array()).any() || (x.array() > reach_hi.array()).any()) continue;
        outgoing.back().insert(outgoing.back().end(), {static_cast<double>(m.global_id(i)), contact_volume(m, i), x.x(), x.y(), x.z()});
      }
    }
    const std::vector<std::vector<double>> received = comm.exchange(peers, outgoing);
    // Ranks own increasing ranges of ids: in rank order, the candidates are in id order.
    for (std::size_t p = 0, r = 0; r < static_cast<std::size_t>(comm.size()); ++r) {
      if (static_cast<int>(r) == comm.rank()) {
        add_owned();
        continue;
      }
      const std::vector<double>& v = received[p++];
      for (std::size_t k = 0; k + 5 <= v.size(); k += 5)
        candidates_.push_back({static_cast<Index>(v[k]), Vec3(v[k + 2], v[k + 3], v[k + 4]), v[k + 1]});
    }
  }

  // Grid over the region's current bounding box, cells of side >= r_c, at most ~4 cells
  // per point of the region.
  void sort_into_cells() const {
    cell_size_ = radius_;
    for (;;) {
      double cells = 1;
      for (int d = 0; d < dimension_; ++d) cells *= std::floor((upper_[d] - lower_[d]) / cell_size_) + 1;
      if (cells <= 4.0 * static_cast<double>(region_count_) + 64) break;
      cell_size_ *= 2;
    }
    for (int d = 0; d < 3; ++d)
      cells_[d] = d < dimension_ ? static_cast<long>(std::floor((upper_[d] - lower_[d]) / cell_size_)) + 1 : 1;
    const Size n_cells = static_cast<Size>(cells_[0] * cells_[1] * cells_[2]);
    cell_of_.resize(candidates_.size());
    start_.assign(n_cells + 1, 0);
    for (Size k = 0; k < candidates_.size(); ++k) {
      cell_of_[k] = cell_index(coordinates(candidates_[k].x));
      ++start_[cell_of_[k] + 1];
    }
    for (Size c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
    order_.resize(candidates_.size());
    std::vector<Size> fill(start_.begin(), start_.end() - 1);
    for (Size k = 0; k < candidates_.size(); ++k) order_[fill[cell_of_[k]]++] = k;  // increasing id per cell
  }

  // Cells outside the grid (a candidate beyond the region's box cannot be) are clamped.
  std::array<long, 3> coordinates(const Vec3& x) const {
    std::array<long, 3> c{0, 0, 0};
    for (int d = 0; d < dimension_; ++d)
      c[static_cast<Size>(d)] = std::clamp(static_cast<long>(std::floor((x[d] - lower_[d]) / cell_size_)), 0L, cells_[d] - 1);
    return c;
  }
  Size cell_index(const std::array<long, 3>& c) const {
    return static_cast<Size>((c[2] * cells_[1] + c[1]) * cells_[0] + c[0]);
  }

  // Whether i holds an intact bond to the point of global id j (families are in
  // increasing id, local order being global order).
  bool bonded(const Model& m, Index i, Index j) const {
    const auto first = m.bonds.neighbor.begin() + static_cast<std::ptrdiff_t>(m.bonds.offset[i]);
    const auto last = m.bonds.neighbor.begin() + static_cast<std::ptrdiff_t>(m.bonds.offset[i + 1]);
    const auto it = std::lower_bound(first, last, j, [&](Index n, Index id) { return m.global_id(n) < id; });
    return it != last && m.global_id(*it) == j && m.bonds.weight[static_cast<Size>(it - m.bonds.neighbor.begin())] > 0;
  }

  Vec3 force_on(const Model& m, Index i, Size k) const {
    const Vec3 xi = candidates_[k].x;
    const auto c = coordinates(xi);
    Vec3 f = Vec3::Zero();
    const long reach_z = dimension_ == 3 ? 1 : 0;
    for (long dz = -reach_z; dz <= reach_z; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          const std::array<long, 3> n{c[0] + dx, c[1] + dy, c[2] + dz};
          if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= cells_[0] || n[1] >= cells_[1] || n[2] >= cells_[2]) continue;
          const Size cell = cell_index(n);
          for (Size s = start_[cell]; s < start_[cell + 1]; ++s) {
            const Size kj = order_[s];
            if (kj == k) continue;
            const Candidate& j = candidates_[kj];
            const Vec3 y = xi - j.x;
            const double r = y.norm();
            if (!(r < radius_) || r == 0 || bonded(m, i, j.global)) continue;
            f += stiffness_ * (radius_ - r) / r * j.volume * y;
          }
        }
    return f;
  }

  struct Candidate {
    Index global;
    Vec3 x;
    double volume;
  };

  Parameters parameters_;
  double factor_;
  std::vector<Index> points_, owned_;  // the region's points here, and those owned
  Size region_count_ = 0;              // on every rank
  int dimension_ = 2;
  double radius_ = 0, stiffness_ = 0;
  // Scratch of the candidates and the cell sort, rebuilt every step.
  mutable std::vector<Candidate> candidates_;
  mutable Size first_owned_ = 0;  // the owned points' place among the candidates
  mutable double cell_size_ = 0;
  mutable Vec3 lower_ = Vec3::Zero(), upper_ = Vec3::Zero();
  mutable std::array<long, 3> cells_{1, 1, 1};
  mutable std::vector<Size> cell_of_, start_, order_;
};

const BuiltinRegistration registration([](Registry& r) {
  r.boundary.add<ShortRangeContact>("short_range_contact", Ranks::several);
});

}  // namespace
}  // namespace periporo
