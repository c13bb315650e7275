#include "compiler/ocx/sections.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "compiler/ocx/curves.h"

namespace weldc::ocx {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kAxisCos = std::cos(10 * kPi / 180);   // a part along an axis within 10 deg
const double kSteepCos = std::cos(20 * kPi / 180);  // a seam vertical within 20 deg
const double kSquareCos = std::cos(1 * kPi / 180);  // a bracket's foot along the floor within 1 deg
// The girder's foot is welded from this far beyond the floor's scallop (the type's start).
constexpr double kGirderFootClearMm = 20;
// A collar's lower edge stands this far above the bottom plate (the type's drain).
constexpr double kCollarFootMm = 40;
// Where the cart's datum bars rest, from a girder's face along the floor: vertical_fillet's
// girder stands at x = 700 mm of the cart's frame, its base at 430 (the mirrored: 160 and 430).
constexpr double kCartFromGirderMm = 270;

Point direction_of(const Piece& p) { return (p.points.back() - p.points.front()).normalized(); }

// A seam or part name as a name in the language: letters, digits and '_', a letter first.
std::string name_of(const std::string& label, char lead) {
  std::string out;
  for (char c : label) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), lead);
  return out;
}

std::string axis_label(const Point& d) {
  static const char* const kAxes[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) >= kAxisCos) return fmt::format("{}{}", d[axis] > 0 ? '+' : '-', kAxes[axis]);
  }
  return fmt::format("({:.2f} {:.2f} {:.2f})", d.x(), d.y(), d.z());
}

// What is said of a seam's pieces: welded by a section, or why a section does not weld them.
struct Claim {
  double from, to;
  int section;      // -1: a reason, not a weld
  std::string why, reason;
};

class Coverage {
 public:
  explicit Coverage(size_t seams) : claims_(seams) {}
  void weld(int seam, int side, double from, double to, int section) { of(seam, side).push_back({std::min(from, to), std::max(from, to), section, "", ""}); }
  // Why no section welds a piece; `reason` the same without the parts' names, if it names any.
  void refuse(int seam, int side, double from, double to, std::string why, std::string reason = "") {
    if (reason.empty()) reason = why;
    if (std::abs(to - from) > 1e-6) of(seam, side).push_back({std::min(from, to), std::max(from, to), -1, std::move(why), std::move(reason)});
  }
  bool welded(int seam, int side) const {
    const auto& claims = claims_[seam][side > 0];
    return std::any_of(claims.begin(), claims.end(), [](const Claim& c) { return c.section >= 0; });
  }
  // The pieces of side `side` of a seam `length` long that no section welds, each with why.
  struct Open {
    double from, to;
    std::string why, reason;
  };
  std::vector<Open> open(int seam, int side, double length, double tolerance) const {
    const auto& claims = claims_[seam][side > 0];
    std::vector<double> cuts{0, length};
    for (const Claim& c : claims) cuts.insert(cuts.end(), {std::clamp(c.from, 0.0, length), std::clamp(c.to, 0.0, length)});
    std::sort(cuts.begin(), cuts.end());
    std::vector<Open> out;
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      if (cuts[i + 1] - cuts[i] < 1e-6) continue;
      const double m = (cuts[i] + cuts[i + 1]) / 2;
      const Claim* why = nullptr;
      bool done = false;
      for (const Claim& c : claims) {
        if (c.from > m || c.to < m) continue;
        if (c.section >= 0) done = true;
        else if (!why) why = &c;
      }
      if (done) continue;
      const std::string text = why ? why->why : "no section type matches", reason = why ? why->reason : text;
      if (!out.empty() && std::abs(out.back().to - cuts[i]) < 1e-6 && out.back().why == text) {
        out.back().to = cuts[i + 1];
      } else {
        out.push_back({cuts[i], cuts[i + 1], text, reason});
      }
    }
    std::erase_if(out, [&](const Open& piece) { return piece.to - piece.from < tolerance; });
    return out;
  }

 private:
  std::vector<Claim>& of(int seam, int side) { return claims_[seam][side > 0]; }
  std::vector<std::array<std::vector<Claim>, 2>> claims_;
};

class Recogniser {
 public:
  Recogniser(const Model& model, const std::vector<Seam>& seams, const SeamSettings& settings, const TypeCheck& check,
             const TypeRange& range)
      : model_(model), seams_(seams), settings_(settings), check_(check), range_(range), coverage_(seams.size()) {
    up_ = -settings.gravity.normalized();
    for (const Plate& p : model.plates) plates_.emplace(p.id, &p);
    for (const Stiffener& s : model.stiffeners) stiffeners_.emplace(s.id, &s);
    for (size_t i = 0; i < seams.size(); ++i) {
      if (!seams[i].butt) by_part_[seams[i].part_a].push_back(static_cast<int>(i));
    }
    classify();
  }

