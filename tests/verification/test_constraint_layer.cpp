// The thin-layer warning (simulation/constraint_layer.hpp): a prescribed layer one
// horizon thick is reported, two horizons are enough for the point formulation, the
// bond-associated one needs three; the corners of a platen next to the free sides of a
// specimen are not mistaken for a thin layer.
#include <catch2/catch.hpp>

#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

namespace {
// A 2 x 2.4 block (dx 0.1, delta 0.3015) with fixed bottom and top layers `thickness` deep.
std::vector<std::string> warnings(double thickness, bool bond_associated, const char* jitter = "0") {
  const std::string t = std::to_string(thickness), top = std::to_string(2.4 - thickness);
  const std::string extra =
      "<regions><region name=\"base\"><box lower=\"-1 -1\" upper=\"3 " + t + "\"/></region>"
      "<region name=\"top\"><box lower=\"-1 " + top + "\" upper=\"3 3\"/></region></regions>\n"
      "<boundary_conditions>"
      "<boundary type=\"prescribed_displacement\" region=\"base\" component=\"y\" value=\"0\"/>"
      "<boundary type=\"prescribed_velocity\" region=\"top\" component=\"y\" value=\"-0.01\"/>"
      "</boundary_conditions>\n";
  std::map<std::string, std::string> setting = {{"upper", "2 2.4"}, {"jitter", jitter}};
  if (bond_associated) setting["correspondence"] = "type=\"bond_associated\"";
  testing::Environment env;
  return env.build(testing::block_scene(2, setting, extra)).warnings;
}
}  // namespace

TEST_CASE("a prescribed layer thinner than the formulation needs is reported, a thick enough one is not") {
  // Layers of 3 rows (one horizon), 6 rows (two) and 9 rows (three) of dx = 0.1.
  const auto thin_point = warnings(0.3, false);
  REQUIRE(thin_point.size() == 2);
  CHECK_THAT(thin_point[0], Catch::Contains("test.xml:11: <boundary>") &&
                                Catch::Contains("its layer is thinner than 2 horizons (0.603 m)") &&
                                Catch::Contains("the first at (0.05, 0.05)"));
  CHECK_THAT(thin_point[1], Catch::Contains("the first at (0.05, 2.25)"));  // the top layer
  CHECK(warnings(0.6, false).empty());
  // One row: the body points next to it are cut on the far side as well.
  const auto one_row = warnings(0.1, false);
  REQUIRE(one_row.size() == 2);
  CHECK_THAT(one_row[0], Catch::Contains("20 of the 20 points"));
  // Irregular points (jitter 0.3 dx) leave family moments of a few per cent: no warning.
  const auto jittered = warnings(0.6, false, "0.3");
  INFO((jittered.empty() ? "" : jittered.front()));
  CHECK(jittered.empty());
  CHECK(warnings(0.3, false, "0.3").size() == 2);
  CHECK(warnings(0.9, true, "0.3").empty());
  const auto thin_bonds = warnings(0.6, true);
  REQUIRE(thin_bonds.size() == 2);
  CHECK_THAT(thin_bonds[0], Catch::Contains("thinner than 3 horizons"));
  const auto thick_bonds = warnings(0.9, true);
  INFO((thick_bonds.empty() ? "" : thick_bonds.front()));
  CHECK(thick_bonds.empty());
}
