#include "compiler/ocx/curves.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace weldc::ocx {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The steps a turn of `angle` about a radius `r` takes so that no chord is more than kChordMm
// from the arc (at least one; at most 4 096).
int steps_for(double angle, double r) {
  if (r <= kChordMm) return std::max(1, static_cast<int>(std::ceil(std::abs(angle) / (kPi / 4))));
  const double step = 2 * std::acos(1 - kChordMm / r);
  return std::clamp(static_cast<int>(std::ceil(std::abs(angle) / step)), 1, 4096);
}

struct Circle {
  Point center, u, v;  // u toward the first point, v a quarter turn on in the circle's plane
  double r;
};
std::optional<Circle> circle_of(const Point& a, const Point& b, const Point& c) {
  const Point ab = b - a, ac = c - a, n = ab.cross(ac);
  if (n.norm() < 1e-9 * ab.norm() * ac.norm() || n.norm() < 1e-12) return std::nullopt;
  const Point center = a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2 * n.squaredNorm());
  Circle circle;
  circle.center = center;
  circle.r = (a - center).norm();
  circle.u = (a - center).normalized();
  circle.v = n.normalized().cross(circle.u);
  return circle;
}
double angle_on(const Circle& c, const Point& p) {
  const double angle = std::atan2((p - c.center).dot(c.v), (p - c.center).dot(c.u));
  return angle < 0 ? angle + 2 * kPi : angle;
}
Piece arc_piece(const Circle& c, double sweep) {
  Piece piece;
  piece.straight = false;
  const int n = steps_for(sweep, c.r);
  for (int i = 0; i <= n; ++i) {
    const double t = sweep * i / n;
    piece.points.push_back(c.center + c.r * (std::cos(t) * c.u + std::sin(t) * c.v));
  }
  return piece;
}

// The B-spline basis functions of degree p at u in knot span `span` (The NURBS Book, A2.2).
std::vector<double> basis(const std::vector<double>& U, int span, double u, int p) {
  std::vector<double> N(p + 1, 0.0), left(p + 1), right(p + 1);
  N[0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - U[span + 1 - j];
    right[j] = U[span + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double temp = N[r] / (right[r + 1] + left[j - r]);
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
  }
  return N;
}

class NurbsCurve {
 public:
  explicit NurbsCurve(const Nurbs& n) : n_(n) {}
  // The knot span holding u (the last non-empty one for u at the end).
  int span_of(double u) const {
    const int last = static_cast<int>(n_.points.size()) - 1;
    if (u >= n_.knots[last + 1]) {
      int s = last;
      while (s > n_.degree && n_.knots[s] >= n_.knots[s + 1]) --s;
      return s;
    }
    const auto it = std::upper_bound(n_.knots.begin(), n_.knots.end(), u);
    return std::clamp(static_cast<int>(it - n_.knots.begin()) - 1, n_.degree, last);
  }
  Point at(double u) const {
    const int span = span_of(u), p = n_.degree;
    const std::vector<double> N = basis(n_.knots, span, u, p);
    Point sum = Point::Zero();
    double w = 0;
    for (int j = 0; j <= p; ++j) {
      const int i = span - p + j;
      const double wi = n_.weights.empty() ? 1.0 : n_.weights[i];
      sum += N[j] * wi * n_.points[i];
      w += N[j] * wi;
    }
    return sum / w;
  }
  // The curve between a and b as a polyline within kChordMm, by halving.
  void sample(double a, double b, const Point& pa, const Point& pb, int depth, std::vector<Point>& out) const {
    const double m = (a + b) / 2;
    const Point pm = at(m);
    const Point chord = pb - pa;
    const double off = chord.norm() < 1e-12 ? (pm - pa).norm() : chord.cross(pm - pa).norm() / chord.norm();
    // Halved at least three times a span, so that an S-shaped span is never taken for straight.
    if (depth < 12 && (off > kChordMm || depth < 3)) {
      sample(a, m, pa, pm, depth + 1, out);
      sample(m, b, pm, pb, depth + 1, out);
      return;
    }
    out.push_back(pb);
  }

 private:
  const Nurbs& n_;
};

}  // namespace

