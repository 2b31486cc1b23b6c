// Expressions over variables (base/expression.hpp) and their exact derivatives: values
// against hand-computed ones, derivatives against closed forms and against central
// differences of the expression itself (an independent computation: it never looks at
// the derivative tree), over every function of the language.
#include <catch2/catch.hpp>

#include <cmath>

#include "periporo/base/expression.hpp"

using namespace periporo;

namespace {
const std::vector<std::string> kVariables = {"x", "y", "t"};

Expression parse(const std::string& text) { return Expression::parse(text, {{"a", 0.7}}, kVariables); }

// d f / d v_k by a fourth-order central difference, step h.
double central_difference(const Expression& f, std::vector<double> v, int k, double h) {
  const auto at = [&](double shift) {
    std::vector<double> w = v;
    w[static_cast<std::size_t>(k)] += shift;
    return f(w);
  };
  return (8 * (at(h) - at(-h)) - (at(2 * h) - at(-2 * h))) / (12 * h);
}
}  // namespace

TEST_CASE("an expression over variables evaluates like the formula it writes") {
  const std::vector<double> v = {0.3, -1.2, 2.5};
  CHECK(parse("x + 2 * y - t")(v) == Approx(0.3 - 2.4 - 2.5).epsilon(1e-15));
  CHECK(parse("a * x ^ 2")(v) == Approx(0.7 * 0.09).epsilon(1e-15));
  CHECK(parse("max(x, y, t) - min(x, y)")(v) == Approx(2.5 + 1.2).epsilon(1e-15));
  CHECK(parse("cos(pi * t)")(v) == Approx(std::cos(M_PI * 2.5)).margin(1e-15));
  CHECK(parse("3 * 4 + x").depends_on(0));
  CHECK_FALSE(parse("3 * 4 + x").depends_on(2));
  CHECK_FALSE(parse("0 * t + x").depends_on(2));  // folded away
  CHECK(parse("2 ^ 3 * a").is_constant());
  CHECK_THROWS_WITH(Expression::parse("x + z", {}, kVariables),
                    Catch::Contains("unknown name 'z'") && Catch::Contains("the variables here are x, y, t"));
  CHECK_THROWS_WITH(parse("1 / (x - x)")({0.1, 0, 0}), Catch::Contains("division by zero"));
  CHECK_THROWS_WITH(parse("sqrt(y)")({0, -1, 0}), Catch::Contains("sqrt is not defined there"));
  CHECK_THROWS_WITH(parse("x")({1, 2}), Catch::Contains("3 variable values expected"));
}

TEST_CASE("derivatives are exact: closed forms") {
  const std::vector<double> v = {0.4, 1.5, 2.0};
  CHECK(parse("t ^ 3").derivative(2)(v) == Approx(12).epsilon(1e-15));
  CHECK(parse("t ^ 3").derivative(2).derivative(2)(v) == Approx(12).epsilon(1e-15));
  CHECK(parse("sin(a * t) * x").derivative(2)(v) == Approx(0.4 * 0.7 * std::cos(1.4)).epsilon(1e-15));
  CHECK(parse("sin(a * t) * x").derivative(2).derivative(2)(v) ==
        Approx(-0.4 * 0.49 * std::sin(1.4)).epsilon(1e-15));
  CHECK(parse("x * y").derivative(2).is_constant());  // no t: zero
  CHECK(parse("x * y").derivative(2)(v) == 0);
  CHECK(parse("abs(x - 1)").derivative(0)(v) == -1);
  CHECK(parse("min(x, 1) + max(y, 1)").derivative(0)(v) == 1);
  CHECK(parse("min(x, 1) + max(y, 1)").derivative(1)(v) == 1);
  CHECK(parse("min(x, 0.1)").derivative(0)(v) == 0);
  CHECK(parse("floor(3 * t) + x").derivative(2)(v) == 0);
  CHECK(parse("2 ^ t").derivative(2)(v) == Approx(4 * std::log(2.0)).epsilon(1e-15));
  CHECK(parse("x ^ y").derivative(1)(v) == Approx(std::pow(0.4, 1.5) * std::log(0.4)).epsilon(1e-14));
}

TEST_CASE("derivatives agree with central differences for every function of the language") {
  const std::vector<std::string> cases = {
      "x * y + t / (1 + x ^ 2)", "sin(x * t) - cos(y) * tan(0.3 * t)", "asin(0.5 * x) + acos(0.2 * y) * atan(t)",
      "sqrt(2 + x * t) * exp(-y * t) / log(2 + t)", "abs(x - y) * t ^ 2.5 - (y / t) ^ 3", "x ^ (t / 3) + -(y * t)",
      "max(x * t, y) - min(sin(t), x) + round(0.3) + ceil(0.2) * floor(1.7)"};
  const std::vector<std::vector<double>> points = {{0.4, 1.1, 1.3}, {-0.7, 0.6, 2.2}, {1.2, -0.9, 0.8}};
  for (const auto& text : cases) {
    const Expression f = Expression::parse(text, {}, kVariables);
    for (int k = 0; k < 3; ++k) {
      const Expression df = f.derivative(k);
      const Expression d2f = df.derivative(k);
      for (const auto& p : points) {
        if (text.find("x ^") != std::string::npos && p[0] < 0) continue;  // a negative base to a real power
        INFO(text << " d/d" << kVariables[static_cast<std::size_t>(k)] << " at " << p[0] << ", " << p[1] << ", " << p[2]);
        const double h = 1e-3;
        // Truncation error ~ h^4 f^(5), round-off ~ eps |f| / h: both below 1e-8 here.
        CHECK(df(p) == Approx(central_difference(f, p, k, h)).epsilon(1e-8).margin(1e-8));
        CHECK(d2f(p) == Approx(central_difference(df, p, k, h)).epsilon(1e-8).margin(1e-8));
      }
    }
  }
}
