#include "compiler/sema/eval.h"

#include <cmath>
#include <span>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "compiler/sema/functions.h"

namespace weldc {
namespace {

const Dimension kLength = Dimension::of(Dimension::kLength);
const Dimension kAngle = Dimension::of(Dimension::kAngle);

int size_of(Value::Kind k) {
  switch (k) {
    case Value::Kind::kVector: return 3;
    case Value::Kind::kJoints:
    case Value::Kind::kPose: return 6;
    case Value::Kind::kBox: return 9;
    default: return 1;
  }
}

bool finite(const Value& v) {
  for (int i = 0; i < size_of(v.kind); ++i) {
    if (!std::isfinite(v.x[i])) return false;
  }
  return true;
}

}  // namespace

std::string a_dimension(const Dimension& d) {
  const std::string name = dimension_name(d);
  const bool vowel = std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name;
}

std::string describe(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kNumber: return a_dimension(v.dimension);
    case Value::Kind::kVector:
      return v.dimension == kLength ? "a point" : "a list of three of " + dimension_name(v.dimension);
    case Value::Kind::kJoints: return "six joint angles";
    case Value::Kind::kPose: return "a pose";
    case Value::Kind::kBox: return "a box";
    case Value::Kind::kBool: return "a condition";
    case Value::Kind::kString: return "a string";
    case Value::Kind::kPoisoned: return "a value that could not be computed";
  }
  return "a value";
}

Box box_of(const Value& v) {
  Box b;
  b.pose = frame_from({v.x[0], v.x[1], v.x[2], v.x[3], v.x[4], v.x[5]});
  b.size = Vec3(v.x[6], v.x[7], v.x[8]);
  return b;
}

std::string format_value(const Value& v, int digits) {
  if (v.kind != Value::Kind::kNumber) return describe(v);
  if (v.dimension == kAngle) return fmt::format("{:.{}g} deg", in_degrees(v.x[0]), digits);
  const std::string unit = canonical_unit(v.dimension);
  return fmt::format("{:.{}g}{}{}", v.x[0], digits, unit.empty() ? "" : " ", unit);
}

int digits_apart(const Value& a, const Value& b) {
  int digits = 6;
  while (digits < 17 && format_value(a, digits) == format_value(b, digits)) ++digits;
  return digits;
}

Evaluator constant_evaluator(Diagnostics& diags) {
  return Evaluator(diags, [](const std::string&) -> const Value* { return nullptr; });
}

std::optional<Unit> Evaluator::unit_of(const std::string& unit, Span span) {
  if (auto u = find_unit(unit)) return u;
  std::string known;
  for (const Unit& u : all_units()) known += (known.empty() ? "" : ", ") + std::string(u.name);
  Diagnostic& d = diags_.error(DiagId::E0300, span, fmt::format("unknown unit '{}'", unit));
  d.notes.push_back("the units are " + known);
  return std::nullopt;
}

std::optional<Value> Evaluator::eval(const ast::Expr& e) {
  std::optional<Value> v = std::visit(
      [&](const auto& node) -> std::optional<Value> {
        using T = std::decay_t<decltype(node)>;
        if constexpr (std::is_same_v<T, ast::Number>) {
          return number(e, node);
        } else if constexpr (std::is_same_v<T, ast::List>) {
          return list(e, node);
        } else if constexpr (std::is_same_v<T, ast::Call>) {
          return call(e, node);
        } else if constexpr (std::is_same_v<T, ast::Reference>) {
          if (const Value* found = lookup_(node.name)) {
            if (found->kind == Value::Kind::kPoisoned) return std::nullopt;
            return *found;
          }
          Diagnostic& d = diags_.error(DiagId::E0200, e.span, fmt::format("unknown name '{}'", node.name));
          if (help_) help_(d, node.name);
          return std::nullopt;
        } else if constexpr (std::is_same_v<T, ast::String>) {
          Value s;
          s.kind = Value::Kind::kString;
          return s;
        } else if constexpr (std::is_same_v<T, ast::Member>) {
          return member(node);
        } else if constexpr (std::is_same_v<T, ast::Unary>) {
          return unary(e, node);
        } else {
          static_assert(std::is_same_v<T, ast::Binary>);
          return binary(node);
        }
      },
      e.node);
  if (v && !finite(*v)) {
    diags_.error(DiagId::E0304, e.span, "the result is not a finite number");
    return std::nullopt;
  }
  return v;
}

