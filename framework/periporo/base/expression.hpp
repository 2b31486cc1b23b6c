// Arithmetic expressions in scene attributes: numbers, named values, + - * / ^,
// parentheses and the functions sin cos tan asin acos atan sqrt exp log abs floor ceil
// round min max.
// Angles are radians; the constants pi and deg (= pi/180) let a scene write tan(24*deg).
#pragma once

#include <map>
#include <stdexcept>
#include <string>

namespace periporo {

// Thrown with a message that says what was expected and where in the expression.
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double evaluate_expression(const std::string& text, const std::map<std::string, double>& names);

}  // namespace periporo
