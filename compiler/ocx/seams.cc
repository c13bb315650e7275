#include "compiler/ocx/seams.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "compiler/ocx/curves.h"

namespace weldc::ocx {
namespace {

using Point2 = Eigen::Vector2d;
using Ring = std::vector<Point2>;

// Two faces meet at a joint where their normals are at least this far from parallel.
const double kParallelCos = std::cos(10.0 * 3.14159265358979323846 / 180);
// Pieces of a seam continue one another where they turn by less than this.
const double kStraightCos = std::cos(0.5 * 3.14159265358979323846 / 180);
const double kSmoothCos = std::cos(15.0 * 3.14159265358979323846 / 180);

struct Box {
  Point lo = Point::Constant(1e300), hi = Point::Constant(-1e300);
  void add(const Point& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool meets(const Box& o, double margin) const {
    return (lo.array() - margin <= o.hi.array()).all() && (o.lo.array() - margin <= hi.array()).all();
  }
};

// A plate as a face to weld onto: its plane, its outline and holes in the plane's coordinates.
struct Face {
  const Plate* plate;
  Point e1, e2;
  Ring outer;
  std::vector<Ring> holes;
  Box box;
  Point2 at(const Point& p) const { return {(p - plate->origin).dot(e1), (p - plate->origin).dot(e2)}; }
  double off(const Point& p) const { return (p - plate->origin).dot(plate->normal); }
};

Ring ring_of(const Face& f, const Contour& c) {
  Ring ring;
  for (const Piece& piece : c.pieces) {
    for (size_t i = 0; i + 1 < piece.points.size(); ++i) ring.push_back(f.at(piece.points[i]));
  }
  return ring;
}

Face face_of(const Plate& p, double tolerance) {
  Face f;
  f.plate = &p;
  f.e1 = p.normal.unitOrthogonal();
  f.e2 = p.normal.cross(f.e1);
  f.outer = ring_of(f, p.outer);
  for (const Piece& piece : p.outer.pieces) {
    for (const Point& q : piece.points) f.box.add(q);
  }
  // A hole is this plate's where it lies on its face (a panel's holes are given to each plate).
  for (const Contour& h : p.holes) {
    bool on = true;
    for (const Piece& piece : h.pieces) {
      for (const Point& q : piece.points) on = on && std::abs(f.off(q)) <= p.thickness_mm + tolerance;
    }
    if (on) f.holes.push_back(ring_of(f, h));
  }
  return f;
}

bool inside(const Ring& ring, const Point2& p) {
  bool in = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 &a = ring[i], &b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
  }
  return in;
}
double distance_to(const Ring& ring, const Point2& p) {
  double best = 1e300;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 d = ring[i] - ring[j];
    const double t = d.squaredNorm() > 0 ? std::clamp((p - ring[j]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0;
    best = std::min(best, (ring[j] + t * d - p).norm());
  }
  return best;
}
// Where segment a-b crosses the ring's edges, as parameters along it.
void crossings(const Ring& ring, const Point2& a, const Point2& b, std::vector<double>& ts) {
  const Point2 r = b - a;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 s = ring[i] - ring[j];
    const double denominator = r.x() * s.y() - r.y() * s.x();
    if (std::abs(denominator) < 1e-12) continue;
    const Point2 q = ring[j] - a;
    const double t = (q.x() * s.y() - q.y() * s.x()) / denominator, u = (q.x() * r.y() - q.y() * r.x()) / denominator;
    if (t > 0 && t < 1 && u >= 0 && u <= 1) ts.push_back(t);
  }
}

// Whether the face holds point m of its plane: inside its outline (its edge included, within
// the tolerance, unless `interior_only`) and out of its holes.
bool holds(const Face& f, const Point2& m, double tolerance, bool interior_only) {
  bool in = interior_only ? inside(f.outer, m) && distance_to(f.outer, m) > tolerance
                          : inside(f.outer, m) || distance_to(f.outer, m) <= tolerance;
  for (const Ring& h : f.holes) {
    in = in && !(inside(h, m) && distance_to(h, m) > tolerance) && !(interior_only && distance_to(h, m) <= tolerance);
  }
  return in;
}

// The parts of segment p-q on the face: inside its outline (its edge included, within the
// tolerance, unless `interior_only`) and out of its holes.
std::vector<std::pair<double, double>> on_face(const Face& f, const Point& p, const Point& q, double tolerance, bool interior_only = false) {
  const Point2 a = f.at(p), b = f.at(q);
  std::vector<double> ts{0, 1};
  crossings(f.outer, a, b, ts);
  for (const Ring& h : f.holes) crossings(h, a, b, ts);
  std::sort(ts.begin(), ts.end());
  std::vector<std::pair<double, double>> out;
  const double length = (b - a).norm();
  for (size_t i = 0; i + 1 < ts.size(); ++i) {
    if ((ts[i + 1] - ts[i]) * length < 1e-6) continue;
    const Point2 m = a + (ts[i] + ts[i + 1]) / 2 * (b - a);
    if (!holds(f, m, tolerance, interior_only)) continue;
    if (!out.empty() && std::abs(out.back().second - ts[i]) < 1e-12) out.back().second = ts[i + 1];
    else out.emplace_back(ts[i], ts[i + 1]);
  }
  return out;
}

Point direction_of(const Piece& p) {
  const Point d = p.points.back() - p.points.front();
  if (d.norm() > 1e-9) return d.normalized();
  return (p.points[1] - p.points[0]).normalized();  // a closed one: its first segment's
}

// Seam pieces one after another, each continued by the next segment where it goes on from its
// end smoothly (turning by less than 15 deg: exporters facet curves by 10 deg and less): a
// straight piece while every segment is on its line, a curved one from the first that is not
// (a curve exported as short lines or spans is one seam, as the robot welds it).
class Runs {
 public:
  explicit Runs(double tolerance) : tolerance_(tolerance) {}
  void add(const Point& a, const Point& b, bool straight) {
    if ((b - a).norm() < 1e-6) return;
    if (!runs_.empty()) {
      Piece& last = runs_.back();
      const Point end_direction = (last.points.back() - last.points[last.points.size() - 2]).normalized();
      const double turn = end_direction.dot((b - a).normalized());
      if ((last.points.back() - a).norm() <= tolerance_ && turn >= kSmoothCos) {
        const bool on_line = last.straight && straight && (b - last.points.front()).normalized().dot(direction_of(last)) >= kStraightCos;
        if (on_line) {
          last.points.back() = b;
        } else {
          last.straight = false;
          last.points.push_back(b);
        }
        return;
      }
    }
    runs_.push_back(Piece{{a, b}, straight});
  }
  // The last run continued by the first, where a closed contour began in the middle of one.
  std::vector<Piece> close() {
    if (runs_.size() > 1) {
      Piece &first = runs_.front(), &last = runs_.back();
      const double turn = direction_of(last).dot(direction_of(first));
      if (first.straight && last.straight && (last.points.back() - first.points.front()).norm() <= tolerance_ && turn >= kStraightCos) {
        first.points.front() = last.points.front();
        runs_.pop_back();
      } else if ((last.points.back() - first.points.front()).norm() <= tolerance_ &&
                 (last.points.back() - last.points[last.points.size() - 2]).normalized().dot((first.points[1] - first.points[0]).normalized()) >= kSmoothCos) {
        last.points.insert(last.points.end(), std::next(first.points.begin()), first.points.end());
        last.straight = false;
        runs_.front() = std::move(last);
        runs_.pop_back();
      }
    }
    return std::move(runs_);
  }

