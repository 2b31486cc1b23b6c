// Arithmetic expressions in scene attributes: numbers, named values, + - * / ^,
// parentheses and the functions sin cos tan asin acos atan sqrt exp log abs floor ceil
// round min max.
// Angles are radians; the constants pi and deg (= pi/180) let a scene write tan(24*deg).
//
// A scene value is evaluated once (evaluate_expression). A field, for instance a
// prescribed displacement u(x, y, z, t), is parsed once into an Expression over named
// variables and evaluated per point and step; its exact derivative with respect to a
// variable is another Expression (expression_derivative.cpp), so a prescribed
// displacement and the velocity and acceleration it implies always agree.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace periporo {

// Thrown with a message that says what was expected and where in the expression.
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Expression {
 public:
  // The operations of the tree. select_le(a, b, c, d) = a <= b ? c : d and sign(a) are
  // not in the language: they appear in derivatives of min, max and abs.
  enum class Op {
    constant, variable, add, subtract, multiply, divide, power, negate,
    sin, cos, tan, asin, acos, atan, sqrt, exp, log, abs, floor, ceil, round,
    min, max, select_le, sign
  };
  struct Node {
    Op op = Op::constant;
    double value = 0;                 // constant
    int variable = -1;                // variable: index into the variables
    std::vector<int> children;        // operand node indices
    std::size_t position = 0;         // character in the text, for messages
  };

  // Parses `text`; `names` are constants (scene parameters), `variables` the names whose
  // values are passed at evaluation, in this order.
  static Expression parse(const std::string& text, const std::map<std::string, double>& names,
                          const std::vector<std::string>& variables = {});

  // Value for variable values values[k] (as many as variables). Throws ExpressionError
  // for a division by zero or a function outside its domain.
  double operator()(const std::vector<double>& values) const;
  double evaluate(const double* values) const;

  // d/d(variable k), exact; the text of the result is "d(text)/d(name)".
  Expression derivative(int variable) const;
  bool depends_on(int variable) const;
  bool is_constant() const { return nodes_[static_cast<std::size_t>(root_)].op == Op::constant; }

  const std::string& text() const { return text_; }
  const std::vector<std::string>& variables() const { return variables_; }

  // -- building (the parser and the derivative), with constant folding --
  Expression() = default;
  Expression(std::string text, std::vector<std::string> variables)
      : text_(std::move(text)), variables_(std::move(variables)) {}
  int constant(double v);
  int variable(int k);
  int apply(Op op, std::vector<int> children, std::size_t position = 0);
  void set_root(int node) { root_ = node; }
  const Node& node(int k) const { return nodes_[static_cast<std::size_t>(k)]; }
  int root() const { return root_; }

 private:
  int add_node(Node n);
  double evaluate_node(int k, const double* values) const;
  [[noreturn]] void fail(const Node& n, const std::string& what) const;

  std::string text_;
  std::vector<std::string> variables_;
  std::vector<Node> nodes_;
  int root_ = -1;
};

double evaluate_expression(const std::string& text, const std::map<std::string, double>& names);

}  // namespace periporo