std::optional<double> Evaluator::quantity(const ast::Expr& e, Dimension want, std::string_view what) {
  const std::optional<Value> v = eval(e);
  if (!v) return std::nullopt;
  if (v->kind != Value::Kind::kNumber || v->dimension != want) {
    Diagnostic& d = diags_.error(DiagId::E0302, e.span,
                                 fmt::format("{} must be {}, not {}", what, a_dimension(want), describe(*v)));
    d.primary_label = describe(*v);
    offer_unit(d, e, want);
    return std::nullopt;
  }
  return v->x[0];
}

void offer_unit(Diagnostic& d, const ast::Expr& e, Dimension want) {
  const auto* n = std::get_if<ast::Number>(&e.node);
  if (n == nullptr || !n->unit.empty() || want.dimensionless()) return;
  // The unit a welding engineer writes such a value in: the canonical one, but degrees.
  std::string unit = canonical_unit(want);
  if (want == kAngle) unit = "deg";
  if (want == kAngle / Dimension::of(Dimension::kTime)) unit = "deg/s";
  if (!find_unit(unit)) return;  // a dimension no unit of the language writes alone
  d.fixes.push_back({fmt::format("write it in {}: {} {}", unit, n->text, unit), Span{e.span.file, e.span.end, e.span.end}, " " + unit});
}

std::optional<Value> Evaluator::number(const ast::Expr&, const ast::Number& n) {
  if (n.unit.empty()) return Value::number(n.value, Dimension::none());
  const std::optional<Unit> u = unit_of(n.unit, n.unit_span);
  if (!u) return std::nullopt;
  return Value::number(to_canonical(n.value, *u), u->dimension);
}

std::optional<Value> Evaluator::apply_unit(const ast::Expr& e, Value v, const std::string& unit,
                                           Span unit_span) {
  if (unit.empty()) return v;
  const std::optional<Unit> u = unit_of(unit, unit_span);
  if (!u) return std::nullopt;
  if (!v.dimension.dimensionless() || v.kind == Value::Kind::kPose || v.kind == Value::Kind::kBool ||
      v.kind == Value::Kind::kString) {
    Diagnostic& d = diags_.error(DiagId::E0306, unit_span,
                                 fmt::format("'{}' applied to {}, which has its own unit", unit, describe(v)));
    d.secondary.push_back({e.span, describe(v)});
    d.help = "write the unit on each number, or on none of them";
    return std::nullopt;
  }
  for (int i = 0; i < size_of(v.kind); ++i) v.x[i] = to_canonical(v.x[i], *u);
  v.dimension = u->dimension;
  return v;
}

// The values a list or a call pushed onto the evaluator's arguments, popped when it is done
// with them. Read only once they are all pushed: a push may move them.
class Evaluator::ArgumentsOf {
 public:
  explicit ArgumentsOf(std::vector<Value>& arguments) : arguments_(arguments), base_(arguments.size()) {}
  ArgumentsOf(const ArgumentsOf&) = delete;
  ArgumentsOf& operator=(const ArgumentsOf&) = delete;
  ~ArgumentsOf() { arguments_.resize(base_); }
  std::span<const Value> values() const { return std::span<const Value>(arguments_).subspan(base_); }

 private:
  std::vector<Value>& arguments_;
  size_t base_;
};

bool Evaluator::eval_all(const std::vector<ast::ExprPtr>& exprs, const std::string& unit, Span unit_span) {
  for (const ast::ExprPtr& e : exprs) {
    std::optional<Value> v = eval(*e);
    // One unit for them all: one error for it, at the first value it does not fit.
    if (v && !unit.empty()) v = apply_unit(*e, *v, unit, unit_span);
    if (!v) return false;
    arguments_.push_back(*v);
  }
  return true;
}

std::optional<Value> Evaluator::list(const ast::Expr& e, const ast::List& l) {
  const ArgumentsOf pushed(arguments_);
  if (!eval_all(l.items, l.unit, l.unit_span)) return std::nullopt;
  const std::span<const Value> items = pushed.values();
  if (items.size() == 1) return items[0];  // (a): a group
  if (items.size() != 3) {
    diags_.error(DiagId::E0305, e.span,
                 fmt::format("a list of {} values: a point or an offset has three", items.size()))
        .help = "six joint angles are joints(j1, ..., j6), a pose is pose(x, y, z, rz, ry, rx)";
    return std::nullopt;
  }
  Value out;
  out.kind = Value::Kind::kVector;
  out.dimension = items[0].dimension;
  for (int i = 0; i < 3; ++i) {
    if (items[i].kind != Value::Kind::kNumber || items[i].dimension != out.dimension) {
      Diagnostic& d = diags_.error(DiagId::E0301, l.items[i]->span,
                                   fmt::format("the components of a point must have one dimension: "
                                               "this is {}, the first is {}",
                                               describe(items[i]), describe(items[0])));
      d.primary_label = describe(items[i]);
      d.secondary.push_back({l.items[0]->span, describe(items[0])});
      return std::nullopt;
    }
    out.x[i] = items[i].x[0];
  }
  return out;
}

