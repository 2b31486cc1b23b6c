#include "periporo/base/expression.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace periporo {
namespace {

using Op = Expression::Op;

const std::map<std::string, Op>& one_argument_functions() {
  static const std::map<std::string, Op> functions = {
      {"sin", Op::sin},   {"cos", Op::cos},   {"tan", Op::tan},     {"asin", Op::asin}, {"acos", Op::acos},
      {"atan", Op::atan}, {"sqrt", Op::sqrt}, {"exp", Op::exp},     {"log", Op::log},   {"abs", Op::abs},
      {"floor", Op::floor}, {"ceil", Op::ceil}, {"round", Op::round}};
  return functions;
}

// Recursive descent over the grammar
//   sum     = product { ('+' | '-') product }
//   product = power { ('*' | '/') power }
//   power   = unary [ '^' power ]            (right associative)
//   unary   = ['-' | '+'] unary | primary
//   primary = number | name | name '(' sum { ',' sum } ')' | '(' sum ')'
// building the tree in `e` (whose constructors fold constant operands).
class Parser {
 public:
  Parser(Expression& e, const std::string& text, const std::map<std::string, double>& names,
         const std::vector<std::string>& variables)
      : e_(e), s_(text), names_(names), variables_(variables) {}

  int parse() {
    const int root = sum();
    skip_space();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ExpressionError("in '" + s_ + "' at character " + std::to_string(pos_ + 1) + ": " + what);
  }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  int sum() {
    int v = product();
    for (;;) {
      if (accept('+')) v = e_.apply(Op::add, {v, product()}, pos_);
      else if (accept('-')) v = e_.apply(Op::subtract, {v, product()}, pos_);
      else return v;
    }
  }
  int product() {
    int v = power();
    for (;;) {
      if (accept('*')) v = e_.apply(Op::multiply, {v, power()}, pos_);
      else if (accept('/')) v = e_.apply(Op::divide, {v, power()}, pos_);
      else return v;
    }
  }
  int power() {
    const int base = unary();
    if (!accept('^')) return base;
    const int exponent = power();
    return e_.apply(Op::power, {base, exponent}, pos_);
  }
  int unary() {
    if (accept('-')) {
      const int operand = unary();
      return e_.apply(Op::negate, {operand}, pos_);
    }
    if (accept('+')) return unary();
    return primary();
  }
  int primary() {
    skip_space();
    if (pos_ >= s_.size()) fail("expected a number, a name or '('");
    if (accept('(')) {
      const int v = sum();
      if (!accept(')')) fail("expected ')'");
      return v;
    }
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    fail("expected a number, a name or '('");
  }
  int number() {
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("malformed number");
    pos_ += static_cast<std::size_t>(end - begin);
    return e_.constant(v);
  }
  int name() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    const std::string id = s_.substr(start, pos_ - start);
    if (accept('(')) return call(id);
    if (id == "pi") return e_.constant(M_PI);
    if (id == "deg") return e_.constant(M_PI / 180.0);
    if (const auto v = std::find(variables_.begin(), variables_.end(), id); v != variables_.end())
      return e_.variable(static_cast<int>(v - variables_.begin()));
    const auto it = names_.find(id);
    if (it == names_.end()) {
      pos_ = start;
      fail("unknown name '" + id + "' (" + known_names() + ")");
    }
    return e_.constant(it->second);
  }
  std::string known_names() const {
    if (variables_.empty()) return "define it in <parameters> before it is used";
    std::string list;
    for (const auto& v : variables_) list += (list.empty() ? "" : ", ") + v;
    return "the variables here are " + list + "; scene parameters enter as ${name}";
  }
  int call(const std::string& f) {
    std::vector<int> args{sum()};
    while (accept(',')) args.push_back(sum());
    if (!accept(')')) fail("expected ')' after the arguments of " + f);
    if (const auto it = one_argument_functions().find(f); it != one_argument_functions().end()) {
      if (args.size() != 1) fail(f + " takes one argument");
      return e_.apply(it->second, args, pos_);
    }
    if (f == "min" || f == "max") {
      if (args.size() < 2) fail(f + " takes two or more arguments");
      int v = args[0];
      for (std::size_t k = 1; k < args.size(); ++k) v = e_.apply(f == "min" ? Op::min : Op::max, {v, args[k]}, pos_);
      return v;
    }
    fail("unknown function '" + f + "'; known: sin cos tan asin acos atan sqrt exp log abs floor ceil round min max");
  }

  Expression& e_;
  const std::string& s_;
  const std::map<std::string, double>& names_;
  const std::vector<std::string>& variables_;
  std::size_t pos_ = 0;
};

