#include "compiler/sema/eval.h"

#include <cmath>

#include <gtest/gtest.h>

#include "compiler/front/parse.h"

namespace weldc {
namespace {

// The value of `expression` (no names known), or the diagnostics it gave.
struct Evaluated {
  std::optional<Value> value;
  std::string errors;
};

Evaluated evaluate(const std::string& expression) {
  SourceManager sources;
  Diagnostics diags;
  const int f = sources.add("test.weld", "section s {\n  let x = " + expression + "\n}\n");
  const std::optional<ast::File> file = parse(sources, f, diags);
  if (!file) return {std::nullopt, render_text(diags, sources)};
  const auto& section = std::get<ast::Section>(file->declarations.at(0));
  const auto& let = std::get<ast::Let>(section.items.at(0));
  Evaluator eval(diags, [](const std::string&) { return std::optional<Value>(); });
  Evaluated out{eval.eval(*let.value), {}};
  out.errors = render_text(diags, sources);
  return out;
}

// A number of dimension `d` near `want`.
void expect_number(const std::string& expression, double want, Dimension d) {
  const Evaluated e = evaluate(expression);
  ASSERT_TRUE(e.value) << expression << "\n" << e.errors;
  EXPECT_EQ(e.value->kind, Value::Kind::kNumber) << expression;
  EXPECT_EQ(dimension_name(e.value->dimension), dimension_name(d)) << expression;
  EXPECT_NEAR(e.value->x[0], want, 1e-9) << expression;
}

const Dimension kNone = Dimension::none();
const Dimension kMm = Dimension::of(Dimension::kLength);
const Dimension kRad = Dimension::of(Dimension::kAngle);

TEST(Eval, TrigonometryOfAnAngleIsANumber) {
  expect_number("sin(30 deg)", 0.5, kNone);
  expect_number("cos(60 deg)", 0.5, kNone);
  expect_number("tan(45 deg)", 1.0, kNone);
  expect_number("sin(3.14159265358979 rad / 2)", 1.0, kNone);
  // So that an angle parameter shapes a length: the run of a 30 degree incline of 200 mm.
  expect_number("200 mm * cos(30 deg)", 200 * std::sqrt(3.0) / 2, kMm);
}

TEST(Eval, Atan2OfTwoLengthsIsAnAngle) {
  expect_number("atan2(100 mm, 100 mm)", M_PI / 4, kRad);
  expect_number("atan2(1 cm, -10 mm)", 3 * M_PI / 4, kRad);
  expect_number("atan2(-2, 0)", -M_PI / 2, kRad);
}

TEST(Eval, SqrtHalvesTheDimension) {
  expect_number("sqrt(30 mm * 30 mm + 40 mm * 40 mm)", 50, kMm);
  expect_number("sqrt(16)", 4, kNone);
}

TEST(Eval, MinMaxAbsKeepTheDimension) {
  expect_number("min(2 cm, 30 mm)", 20, kMm);
  expect_number("max(-5 mm, -7 mm)", -5, kMm);
  expect_number("abs(-90 deg)", M_PI / 2, kRad);
}

TEST(Eval, TrigonometryOfANumberIsAnError) {
  const Evaluated e = evaluate("sin(30)");
  EXPECT_FALSE(e.value);
  EXPECT_EQ(e.errors,
            "test.weld:2:15: error: the value of sin() must be an angle, not a number [E0302]\n"
            "2 |   let x = sin(30)\n"
            "  |               ^^ a number\n"
            "1 error\n");
}

TEST(Eval, Atan2OfALengthAndAnAngleIsAnError) {
  const Evaluated e = evaluate("atan2(10 mm, 5 deg)");
  EXPECT_FALSE(e.value);
  EXPECT_EQ(e.errors,
            "test.weld:2:24: error: the second value of atan2() must be a length, not an angle [E0302]\n"
            "2 |   let x = atan2(10 mm, 5 deg)\n"
            "  |                        ^^^^^ an angle\n"
            "1 error\n");
}

TEST(Eval, SqrtOfALengthIsAnError) {
  const Evaluated e = evaluate("sqrt(25 mm)");
  EXPECT_FALSE(e.value);
  EXPECT_EQ(e.errors,
            "test.weld:2:16: error: sqrt() of a length has no dimension: it needs even powers, as an area has [E0302]\n"
            "2 |   let x = sqrt(25 mm)\n"
            "  |                ^^^^^ a length\n"
            "1 error\n");
}

TEST(Eval, OutsideTheDomainIsAnError) {
  EXPECT_EQ(evaluate("sqrt(0 mm * 1 mm - 4 mm * 1 mm)").errors,
            "test.weld:2:16: error: sqrt() of a negative value [E0304]\n"
            "2 |   let x = sqrt(0 mm * 1 mm - 4 mm * 1 mm)\n"
            "  |                ^^^^^^^^^^^^^^^^^^^^^^^^^ this is -4 mm^2\n"
            "1 error\n");
  EXPECT_EQ(evaluate("tan(90 deg)").errors,
            "test.weld:2:15: error: tan() of a right angle is infinite [E0304]\n"
            "2 |   let x = tan(90 deg)\n"
            "  |               ^^^^^^ this is 90 deg\n"
            "1 error\n");
  EXPECT_EQ(evaluate("atan2(0 mm, 0 mm)").errors,
            "test.weld:2:11: error: atan2(0, 0) has no angle: both values are 0 [E0304]\n"
            "2 |   let x = atan2(0 mm, 0 mm)\n"
            "  |           ^^^^^^^^^^^^^^^^^\n"
            "1 error\n");
}

}  // namespace
}  // namespace weldc
