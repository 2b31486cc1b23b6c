// Schema validation: every kind of bad attribute is refused with its location.
#include <catch2/catch.hpp>

#include "periporo/base/parameters.hpp"

using namespace periporo;

namespace {
ParameterSchema example_schema() {
  ParameterSchema s;
  s.real("bulk_modulus", "Pa", "K").positive();
  s.real("ratio", "", "r").at_least(0).at_most(1).default_value("0.5");
  s.integer("count", "n").positive().optional();
  s.choice("mode", {"fast", "exact"}, "m").default_value("fast");
  s.real_list("gravity", "m/s^2", "g").length_is_dimension().optional();
  s.boolean("flag", "f").default_value("false");
  return s;
}
const SourceLocation here{"scene.xml", 12, "material"};

std::string error_of(const std::map<std::string, std::string>& attributes) {
  try {
    validate_parameters(example_schema(), attributes, here, 2);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("valid attributes are converted and defaults filled in") {
  const Parameters p = validate_parameters(
      example_schema(), {{"bulk_modulus", "3.8e6"}, {"gravity", "0 -9.81"}, {"flag", "true"}}, here, 2);
  CHECK(p.real("bulk_modulus") == 3.8e6);
  CHECK(p.real("ratio") == 0.5);
  CHECK(p.string("mode") == "fast");
  CHECK(p.real_list("gravity") == std::vector<double>{0, -9.81});
  CHECK(p.boolean("flag"));
  CHECK_FALSE(p.has("count"));
}

TEST_CASE("bad attributes name the file, line, element and what was expected") {
  using Catch::Matchers::Contains;
  CHECK_THAT(error_of({{"bulk_modulos", "1"}}),
             Contains("scene.xml:12: <material>") && Contains("unknown attribute 'bulk_modulos'") &&
                 Contains("did you mean 'bulk_modulus'"));
  CHECK_THAT(error_of({}), Contains("missing required attribute 'bulk_modulus'"));
  CHECK_THAT(error_of({{"bulk_modulus", "abc"}}), Contains("is not a number"));
  CHECK_THAT(error_of({{"bulk_modulus", "-1"}}), Contains("out of range: expected > 0"));
  CHECK_THAT(error_of({{"bulk_modulus", "0"}}), Contains("out of range"));
  CHECK_THAT(error_of({{"bulk_modulus", "1"}, {"ratio", "1.5"}}), Contains("expected [0, 1]"));
  CHECK_THAT(error_of({{"bulk_modulus", "1"}, {"count", "2.5"}}), Contains("not an integer"));
  CHECK_THAT(error_of({{"bulk_modulus", "1"}, {"mode", "fats"}}),
             Contains("not one of: fast, exact") && Contains("did you mean 'fast'"));
  CHECK_THAT(error_of({{"bulk_modulus", "1"}, {"gravity", "0 -9.81 0"}}), Contains("must have 2 components"));
  CHECK_THAT(error_of({{"bulk_modulus", "1"}, {"flag", "maybe"}}), Contains("not a boolean"));
  CHECK_THAT(error_of({{"bulk_modulus", "1e400"}}), Contains("bulk_modulus"));
  CHECK_THAT(error_of({{"bulk_modulus", "nan"}}), Contains("bulk_modulus"));
}

TEST_CASE("closest_name suggests only near misses") {
  CHECK(closest_name("conicl", {"constant", "conical", "gaussian"}) == "conical");
  CHECK(closest_name("xyz", {"constant", "conical", "gaussian"}).empty());
}

TEST_CASE("a component's own parameter replaces the interface's of the same name") {
  ParameterSchema common;
  common.string("region", "required by the interface");
  ParameterSchema own;
  own.string("region", "the component's, with a default").default_value("all");
  own.real("radius", "m", "r").positive().optional();
  common.merge(own);
  const Parameters p = validate_parameters(common, {}, here, 2);  // no region given
  CHECK(p.string("region") == "all");
  CHECK(common.find("region")->doc() == "the component's, with a default");
}

TEST_CASE("a non-finite number is named without a unit glued to the sentence") {
  CHECK(error_of({{"bulk_modulus", "inf"}}).find("is not a finite number") != std::string::npos);
  CHECK(error_of({{"bulk_modulus", "inf"}}).find("finite number Pa") == std::string::npos);
}
