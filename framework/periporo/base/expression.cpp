#include "periporo/base/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <vector>

namespace periporo {
namespace {

// Recursive descent over the grammar
//   sum     = product { ('+' | '-') product }
//   product = power { ('*' | '/') power }
//   power   = unary [ '^' power ]            (right associative)
//   unary   = ['-' | '+'] unary | primary
//   primary = number | name | name '(' sum { ',' sum } ')' | '(' sum ')'
class Parser {
 public:
  Parser(const std::string& text, const std::map<std::string, double>& names) : s_(text), names_(names) {}

  double parse() {
    const double value = sum();
    skip_space();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return value;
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
  double sum() {
    double v = product();
    for (;;) {
      if (accept('+')) v += product();
      else if (accept('-')) v -= product();
      else return v;
    }
  }
  double product() {
    double v = power();
    for (;;) {
      if (accept('*')) {
        v *= power();
      } else if (accept('/')) {
        const double d = power();
        if (d == 0) fail("division by zero");
        v /= d;
      } else {
        return v;
      }
    }
  }
  double power() {
    const double base = unary();
    return accept('^') ? std::pow(base, power()) : base;
  }
  double unary() {
    if (accept('-')) return -unary();
    if (accept('+')) return unary();
    return primary();
  }
  double primary() {
    skip_space();
    if (pos_ >= s_.size()) fail("expected a number, a name or '('");
    if (accept('(')) {
      const double v = sum();
      if (!accept(')')) fail("expected ')'");
      return v;
    }
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    fail("expected a number, a name or '('");
  }
  double number() {
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("malformed number");
    pos_ += static_cast<std::size_t>(end - begin);
    return v;
  }
  double name() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    const std::string id = s_.substr(start, pos_ - start);
    if (accept('(')) return call(id);
    if (id == "pi") return M_PI;
    if (id == "deg") return M_PI / 180.0;
    const auto it = names_.find(id);
    if (it == names_.end()) {
      pos_ = start;
      fail("unknown name '" + id + "' (define it in <parameters> before it is used)");
    }
    return it->second;
  }
  double call(const std::string& f) {
    std::vector<double> args{sum()};
    while (accept(',')) args.push_back(sum());
    if (!accept(')')) fail("expected ')' after the arguments of " + f);
    static const std::map<std::string, double (*)(double)> one = {
        {"sin", std::sin},   {"cos", std::cos},   {"tan", std::tan}, {"asin", std::asin},
        {"acos", std::acos}, {"atan", std::atan}, {"sqrt", std::sqrt}, {"exp", std::exp},
        {"log", std::log},   {"abs", std::fabs}, {"floor", std::floor}, {"ceil", std::ceil},
        {"round", std::round}};
    if (const auto it = one.find(f); it != one.end()) {
      if (args.size() != 1) fail(f + " takes one argument");
      const double v = it->second(args[0]);
      if (!std::isfinite(v)) fail(f + " is not defined there");
      return v;
    }
    if (f == "min" || f == "max") {
      if (args.size() < 2) fail(f + " takes two or more arguments");
      double v = args[0];
      for (double a : args) v = f == "min" ? std::min(v, a) : std::max(v, a);
      return v;
    }
    fail("unknown function '" + f + "'; known: sin cos tan asin acos atan sqrt exp log abs floor ceil round min max");
  }

  const std::string& s_;
  const std::map<std::string, double>& names_;
  std::size_t pos_ = 0;
};

}  // namespace

double evaluate_expression(const std::string& text, const std::map<std::string, double>& names) {
  return Parser(text, names).parse();
}

}  // namespace periporo
