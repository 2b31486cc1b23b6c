#include "periporo/simulation/integration_points.hpp"

#include <algorithm>
#include <sstream>

#include "periporo/distributed/communicator.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

namespace {

// Whether integration point q of material k lies in the selection (see the header).
bool selected(const Model& m, Size k, Size q, const std::vector<char>& wanted) {
  const Index ip = m.materials[k].integration_points[q];
  if (!m.on_bonds()) return wanted[ip];
  const auto& b = m.bond_integration;
  const Size p = b.pair[ip];
  const auto counts = [&](Index end) { return static_cast<Size>(m.material_of[end]) != k || wanted[end]; };
  return counts(b.first[p]) && counts(b.second[p]);
}

// The first complaint of any rank (in rank order, the global order of the points): rank 0
// reports it; the other ranks learn that there was one.
std::string agreed_complaint(const std::string& mine) {
  const Communicator& comm = Communicator::world();
  if (!comm.distributed()) return mine;
  std::vector<char> text(mine.begin(), mine.end());
  text.push_back('\0');
  const std::vector<char> all = comm.gather_bytes(text);
  const bool any = comm.any(!mine.empty());
  if (!any) return {};
  if (comm.rank() != 0) return "a point on another rank: rank 0 reports it";
  for (auto at = all.begin(); at != all.end();) {
    const auto end = std::find(at, all.end(), '\0');
    if (end != at) return std::string(at, end);
    at = end + 1;
  }
  return {};
}

std::string local_complaint(Model& m, const std::vector<Index>& points, const IntegrationPointVisit& visit) {
  std::vector<char> wanted(m.point_count(), 0);
  for (const Index i : points) wanted[i] = 1;
  for (Size k = 0; k < m.materials.size(); ++k) {
    auto& binding = m.materials[k];
    for (Size q = 0; q < binding.integration_points.size(); ++q) {
      if (!selected(m, k, q, wanted)) continue;
      const Vec3 X = m.integration_point_position(k, q);
      const std::string complaint = visit(binding, binding.state.data() + q * binding.state_stride, X);
      if (!complaint.empty()) {
        std::ostringstream s;
        s << "material '" << binding.name << "' at ";
        if (m.on_bonds()) s << "the bond with midpoint X = (";
        else s << "point " << m.global_id(binding.integration_points[q]) << " (X = ";
        s << X.head(m.dimension).transpose() << "): " << complaint;
        return s.str();
      }
    }
  }
  return {};
}

}  // namespace

std::string visit_integration_points(Model& m, const std::vector<Index>& points, const IntegrationPointVisit& visit) {
  return agreed_complaint(local_complaint(m, points, visit));
}

}  // namespace periporo
