// Bad scenes are refused with a message naming the file, line, element and what was
// expected. Line numbers refer to the layout of testing::block_scene: 3 discretization,
// 4 influence, 7 materials, 8 bodies, 9 integrator, 10+ the extra elements.
#include <catch2/catch.hpp>

#include "scene_fixture.hpp"

using namespace periporo;
using Catch::Matchers::Contains;

namespace {
std::string error_of(const std::string& xml, const SceneOptions& options = {}) {
  testing::Environment env;
  try {
    env.build(xml, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

const std::string good = testing::block_scene(2);
}  // namespace

TEST_CASE("the base scene of these tests is valid") { CHECK(error_of(good) == "(no error)"); }

TEST_CASE("typo in an element name") {
  CHECK_THAT(error_of(replaced(good, "<influence ", "<influense ")),
             Contains("test.xml:4: <influense>") && Contains("unknown element <influense>") &&
                 Contains("did you mean <influence>?"));
}

TEST_CASE("typo in an attribute name") {
  CHECK_THAT(error_of(replaced(good, "bulk_modulus=", "bulk_modulos=")),
             Contains("test.xml:7: <material>") && Contains("unknown attribute 'bulk_modulos'") &&
                 Contains("did you mean 'bulk_modulus'?"));
}

TEST_CASE("missing required parameter") {
  CHECK_THAT(error_of(replaced(good, "density=\"1000\"", "")),
             Contains("test.xml:7: <material>") && Contains("missing required attribute 'density'"));
}

TEST_CASE("wrong type") {
  CHECK_THAT(error_of(replaced(good, "density=\"1000\"", "density=\"heavy\"")),
             Contains("test.xml:7: <material>") && Contains("'density' = \"heavy\" is not a number"));
}

TEST_CASE("out-of-range values: negative modulus, zero spacing, horizon below one spacing") {
  CHECK_THAT(error_of(testing::block_scene(2, {{"bulk", "-3e6"}})),
             Contains("test.xml:7: <material>") && Contains("'bulk_modulus' = -3e+06 is out of range: expected > 0"));
  CHECK_THAT(error_of(testing::block_scene(2, {{"spacing", "0"}})),
             Contains("test.xml:3: <discretization>") && Contains("'spacing' = 0 is out of range"));
  CHECK_THAT(error_of(testing::block_scene(2, {{"ratio", "0.8"}})),
             Contains("test.xml:3: <discretization>") && Contains("'horizon_ratio' = 0.8 is out of range: expected >= 1"));
}

TEST_CASE("unknown component type lists the known names") {
  CHECK_THAT(error_of(testing::block_scene(2, {{"influence", "conicl"}})),
             Contains("test.xml:4: <influence>") &&
                 Contains("unknown influence function type 'conicl' (did you mean 'conical'?)") &&
                 Contains("known: conical, constant, gaussian"));
  CHECK_THAT(error_of(testing::block_scene(2, {{"material", "drucker"}})),
             Contains("unknown material type 'drucker'") && Contains("known: hencky_elastic, linear_elastic"));
}

TEST_CASE("a region that selects no points") {
  const std::string xml = testing::block_scene(
      2, {}, "<regions><region name=\"far\"><box lower=\"5 5\" upper=\"6 6\"/></region></regions>\n");
  CHECK_THAT(error_of(xml), Contains("test.xml:10: <region>") && Contains("region 'far' selects no points"));
}

TEST_CASE("a boundary condition naming an unknown region") {
  const std::string xml = testing::block_scene(
      2, {}, "<boundary_conditions><boundary type=\"body_force\" region=\"al\" acceleration=\"0 -9.81\"/>"
             "</boundary_conditions>\n");
  CHECK_THAT(error_of(xml), Contains("test.xml:10: <boundary>") && Contains("unknown region 'al'") &&
                                Contains("did you mean 'all'?"));
}

TEST_CASE("a missing plugin library") {
  CHECK_THAT(error_of(replaced(good, "<plugin name=\"elastic\"/>", "<plugin name=\"elastik\"/>")),
             Contains("test.xml:2: <plugin>") && Contains("plugin 'elastik' not found"));
}

TEST_CASE("mixed or incomplete elastic constants") {
  CHECK_THAT(error_of(replaced(good, "shear_modulus=\"6e5\"", "poisson_ratio=\"0.3\"")),
             Contains("give either bulk_modulus and shear_modulus, or youngs_modulus and poisson_ratio"));
  CHECK_THAT(error_of(replaced(good, "shear_modulus=\"6e5\"", "")), Contains("'shear_modulus': missing"));
}

TEST_CASE("malformed XML, entity declarations and bad overrides") {
  CHECK_THAT(error_of(replaced(good, "</materials>", "</material>")), Contains("XML syntax error"));
  CHECK_THAT(error_of("<!DOCTYPE x [<!ENTITY a \"aaaa\">]>\n" + good), Contains("entity expansion is refused"));
  SceneOptions set;
  set.overrides = {"integrator.end_tme=1"};
  CHECK_THAT(error_of(good, set), Contains("unknown attribute 'end_tme'"));
  set.overrides = {"integratr.end_time=1"};
  CHECK_THAT(error_of(good, set), Contains("<command line>") && Contains("no element matches 'integratr'"));
}

TEST_CASE("overrides change the scene") {
  testing::Environment env;
  SceneOptions set;
  set.overrides = {"materials/material[m].density=2500", "integrator.time_step=1e-5"};
  Scene scene = env.build(good, set);
  CHECK(scene.simulation->model.materials.front().density == 2500);
  CHECK(scene.simulation->time_step == 1e-5);
}
