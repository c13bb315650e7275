// The curves of OCX as pieces (model.h): a straight piece its two ends, a curved one a
// polyline within kChordMm of the curve.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/ocx/model.h"

namespace weldc::ocx {

// The circular arc from `start` through `middle` to `end`; none if the three are in a line.
std::optional<Piece> circular_arc(const Point& start, const Point& middle, const Point& end);
// The whole circle through three points; none if they are in a line.
std::optional<Piece> circle_through(const Point& a, const Point& b, const Point& c);
// The ellipse about `center` with its semi-axes along `major` and `minor` (unit vectors).
Piece ellipse(const Point& center, const Point& major, const Point& minor, double major_radius, double minor_radius);

struct Nurbs {
  int degree = 0;
  std::vector<double> knots;
  std::vector<Point> points;
  std::vector<double> weights;  // empty: all 1
};
// Why `n` is not a curve (the knots too few, not ascending, a weight not positive), or empty.
std::string nurbs_problem(const Nurbs& n);
// The curve as pieces, split where it is only C0 (a knot repeated `degree` times): a span whose
// control points lie on a line within 0.05 mm (exporters round to 0.01 mm) is a straight
// piece, any other a polyline.
std::vector<Piece> nurbs_pieces(const Nurbs& n);

// The length of a piece.
double length_of(const Piece& p);
// The point halfway along it.
Point middle_of(const Piece& p);

}  // namespace weldc::ocx
