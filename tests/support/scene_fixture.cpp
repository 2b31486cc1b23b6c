#include "scene_fixture.hpp"

#include "placeholders.hpp"

#include "periporo/simulation/model.hpp"

namespace periporo::testing {

std::string block_scene(int dimension, const std::map<std::string, std::string>& values,
                        const std::string& extra) {
  std::map<std::string, std::string> v = {
      {"spacing", "0.1"}, {"ratio", "3.015"}, {"partial_volume", "linear"},
      {"jitter", "0"}, {"influence", "constant"}, {"stabilization", "0"},
      {"material", "hencky_elastic"}, {"bulk", "1e6"}, {"shear", "6e5"}, {"density", "1000"},
      {"lower", dimension == 2 ? "0 0" : "0 0 0"}, {"upper", dimension == 2 ? "2 1" : "1 1 1"},
      {"end_time", "0"}, {"time_step", "auto"}, {"neighbor_search", "cell_list"},
      {"material_extra", ""}, {"plugin", "elastic"}, {"correspondence", ""}, {"integrator_extra", ""}};
  for (const auto& [key, value] : values) v[key] = value;
  // A <correspondence> element replaces <stabilization> (the bond-associated formulation refuses one).
  const std::string formulation = v["correspondence"].empty()
                                      ? "  <stabilization coefficient=\"{stabilization}\"/>\n"
                                      : "  <correspondence {correspondence}/>\n";
  const std::string text =
      "<periporo dimension=\"" + std::to_string(dimension) + "\">\n"
      "  <plugins><plugin name=\"{plugin}\"/></plugins>\n"
      "  <discretization spacing=\"{spacing}\" horizon_ratio=\"{ratio}\" "
      "partial_volume=\"{partial_volume}\" jitter=\"{jitter}\"/>\n"
      "  <influence type=\"{influence}\"/>\n"
      "  <neighbor_search type=\"{neighbor_search}\"/>\n"
      + formulation +
      "  <materials><material name=\"m\" type=\"{material}\" density=\"{density}\" "
      "bulk_modulus=\"{bulk}\" shear_modulus=\"{shear}\" {material_extra}/></materials>\n"
      "  <bodies><body material=\"m\"><box lower=\"{lower}\" upper=\"{upper}\"/></body></bodies>\n"
      "  <integrator type=\"explicit_newmark\" time_step=\"{time_step}\" end_time=\"{end_time}\" {integrator_extra}/>\n" +
      extra + "</periporo>\n";
  return substitute(substitute(text, v), v);
}

std::string two_material_scene(const std::string& correspondence) {
  return "<periporo dimension=\"2\">\n  <plugins><plugin name=\"elastic\"/></plugins>\n"
         "  <discretization spacing=\"0.1\" horizon_ratio=\"3.015\" partial_volume=\"linear\" jitter=\"0.2\"/>\n" +
         correspondence +
         "  <materials><material name=\"soft\" type=\"hencky_elastic\" density=\"1000\" bulk_modulus=\"1e6\" "
         "shear_modulus=\"6e5\"/><material name=\"stiff\" type=\"hencky_elastic\" density=\"1000\" "
         "bulk_modulus=\"4e6\" shear_modulus=\"2.4e6\"/></materials>\n"
         "  <bodies><body material=\"soft\"><box lower=\"0 0\" upper=\"0.7 1\"/></body>"
         "<body material=\"stiff\"><box lower=\"0.7 0\" upper=\"1.5 1\"/></body></bodies>\n"
         "  <integrator type=\"explicit_newmark\" time_step=\"auto\" end_time=\"0\"/>\n</periporo>\n";
}

ColumnSupports column_supports() {
  return {"  <region name=\"base\"><box lower=\"-1 -1\" upper=\"2 0\"/></region>\n"
          "  <region name=\"sides\"><union><box lower=\"-1 -1\" upper=\"0.1 5\"/><box lower=\"0.9 -1\" upper=\"2 5\"/></union></region>\n",
          "  <boundary type=\"body_force\" region=\"all\" acceleration=\"0 -9.81\"/>\n"
          "  <boundary type=\"prescribed_displacement\" region=\"base\" component=\"y\" value=\"0\"/>\n"
          "  <boundary type=\"prescribed_displacement\" region=\"base\" component=\"x\" value=\"0\"/>\n"
          "  <boundary type=\"prescribed_displacement\" region=\"sides\" component=\"x\" value=\"0\"/>\n"};
}

bool is_interior(const Model& m, Index i, double margin, const Vec3& lower, const Vec3& upper) {
  const Vec3 X = m.point_vector(m.reference_position, i);
  for (int d = 0; d < m.dimension; ++d)
    if (X[d] - lower[d] < margin || upper[d] - X[d] < margin) return false;
  return true;
}

}  // namespace periporo::testing
