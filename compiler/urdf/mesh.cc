#include "compiler/urdf/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <libqhull_r/libqhull_r.h>
#include <libqhull_r/geom_r.h>  // qh_getarea

#include "compiler/front/file_reader.h"

namespace weldc {
namespace {

constexpr size_t kBinaryHeader = 84;     // 80 bytes of header, then the triangle count
constexpr size_t kBinaryTriangle = 50;   // a normal and three vertices (float32 each), 2 bytes of attributes

// An order of points (any fixed one: what is built of a mesh must not depend on its file's order).
bool less_xyz(const Vec3& a, const Vec3& b) { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); }

// A triangle of three finite corners, or nothing.
bool finite(const Triangle& t) {
  return std::all_of(t.begin(), t.end(), [](const Vec3& v) { return v.allFinite(); });
}

std::optional<StlMesh> read_binary(const std::string& bytes, std::string* error) {
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof count);  // little-endian, as the format and this machine
  StlMesh mesh;
  mesh.triangles.reserve(count);
  for (size_t t = 0; t < count; ++t) {
    const char* at = bytes.data() + kBinaryHeader + t * kBinaryTriangle + 12;  // past the normal
    Triangle triangle;
    for (int v = 0; v < 3; ++v) {
      std::array<float, 3> xyz;
      std::memcpy(xyz.data(), at + 12 * v, sizeof xyz);
      triangle[v] = Vec3(xyz[0], xyz[1], xyz[2]);
    }
    if (!finite(triangle)) {
      *error = fmt::format("triangle {} has a vertex that is not a finite number", t + 1);
      return std::nullopt;
    }
    mesh.triangles.push_back(triangle);
  }
  return mesh;
}

std::optional<StlMesh> read_ascii(const std::string& text, std::string* error) {
  std::istringstream in(text);
  std::string line;
  std::vector<Vec3> vertices;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) continue;
    if (keyword == "vertex") {
      std::array<double, 3> xyz;
      std::string word, rest;
      for (double& c : xyz) {
        char* end = nullptr;
        if (!(words >> word) || (c = std::strtod(word.c_str(), &end), *end != '\0') || !std::isfinite(c)) {
          *error = fmt::format("line {}: 'vertex' needs three finite numbers", number);
          return std::nullopt;
        }
      }
      if (words >> rest) {
        *error = fmt::format("line {}: 'vertex' needs three finite numbers, not more", number);
        return std::nullopt;
      }
      vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (keyword != "solid" && keyword != "facet" && keyword != "outer" && keyword != "endloop" &&
               keyword != "endfacet" && keyword != "endsolid") {
      *error = fmt::format("line {}: '{}' is not a word of an ASCII STL file", number, keyword);
      return std::nullopt;
    }
  }
  if (vertices.empty() || vertices.size() % 3 != 0) {
    *error = fmt::format("{} vertices: an ASCII STL file has three a triangle, and at least one triangle", vertices.size());
    return std::nullopt;
  }
  StlMesh mesh;
  for (size_t i = 0; i < vertices.size(); i += 3) mesh.triangles.push_back({vertices[i], vertices[i + 1], vertices[i + 2]});
  return mesh;
}

// The least circle holding every one of `points` (2-D): Welzl's algorithm, incrementally, over
// the points in a fixed pseudo-random order (expected linear time, and the same answer each run).
struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = -1;
  bool holds(const Eigen::Vector2d& p) const {
    const double reach = radius * (1 + 1e-12) + 1e-12;
    return radius >= 0 && (p - centre).squaredNorm() <= reach * reach;
  }
};

Circle through(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return {(a + b) / 2, (a - b).norm() / 2}; }

Circle through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a, ac = c - a;
  const double d = 2 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(d) < 1e-18 * (ab.squaredNorm() + ac.squaredNorm())) {
    // On a line: the circle on the two that are farthest apart.
    Circle best = through(a, b);
    for (const Circle& other : {through(a, c), through(b, c)}) {
      if (other.radius > best.radius) best = other;
    }
    return best;
  }
  const Eigen::Vector2d offset((ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm()) / d,
                               (ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm()) / d);
  return {a + offset, offset.norm()};
}