 private:
  double tolerance_;
  std::vector<Piece> runs_;
};

Point mid_of(const Piece& p) {
  Point sum = Point::Zero();
  for (const Point& q : p.points) sum += q;
  return sum / static_cast<double>(p.points.size());
}

// The runs of `pieces` (an edge of a part, or a trace line) that lie on face f: within `reach`
// of its plane (its thickness and the tolerance unless said), on its outline.
std::vector<Piece> runs_on(const Face& f, const std::vector<Piece>& pieces, double tolerance, double reach = -1,
                           bool interior_only = false) {
  Runs runs(tolerance);
  if (reach < 0) reach = f.plate->thickness_mm + tolerance;
  for (const Piece& piece : pieces) {
    for (size_t i = 0; i + 1 < piece.points.size(); ++i) {
      const Point &p = piece.points[i], &q = piece.points[i + 1];
      if (std::abs(f.off(p)) > reach || std::abs(f.off(q)) > reach) continue;
      if ((f.at(q) - f.at(p)).norm() < tolerance) {
        // Across the face's thickness (a slot's edge over a web's top): on it where it meets it.
        const Point2 m = f.at((p + q) / 2);
        if (holds(f, m, tolerance, interior_only)) runs.add(p, q, piece.straight);
        continue;
      }
      for (const auto& [t0, t1] : on_face(f, p, q, tolerance, interior_only)) runs.add(p + t0 * (q - p), p + t1 * (q - p), piece.straight);
    }
  }
  return runs.close();
}

// Two seams of the same two parts along the same line: found once from each part's edge at a
// corner joint. (One part's two edges on the other, as a slot's sides on a web, are two.)
bool same_joint(const Seam& a, const Seam& b, double tolerance) {
  if (!(a.part_a == b.part_b && a.part_b == b.part_a)) return false;
  const Point da = direction_of(a.path);
  if (std::abs(da.dot(direction_of(b.path))) < kSmoothCos) return false;
  const Point from = a.path.points.front();
  const auto lateral = [&](const Point& p) { return ((p - from) - (p - from).dot(da) * da).norm(); };
  const double reach = a.thickness_a_mm + a.thickness_b_mm + tolerance;
  if (lateral(b.path.points.front()) > reach || lateral(b.path.points.back()) > reach) return false;
  const double a0 = 0, a1 = (a.path.points.back() - from).dot(da);
  const double b0 = (b.path.points.front() - from).dot(da), b1 = (b.path.points.back() - from).dot(da);
  const double overlap = std::min(std::max(a0, a1), std::max(b0, b1)) - std::max(std::min(a0, a1), std::min(b0, b1));
  return overlap >= 0.5 * std::min(a.length_mm, b.length_mm);
}

// A stiffener's web as a face a plate's edge is welded to (a floor slotted round it, a collar
// against it): a piece of web a straight piece of its trace, as high as its section.
std::vector<Plate> webs_of(const std::vector<Stiffener>& stiffeners) {
  std::vector<Plate> webs;
  for (const Stiffener& st : stiffeners) {
    if (st.web_direction.norm() == 0 || st.height_mm <= 0) continue;
    for (const Piece& piece : st.trace) {
      if (!piece.straight) continue;  // a bent stiffener's web is not flat
      const Point &p = piece.points.front(), &q = piece.points.back();
      const Point along = (q - p).normalized();
      Point up = st.web_direction - st.web_direction.dot(along) * along;
      if (up.norm() < 1e-9) continue;
      up = up.normalized() * st.height_mm;
      Plate web;
      web.id = st.id;
      web.name = st.name;
      web.panel = st.panel;
      web.thickness_mm = st.web_thickness_mm;
      const Point corners[] = {p, q, q + up, p + up};
      for (int i = 0; i < 4; ++i) web.outer.pieces.push_back(Piece{{corners[i], corners[(i + 1) % 4]}, true});
      web.origin = (p + q + up) / 2;
      web.normal = along.cross(up).normalized();
      web.line = st.line;
      webs.push_back(std::move(web));
    }
  }
  return webs;
}

double area_of(const Ring& ring) {
  double twice = 0;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) twice += ring[j].x() * ring[i].y() - ring[i].x() * ring[j].y();
  return std::abs(twice) / 2;
}

}  // namespace