  Recognised run() {
    std::vector<const Plate*> floors;
    for (const Plate& p : model_.plates) {
      if (floors_.count(p.id)) floors.push_back(&p);
    }
    std::stable_sort(floors.begin(), floors.end(), [](const Plate* a, const Plate* b) { return a->origin.x() < b->origin.x() - 1e-6; });
    for (const Plate* f : floors) {
      for (int s : {+1, -1}) face(*f, s);
    }
    Recognised out;
    out.sections = std::move(sections_);
    for (const auto& [name, cell] : cells_) {
      if (used_cells_.count(name)) out.cells.push_back(cell);
    }
    std::sort(out.cells.begin(), out.cells.end(), [](const FoundCell& a, const FoundCell& b) {
      return std::tie(a.x_mm, a.y_mm, a.name) < std::tie(b.x_mm, b.y_mm, b.name);
    });
    for (size_t i = 0; i < seams_.size(); ++i) {
      const Seam& seam = seams_[i];
      for (int side : sides_of(seam)) {
        for (const Coverage::Open& piece : coverage_.open(static_cast<int>(i), side, seam.length_mm, settings_.tolerance_mm)) {
          out.not_covered.push_back({seam.id, seam.butt ? "" : axis_label(side * side_axis(seam)), piece.from, piece.to, piece.why, piece.reason});
        }
      }
    }
    return out;
  }

 private:
  // A floor's face, where a cart stands: its frame as the section types' [W] (y into the bay,
  // z up, x = y × z), z = 0 at the floor's top edge where measured.
  struct Face {
    const Plate* floor;
    int s;
    Point x, y, z, origin;
    std::string base;  // its sections' ids begin with it
    double local_x(const Point& q) const { return x.dot(q - origin); }
    double local_y(const Point& q) const { return y.dot(q - origin); }
  };

  void classify() {
    const double level = std::sin(10 * kPi / 180);
    for (const Plate& p : model_.plates) {
      const double upness = std::abs(p.normal.dot(up_));
      if (p.bracket || (upness > level && upness < kAxisCos)) brackets_.insert(p.id);
      else if (upness >= kAxisCos) bottoms_.insert(p.id);
      else if (std::abs(p.normal.x()) >= kAxisCos) across_.insert(p.id);
      else if (std::abs(p.normal.y()) >= kAxisCos) girders_.insert(p.id);
    }
    // A plate across the ship standing on the bottom is a floor; one lapped on a floor, a collar.
    for (const std::string& id : across_) {
      for (int i : by_part(id)) {
        if (bottoms_.count(seams_[i].part_b)) floors_.insert(id);
      }
    }
    for (const std::string& id : across_) {
      if (floors_.count(id)) continue;
      for (int i : by_part(id)) {
        if (floors_.count(seams_[i].part_b)) collars_.insert(id);
      }
    }
    // Where cells begin and end: the floors' planes across, girders and longitudinals along.
    for (const Plate& p : model_.plates) {
      if (floors_.count(p.id)) frames_.emplace(p.origin.x(), p.label());
      if (girders_.count(p.id)) walls_.emplace(p.origin.y(), p.label());
      if (bottoms_.count(p.id)) {
        for (const Piece& piece : p.outer.pieces) {
          for (const Point& q : piece.points) lo_ = lo_.cwiseMin(q), hi_ = hi_.cwiseMax(q);
        }
      }
    }
    for (const Stiffener& st : model_.stiffeners) {
      if (on_bottom(st.id) && along_x(st)) walls_.emplace(st.trace.front().points.front().y(), st.label());
    }
  }

  const std::vector<int>& by_part(const std::string& id) const {
    static const std::vector<int> none;
    const auto it = by_part_.find(id);
    return it == by_part_.end() ? none : it->second;
  }
  bool on_bottom(const std::string& id) const {
    for (int i : by_part(id)) {
      if (bottoms_.count(seams_[i].part_b)) return true;
    }
    return false;
  }
  static bool along_x(const Stiffener& st) {
    for (const Piece& piece : st.trace) {
      if (!piece.straight || std::abs(direction_of(piece).x()) < kAxisCos) return false;
    }
    return !st.trace.empty();
  }