Circle least_circle(std::vector<Eigen::Vector2d> p) {
  std::mt19937_64 random(5);
  for (size_t i = p.size(); i > 1; --i) std::swap(p[i - 1], p[random() % i]);
  Circle c{p[0], 0};
  for (size_t i = 1; i < p.size(); ++i) {
    if (c.holds(p[i])) continue;
    c = {p[i], 0};
    for (size_t j = 0; j < i; ++j) {
      if (c.holds(p[j])) continue;
      c = through(p[i], p[j]);
      for (size_t k = 0; k < j; ++k) {
        if (!c.holds(p[k])) c = through(p[i], p[j], p[k]);
      }
    }
  }
  return c;
}

// The points' principal directions (unit columns), the one they spread along most first.
Mat3 principal_directions(const std::vector<Vec3>& points) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Mat3 spread = Mat3::Zero();
  for (const Vec3& p : points) spread += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(spread);
  Mat3 out;
  for (int k = 0; k < 3; ++k) out.col(k) = solver.eigenvectors().col(2 - k).normalized();
  return out;
}

// The least capsule along `axis` (unit) that holds every point: its radius the least circle of
// the points seen along the axis, its ends as near as that radius lets them.
Capsule capsule_along(const std::vector<Vec3>& points, const Vec3& axis) {
  const Vec3 u = axis.unitOrthogonal(), w = axis.cross(u);
  std::vector<Eigen::Vector2d> across;
  across.reserve(points.size());
  for (const Vec3& p : points) across.emplace_back(p.dot(u), p.dot(w));
  const Circle circle = least_circle(across);
  const double radius = circle.radius * (1 + 1e-12) + 1e-12;
  // The segment's upper end must reach t - h of every point, its lower end start by t + h.
  double upper = -std::numeric_limits<double>::infinity(), lower = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < points.size(); ++i) {
    const double t = points[i].dot(axis), r = (across[i] - circle.centre).norm();
    const double h = std::sqrt(std::max(0.0, radius * radius - r * r));
    upper = std::max(upper, t - h);
    lower = std::min(lower, t + h);
  }
  // lower above upper: the points are no longer than wide, and a sphere between holds them all.
  if (lower > upper) lower = upper = (lower + upper) / 2;
  const Vec3 centre = circle.centre.x() * u + circle.centre.y() * w;
  // A margin of rounding, so that every vertex is inside when measured again: the farthest
  // lie on the caps, at the radius itself.
  return {centre + lower * axis, centre + upper * axis, radius * (1 + 1e-12) + 1e-9};
}

}  // namespace

std::string find_mesh(const std::string& filename, const std::vector<std::string>& package_paths,
                      const std::filesystem::path& relative_to, std::vector<std::string>& tried) {
  namespace fs = std::filesystem;
  const std::string package = "package://", file = "file://";
  if (filename.starts_with(package)) {
    const std::string rest = filename.substr(package.size());
    const size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash), inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (const std::string& folder : package_paths) {
      for (const fs::path& candidate : {fs::path(folder) / name / inside, fs::path(folder) / inside}) {
        if (candidate == fs::path(folder) / inside && fs::path(folder).filename() != name) continue;
        tried.push_back(candidate.string());
        if (fs::is_regular_file(candidate)) return candidate.string();
      }
    }
    return "";
  }
  fs::path path = filename.starts_with(file) ? fs::path(filename.substr(file.size())) : fs::path(filename);
  if (path.is_relative()) path = relative_to / path;
  tried.push_back(path.string());
  return fs::is_regular_file(path) ? path.string() : "";
}

std::optional<StlMesh> read_stl(const std::string& path, std::string* error) {
  FileReader::Result file = read_regular_file(path, kMaxStlBytes);
  switch (file.status) {
    case FileReader::Status::kRead:
      return parse_stl(file.text, error);
    case FileReader::Status::kTooLarge:
      *error = fmt::format("{} MB, more than the {} MB weldc reads of a mesh", file.size >> 20, kMaxStlBytes >> 20);
      return std::nullopt;
    case FileReader::Status::kNotRegular:
    case FileReader::Status::kDirectory:
      *error = "it is not a regular file";
      return std::nullopt;
    default:
      *error = "it cannot be opened";
      return std::nullopt;
  }
}

