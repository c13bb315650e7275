// Values of the weld language and the evaluation of expressions, with dimensional analysis.
//
// Evaluation and type checking are one walk: a constant file (a robot, a block) is
// evaluated outright; a section's or a rule's expressions are evaluated with the
// parameters bound to sample values, which checks every dimension on the way. Errors go to
// the diagnostics sink with both spans labelled, and yield no value.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/front/units.h"
#include "weldc/runtime/geometry.h"

namespace weldc {

struct Value {
  // kPoisoned: what a `let` whose expression failed holds. Its error is said; a use of it says
  // nothing more and yields no value, so that one mistake is one diagnostic.
  enum class Kind { kNumber, kVector, kJoints, kPose, kBox, kBool, kString, kPoisoned };
  Kind kind = Kind::kNumber;
  // kNumber, kVector: the dimension of every component. kJoints: angle. kPose: x, y, z are
  // lengths and rz, ry, rx angles. kBox: its centre (x, y, z), its axes' angles (rz, ry, rx:
  // a pose's) and its edge lengths along them, as runtime's Box: a plate of any orientation.
  // A string says nothing more than that it is one: no expression computes with its text (a
  // message is taken from the syntax tree), so a value copies as the numbers it is.
  Dimension dimension;
  std::array<double, 9> x{};

  static Value number(double v, Dimension d) {
    Value out;
    out.dimension = d;
    out.x[0] = v;
    return out;
  }
  static Value poisoned() {
    Value out;
    out.kind = Kind::kPoisoned;
    return out;
  }
  static Value boolean(bool b) {
    Value out;
    out.kind = Kind::kBool;
    out.x[0] = b ? 1 : 0;
    return out;
  }
};
static_assert(std::is_trivially_copyable_v<Value>, "a scope's values are copied as they are looked up");

// "a length", "an angle", "a number", ... for messages.
std::string a_dimension(const Dimension& d);
// "a length", "a point (mm)", "six joint angles", ... for messages.
std::string describe(const Value& v);
// A box value (a plate) as the runtime's solid.
Box box_of(const Value& box);
// A number as written back to the user: "320.5 mm", "45 deg", "0.2" (`digits` significant
// digits); other values described.
std::string format_value(const Value& v, int digits = 6);
// The significant digits (6 or more) that show `a` and `b` apart, where they differ: a value
// a hair outside its range must not print as the bound it crossed.
int digits_apart(const Value& a, const Value& b);

// The order of std::string's own comparison (bytes as unsigned char, a prefix first),
// compared in place: the maps of a section's names are searched for every name every section
// reads, the names are short, and std::less called memcmp through the PLT for each step.
// Transparent: a view is looked up without a string made of it.
struct NameOrder {
  using is_transparent = void;
  bool operator()(std::string_view a, std::string_view b) const {
    const size_t common = a.size() < b.size() ? a.size() : b.size();
    for (size_t i = 0; i < common; ++i) {
      if (a[i] != b[i]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[i]);
    }
    return a.size() < b.size();
  }
};

// What a name means where an expression is evaluated: its value, kept where the scope keeps
// it, or null (unknown).
using Lookup = std::function<const Value*(const std::string&)>;

// Adds what the scope knows to an "unknown name" error (a note, a suggestion).
using UnknownNameHelp = std::function<void(Diagnostic&, const std::string&)>;

class Evaluator {
 public:
  Evaluator(Diagnostics& diags, Lookup lookup, UnknownNameHelp help = {})
      : diags_(diags), lookup_(std::move(lookup)), help_(std::move(help)) {}

  // The value of `e`, or nothing after reporting why.
  std::optional<Value> eval(const ast::Expr& e);

  // eval, then a check that the result is a number of `want` (E0302 otherwise).
  std::optional<double> quantity(const ast::Expr& e, Dimension want, std::string_view what);

 private:
  std::optional<Value> number(const ast::Expr& e, const ast::Number& n);
  std::optional<Value> list(const ast::Expr& e, const ast::List& l);
  std::optional<Value> call(const ast::Expr& e, const ast::Call& c);
  std::optional<Value> member(const ast::Member& m);
  std::optional<Value> unary(const ast::Expr& e, const ast::Unary& u);
  std::optional<Value> binary(const ast::Binary& b);
  // Every expression's value, the unit (if any) applied to each, pushed onto arguments_;
  // false if one fails. The caller pops them (ArgumentsOf).
  bool eval_all(const std::vector<ast::ExprPtr>& exprs, const std::string& unit, Span unit_span);
  class ArgumentsOf;
  // A unit written after a list or call: scales plain numbers into it.
  std::optional<Value> apply_unit(const ast::Expr& e, Value v, const std::string& unit, Span unit_span);
  std::optional<Unit> unit_of(const std::string& unit, Span span);

  Diagnostics& diags_;
  Lookup lookup_;
  UnknownNameHelp help_;
  // The values of the lists' items and the calls' arguments being evaluated, innermost last:
  // one buffer for them all, where a vector each was an allocation for every point of every
  // section.
  std::vector<Value> arguments_;
};

// Where `e` is a number written without a unit and `want` has one, the fix that writes it:
// `150` -> `150 mm` (angles in degrees, speeds in mm/s).
void offer_unit(Diagnostic& d, const ast::Expr& e, Dimension want);

// An evaluator of expressions that name nothing: a robot's, a program's, a range's constants.
Evaluator constant_evaluator(Diagnostics& diags);

}  // namespace weldc