  // The normal of a seam's part b (a plate, or a stiffener's web), and of its part a.
  Point normal_of(const std::string& id) const {
    if (const auto p = plates_.find(id); p != plates_.end()) return p->second->normal;
    if (const auto s = stiffeners_.find(id); s != stiffeners_.end() && !s->second->trace.empty()) {
      const Point along = direction_of(s->second->trace.front());
      const Point web = s->second->web_direction.norm() > 0 ? Point(s->second->web_direction) : up_;
      return along.cross(web).normalized();
    }
    return up_;
  }
  // The direction across a joint from its line, in b's face: a fillet's bead lies on one side or
  // the other (a's plate's normal where the seam runs across b's face, as over a web's top).
  Point side_axis(const Seam& seam) const {
    const Point across = normal_of(seam.part_b).cross(direction_of(seam.path));
    if (across.norm() > 0.1) return across.normalized();
    return normal_of(seam.part_a);
  }
  // The sides a seam has a fillet on: both of a T-joint; of a plate lapped on another, the one
  // off the lapped plate's face; a butt seam's one.
  std::vector<int> sides_of(const Seam& seam) const {
    if (seam.butt) return {+1};
    if (std::abs(normal_of(seam.part_a).dot(normal_of(seam.part_b))) >= kAxisCos) {
      const auto a = plates_.find(seam.part_a);
      if (a != plates_.end()) return {side_axis(seam).dot(a->second->origin - middle_of(seam.path)) < 0 ? +1 : -1};
    }
    return {+1, -1};
  }
  int side_toward(int seam, const Point& d) const { return side_axis(seams_[seam]).dot(d) >= 0 ? +1 : -1; }
  // Where point p is along straight seam i, from its first point.
  double along(int i, const Point& p) const {
    const Piece& path = seams_[i].path;
    return std::clamp((p - path.points.front()).dot(direction_of(path)), 0.0, seams_[i].length_mm);
  }

  // The floor's top edge above point p (its highest where the vertical through p crosses its
  // outline), and its foot: where it stands on the bottom nearest p along it.
  std::optional<double> top_at(const Plate& floor, const Point& p) const {
    const Point h = up_.cross(floor.normal).normalized();
    const double u = h.dot(p - floor.origin);
    std::optional<double> top;
    for (const Piece& piece : floor.outer.pieces) {
      for (size_t i = 0; i + 1 < piece.points.size(); ++i) {
        const Point &a = piece.points[i], &b = piece.points[i + 1];
        const double ua = h.dot(a - floor.origin), ub = h.dot(b - floor.origin);
        if ((ua - u) * (ub - u) > 0 || std::abs(ub - ua) < 1e-9) continue;
        const double z = up_.dot(a) + (u - ua) / (ub - ua) * (up_.dot(b) - up_.dot(a));
        if (!top || z > *top) top = z;
      }
    }
    return top;
  }
  std::optional<double> foot_at(const Plate& floor, const Point& p) const {
    const Point h = up_.cross(floor.normal).normalized();
    const double u = h.dot(p - floor.origin);
    std::optional<double> foot;
    double best = 1e300;
    for (int i : by_part(floor.id)) {
      if (!bottoms_.count(seams_[i].part_b)) continue;
      for (const Point& q : seams_[i].path.points) {
        const double gap = std::abs(h.dot(q - floor.origin) - u);
        if (gap < best) best = gap, foot = up_.dot(q);
      }
      // Within the piece: its height where it passes p.
      const Point &a = seams_[i].path.points.front(), &b = seams_[i].path.points.back();
      const double ua = h.dot(a - floor.origin), ub = h.dot(b - floor.origin);
      if ((ua - u) * (ub - u) <= 0 && std::abs(ub - ua) > 1e-9) {
        best = 0;
        foot = up_.dot(a) + (u - ua) / (ub - ua) * (up_.dot(b) - up_.dot(a));
      }
    }
    return foot;
  }
  std::optional<double> depth_at(const Plate& floor, const Point& p) const {
    const auto top = top_at(floor, p), foot = foot_at(floor, p);
    if (!top || !foot) return std::nullopt;
    return *top - *foot;
  }