double one_argument(Op op, double a) {
  switch (op) {
    case Op::sin: return std::sin(a);
    case Op::cos: return std::cos(a);
    case Op::tan: return std::tan(a);
    case Op::asin: return std::asin(a);
    case Op::acos: return std::acos(a);
    case Op::atan: return std::atan(a);
    case Op::sqrt: return std::sqrt(a);
    case Op::exp: return std::exp(a);
    case Op::log: return std::log(a);
    case Op::abs: return std::fabs(a);
    case Op::floor: return std::floor(a);
    case Op::ceil: return std::ceil(a);
    case Op::round: return std::round(a);
    case Op::sign: return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
    case Op::negate: return -a;
    default: return 0;
  }
}

const char* function_name(Op op) {
  for (const auto& [name, code] : one_argument_functions())
    if (code == op) return name.c_str();
  return "the operation";
}

}  // namespace

Expression Expression::parse(const std::string& text, const std::map<std::string, double>& names,
                             const std::vector<std::string>& variables) {
  Expression e(text, variables);
  e.set_root(Parser(e, text, names, variables).parse());
  return e;
}

int Expression::add_node(Node n) {
  nodes_.push_back(std::move(n));
  return static_cast<int>(nodes_.size()) - 1;
}

int Expression::constant(double v) {
  Node n;
  n.value = v;
  return add_node(n);
}

int Expression::variable(int k) {
  Node n;
  n.op = Op::variable;
  n.variable = k;
  return add_node(n);
}

int Expression::apply(Op op, std::vector<int> children, std::size_t position) {
  const auto is = [&](int k, double v) { return node(k).op == Op::constant && node(k).value == v; };
  // The identities that keep derivatives short (0 + a, 1 * a, 0 * a, a ^ 1).
  if (op == Op::add && is(children[0], 0)) return children[1];
  if ((op == Op::add || op == Op::subtract) && is(children[1], 0)) return children[0];
  if (op == Op::multiply && (is(children[0], 0) || is(children[1], 0))) return constant(0);
  if (op == Op::multiply && is(children[0], 1)) return children[1];
  if ((op == Op::multiply || op == Op::divide || op == Op::power) && is(children[1], 1)) return children[0];
  Node n;
  n.op = op;
  n.children = std::move(children);
  n.position = position;
  const bool folds = std::all_of(n.children.begin(), n.children.end(),
                                 [&](int k) { return node(k).op == Op::constant; });
  const int index = add_node(std::move(n));
  if (!folds) return index;
  const double v = evaluate_node(index, nullptr);
  nodes_.pop_back();
  return constant(v);
}

void Expression::fail(const Node& n, const std::string& what) const {
  throw ExpressionError("in '" + text_ + "' at character " + std::to_string(n.position + 1) + ": " + what);
}

double Expression::evaluate_node(int k, const double* values) const {
  const Node& n = node(k);
  const auto arg = [&](std::size_t c) { return evaluate_node(n.children[c], values); };
  switch (n.op) {
    case Op::constant: return n.value;
    case Op::variable: return values[n.variable];
    case Op::add: return arg(0) + arg(1);
    case Op::subtract: return arg(0) - arg(1);
    case Op::multiply: return arg(0) * arg(1);
    case Op::divide: {
      const double d = arg(1);
      if (d == 0) fail(n, "division by zero");
      return arg(0) / d;
    }
    case Op::power: {
      const double v = std::pow(arg(0), arg(1));
      if (!std::isfinite(v)) fail(n, "the power is not defined there");
      return v;
    }
    case Op::min: return std::min(arg(0), arg(1));
    case Op::max: return std::max(arg(0), arg(1));
    case Op::select_le: return arg(0) <= arg(1) ? arg(2) : arg(3);
    default: {
      const double v = one_argument(n.op, arg(0));
      if (!std::isfinite(v)) fail(n, std::string(function_name(n.op)) + " is not defined there");
      return v;
    }
  }
}

double Expression::evaluate(const double* values) const { return evaluate_node(root_, values); }

double Expression::operator()(const std::vector<double>& values) const {
  if (values.size() != variables_.size())
    throw ExpressionError("in '" + text_ + "': " + std::to_string(variables_.size()) + " variable values expected, got " +
                          std::to_string(values.size()));
  return evaluate(values.data());
}

bool Expression::depends_on(int variable) const {
  // Only the nodes reachable from the root: folding leaves unused nodes behind.
  std::vector<int> open{root_};
  while (!open.empty()) {
    const Node& n = node(open.back());
    open.pop_back();
    if (n.op == Op::variable && n.variable == variable) return true;
    open.insert(open.end(), n.children.begin(), n.children.end());
  }
  return false;
}

double evaluate_expression(const std::string& text, const std::map<std::string, double>& names) {
  return Expression::parse(text, names).evaluate(nullptr);
}

}  // namespace periporo