std::optional<StlMesh> parse_stl(const std::string& bytes, std::string* error) {
  if (bytes.size() >= kBinaryHeader) {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, sizeof count);
    if (bytes.size() == kBinaryHeader + size_t{count} * kBinaryTriangle && count > 0) return read_binary(bytes, error);
  }
  if (bytes.compare(0, 5, "solid") == 0) return read_ascii(bytes, error);
  if (bytes.size() >= kBinaryHeader) {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, sizeof count);
    *error = fmt::format("a binary STL of {} triangles is {} bytes, the file {}", count,
                         kBinaryHeader + size_t{count} * kBinaryTriangle, bytes.size());
  } else {
    *error = fmt::format("{} bytes: not an STL file (binary or ASCII)", bytes.size());
  }
  return std::nullopt;
}

Capsule bounding_capsule(const std::vector<Vec3>& points) {
  const Mat3 principal = principal_directions(points);
  Capsule best;
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {  // the longest direction first: it wins a tie
    const Capsule c = capsule_along(points, principal.col(k));
    if (capsule_volume(c) < least) {
      least = capsule_volume(c);
      best = c;
    }
  }
  return best;
}

namespace {

// A part of a mesh: its pieces (convex polygons: triangles, or what is left of them after
// cuts), their corners (a corner of several pieces once for each: the capsule is the same), and
// the capsule that holds them.
struct Part {
  std::vector<std::vector<Vec3>> pieces;
  std::vector<Vec3> points;
  Capsule capsule;
};

// A part and its capsule: the least of its three principal directions'.
Part part_of(std::vector<std::vector<Vec3>> pieces) {
  Part part{std::move(pieces), {}, {}};
  for (const auto& piece : part.pieces) part.points.insert(part.points.end(), piece.begin(), piece.end());
  part.capsule = bounding_capsule(part.points);
  return part;
}

// A trial cut is weighed by quick capsules: along the direction the points spread along most,
// of every k-th corner of each side (at most kTrialPoints).
constexpr size_t kTrialPoints = 500;
Capsule quick_capsule(const std::vector<Vec3>& some) { return capsule_along(some, principal_directions(some).col(0)); }

// A convex polygon clipped to the side of the plane n.x = c where the sign of (n.x - c) is
// `side` (Sutherland-Hodgman, one plane), its corners added to `out`; the corners on the plane
// go to both sides.
void clip_into(const std::vector<Vec3>& polygon, const Vec3& n, double c, double side, std::vector<Vec3>& out) {
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[(i + 1) % polygon.size()];
    const double da = side * (n.dot(a) - c), db = side * (n.dot(b) - c);
    if (da >= 0) out.push_back(a);
    if ((da > 0 && db < 0) || (da < 0 && db > 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
}

// Which side of the plane n.x = c a piece goes to: a piece that only touches the plane stays
// whole on its side (what is left on the other is a point or an edge its own side holds); one
// that lies in the plane goes above; one the plane crosses is clipped to both.
enum class Side { kBelow, kAbove, kBoth };
Side side_of(const std::vector<Vec3>& piece, const Vec3& n, double c) {
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for (const Vec3& v : piece) {
    lowest = std::min(lowest, n.dot(v) - c);
    highest = std::max(highest, n.dot(v) - c);
  }
  if (highest <= 0 && lowest < 0) return Side::kBelow;
  if (lowest >= 0) return Side::kAbove;
  return Side::kBoth;
}

// The two parts of `part` on either side of the plane n.x = c, or nothing where one is empty.
std::optional<std::pair<Part, Part>> cut(const Part& part, const Vec3& n, double c) {
  std::vector<std::vector<Vec3>> below, above;
  for (const auto& piece : part.pieces) {
    const Side side = side_of(piece, n, c);
    if (side == Side::kBelow) {
      below.push_back(piece);
    } else if (side == Side::kAbove) {
      above.push_back(piece);
    } else {
      clip_into(piece, n, c, -1, below.emplace_back());
      clip_into(piece, n, c, 1, above.emplace_back());
    }
  }
  if (below.empty() || above.empty()) return std::nullopt;
  return std::pair{part_of(std::move(below)), part_of(std::move(above))};
}

// What a cut of `part` at the plane n.x = c would leave, weighed by the quick capsules of its
// two parts' corners (in the order cut() gives them), without making the parts: their volume
// where it is less than `least`, else nothing (as where one part is empty). The corners are
// walked to count them, then each side's to take every k-th (no side is ever held whole), the
// side of more corners first: where its capsule alone is `least` or more, the other is not
// needed. `room` is the walks' memory, reused.
struct TrialRoom {
  std::vector<Side> sides;
  std::vector<Vec3> clipped, some;
};
std::optional<double> trial_cut(const Part& part, const Vec3& n, double c, double least, TrialRoom& room) {
  room.sides.clear();
  std::array<size_t, 2> count = {0, 0};  // the corners below, above
  for (const auto& piece : part.pieces) {
    const Side side = room.sides.emplace_back(side_of(piece, n, c));
    if (side == Side::kBoth) {
      for (int s = 0; s < 2; ++s) {
        room.clipped.clear();
        clip_into(piece, n, c, s == 0 ? -1 : 1, room.clipped);
        count[s] += room.clipped.size();
      }
    } else {
      count[side == Side::kAbove] += piece.size();
    }
  }
  if (count[0] == 0 || count[1] == 0) return std::nullopt;
  // The quick capsule's volume of one side's every k-th corner.
  auto side_volume = [&](int s) {
    const size_t stride = (count[s] + kTrialPoints - 1) / kTrialPoints;
    const Side own = s == 0 ? Side::kBelow : Side::kAbove;
    size_t at = 0;
    room.some.clear();
    auto take = [&](const std::vector<Vec3>& corners) {
      for (const Vec3& v : corners) {
        if (at++ % stride == 0) room.some.push_back(v);
      }
    };
    for (size_t i = 0; i < part.pieces.size(); ++i) {
      if (room.sides[i] == own) {
        take(part.pieces[i]);
      } else if (room.sides[i] == Side::kBoth) {
        room.clipped.clear();
        clip_into(part.pieces[i], n, c, s == 0 ? -1 : 1, room.clipped);
        take(room.clipped);
      }
    }
    return capsule_volume(quick_capsule(room.some));
  };
  const int first = count[1] > count[0] ? 1 : 0;
  const double one = side_volume(first);
  if (!(one < least)) return std::nullopt;
  const double volume = one + side_volume(1 - first);
  if (!(volume < least)) return std::nullopt;
  return volume;
}

// Where `part` is best cut in two: across one of its principal directions (its capsule's axis
// among them) or one of the mesh frame's axes (a link's parts are often square to them), at one
// of the sixteenths of its corners along it: the two capsules of least total volume, if less
// than its own. The trials are weighed by quick capsules, the cut chosen fitted as every part
// is.
std::optional<std::pair<Part, Part>> best_cut(const Part& part) {
  if (part.points.size() < 4) return std::nullopt;
  const Mat3 principal = principal_directions(part.points);
  // (The capsule's own axis is one of the principal directions: bounding_capsule tries only
  // those. A frame axis that is one of them, as a box square to the frame has, is tried once.)
  std::vector<Vec3> directions = {principal.col(0), principal.col(1), principal.col(2)};
  for (const Vec3 axis : {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}) {
    if (std::none_of(directions.begin(), directions.end(), [&](const Vec3& d) { return std::abs(d.dot(axis)) > 1 - 1e-12; })) {
      directions.push_back(axis);
    }
  }
  double least = capsule_volume(part.capsule);
  std::optional<std::pair<Vec3, double>> plane;
  TrialRoom room;
  std::vector<double> along;
  along.reserve(part.points.size());
  for (const Vec3& n : directions) {
    along.clear();
    for (const Vec3& p : part.points) along.push_back(n.dot(p));
    // The sixteenths of the corners along n: the even ones tried, then the odd ones either side
    // of the best of them. Each placed as a sort would place it, the ones placed bounding the
    // rest.
    auto sixteenth = [&](int q) { return along.begin() + static_cast<std::ptrdiff_t>(along.size() * q / 16); };
    auto place = [&](int q) {
      std::nth_element(q == 1 ? along.begin() : sixteenth(q - 1), sixteenth(q), q == 15 ? along.end() : sixteenth(q + 1));
    };
    int best = 0;
    auto trial = [&](int q) {
      if (const std::optional<double> volume = trial_cut(part, n, *sixteenth(q), least, room)) {
        least = *volume;
        plane.emplace(n, *sixteenth(q));
        best = q;
      }
    };
    for (int q = 2; q < 16; q += 2) {
      std::nth_element(q == 2 ? along.begin() : sixteenth(q - 2), sixteenth(q), along.end());
      trial(q);
    }
    if (best != 0) {
      const int even = best;
      for (const int q : {even - 1, even + 1}) {
        place(q);
        trial(q);
      }
    }
  }
  if (!plane) return std::nullopt;
  return cut(part, plane->first, plane->second);
}

}  // namespace

std::vector<Vec3> distinct_vertices(const std::vector<Triangle>& triangles) {
  std::vector<Vec3> v;
  v.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) v.insert(v.end(), t.begin(), t.end());
  std::sort(v.begin(), v.end(), less_xyz);
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::vector<Capsule> bounding_capsules(const std::vector<Triangle>& triangles, int most) {
  std::vector<std::vector<Vec3>> pieces;
  for (const Triangle& t : triangles) pieces.emplace_back(t.begin(), t.end());
  // Each part with its own best cut, found once.
  struct Cuttable {
    Part part;
    std::optional<std::pair<Part, Part>> cut;
  };
  auto cuttable = [&](Part part, bool may_cut) {
    Cuttable c{std::move(part), {}};
    if (may_cut) c.cut = best_cut(c.part);
    return c;
  };
  std::vector<Cuttable> parts;
  parts.push_back(cuttable(part_of(std::move(pieces)), most > 1));
  // Cut the part whose cut saves the most, while a cut saves a tenth of the whole at least.
  while (static_cast<int>(parts.size()) < most) {
    double total = 0;
    for (const Cuttable& p : parts) total += capsule_volume(p.part.capsule);
    double saved = 0.1 * total;
    size_t which = parts.size();
    for (size_t i = 0; i < parts.size(); ++i) {
      if (!parts[i].cut) continue;
      const auto& [low, high] = *parts[i].cut;
      const double saving = capsule_volume(parts[i].part.capsule) - capsule_volume(low.capsule) - capsule_volume(high.capsule);
      if (saving > saved) {
        saved = saving;
        which = i;
      }
    }
    if (which == parts.size()) break;
    auto [low, high] = std::move(*parts[which].cut);
    const bool more = static_cast<int>(parts.size()) + 1 < most;  // else these two are not cut again
    parts[which] = cuttable(std::move(low), more);
    parts.insert(parts.begin() + static_cast<std::ptrdiff_t>(which) + 1, cuttable(std::move(high), more));
  }
  std::vector<Capsule> out;
  for (const Cuttable& p : parts) out.push_back(p.part.capsule);
  return out;
}

double capsule_volume(const Capsule& c) {
  return kPi * c.radius * c.radius * ((c.b - c.a).norm() + 4 * c.radius / 3);
}

std::optional<double> convex_hull_volume(const std::vector<Vec3>& points) {
  if (points.size() < 4) return std::nullopt;
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * points.size());
  for (const Vec3& p : points) coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  // Qhull reports what it cannot build (flat points) to its error file: said here instead.
  FILE* quiet = std::fopen("/dev/null", "w");
  qhT state;
  qhT* qh = &state;
  qh_zero(qh, quiet);
  char options[] = "qhull Qt";
  const int failed = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coordinates.data(), False, options, nullptr, quiet);
  double volume = 0;
  if (!failed) {
    qh_getarea(qh, qh->facet_list);
    volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0, total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  if (quiet) std::fclose(quiet);
  if (failed || !(volume > 0)) return std::nullopt;
  return volume;
}

}  // namespace weldc