  // The cell point p is in, made known to the manifest.
  std::string cell_of(const Point& p) {
    const auto fore = frames_.upper_bound(p.x() + 1e-6);
    const auto port = walls_.upper_bound(p.y() + 1e-6);
    const bool has_aft = fore != frames_.begin(), has_low = port != walls_.begin();
    const double x0 = has_aft ? std::prev(fore)->first : lo_.x(), x1 = fore != frames_.end() ? fore->first : hi_.x();
    const double y0 = has_low ? std::prev(port)->first : lo_.y(), y1 = port != walls_.end() ? port->first : hi_.y();
    // Named by the frame tables' planes at its aft and low ends where the model has them, else
    // by the parts there.
    const std::string across = name_of(plane_at(model_.x_planes, x0).value_or(has_aft ? std::prev(fore)->second : "before_" + frames_.begin()->second), 'B');
    const std::string along = name_of(plane_at(model_.y_planes, y0).value_or(has_low ? std::prev(port)->second : "below_" + walls_.begin()->second), 'W');
    std::string name = across + (std::isdigit(static_cast<unsigned char>(across.back())) && std::isalpha(static_cast<unsigned char>(along[0])) ? "" : "_") + along;
    const FoundCell cell{name, std::round((x0 + x1) / 2 * 100) / 100, std::round((y0 + y1) / 2 * 100) / 100};
    for (int n = 2;; ++n) {
      const auto [it, inserted] = cells_.emplace(name, FoundCell{name, cell.x_mm, cell.y_mm});
      if (inserted || (it->second.x_mm == cell.x_mm && it->second.y_mm == cell.y_mm)) break;
      name = cell.name + "_" + std::to_string(n);
    }
    used_cells_.insert(name);
    return name;
  }

  // A section of `type` with `values` if the type takes them: its index, or -1 with why_.
  int offer(const std::string& type, const std::string& id, std::vector<Parameter> values, const Point& in_cell,
            std::vector<int> seams) {
    why_ = check_(type, values);
    if (!why_.empty()) return -1;
    std::string unique = id;
    for (int n = 2; ids_.count(unique); ++n) unique = id + "_" + std::to_string(n);
    ids_.insert(unique);
    FoundSection section{unique, type, cell_of(in_cell), std::move(values), {}};
    std::sort(seams.begin(), seams.end());
    seams.erase(std::unique(seams.begin(), seams.end()), seams.end());
    for (int i : seams) section.seams.push_back(seams_[i].id);
    sections_.push_back(std::move(section));
    return static_cast<int>(sections_.size()) - 1;
  }
  void weld_or_refuse(int section, int seam, int side, double from, double to) {
    if (section >= 0) coverage_.weld(seam, side, from, to, section);
    else coverage_.refuse(seam, side, from, to, why_);
  }

  // The floor's foot on the bottom, its pieces along the face.
  std::vector<int> foot_pieces(const Face& f) const {
    std::vector<int> out;
    for (int i : by_part(f.floor->id)) {
      const Seam& s = seams_[i];
      if (bottoms_.count(s.part_b) && s.path.straight && std::abs(direction_of(s.path).dot(f.x)) >= kAxisCos) out.push_back(i);
    }
    std::sort(out.begin(), out.end(), [&](int a, int b) { return mid_x(f, a) < mid_x(f, b); });
    return out;
  }
  double mid_x(const Face& f, int seam) const { return f.local_x(middle_of(seams_[seam].path)); }
  std::pair<double, double> x_span(const Face& f, int seam) const {
    const double a = f.local_x(seams_[seam].path.points.front()), b = f.local_x(seams_[seam].path.points.back());
    return {std::min(a, b), std::max(a, b)};
  }
  Point at_x(const Face& f, int seam, double x) const {  // the point of straight seam `seam` at the face's x
    const Point &a = seams_[seam].path.points.front(), &b = seams_[seam].path.points.back();
    const double xa = f.local_x(a), xb = f.local_x(b);
    return a + (x - xa) / (xb - xa) * (b - a);
  }

  void face(const Plate& floor, int s) {
    Face f;
    f.floor = &floor;
    f.s = s;
    const Point n = floor.normal.x() >= 0 ? floor.normal : Point(-floor.normal);
    f.y = s * n;
    f.z = up_;
    f.x = f.y.cross(f.z).normalized();
    f.origin = floor.origin + s * floor.thickness_mm / 2 * n;
    f.base = name_of(plane_at(model_.x_planes, floor.origin.x()).value_or(floor.label()), 'S') + (s > 0 ? "F" : "A");
    floor_corners(f);
    longitudinals(f);
    brackets(f);
    floor_foot(f);
  }