std::optional<Value> Evaluator::call(const ast::Expr& e, const ast::Call& c) {
  const ArgumentsOf pushed(arguments_);
  if (!eval_all(c.args, c.unit, c.unit_span)) return std::nullopt;
  const std::span<const Value> args = pushed.values();
  const std::string& f = c.function.text;

  // Checks that argument i is a number of dimension `want`.
  auto expect = [&](size_t i, Dimension want, std::string_view role) {
    if (args[i].kind == Value::Kind::kNumber && args[i].dimension == want) return true;
    Diagnostic& d = diags_.error(DiagId::E0302, c.args[i]->span,
                                 fmt::format("{} of {}() must be {}, not {}", role, f, a_dimension(want),
                                             describe(args[i])));
    d.primary_label = describe(args[i]);
    return false;
  };
  auto arity = [&](size_t n, std::string_view form) {
    if (args.size() == n) return true;
    diags_.error(DiagId::E0305, e.span, fmt::format("{}() takes {} values, not {}", f, n, args.size()))
        .help = std::string(form);
    return false;
  };

  if (f == "pose") {
    if (!arity(6, "pose(x, y, z, rz, ry, rx): Trans(x, y, z) * Rotz(rz) * Roty(ry) * Rotx(rx)")) return std::nullopt;
    static constexpr const char* kRoles[6] = {"x", "y", "z", "rz", "ry", "rx"};
    Value out;
    out.kind = Value::Kind::kPose;
    for (size_t i = 0; i < 6; ++i) {
      if (!expect(i, i < 3 ? kLength : kAngle, kRoles[i])) return std::nullopt;
      out.x[i] = args[i].x[0];
    }
    return out;
  }
  if (f == "joints") {
    if (!arity(6, "joints(j1, j2, j3, j4, j5, j6) deg")) return std::nullopt;
    Value out;
    out.kind = Value::Kind::kJoints;
    out.dimension = kAngle;
    for (size_t i = 0; i < 6; ++i) {
      if (!expect(i, kAngle, fmt::format("joint {}", i + 1))) return std::nullopt;
      out.x[i] = args[i].x[0];
    }
    return out;
  }
  if (f == "box") {
    if (!arity(2, "box(corner, opposite corner), both points in mm")) return std::nullopt;
    for (size_t i = 0; i < 2; ++i) {
      if (args[i].kind != Value::Kind::kVector || args[i].dimension != kLength) {
        diags_.error(DiagId::E0302, c.args[i]->span,
                     fmt::format("a corner of box() must be a point, not {}", describe(args[i])));
        return std::nullopt;
      }
    }
    Value out;
    out.kind = Value::Kind::kBox;
    out.dimension = kLength;
    for (int k = 0; k < 3; ++k) {
      out.x[k] = 0.5 * (args[0].x[k] + args[1].x[k]);
      out.x[6 + k] = std::abs(args[1].x[k] - args[0].x[k]);
    }
    return out;
  }
  if (f == "box_at") {
    // A plate of any orientation: from the pose's origin, along its x, y and z axes by the
    // three lengths (an inclined plate is a box_at a turned pose).
    if (!arity(2, "box_at(pose(x, y, z, rz, ry, rx), (length along x, along y, along z) mm)")) return std::nullopt;
    if (args[0].kind != Value::Kind::kPose) {
      diags_.error(DiagId::E0302, c.args[0]->span, fmt::format("the corner of box_at() must be a pose, not {}", describe(args[0])))
          .help = "pose(x, y, z, rz, ry, rx): the corner, and the directions of the box's edges";
      return std::nullopt;
    }
    if (args[1].kind != Value::Kind::kVector || args[1].dimension != kLength) {
      diags_.error(DiagId::E0302, c.args[1]->span, fmt::format("the size of box_at() must be three lengths, not {}", describe(args[1])));
      return std::nullopt;
    }
    for (int k = 0; k < 3; ++k) {
      if (args[1].x[k] > 0) continue;
      Diagnostic& d = diags_.error(DiagId::E0303, c.args[1]->span,
                                   fmt::format("the size of box_at() must be above 0 along each axis: along {} it is {:g} mm",
                                               "xyz"[k], args[1].x[k]));
      d.help = "turn the pose instead: the box goes from its origin along its axes";
      return std::nullopt;
    }
    const Frame corner = frame_from({args[0].x[0], args[0].x[1], args[0].x[2], args[0].x[3], args[0].x[4], args[0].x[5]});
    const Vec3 size(args[1].x[0], args[1].x[1], args[1].x[2]);
    const Vec3 centre = corner * Vec3(0.5 * size);
    Value out;
    out.kind = Value::Kind::kBox;
    out.dimension = kLength;
    for (int k = 0; k < 3; ++k) {
      out.x[k] = centre[k];
      out.x[3 + k] = args[0].x[3 + k];
      out.x[6 + k] = size[k];
    }
    return out;
  }
  if (f == "min" || f == "max") {
    if (!arity(2, f + "(a, b), of one dimension")) return std::nullopt;
    if (!expect(0, args[0].dimension, "the first value") || !expect(1, args[0].dimension, "the second value")) {
      return std::nullopt;
    }
    const double a = args[0].x[0], b = args[1].x[0];
    return Value::number(f == "min" ? std::min(a, b) : std::max(a, b), args[0].dimension);
  }
  if (f == "abs") {
    if (!arity(1, "abs(a)") || !expect(0, args[0].dimension, "the value")) return std::nullopt;
    return Value::number(std::abs(args[0].x[0]), args[0].dimension);
  }
  if (f == "sin" || f == "cos" || f == "tan") {
    // Of an angle, a number: a plain number would be radians or degrees by guess.
    if (!arity(1, f + "(angle)") || !expect(0, kAngle, "the value")) return std::nullopt;
    const double a = args[0].x[0];
    if (f == "tan" && std::abs(std::cos(a)) < 1e-12) {
      Diagnostic& d = diags_.error(DiagId::E0304, c.args[0]->span, "tan() of a right angle is infinite");
      d.primary_label = fmt::format("this is {}", format_value(args[0]));
      return std::nullopt;
    }
    return Value::number(f == "sin" ? std::sin(a) : f == "cos" ? std::cos(a) : std::tan(a), Dimension::none());
  }
  if (f == "atan2") {
    // atan2(y, x): the heading of (x, y), two values of one dimension (lengths, most often).
    if (!arity(2, "atan2(y, x), of one dimension: the angle of (x, y) from the x axis")) return std::nullopt;
    if (!expect(0, args[0].dimension, "the first value") || !expect(1, args[0].dimension, "the second value")) {
      return std::nullopt;
    }
    if (args[0].x[0] == 0 && args[1].x[0] == 0) {
      diags_.error(DiagId::E0304, e.span, "atan2(0, 0) has no angle: both values are 0");
      return std::nullopt;
    }
    return Value::number(std::atan2(args[0].x[0], args[1].x[0]), kAngle);
  }
  if (f == "sqrt") {
    if (!arity(1, "sqrt(a)") || !expect(0, args[0].dimension, "the value")) return std::nullopt;
    Dimension root;
    for (int b = 0; b < Dimension::kBases; ++b) {
      if (args[0].dimension.exponent[b] % 2 != 0) {
        Diagnostic& d = diags_.error(DiagId::E0302, c.args[0]->span,
                                     fmt::format("sqrt() of {} has no dimension: it needs even powers, as an area has",
                                                 describe(args[0])));
        d.primary_label = describe(args[0]);
        return std::nullopt;
      }
      root.exponent[b] = static_cast<int8_t>(args[0].dimension.exponent[b] / 2);
    }
    if (args[0].x[0] < 0) {
      Diagnostic& d = diags_.error(DiagId::E0304, c.args[0]->span, "sqrt() of a negative value");
      d.primary_label = fmt::format("this is {}", format_value(args[0]));
      return std::nullopt;
    }
    return Value::number(std::sqrt(args[0].x[0]), root);
  }
  Diagnostic& d = diags_.error(DiagId::E0200, c.function.span, fmt::format("unknown function '{}'", f));
  std::vector<std::string> names;
  for (const FunctionSignature& known : language_functions()) names.emplace_back(known.name);
  if (auto near = closest(f, names)) d.help = fmt::format("did you mean '{}'?", *near);
  d.notes.push_back(fmt::format("the functions are {}", fmt::join(names, ", ")));
  return std::nullopt;
}