std::optional<Piece> circular_arc(const Point& start, const Point& middle, const Point& end) {
  const std::optional<Circle> c = circle_of(start, middle, end);
  if (!c) return std::nullopt;
  // Through the middle: the sweep from start to end the way that passes it.
  const double to_middle = angle_on(*c, middle), to_end = angle_on(*c, end);
  const double sweep = to_middle <= to_end ? to_end : to_end - 2 * kPi;
  Piece piece = arc_piece(*c, sweep == 0 ? 2 * kPi : sweep);
  piece.points.back() = end;
  return piece;
}

std::optional<Piece> circle_through(const Point& a, const Point& b, const Point& c) {
  const std::optional<Circle> circle = circle_of(a, b, c);
  if (!circle) return std::nullopt;
  Piece piece = arc_piece(*circle, 2 * kPi);
  piece.points.back() = piece.points.front();
  return piece;
}

Piece ellipse(const Point& center, const Point& major, const Point& minor, double major_radius, double minor_radius) {
  Piece piece;
  piece.straight = false;
  const int n = steps_for(2 * kPi, std::max(major_radius, minor_radius));
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * kPi * (i % n) / n;
    piece.points.push_back(center + major_radius * std::cos(t) * major + minor_radius * std::sin(t) * minor);
  }
  return piece;
}

std::string nurbs_problem(const Nurbs& n) {
  const size_t count = n.points.size();
  if (n.degree < 1) return fmt::format("its degree is {}", n.degree);
  if (count < static_cast<size_t>(n.degree) + 1) return fmt::format("{} control points are too few for degree {}", count, n.degree);
  if (n.knots.size() != count + n.degree + 1) {
    return fmt::format("it has {} knots, and {} control points of degree {} need {}", n.knots.size(), count, n.degree,
                       count + n.degree + 1);
  }
  for (size_t i = 1; i < n.knots.size(); ++i) {
    if (n.knots[i] < n.knots[i - 1]) return "its knots are not in ascending order";
  }
  if (n.knots[n.degree] >= n.knots[count]) return "its knots leave it no length";
  if (!n.weights.empty() && n.weights.size() != count) return "it has not a weight for each control point";
  for (const double w : n.weights) {
    if (!(w > 0)) return "a weight is not positive";
  }
  return "";
}

std::vector<Piece> nurbs_pieces(const Nurbs& n) {
  const NurbsCurve curve(n);
  const int p = n.degree, count = static_cast<int>(n.points.size());
  // The breaks: the ends, and each inner knot repeated p times or more.
  std::vector<double> breaks{n.knots[p]};
  for (int i = p + 1; i < count;) {
    int repeat = 1;
    while (i + repeat < count && n.knots[i + repeat] == n.knots[i]) ++repeat;
    if (repeat >= p && n.knots[i] > breaks.back()) breaks.push_back(n.knots[i]);
    i += repeat;
  }
  if (n.knots[count] > breaks.back()) breaks.push_back(n.knots[count]);
  std::vector<Piece> pieces;
  for (size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double a = breaks[b], e = breaks[b + 1];
    const Point pa = curve.at(a), pe = curve.at(e);
    // The control points that shape (a, e): those of its spans.
    const int first = curve.span_of(a) - p, last = curve.span_of(std::nextafter(e, a));
    bool straight = (pe - pa).norm() > 1e-9;
    for (int i = std::max(first, 0); straight && i <= std::min(last, count - 1); ++i) {
      const Point d = pe - pa;
      straight = d.cross(n.points[i] - pa).norm() / d.norm() <= 0.05;
    }
    Piece piece;
    piece.points.push_back(pa);
    if (straight) {
      piece.points.push_back(pe);
    } else {
      piece.straight = false;
      curve.sample(a, e, pa, pe, 0, piece.points);
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

double length_of(const Piece& p) {
  double length = 0;
  for (size_t i = 1; i < p.points.size(); ++i) length += (p.points[i] - p.points[i - 1]).norm();
  return length;
}

Point middle_of(const Piece& p) {
  const double half = length_of(p) / 2;
  double walked = 0;
  for (size_t i = 1; i < p.points.size(); ++i) {
    const double step = (p.points[i] - p.points[i - 1]).norm();
    if (walked + step >= half && step > 0) return p.points[i - 1] + (half - walked) / step * (p.points[i] - p.points[i - 1]);
    walked += step;
  }
  return p.points.front();
}

}  // namespace weldc::ocx