  // The floor's edge on a girder: vertical_fillet where the girder is on the cart's +x,
  // vertical_fillet_mirrored on its -x; girder_foot along the girder's foot on the cart's side.
  void floor_corners(const Face& f) {
    const Plate& floor = *f.floor;
    Point centroid = Point::Zero();
    int count = 0;
    for (const Piece& piece : floor.outer.pieces) centroid += piece.points.front(), ++count;
    centroid /= std::max(count, 1);
    for (int i : by_part(floor.id)) {
      const Seam& seam = seams_[i];
      if (!girders_.count(seam.part_b) || std::abs(direction_of(seam.path).dot(up_)) < kSteepCos) continue;
      const Plate& girder = *plates_.at(seam.part_b);
      const Point mid = middle_of(seam.path);
      const bool plus = f.x.dot(centroid - mid) < 0;  // the floor away from the girder on the cart's -x
      const Point cart = mid + (plus ? -kCartFromGirderMm : kCartFromGirderMm) * f.x;
      const auto foot = foot_at(floor, mid), depth = depth_at(floor, cart);
      if (!foot || !depth) continue;
      double low = 1e300, high = -1e300;
      for (const Point& q : seam.path.points) low = std::min(low, up_.dot(q)), high = std::max(high, up_.dot(q));
      const double scallop = low - *foot;
      const int section = offer(plus ? "vertical_fillet" : "vertical_fillet_mirrored",
                                f.base + wall_part(girder.label(), girder.origin.y()) + (plus ? "" : planes_name(girder.origin.y()) ? "M" : "_mirrored"),
                                {{"depth", *depth}, {"floor_t", floor.thickness_mm}, {"girder_t", girder.thickness_mm},
                                 {"scallop", scallop}, {"seam", high - *foot}},
                                mid + 100 * f.y + (plus ? -100 : 100) * f.x, {i});
      weld_or_refuse(section, i, side_toward(i, f.y), 0, seam.length_mm);
      if (plus) girder_foot(f, girder, *depth, scallop);
    }
  }

  void girder_foot(const Face& f, const Plate& girder, double depth, double scallop) {
    const double start = scallop + kGirderFootClearMm;
    for (int i : by_part(girder.id)) {
      const Seam& seam = seams_[i];
      if (!bottoms_.count(seam.part_b) || !seam.path.straight || std::abs(direction_of(seam.path).dot(f.y)) < kAxisCos) continue;
      const double ya = f.local_y(seam.path.points.front()), yb = f.local_y(seam.path.points.back());
      if (std::min(ya, yb) > start || std::max(ya, yb) <= start) continue;
      const Point from = seam.path.points.front() + (start - ya) / (yb - ya) * (seam.path.points.back() - seam.path.points.front());
      double length = std::max(ya, yb) - start, welded = length;
      const auto limits = range_("girder_foot", "length");
      if (limits && length > limits->second) welded = limits->second;
      const int side = side_toward(i, -f.x);
      const Point to = from + welded * f.y;
      const int section = offer("girder_foot", f.base + wall_part(girder.label(), girder.origin.y()) + (planes_name(girder.origin.y()) ? "F" : "_foot"),
                                {{"depth", depth}, {"floor_t", f.floor->thickness_mm}, {"girder_t", girder.thickness_mm},
                                 {"scallop", scallop}, {"length", welded}},
                                from + welded / 2 * f.y - 100 * f.x, {i});
      weld_or_refuse(section, i, side, along(i, from), along(i, to));
      if (section >= 0 && welded < length) {
        coverage_.refuse(i, side, along(i, to), along(i, from + length * f.y),
                         fmt::format("girder_foot welds at most {:g} mm from one placement", welded));
      }
      coverage_.refuse(i, side, along(i, from - (start + f.floor->thickness_mm) * f.y), along(i, from),
                       fmt::format("under floor '{}' and its scallop: girder_foot starts {:g} mm clear of it", f.floor->label(),
                                   kGirderFootClearMm),
                       fmt::format("under a floor and its scallop: girder_foot starts {:g} mm clear of it", kGirderFootClearMm));
      return;
    }
  }

