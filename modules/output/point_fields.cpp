#include "modules/output/point_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "periporo/base/parallel.hpp"
#include "periporo/mechanics/bond_failure.hpp"

namespace periporo {

namespace {

PointField vector_field(const std::string& name, const std::string& doc,
                        std::vector<double> Model::*member) {
  return {name, 3, doc, [member](const Model& m, std::vector<double>& out) {
            const auto& field = m.*member;
            const Size D = static_cast<Size>(m.dimension);
            out.assign(m.point_count() * 3, 0.0);
            for (Size i = 0; i < m.point_count(); ++i)
              for (Size d = 0; d < D; ++d) out[3 * i + d] = field[D * i + d];
          }};
}

PointField tensor_field(const std::string& name, const std::string& doc,
                        std::function<Mat3(const Model&, Size)> tensor) {
  return {name, 9, doc, [tensor](const Model& m, std::vector<double>& out) {
            out.assign(m.point_count() * 9, 0.0);
            parallel_for_chunks(m.point_count(), [&](Size begin, Size end) {
              for (Size i = begin; i < end; ++i) {
                const Mat3 T = tensor(m, i);
                for (int r = 0; r < 3; ++r)
                  for (int c = 0; c < 3; ++c) out[9 * i + 3 * static_cast<Size>(r) + static_cast<Size>(c)] = T(r, c);
              }
            });
          }};
}

PointField scalar_field(const std::string& name, const std::string& doc,
                        std::function<double(const Model&, Size)> value) {
  return {name, 1, doc, [value](const Model& m, std::vector<double>& out) {
            out.resize(m.point_count());
            for (Size i = 0; i < m.point_count(); ++i) out[i] = value(m, i);
          }};
}

Mat3 cauchy(const Model& m, Size i) {
  const Mat3& F = m.deformation_gradient[i];
  return m.piola_stress[i] * F.transpose() / F.determinant();
}

}  // namespace

std::vector<PointField> available_point_fields(const Model& model) {
  std::vector<PointField> fields = {
      vector_field("displacement", "u (m)", &Model::displacement),
      vector_field("velocity", "v (m/s)", &Model::velocity),
      vector_field("acceleration", "a (m/s^2)", &Model::acceleration),
      vector_field("force_density", "internal force per reference volume L (N/m^3)",
                   &Model::force_density),
      tensor_field("stress", "Cauchy stress sigma = P F^T / J (Pa), tension positive",
                   [](const Model& m, Size i) { return cauchy(m, i); }),
      tensor_field("first_piola_stress", "P (Pa)",
                   [](const Model& m, Size i) { return m.piola_stress[i]; }),
      tensor_field("deformation_gradient", "nonlocal F",
                   [](const Model& m, Size i) { return m.deformation_gradient[i]; }),
      scalar_field("mean_stress", "Cauchy mean stress tr(sigma)/3 (Pa), tension positive",
                   [](const Model& m, Size i) { return cauchy(m, i).trace() / 3.0; }),
      scalar_field("deviatoric_stress", "q = sqrt(3/2) |dev sigma| (Pa)",
                   [](const Model& m, Size i) {
                     const Mat3 s = cauchy(m, i);
                     return std::sqrt(1.5) * (s - s.trace() / 3.0 * Mat3::Identity()).norm();
                   }),
      scalar_field("J", "det F",
                   [](const Model& m, Size i) { return m.deformation_gradient[i].determinant(); }),
      scalar_field("damage", "share of the family's neighbour volume whose bond broke (bond failure; 0: none, 1: all)",
                   [](const Model& m, Size i) { return damage(m, i); }),
      scalar_field("removed", "1 where an event took the point out of the body (it stays where it was, carrying "
                              "nothing: threshold it away in ParaView), else 0",
                   [](const Model& m, Size i) { return m.is_removed(i) ? 1.0 : 0.0; }),
      scalar_field("material_id", "index of the material in <materials>",
                   [](const Model& m, Size i) { return static_cast<double>(m.material_of[i]); }),
      scalar_field("volume", "reference volume (m^3; m^2 per unit thickness in 2D)",
                   [](const Model& m, Size i) { return m.volume[i]; }),
  };
  // Fields reported by the materials; NaN on points of materials that lack the field.
  std::vector<std::string> material_names;
  for (const auto& mat : model.materials)
    for (const auto& f : mat.model->output_fields())
      if (std::find(material_names.begin(), material_names.end(), f.name) == material_names.end()) {
        material_names.push_back(f.name);
        const std::string key = f.name;
        fields.push_back({key, 1, f.doc + " (material output)", [key](const Model& m, std::vector<double>& out) {
                            out.assign(m.point_count(), std::numeric_limits<double>::quiet_NaN());
                            for (Size k = 0; k < m.materials.size(); ++k) {
                              const auto names = m.materials[k].model->output_fields();
                              for (std::size_t f = 0; f < names.size(); ++f)
                                if (names[f].name == key) m.material_output(k, f, out);
                            }
                          }});
      }
  for (const auto& [name, extra] : model.extra_fields) {
    const std::string key = name;
    fields.push_back({name, extra.components, extra.doc, [key](const Model& m, std::vector<double>& out) {
                        out = m.extra_fields.at(key).values;
                      }});
  }
  return fields;
}

std::vector<std::string> core_point_field_names() {
  return {"displacement", "velocity", "acceleration", "force_density", "stress",
          "first_piola_stress", "deformation_gradient", "mean_stress", "deviatoric_stress",
          "J", "damage", "removed", "material_id", "volume"};
}

}  // namespace periporo

namespace periporo {

std::vector<std::string> resolve_field_names(const Model& model, const std::vector<std::string>& requested,
                                             const Parameters& output_parameters) {
  std::vector<std::string> names;
  auto add = [&](const std::string& n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  for (const auto& r : requested) {
    if (r != "material_fields") {
      add(r);
      continue;
    }
    for (const auto& mat : model.materials)
      for (const auto& f : mat.model->output_fields()) add(f.name);
  }
  const auto fields = available_point_fields(model);
  for (const auto& n : names) {
    if (std::any_of(fields.begin(), fields.end(), [&](const PointField& f) { return f.name == n; })) continue;
    std::string list;
    for (const auto& f : fields) list += (list.empty() ? "" : ", ") + f.name;
    output_parameters.fail("fields", "unknown field '" + n + "'; available: " + list);
  }
  return names;
}

}  // namespace periporo