std::optional<Value> Evaluator::member(const ast::Member& m) {
  const std::optional<Value> v = eval(*m.object);
  if (!v) return std::nullopt;
  const std::string& f = m.field.text;
  const int index = f == "x" ? 0 : f == "y" ? 1 : f == "z" ? 2 : -1;
  if (v->kind != Value::Kind::kVector || index < 0) {
    diags_.error(DiagId::E0200, m.field.span,
                 fmt::format("{} has no component '{}'", describe(*v), f))
        .help = "a point has components x, y and z";
    return std::nullopt;
  }
  return Value::number(v->x[index], v->dimension);
}

std::optional<Value> Evaluator::unary(const ast::Expr& e, const ast::Unary& u) {
  std::optional<Value> v = eval(*u.operand);
  if (!v) return std::nullopt;
  if (v->kind != Value::Kind::kNumber && v->kind != Value::Kind::kVector) {
    diags_.error(DiagId::E0302, e.span, fmt::format("a sign cannot go before {}", describe(*v)));
    return std::nullopt;
  }
  if (u.op == '-') {
    for (int i = 0; i < size_of(v->kind); ++i) v->x[i] = -v->x[i];
  }
  return v;
}

std::optional<Value> Evaluator::binary(const ast::Binary& b) {
  const std::optional<Value> l = eval(*b.lhs);
  const std::optional<Value> r = eval(*b.rhs);
  if (!l || !r) return std::nullopt;
  const bool l_num = l->kind == Value::Kind::kNumber, r_num = r->kind == Value::Kind::kNumber;
  const bool l_vec = l->kind == Value::Kind::kVector, r_vec = r->kind == Value::Kind::kVector;

  auto mismatch = [&](std::string message) -> std::optional<Value> {
    Diagnostic& d = diags_.error(DiagId::E0301, b.op_span, std::move(message));
    d.secondary.push_back({b.lhs->span, describe(*l)});
    d.secondary.push_back({b.rhs->span, describe(*r)});
    return std::nullopt;
  };

  // The operator by its characters: the grammar writes it as one of + - * / < <= > >= == !=.
  const char sign = b.op[0];
  const bool or_equal = b.op.size() == 2;
  if (sign == '+' || sign == '-') {
    if ((l_num && r_num) || (l_vec && r_vec)) {
      if (l->dimension != r->dimension) {
        return mismatch(sign == '+' ? fmt::format("cannot add {} and {}", describe(*l), describe(*r))
                                    : fmt::format("cannot subtract {} from {}", describe(*r), describe(*l)));
      }
      Value out = *l;
      for (int i = 0; i < size_of(out.kind); ++i) out.x[i] = sign == '+' ? l->x[i] + r->x[i] : l->x[i] - r->x[i];
      return out;
    }
    return mismatch(fmt::format("cannot {} {} and {}", sign == '+' ? "add" : "subtract", describe(*l), describe(*r)));
  }
  if (sign == '*' || sign == '/') {
    if (!(l_num || l_vec) || !r_num || (l_vec && r_vec) || (sign == '/' && !r_num)) {
      if (sign == '*' && l_num && r_vec) {
        Value out = *r;
        out.dimension = l->dimension * r->dimension;
        for (int i = 0; i < 3; ++i) out.x[i] = l->x[0] * r->x[i];
        return out;
      }
      return mismatch(fmt::format("cannot {} {} by {}", sign == '*' ? "multiply" : "divide", describe(*l), describe(*r)));
    }
    if (sign == '/' && r->x[0] == 0) {
      Diagnostic& d = diags_.error(DiagId::E0304, b.rhs->span, "division by zero");
      d.primary_label = "this is 0";
      return std::nullopt;
    }
    Value out = *l;
    out.dimension = sign == '*' ? l->dimension * r->dimension : l->dimension / r->dimension;
    for (int i = 0; i < size_of(out.kind); ++i) out.x[i] = sign == '*' ? l->x[i] * r->x[0] : l->x[i] / r->x[0];
    return out;
  }
  // Comparisons
  if (!l_num || !r_num || l->dimension != r->dimension) {
    return mismatch(fmt::format("cannot compare {} with {}", describe(*l), describe(*r)));
  }
  const double a = l->x[0], c = r->x[0];
  const bool result = sign == '<'   ? (or_equal ? a <= c : a < c)
                      : sign == '>' ? (or_equal ? a >= c : a > c)
                      : sign == '=' ? a == c
                                    : a != c;
  return Value::boolean(result);
}

}  // namespace weldc
