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
  Evaluator eval = constant_evaluator(diags);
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

// box(a, b): along [W]'s axes, its centre between the corners.
TEST(Eval, ABoxBetweenTwoCornersIsAlongTheAxes) {
  const Evaluated e = evaluate("box((0, 0, 0) mm, (100 mm, -20 mm, 12 mm))");
  ASSERT_TRUE(e.value) << e.errors;
  ASSERT_EQ(e.value->kind, Value::Kind::kBox);
  const Box b = box_of(*e.value);
  EXPECT_TRUE(b.pose.R.isApprox(Eigen::Matrix3d::Identity()));
  EXPECT_TRUE(b.pose.p.isApprox(Vec3(50, -10, 6)));
  EXPECT_TRUE(b.size.isApprox(Vec3(100, 20, 12)));
}

// box_at(pose, size): from the pose's origin along its axes: turned 30 degrees about x, the
// box's far top edge is where the turned y and z axes take it.
TEST(Eval, ABoxAtAPoseIsAlongThePosesAxes) {
  const Evaluated e = evaluate("box_at(pose(0 mm, 250 mm, -330 mm, 0 deg, 0 deg, 30 deg), (900 mm, 400 mm, 12 mm))");
  ASSERT_TRUE(e.value) << e.errors;
  const Box b = box_of(*e.value);
  EXPECT_TRUE(b.size.isApprox(Vec3(900, 400, 12)));
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const Vec3 y_axis(0, c, s), z_axis(0, -s, c);
  EXPECT_TRUE(b.pose.R.col(1).isApprox(y_axis));
  EXPECT_TRUE(b.pose.R.col(2).isApprox(z_axis));
  const Vec3 corner(0, 250, -330);
  EXPECT_TRUE(b.pose.p.isApprox(corner + Vec3(450, 0, 0) + 200 * y_axis + 6 * z_axis));
  // The corner itself lies on the box's surface, a point beyond it outside.
  EXPECT_NEAR(distance(corner, b), 0, 1e-9);
  EXPECT_NEAR(distance(corner - 5 * z_axis, b), 5, 1e-9);
}

TEST(Eval, ABoxAtNeedsAPoseAndASizeAboveZero) {
  EXPECT_EQ(evaluate("box_at((0, 0, 0) mm, (1, 1, 1) mm)").errors,
            "test.weld:2:18: error: the corner of box_at() must be a pose, not a point [E0302]\n"
            "2 |   let x = box_at((0, 0, 0) mm, (1, 1, 1) mm)\n"
            "  |                  ^^^^^^^^^^^^\n"
            "  = help: pose(x, y, z, rz, ry, rx): the corner, and the directions of the box's edges\n"
            "1 error\n");
  EXPECT_EQ(evaluate("box_at(pose(0 mm, 0 mm, 0 mm, 0 deg, 0 deg, 0 deg), (10, 0, 5) mm)").errors,
            "test.weld:2:63: error: the size of box_at() must be above 0 along each axis: along y it is 0 mm [E0303]\n"
            "2 |   let x = box_at(pose(0 mm, 0 mm, 0 mm, 0 deg, 0 deg, 0 deg), (10, 0, 5) mm)\n"
            "  |                                                               ^^^^^^^^^^^^^\n"
            "  = help: turn the pose instead: the box goes from its origin along its axes\n"
            "1 error\n");
}

// The items of lists and the arguments of calls share one buffer: calls and lists inside
// others must each read their own values, the outer ones theirs after the inner ones are done.
TEST(Eval, NestedCallsAndListsEachReadTheirOwnValues) {
  const Evaluated e = evaluate("box_at(pose(1 mm, 2 mm, 3 mm, 0 deg, 0 deg, 0 deg), (max(10 mm, 20 mm), 30 mm, abs(-40 mm)))");
  ASSERT_TRUE(e.value) << e.errors;
  const Box b = box_of(*e.value);
  EXPECT_TRUE(b.size.isApprox(Vec3(20, 30, 40)));
  EXPECT_TRUE(b.pose.p.isApprox(Vec3(11, 17, 23)));
}

// An evaluator goes on after an error inside a list (one error, at the inner list), and the
// next list reads its own items.
TEST(Eval, AfterAFailedListTheNextReadsItsOwnItems) {
  SourceManager sources;
  Diagnostics diags;
  const int f = sources.add("test.weld", "section s {\n  let a = (1 mm, (2, 3) mm, 4 mm)\n  let b = (5 mm, 6 mm, 7 mm)\n}\n");
  const std::optional<ast::File> file = parse(sources, f, diags);
  ASSERT_TRUE(file) << render_text(diags, sources);
  const auto& section = std::get<ast::Section>(file->declarations.at(0));
  Evaluator eval = constant_evaluator(diags);
  EXPECT_FALSE(eval.eval(*std::get<ast::Let>(section.items.at(0)).value));
  const std::optional<Value> b = eval.eval(*std::get<ast::Let>(section.items.at(1)).value);
  ASSERT_TRUE(b) << render_text(diags, sources);
  EXPECT_EQ(b->kind, Value::Kind::kVector);
  EXPECT_EQ(b->x[0], 5);
  EXPECT_EQ(b->x[1], 6);
  EXPECT_EQ(b->x[2], 7);
  EXPECT_EQ(render_text(diags, sources),
            "test.weld:2:18: error: a list of 2 values: a point or an offset has three [E0305]\n"
            "2 |   let a = (1 mm, (2, 3) mm, 4 mm)\n"
            "  |                  ^^^^^^^^^\n"
            "  = help: six joint angles are joints(j1, ..., j6), a pose is pose(x, y, z, rz, ry, rx)\n"
            "1 error\n");
}

}  // namespace
}  // namespace weldc
