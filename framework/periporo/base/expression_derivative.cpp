// The exact derivative of an Expression with respect to one of its variables, by the
// chain rule node by node. A prescribed displacement u(x, t) gets its velocity and
// acceleration from here, so that the three agree to round-off at every t.
#include <map>

#include "periporo/base/expression.hpp"

namespace periporo {
namespace {

using Op = Expression::Op;

class Differentiator {
 public:
  Differentiator(const Expression& f, int variable, Expression& result) : f_(f), x_(variable), r_(result) {}

  // The node of `result` holding f at source node k, and its derivative.
  int copy(int k) {
    if (const auto it = copied_.find(k); it != copied_.end()) return it->second;
    const auto& n = f_.node(k);
    int c = 0;
    if (n.op == Op::constant) {
      c = r_.constant(n.value);
    } else if (n.op == Op::variable) {
      c = r_.variable(n.variable);
    } else {
      std::vector<int> children;
      for (int child : n.children) children.push_back(copy(child));
      c = r_.apply(n.op, children, n.position);
    }
    return copied_[k] = c;
  }

  int derivative(int k) {
    if (const auto it = derived_.find(k); it != derived_.end()) return it->second;
    return derived_[k] = rule(k);
  }

 private:
  int rule(int k) {
    const auto& n = f_.node(k);
    if (n.op == Op::constant) return r_.constant(0);
    if (n.op == Op::variable) return r_.constant(n.variable == x_ ? 1 : 0);
    const int a = copy(n.children[0]);
    const int da = derivative(n.children[0]);
    const auto op = [&](Op o, std::vector<int> c) { return r_.apply(o, std::move(c), n.position); };
    const auto one = [&] { return r_.constant(1); };
    switch (n.op) {
      case Op::add: return op(Op::add, {da, derivative(n.children[1])});
      case Op::subtract: return op(Op::subtract, {da, derivative(n.children[1])});
      case Op::negate: return op(Op::negate, {da});
      case Op::multiply: {
        const int b = copy(n.children[1]);
        return op(Op::add, {op(Op::multiply, {da, b}), op(Op::multiply, {a, derivative(n.children[1])})});
      }
      case Op::divide: {  // (a' - (a / b) b') / b
        const int b = copy(n.children[1]);
        const int db = derivative(n.children[1]);
        return op(Op::divide, {op(Op::subtract, {da, op(Op::multiply, {op(Op::divide, {a, b}), db})}), b});
      }
      case Op::power: {
        const int b = copy(n.children[1]);
        if (!depends(n.children[1])) {  // b a^(b-1) a'
          const int lowered = op(Op::power, {a, op(Op::subtract, {b, one()})});
          return op(Op::multiply, {op(Op::multiply, {b, lowered}), da});
        }
        // a^b (b' log a + b a' / a)
        const int db = derivative(n.children[1]);
        const int rate = op(Op::add, {op(Op::multiply, {db, op(Op::log, {a})}),
                                      op(Op::divide, {op(Op::multiply, {b, da}), a})});
        return op(Op::multiply, {copy(k), rate});
      }
      case Op::sin: return op(Op::multiply, {op(Op::cos, {a}), da});
      case Op::cos: return op(Op::negate, {op(Op::multiply, {op(Op::sin, {a}), da})});
      case Op::tan: {
        const int t = op(Op::tan, {a});
        return op(Op::multiply, {op(Op::add, {one(), op(Op::multiply, {t, t})}), da});
      }
      case Op::asin:
      case Op::acos: {
        const int root = op(Op::sqrt, {op(Op::subtract, {one(), op(Op::multiply, {a, a})})});
        const int d = op(Op::divide, {da, root});
        return n.op == Op::asin ? d : op(Op::negate, {d});
      }
      case Op::atan: return op(Op::divide, {da, op(Op::add, {one(), op(Op::multiply, {a, a})})});
      case Op::sqrt: return op(Op::divide, {da, op(Op::multiply, {r_.constant(2), copy(k)})});
      case Op::exp: return op(Op::multiply, {copy(k), da});
      case Op::log: return op(Op::divide, {da, a});
      case Op::abs: return op(Op::multiply, {op(Op::sign, {a}), da});
      case Op::min:
      case Op::max: {  // the derivative of the operand that is selected
        const int b = copy(n.children[1]);
        const int db = derivative(n.children[1]);
        return n.op == Op::min ? op(Op::select_le, {a, b, da, db}) : op(Op::select_le, {a, b, db, da});
      }
      case Op::select_le:
        return op(Op::select_le, {a, copy(n.children[1]), derivative(n.children[2]), derivative(n.children[3])});
      default:  // floor, ceil, round, sign: piecewise constant
        return r_.constant(0);
    }
  }

  bool depends(int k) const {
    const auto& n = f_.node(k);
    if (n.op == Op::variable) return n.variable == x_;
    for (int c : n.children)
      if (depends(c)) return true;
    return false;
  }

  const Expression& f_;
  int x_;
  Expression& r_;
  std::map<int, int> copied_, derived_;
};

}  // namespace

Expression Expression::derivative(int variable) const {
  Expression result("d(" + text_ + ")/d" + variables_.at(static_cast<std::size_t>(variable)), variables_);
  Differentiator d(*this, variable, result);
  result.set_root(d.derivative(root_));
  return result;
}

}  // namespace periporo