std::string kind_of(const Piece& path, const Point& a_side, const Point& b_normal, const Point& gravity) {
  const Point g = gravity.normalized();
  // How steep it runs: the mean over its length (a curved seam's chord says nothing of a ring).
  double along = 0, length = 0;
  for (size_t i = 1; i < path.points.size(); ++i) {
    const Point d = path.points[i] - path.points[i - 1];
    along += std::abs(d.dot(g));
    length += d.norm();
  }
  along = length > 0 ? along / length : 0;
  const double vertical = std::cos(20.0 * 3.14159265358979323846 / 180), horizontal = std::sin(20.0 * 3.14159265358979323846 / 180);
  if (along >= vertical) return "vertical";
  if (along > horizontal) return "inclined";
  // A horizontal seam: overhead where the face is above the part welded to it (a part hanging
  // from its underside), else horizontal.
  if (std::abs(b_normal.dot(g)) >= vertical && a_side.dot(g) > 0) return "overhead";
  return "horizontal";
}

std::vector<Seam> find_seams(const Model& model, const SeamSettings& settings) {
  const double tolerance = settings.tolerance_mm;
  std::vector<Face> faces;
  for (const Plate& p : model.plates) faces.push_back(face_of(p, tolerance));
  const std::vector<Plate> webs = webs_of(model.stiffeners);
  std::vector<Face> web_faces;
  for (const Plate& w : webs) web_faces.push_back(face_of(w, tolerance));
  std::vector<Seam> found;
  // A's edge (or web) `run` welded to b's face, a lying toward `a_side` from it.
  const auto add = [&](const std::string& id_a, const std::string& name_a, double thickness_a, const Plate& b, Piece run,
                       const Point& a_side) {
    Seam s;
    s.part_a = id_a;
    s.name_a = name_a;
    s.thickness_a_mm = thickness_a;
    s.part_b = b.id;
    s.name_b = b.name;
    s.thickness_b_mm = b.thickness_mm;
    s.kind = kind_of(run, a_side, b.normal, settings.gravity);
    s.path = std::move(run);
    s.length_mm = length_of(s.path);
    if (s.length_mm < tolerance) return;
    for (const Seam& other : found) {
      if (same_joint(other, s, tolerance)) return;
    }
    found.push_back(std::move(s));
  };
  const auto side_of = [](const Plate& a, const Piece& run) {
    const Point mid = mid_of(run), d = direction_of(run);
    Point side = a.origin - mid;
    side -= side.dot(d) * d;
    return side.norm() > 1e-9 ? Point(side.normalized()) : a.normal;
  };
  // A part's edge on a plate's face, or on a stiffener's web.
  for (const Face& a : faces) {
    for (const std::vector<Face>* onto : {&faces, &web_faces}) {
      for (const Face& b : *onto) {
        if (&a == &b || std::abs(a.plate->normal.dot(b.plate->normal)) >= kParallelCos) continue;
        if (!a.box.meets(b.box, b.plate->thickness_mm + tolerance)) continue;
        for (Piece& run : runs_on(b, a.plate->outer.pieces, tolerance)) {
          const Point side = side_of(*a.plate, run);
          add(a.plate->id, a.plate->name, a.plate->thickness_mm, *b.plate, std::move(run), side);
        }
      }
    }
  }
  // A plate lapped on another's face (a collar on a floor, a doubler): the smaller one's edges
  // where they lie inside the other's outline, the two touching face to face.
  for (const Face& a : faces) {
    for (const Face& b : faces) {
      if (&a == &b || std::abs(a.plate->normal.dot(b.plate->normal)) < kParallelCos) continue;
      if (area_of(a.outer) >= area_of(b.outer)) continue;
      const double apart = std::abs(b.off(a.plate->origin)), touching = a.plate->thickness_mm + b.plate->thickness_mm;
      if (apart < std::max(a.plate->thickness_mm, b.plate->thickness_mm) / 2 || apart > touching + tolerance) continue;
      if (!a.box.meets(b.box, touching + tolerance)) continue;
      for (Piece& run : runs_on(b, a.plate->outer.pieces, tolerance, touching + tolerance, true)) {
        const Point side = side_of(*a.plate, run);
        add(a.plate->id, a.plate->name, a.plate->thickness_mm, *b.plate, std::move(run), side);
      }
    }
  }
  // A stiffener's web on its plate.
  for (const Stiffener& st : model.stiffeners) {
    Box box;
    for (const Piece& piece : st.trace) {
      for (const Point& q : piece.points) box.add(q);
    }
    for (const Face& b : faces) {
      if (!box.meets(b.box, b.plate->thickness_mm + tolerance)) continue;
      if (st.web_direction.norm() > 0 && std::abs(st.web_direction.dot(b.plate->normal)) < 0.5) continue;
      for (Piece& run : runs_on(b, st.trace, tolerance)) {
        const Point web = st.web_direction.norm() > 0 ? st.web_direction : Point(b.plate->normal);
        add(st.id, st.name, st.web_thickness_mm, *b.plate, std::move(run), web);
      }
    }
  }
  for (size_t i = 0; i < found.size(); ++i) found[i].id = fmt::format("F{:04}", i + 1);
  // The butt seams the model declares, between the plates whose faces hold them.
  int butts = 0;
  for (const DeclaredSeam& declared : model.seams) {
    Runs runs(tolerance);
    for (const Piece& piece : declared.trace) {
      for (size_t i = 0; i + 1 < piece.points.size(); ++i) runs.add(piece.points[i], piece.points[i + 1], piece.straight);
    }
    for (Piece& run : runs.close()) {
      Seam s;
      s.butt = true;
      const Point mid = mid_of(run);
      std::vector<const Face*> holding;
      for (const Face& f : faces) {
        const Point2 m = f.at(mid);
        if (std::abs(f.off(mid)) <= f.plate->thickness_mm + tolerance && distance_to(f.outer, m) <= tolerance + f.plate->thickness_mm) {
          holding.push_back(&f);
        }
      }
      const Point normal = holding.empty() ? Point(-settings.gravity.normalized()) : holding[0]->plate->normal;
      if (!holding.empty()) s.part_a = holding[0]->plate->id, s.name_a = holding[0]->plate->name, s.thickness_a_mm = holding[0]->plate->thickness_mm;
      if (holding.size() > 1) s.part_b = holding[1]->plate->id, s.name_b = holding[1]->plate->name, s.thickness_b_mm = holding[1]->plate->thickness_mm;
      s.kind = kind_of(run, normal.cross(direction_of(run)), normal, settings.gravity);
      s.path = std::move(run);
      s.length_mm = length_of(s.path);
      s.id = fmt::format("B{:04}", ++butts);
      found.push_back(std::move(s));
    }
  }
  return found;
}

}  // namespace weldc::ocx