  // A longitudinal through the floor's slot: combined (the boxing and the floor's foot either
  // side), else boxing; and a collar lapped on this face closing the slot.
  void longitudinals(const Face& f) {
    const Plate& floor = *f.floor;
    const std::vector<int> feet = foot_pieces(f);
    for (const Stiffener& st : model_.stiffeners) {
      if (!along_x(st) || !on_bottom(st.id)) continue;
      std::optional<Point> crossing;
      for (const Piece& piece : st.trace) {
        const Point &a = piece.points.front(), &b = piece.points.back();
        const double da = floor.normal.dot(a - floor.origin), db = floor.normal.dot(b - floor.origin);
        if (da * db <= 0 && da != db) crossing = a + da / (da - db) * (b - a);
      }
      if (!crossing || !top_at(floor, *crossing)) continue;
      const Point& p = *crossing;
      const auto foot = foot_at(floor, p), depth = depth_at(floor, p);
      if (!foot || !depth) continue;
      const double x = f.local_x(p), half = st.web_thickness_mm / 2;
      std::vector<int> boxing;
      double low = 1e300;
      for (int i : by_part(floor.id)) {
        if (seams_[i].part_b != st.id) continue;
        boxing.push_back(i);
        for (const Point& q : seams_[i].path.points) low = std::min(low, up_.dot(q));
      }
      // The floor's foot pieces that end at the slot, on the cart's -x and +x of the web.
      int minus = -1, plus = -1;
      for (int i : feet) {
        const auto [x0, x1] = x_span(f, i);
        if (x1 <= x + 1e-6 && x - x1 < half + 60 && (minus < 0 || x1 > x_span(f, minus).second)) minus = i;
        if (x0 >= x - 1e-6 && x0 - x < half + 60 && (plus < 0 || x0 < x_span(f, plus).first)) plus = i;
      }
      double scallop = low - *foot;
      if (boxing.empty()) {
        if (minus < 0 && plus < 0) continue;  // not slotted here: no longitudinal through this floor
        scallop = 1e300;
        if (minus >= 0) scallop = x - x_span(f, minus).second - half;
        if (plus >= 0) scallop = std::min(scallop, x_span(f, plus).first - x - half);
      }
      const Point in_cell = p + 100 * f.y + (p.y() > 1 ? -100 : 100) * Point::UnitY();
      const std::string id = f.base + wall_part(st.label(), p.y());
      std::vector<Parameter> values{{"depth", *depth}, {"floor_t", floor.thickness_mm}, {"web_t", st.web_thickness_mm},
                                    {"web_h", st.height_mm}, {"scallop", scallop}};
      int section = -1;
      std::string why_not_combined;
      if (minus >= 0 && plus >= 0) {
        const double minus_length = seams_[minus].length_mm, plus_length = seams_[plus].length_mm;
        const double fillet = std::min(minus_length, plus_length);
        std::vector<Parameter> combined = values;
        combined.push_back({"fillet", fillet});
        std::vector<int> welded = boxing;
        welded.insert(welded.end(), {minus, plus});
        section = offer("combined", id, combined, in_cell, welded);
        if (section >= 0) {
          const double slot_minus = x_span(f, minus).second, slot_plus = x_span(f, plus).first;
          const int side_minus = side_toward(minus, f.y), side_plus = side_toward(plus, f.y);
          coverage_.weld(minus, side_minus, along(minus, at_x(f, minus, slot_minus - fillet)), along(minus, at_x(f, minus, slot_minus)), section);
          coverage_.weld(plus, side_plus, along(plus, at_x(f, plus, slot_plus)), along(plus, at_x(f, plus, slot_plus + fillet)), section);
          const std::string shorter = fmt::format("combined welds the floor's foot {:g} mm either side of '{}' (the shorter side's)", fillet, st.label());
          coverage_.refuse(minus, side_minus, along(minus, at_x(f, minus, x_span(f, minus).first)),
                           along(minus, at_x(f, minus, slot_minus - fillet)), shorter);
          coverage_.refuse(plus, side_plus, along(plus, at_x(f, plus, slot_plus + fillet)),
                           along(plus, at_x(f, plus, x_span(f, plus).second)), shorter);
        } else {
          why_not_combined = why_;
        }
      }
      if (section < 0) section = offer("boxing", id, values, in_cell, boxing);
      for (int i : boxing) weld_or_refuse(section, i, side_toward(i, f.y), 0, seams_[i].length_mm);
      collar(f, st, p, *foot, *depth, in_cell);
    }
  }

