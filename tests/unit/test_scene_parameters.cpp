// Scene parameters and ${...} expressions (scene/scene_parameters.hpp): values against
// hand-computed ones, overrides of a parameter, and errors that name file and line.
#include <catch2/catch.hpp>

#include <cmath>

#include "periporo/base/expression.hpp"
#include "periporo/simulation/model.hpp"
#include "scene_fixture.hpp"

using namespace periporo;

TEST_CASE("expressions: arithmetic, precedence, functions, constants") {
  const std::map<std::string, double> names = {{"H", 17}, {"angle", 24}};
  CHECK(evaluate_expression("1 + 2 * 3", names) == 7);
  CHECK(evaluate_expression("(1 + 2) * 3", names) == 9);
  CHECK(evaluate_expression("2 ^ 3 ^ 2", names) == 512);  // right associative
  CHECK(evaluate_expression("-2 ^ 2", names) == 4);       // unary minus binds to the operand
  CHECK(evaluate_expression("10 / 4 - 1.5e0", names) == 1.0);
  CHECK(evaluate_expression("H / tan(angle * deg)", names) == Approx(17 / std::tan(24 * M_PI / 180)).epsilon(1e-15));
  CHECK(evaluate_expression("max(1, H, 3) + min(4, 2)", names) == 19);
  CHECK(evaluate_expression("sqrt(3) * sqrt(3)", names) == Approx(3).epsilon(1e-15));
  CHECK(evaluate_expression("pi", names) == M_PI);
  CHECK(evaluate_expression("ceil(17 / 0.75 - 0.5) * 0.75", names) == 17.25);
  CHECK(evaluate_expression("floor(2.7) + round(2.5)", names) == 5);
}

TEST_CASE("expressions: bad input says what and where") {
  const std::map<std::string, double> names = {{"H", 17}};
  const auto message = [&](const std::string& text) {
    try {
      evaluate_expression(text, names);
    } catch (const ExpressionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("2 * h"), Catch::Contains("unknown name 'h'"));
  CHECK_THAT(message("1 +"), Catch::Contains("expected a number"));
  CHECK_THAT(message("(1 + 2"), Catch::Contains("expected ')'"));
  CHECK_THAT(message("1 / 0"), Catch::Contains("division by zero"));
  CHECK_THAT(message("sqrt(-1)"), Catch::Contains("not defined"));
  CHECK_THAT(message("foo(1)"), Catch::Contains("unknown function 'foo'"));
  CHECK_THAT(message("2 3"), Catch::Contains("unexpected '3'"));
}

namespace {
const std::string parametric_block =
    "<periporo dimension=\"2\">\n"
    "  <parameters dx=\"0.1\" L=\"2\" half=\"L / 2\"/>\n"
    "  <plugins><plugin name=\"elastic\"/></plugins>\n"
    "  <discretization spacing=\"${dx}\"/>\n"
    "  <materials><material name=\"m\" type=\"hencky_elastic\" density=\"1000\" bulk_modulus=\"1e6\" "
    "shear_modulus=\"6e5\"/></materials>\n"
    "  <bodies><body material=\"m\"><box lower=\"0 0\" upper=\"${L} ${half}\"/></body></bodies>\n"
    "  <integrator type=\"explicit_newmark\" end_time=\"0\"/>\n"
    "</periporo>\n";
}

TEST_CASE("scene parameters: substituted everywhere, overridable, derived ones follow") {
  testing::Environment env;
  {
    Scene scene = env.build(parametric_block);
    CHECK(scene.simulation->model.point_count() == 20 * 10);
    CHECK(scene.simulation->model.spacing == 0.1);
  }
  SceneOptions options;
  options.overrides = {"parameters.L=4", "parameters.dx=0.2"};
  Scene scene = env.build(parametric_block, options);
  CHECK(scene.simulation->model.point_count() == 20 * 10);  // 4 x 2 at 0.2
  CHECK(scene.simulation->model.spacing == 0.2);
  // An override of a parameter the scene does not define would define an unused one.
  options.overrides = {"parameters.hlaf=4"};
  CHECK_THROWS_WITH(env.build(parametric_block, options),
                    Catch::Contains("<command line>") && Catch::Contains("defines no parameter 'hlaf'") &&
                        Catch::Contains("did you mean 'half'?") && Catch::Contains("defined: dx, L, half"));
}

TEST_CASE("scene parameters: an unknown name is an input error at its element") {
  testing::Environment env;
  std::string xml = parametric_block;
  xml.replace(xml.find("${L}"), 4, "${Length}");
  try {
    env.build(xml);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("test.xml:6") && Catch::Contains("<box>") &&
                             Catch::Contains("attribute 'upper'") && Catch::Contains("unknown name 'Length'"));
  }
  std::string bad_parameter = parametric_block;
  bad_parameter.replace(bad_parameter.find("L / 2"), 5, "L / 0");
  CHECK_THROWS_WITH(env.build(bad_parameter), Catch::Contains("test.xml:2") && Catch::Contains("parameter 'half'") &&
                                                  Catch::Contains("division by zero"));
  std::string unclosed = parametric_block;
  unclosed.replace(unclosed.find("${dx}"), 5, "${dx");
  CHECK_THROWS_WITH(env.build(unclosed), Catch::Contains("without a closing"));
}
