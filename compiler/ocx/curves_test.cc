#include "compiler/ocx/curves.h"

#include <cmath>

#include <gtest/gtest.h>

namespace weldc::ocx {
namespace {

// Every point of a polyline on the circle, within the chord's allowance between them.
void expect_on_circle(const Piece& p, const Point& center, double r) {
  for (size_t i = 0; i < p.points.size(); ++i) {
    EXPECT_NEAR((p.points[i] - center).norm(), r, 1e-9) << i;
    if (i > 0) {
      EXPECT_LE(r - ((p.points[i] + p.points[i - 1]) / 2 - center).norm(), kChordMm + 1e-9) << i;
    }
  }
}

TEST(Curves, AnArcRunsFromItsStartThroughItsMiddleToItsEnd) {
  // A half circle of radius 100 about the origin, from +x through +y to -x.
  const std::optional<Piece> arc = circular_arc(Point(100, 0, 0), Point(0, 100, 0), Point(-100, 0, 0));
  ASSERT_TRUE(arc);
  EXPECT_FALSE(arc->straight);
  expect_on_circle(*arc, Point::Zero(), 100);
  EXPECT_LT((arc->points.front() - Point(100, 0, 0)).norm(), 1e-9);
  EXPECT_EQ(arc->points.back(), Point(-100, 0, 0));
  EXPECT_NEAR(length_of(*arc), 100 * 3.14159265358979, 0.2);
  for (const Point& p : arc->points) EXPECT_GE(p.y(), -1e-9) << "the half through +y";
  // The other way round: through -y.
  const std::optional<Piece> other = circular_arc(Point(100, 0, 0), Point(0, -100, 0), Point(-100, 0, 0));
  for (const Point& p : other->points) EXPECT_LE(p.y(), 1e-9);
  EXPECT_FALSE(circular_arc(Point(0, 0, 0), Point(1, 1, 1), Point(2, 2, 2))) << "three points in a line";
}

TEST(Curves, ANurbsWithCornersIsStraightPiecesBetweenThem) {
  // NAPA's habit: a rectangle as one cubic NURBS, its corners knots repeated three times.
  Nurbs n;
  n.degree = 3;
  n.knots = {0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4, 4};
  for (const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(3, 0, 0), Point(3, 1, 0), Point(3, 1.5, 0),
                         Point(3, 2, 0), Point(2, 2, 0), Point(1, 2, 0), Point(0, 2, 0), Point(0, 1, 0), Point(0, 0.5, 0), Point(0, 0, 0)}) {
    n.points.push_back(p * 1000);
  }
  ASSERT_EQ(nurbs_problem(n), "");
  const std::vector<Piece> pieces = nurbs_pieces(n);
  ASSERT_EQ(pieces.size(), 4u);
  const Point corners[] = {Point(0, 0, 0), Point(3000, 0, 0), Point(3000, 2000, 0), Point(0, 2000, 0), Point(0, 0, 0)};
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(pieces[i].straight) << i;
    ASSERT_EQ(pieces[i].points.size(), 2u);
    EXPECT_LT((pieces[i].points[0] - corners[i]).norm(), 1e-9) << i;
    EXPECT_LT((pieces[i].points[1] - corners[i + 1]).norm(), 1e-9) << i;
  }
}

TEST(Curves, ARationalNurbsIsItsCircleWithinTheChord) {
  // A quarter circle of radius 500 as a rational quadratic: weights 1, cos 45 deg, 1.
  Nurbs n;
  n.degree = 2;
  n.knots = {0, 0, 0, 1, 1, 1};
  n.points = {Point(500, 0, 0), Point(500, 500, 0), Point(0, 500, 0)};
  n.weights = {1, std::sqrt(0.5), 1};
  const std::vector<Piece> pieces = nurbs_pieces(n);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_FALSE(pieces[0].straight);
  expect_on_circle(pieces[0], Point::Zero(), 500);
  EXPECT_NEAR(length_of(pieces[0]), 500 * 3.14159265358979 / 2, 0.5);
}

TEST(Curves, ANurbsThatIsNoCurveSaysWhy) {
  Nurbs n;
  n.degree = 2;
  n.points = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)};
  n.knots = {0, 0, 0, 1, 1};
  EXPECT_EQ(nurbs_problem(n), "it has 5 knots, and 3 control points of degree 2 need 6");
  n.knots = {0, 0, 1, 0, 1, 1};
  EXPECT_EQ(nurbs_problem(n), "its knots are not in ascending order");
  n.knots = {0, 0, 0, 1, 1, 1};
  n.weights = {1, 0, 1};
  EXPECT_EQ(nurbs_problem(n), "a weight is not positive");
}

}  // namespace
}  // namespace weldc::ocx