  void collar(const Face& f, const Stiffener& st, const Point& web, double foot, double depth, const Point& in_cell) {
    const Plate& floor = *f.floor;
    for (const std::string& id : collars_) {
      const Plate& c = *plates_.at(id);
      if (f.y.dot(c.origin - floor.origin) <= 0) continue;
      std::vector<int> on_web, on_floor;
      for (int i : by_part(id)) {
        if (seams_[i].part_b == st.id) on_web.push_back(i);
        if (seams_[i].part_b == floor.id) on_floor.push_back(i);
      }
      if (on_web.empty() || on_floor.empty()) continue;
      double far = -1e300, top = -1e300, low = 1e300;
      for (const Piece& piece : c.outer.pieces) {
        for (const Point& q : piece.points) {
          far = std::max(far, f.local_x(q) - f.local_x(web));
          top = std::max(top, up_.dot(q) - foot);
          low = std::min(low, up_.dot(q) - foot);
        }
      }
      const std::string name = f.base + wall_part(st.label(), web.y()) + (planes_name(web.y()) ? "C" : "_collar");
      int section = -1;
      if (f.x.dot(c.origin - web) < 0) {
        why_ = fmt::format("collar_plate's collar is on the web's +x side (the cart's): '{}' is on its -x side", c.label());
      } else if (std::abs(top - st.height_mm) > settings_.tolerance_mm) {
        why_ = fmt::format("collar_plate's collar is level with the web's top ({:g} mm above the bottom): '{}' is {:g} mm", st.height_mm,
                           c.label(), std::round(top * 10) / 10);
      } else if (std::abs(low - kCollarFootMm) > settings_.tolerance_mm) {
        why_ = fmt::format("collar_plate's collar stands {:g} mm above the bottom: '{}' {:g} mm", kCollarFootMm, c.label(),
                           std::round(low * 10) / 10);
      } else {
        std::vector<int> welded = on_web;
        welded.insert(welded.end(), on_floor.begin(), on_floor.end());
        section = offer("collar_plate", name,
                        {{"depth", depth}, {"floor_t", floor.thickness_mm}, {"web_t", st.web_thickness_mm}, {"web_h", st.height_mm},
                         {"collar_t", c.thickness_mm}, {"collar_w", far - st.web_thickness_mm / 2}},
                        in_cell, welded);
      }
      for (int i : on_web) weld_or_refuse(section, i, side_toward(i, f.y), 0, seams_[i].length_mm);
      for (int i : on_floor) {
        // Its top edge on the floor; its other edges are not the type's.
        const bool top_edge = std::abs(direction_of(seams_[i].path).dot(up_)) < 0.1 &&
                              std::abs(up_.dot(seams_[i].path.points.front()) - foot - top) <= settings_.tolerance_mm;
        for (int side : sides_of(seams_[i])) {
          if (top_edge) weld_or_refuse(section, i, side, 0, seams_[i].length_mm);
          else if (section >= 0) coverage_.refuse(i, side, 0, seams_[i].length_mm, "collar_plate welds the collar's top edge on the floor only");
        }
      }
    }
  }

  // A bracket leaning from the bottom against this face: bracket_toe along its foot.
  void brackets(const Face& f) {
    const Plate& floor = *f.floor;
    for (const std::string& id : brackets_) {
      const Plate& b = *plates_.at(id);
      if (f.local_y(b.origin) <= 0) continue;
      std::vector<int> tops, feet;
      for (int i : by_part(id)) {
        if (seams_[i].part_b == floor.id) tops.push_back(i);
        if (bottoms_.count(seams_[i].part_b) && seams_[i].path.straight) feet.push_back(i);
      }
      if (tops.empty() || feet.size() != 1) continue;
      const int foot_seam = feet[0];
      const Point mid = middle_of(seams_[foot_seam].path);
      const auto foot = foot_at(floor, mid), depth = depth_at(floor, mid);
      if (!foot || !depth) continue;
      double top = 0;
      for (const Point& q : seams_[tops[0]].path.points) top += up_.dot(q);
      top /= static_cast<double>(seams_[tops[0]].path.points.size());
      // The contour is the bracket's middle plane: the type's is its face on the robot's side.
      const double off = f.local_y(mid), rise = top - *foot, t = b.thickness_mm;
      const double incline = std::atan2(off, rise);
      int section = -1;
      if (std::abs(direction_of(seams_[foot_seam].path).dot(f.x)) < kSquareCos) {
        why_ = fmt::format("bracket_toe's bracket stands square to the floor: the foot of '{}' is not along the floor's face", b.label());
      } else {
        section = offer("bracket_toe", f.base + (model_.y_planes.empty() ? "_" + name_of(b.label(), 'K') : "B"),
                        {{"depth", *depth}, {"floor_t", floor.thickness_mm}, {"bracket_t", t},
                         {"height", rise + t / (2 * std::sin(incline))}, {"incline", incline * 180 / kPi, true},
                         {"width", seams_[foot_seam].length_mm}},
                        mid, {foot_seam});
      }
      // The floor's foot behind it is out of the torch's reach.
      const auto [b0, b1] = x_span(f, foot_seam);
      for (int i : foot_pieces(f)) {
        const auto [x0, x1] = x_span(f, i);
        if (x1 <= b0 || x0 >= b1) continue;
        const int side = side_toward(i, f.y);
        blocked_.insert({i, side});
        coverage_.refuse(i, side, 0, seams_[i].length_mm, fmt::format("behind bracket '{}'", b.label()), "behind a bracket");
      }
      const int robot_side = side_toward(foot_seam, f.y);
      weld_or_refuse(section, foot_seam, robot_side, 0, seams_[foot_seam].length_mm);
      coverage_.refuse(foot_seam, -robot_side, 0, seams_[foot_seam].length_mm, fmt::format("under bracket '{}'", b.label()), "under a bracket");
      for (int i : tops) {
        for (int side : {+1, -1}) coverage_.refuse(i, side, 0, seams_[i].length_mm, "bracket_toe welds the bracket's foot only");
      }
    }
  }

  // The floor's foot on the bottom that no section of this face welds yet: horizontal_fillet,
  // a piece too long for one placement in equal parts where they fit the type's range.
  // The piece of a section's id that names the wall (a girder, a longitudinal) or the piece of
  // floor between two walls it welds: the frame tables' name of its position ("_G", "L1H"), else
  // the parts' ("_CG", "_L1_L2").
  std::string wall_part(const std::string& label, double y) const {
    if (const auto plane = plane_at(model_.y_planes, y)) return name_of(*plane, 'W');
    return "_" + name_of(label, 'W');
  }
  std::string between(const Point& p) const {
    const auto port = walls_.upper_bound(p.y());
    if (port != walls_.begin()) {
      if (const auto plane = plane_at(model_.y_planes, std::prev(port)->first)) return name_of(*plane, 'W') + "H";
    }
    const std::string low = port != walls_.begin() ? std::prev(port)->second : "edge";
    const std::string high = port != walls_.end() ? port->second : "edge";
    return "_" + name_of(low, 'W') + "_" + name_of(high, 'W');
  }
  bool planes_name(double y) const { return plane_at(model_.y_planes, y).has_value(); }
  static std::optional<std::string> plane_at(const std::vector<RefPlane>& planes, double at) {
    for (const RefPlane& plane : planes) {
      if (std::abs(plane.position_mm - at) <= 1) return plane.label();
    }
    return std::nullopt;
  }

  void floor_foot(const Face& f) {
    for (int i : foot_pieces(f)) {
      const int side = side_toward(i, f.y);
      if (coverage_.welded(i, side) || blocked_.count({i, side})) continue;
      const Seam& seam = seams_[i];
      const double length = seam.length_mm;
      const auto limits = range_("horizontal_fillet", "length");
      int parts = 1;
      double each = length;
      if (limits && length > limits->second) {
        parts = static_cast<int>(std::ceil(length / limits->second));
        each = length / parts;
        if (each < limits->first) parts = 1, each = limits->second;
      }
      const auto [x0, x1] = x_span(f, i);
      const double first = x0 + (x1 - x0 - parts * each) / 2;
      for (int k = 0; k < parts; ++k) {
        const double a = first + k * each, b = a + each;
        const Point middle = at_x(f, i, (a + b) / 2);
        const auto depth = depth_at(*f.floor, middle);
        if (!depth) continue;
        const std::string id = f.base + between(middle) + (parts > 1 ? "_" + std::to_string(k + 1) : "");
        const int section = offer("horizontal_fillet", id,
                                  {{"depth", *depth}, {"floor_t", f.floor->thickness_mm}, {"bottom_t", seam.thickness_b_mm}, {"length", each}},
                                  middle + 100 * f.y, {i});
        weld_or_refuse(section, i, side, along(i, at_x(f, i, a)), along(i, at_x(f, i, b)));
      }
      if (parts * each < length - 1e-6 && limits) {
        const std::string why = fmt::format("horizontal_fillet welds {:g} mm .. {:g} mm from one placement", limits->first, limits->second);
        coverage_.refuse(i, side, along(i, at_x(f, i, x0)), along(i, at_x(f, i, first)), why);
        coverage_.refuse(i, side, along(i, at_x(f, i, first + parts * each)), along(i, at_x(f, i, x1)), why);
      }
    }
  }

  const Model& model_;
  const std::vector<Seam>& seams_;
  const SeamSettings& settings_;
  const TypeCheck& check_;
  const TypeRange& range_;
  Coverage coverage_;
  Point up_;
  std::map<std::string, const Plate*> plates_;
  std::map<std::string, const Stiffener*> stiffeners_;
  std::map<std::string, std::vector<int>> by_part_;  // the seams of each part's edge (or web)
  std::set<std::string> bottoms_, across_, floors_, collars_, girders_, brackets_;
  std::multimap<double, std::string> frames_, walls_;  // the floors' planes (x), the girders' and longitudinals' (y)
  Point lo_ = Point::Constant(1e300), hi_ = Point::Constant(-1e300);  // the bottom's extent
  std::map<std::string, FoundCell> cells_;
  std::set<std::string> used_cells_, ids_;
  std::set<std::pair<int, int>> blocked_;  // a floor's foot (seam, side) behind a bracket
  std::vector<FoundSection> sections_;
  std::string why_;
};

}  // namespace

Recognised recognise_sections(const Model& model, const std::vector<Seam>& seams, const SeamSettings& settings,
                              const TypeCheck& check, const TypeRange& range) {
  return Recogniser(model, seams, settings, check, range).run();
}

}  // namespace weldc::ocx
