#include "compiler/ocx/read.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <unordered_map>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include "compiler/ocx/curves.h"

namespace weldc::ocx {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A mistake in the file, at an element: the part it is in is not read, the others are.
struct Failure {
  DiagId id;
  const xmlNode* at;
  std::string message;
};

std::string_view local_name(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }

std::vector<const xmlNode*> elements(const xmlNode* n, std::string_view name = {}) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && (name.empty() || local_name(c) == name)) out.push_back(c);
  }
  return out;
}
const xmlNode* element(const xmlNode* n, std::string_view name) {
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && local_name(c) == name) return c;
  }
  return nullptr;
}
const xmlNode* ancestor(const xmlNode* n, std::string_view name) {
  for (const xmlNode* p = n->parent; p != nullptr && p->type == XML_ELEMENT_NODE; p = p->parent) {
    if (local_name(p) == name) return p;
  }
  return nullptr;
}
// An attribute by its local name, whatever its namespace (ocx:GUIDRef, xml:id).
std::optional<std::string> attribute(const xmlNode* n, const char* name) {
  xmlChar* value = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return std::nullopt;
  std::string text(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return text;
}

// The area a closed contour encloses (by Newell's normal).
double area_of(const Contour& c) {
  Point normal = Point::Zero();
  for (const Piece& piece : c.pieces) {
    for (size_t i = 0; i + 1 < piece.points.size(); ++i) normal += piece.points[i].cross(piece.points[i + 1]);
  }
  return normal.norm() / 2;
}

std::vector<double> numbers_in(const xmlNode* at, const std::string& text, const char* what) {
  std::vector<double> out;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == ',')) ++p;
    if (p == end) break;
    double value = 0;
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || next == p) {
      throw Failure{DiagId::E0824, at, fmt::format("{} is not a list of numbers: '{}'", what, text)};
    }
    if (!std::isfinite(value)) throw Failure{DiagId::E0824, at, fmt::format("{} holds a number that is not finite: '{}'", what, text)};
    out.push_back(value);
    p = next;
  }
  return out;
}

class Reader {
 public:
  Reader(const SourceManager& sources, int source, Diagnostics& diags) : sources_(sources), source_(source), diags_(diags) {}

  std::optional<Model> run() {
    const std::string& text = sources_.file(source_).text();
    std::unique_ptr<xmlParserCtxt, decltype(&xmlFreeParserCtxt)> ctxt(xmlNewParserCtxt(), xmlFreeParserCtxt);
    if (!ctxt) return std::nullopt;
    doc_ = xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()), nullptr, nullptr,
                             XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (doc_ == nullptr) {
      const xmlError* e = xmlCtxtGetLastError(ctxt.get());
      std::string why = e != nullptr && e->message != nullptr ? e->message : "it does not parse";
      while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
      if (!why.empty()) why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
      diags_.error(DiagId::E0820, at_line(e != nullptr ? e->line : 1, e != nullptr ? e->int2 : 1), fmt::format("not XML: {}", why));
      return std::nullopt;
    }
    std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> owned(doc_, xmlFreeDoc);
    const xmlNode* root = xmlDocGetRootElement(doc_);
    if (root == nullptr || local_name(root) != "ocxXML") {
      diags_.error(DiagId::E0821, root ? span_of(root) : at_line(1, 1),
                   fmt::format("not OCX: its root element is <{}>, not <ocxXML>", root ? std::string(local_name(root)) : ""));
      return std::nullopt;
    }
    model_.schema_version = attribute(root, "schemaVersion").value_or("");
    if (!model_.schema_version.starts_with("3.0") && !model_.schema_version.starts_with("3.1")) {
      diags_.error(DiagId::E0821, span_of(root),
                   model_.schema_version.empty() ? std::string("the OCX file says no schemaVersion")
                                                 : fmt::format("OCX schema version '{}' is not one weldc reads", model_.schema_version))
          .help = "weldc reads OCX 3.0 and 3.1: export with one of them";
      return std::nullopt;
    }
    if (const xmlNode* header = element(root, "Header")) model_.originating_system = attribute(header, "originating_system").value_or("");
    index(root);
    guarded([&] { check_references(root); });
    if (diags_.has_errors()) return std::nullopt;
    guarded([&] {
      if (const std::optional<double> t = tolerance(root)) tolerance_mm_ = std::max(*t, 0.1);
    });
    read_parts(root);
    if (diags_.has_errors()) return std::nullopt;
    return std::move(model_);
  }

 private:
  template <class F>
  void guarded(F&& f) {
    try {
      f();
    } catch (const Failure& failure) {
      diags_.error(failure.id, span_of(failure.at), failure.message);
    }
  }

  Span at_line(int line, int column) const {
    const std::string& text = sources_.file(source_).text();
    size_t at = 0;
    for (int l = 1; l < line && at != std::string::npos; ++l) {
      at = text.find('\n', at);
      if (at != std::string::npos) ++at;
    }
    if (at == std::string::npos || at > text.size()) at = 0;
    const size_t end = std::min(text.find('\n', at), text.size());
    at = std::min(at + static_cast<size_t>(std::max(column, 1) - 1), end);
    return {source_, static_cast<uint32_t>(at), static_cast<uint32_t>(at)};
  }
  // The element's start tag name on its line.
  Span span_of(const xmlNode* n) const {
    Span line = at_line(static_cast<int>(xmlGetLineNo(n)), 1);
    const std::string& text = sources_.file(source_).text();
    const size_t end = std::min(text.find('\n', line.begin), text.size());
    std::string tag = "<";
    if (n->ns != nullptr && n->ns->prefix != nullptr) tag += std::string(reinterpret_cast<const char*>(n->ns->prefix)) + ":";
    tag += local_name(n);
    const size_t at = text.find(tag, line.begin);
    if (at == std::string::npos || at >= end) return line;
    return {source_, static_cast<uint32_t>(at + 1), static_cast<uint32_t>(at + tag.size())};
  }

  // Every element with an id, and the units of length the file declares.
  void index(const xmlNode* n) {
    for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      if (const std::optional<std::string> id = attribute(c, "id")) {
        ids_.emplace(*id, c);
        if (const std::optional<std::string> guid = attribute(c, "GUIDRef")) guids_.emplace(*guid, c);
      }
      if (local_name(c) == "Unit") unit(c);
      index(c);
    }
  }
  // A UnitsML unit: a length if its symbol, its name or its one root unit says so.
  void unit(const xmlNode* u) {
    const std::optional<std::string> id = attribute(u, "id");
    if (!id) return;
    static const std::map<std::string, double> kLengths{
        {"m", 1000},          {"mm", 1},          {"cm", 10},          {"km", 1e6},         {"in", 25.4},        {"ft", 304.8},
        {"meter", 1000},      {"metre", 1000},    {"millimeter", 1},   {"millimetre", 1},   {"centimeter", 10},  {"centimetre", 10},
        {"kilometer", 1e6},   {"kilometre", 1e6}, {"inch", 25.4},      {"foot", 304.8},     {"yard", 914.4}};
    std::optional<double> mm;
    if (const xmlNode* symbol = element(u, "UnitSymbol")) {
      if (const auto type = attribute(symbol, "type"); type && kLengths.count(*type)) mm = kLengths.at(*type);
    }
    if (!mm) {
      if (const xmlNode* name = element(u, "UnitName")) {
        xmlChar* content = xmlNodeGetContent(name);
        std::string text = content ? reinterpret_cast<const char*>(content) : "";
        xmlFree(content);
        const size_t b = text.find_first_not_of(" \t\r\n"), e = text.find_last_not_of(" \t\r\n");
        text = b == std::string::npos ? "" : text.substr(b, e - b + 1);
        if (kLengths.count(text)) mm = kLengths.at(text);
      }
    }
    if (!mm) {
      const xmlNode* roots = element(u, "RootUnits");
      const std::vector<const xmlNode*> root = roots ? elements(roots, "EnumeratedRootUnit") : std::vector<const xmlNode*>{};
      if (root.size() == 1 && attribute(root[0], "unit") == "meter" && attribute(root[0], "powerNumerator").value_or("1") == "1") {
        static const std::map<std::string, double> kPrefixes{{"", 1000}, {"m", 1}, {"c", 10}, {"d", 100}, {"k", 1e6}};
        const std::string prefix = attribute(root[0], "prefix").value_or("");
        if (kPrefixes.count(prefix)) mm = kPrefixes.at(prefix);
      }
    }
    lengths_[*id] = mm;
  }
  double mm_per(const xmlNode* at) const {
    const std::optional<std::string> unit = attribute(at, "unit");
    if (!unit) throw Failure{DiagId::E0825, at, fmt::format("<{}> gives no unit", local_name(at))};
    const auto declared = lengths_.find(*unit);
    if (declared != lengths_.end()) {
      if (!declared->second) throw Failure{DiagId::E0825, at, fmt::format("unit '{}' of <{}> is not a length", *unit, local_name(at))};
      return *declared->second;
    }
    // The OCX catalogue's own, where the file does not declare them.
    static const std::map<std::string, double> kOcx{{"Um", 1000}, {"Umm", 1}, {"Ucm", 10}, {"Udm", 100}, {"Ukm", 1e6}};
    if (kOcx.count(*unit)) return kOcx.at(*unit);
    throw Failure{DiagId::E0825, at, fmt::format("unit '{}' of <{}> is not one the file declares", *unit, local_name(at))};
  }

  // A length, mm: <X numericvalue="..." unit="..."/>.
  double length(const xmlNode* at) const {
    const std::vector<double> v = numbers_in(at, attribute(at, "numericvalue").value_or(""), "its numericvalue");
    if (v.size() != 1) throw Failure{DiagId::E0824, at, fmt::format("<{}> gives not one numericvalue", local_name(at))};
    return v[0] * mm_per(at);
  }
  double length_in(const xmlNode* n, std::string_view name) const { return length(required(n, name)); }
  Point point(const xmlNode* at) const {
    const std::vector<double> v = numbers_in(at, attribute(at, "coordinates").value_or(""), "its coordinates");
    if (v.size() != 3) throw Failure{DiagId::E0824, at, fmt::format("<{}> gives {} coordinates, not 3", local_name(at), v.size())};
    return Point(v[0], v[1], v[2]) * mm_per(at);
  }
  Point point_in(const xmlNode* n, std::string_view name) const { return point(required(n, name)); }
  Point direction_in(const xmlNode* n, std::string_view name) const {
    const xmlNode* at = required(n, name);
    const std::vector<double> v = numbers_in(at, attribute(at, "direction").value_or(""), "its direction");
    if (v.size() != 3) throw Failure{DiagId::E0824, at, fmt::format("<{}> gives {} components, not 3", local_name(at), v.size())};
    const Point d(v[0], v[1], v[2]);
    if (d.norm() < 1e-12) throw Failure{DiagId::E0824, at, fmt::format("<{}> is a direction of length zero", local_name(at))};
    return d.normalized();
  }
  const xmlNode* required(const xmlNode* n, std::string_view name) const {
    const xmlNode* c = element(n, name);
    if (c == nullptr) throw Failure{DiagId::E0826, n, fmt::format("<{}> has no <{}>", local_name(n), name)};
    return c;
  }
  // The element a reference names: by its localRef, else (as some exporters write them) by its
  // GUIDRef alone.
  const xmlNode* referenced(const xmlNode* ref) const {
    if (const std::optional<std::string> id = attribute(ref, "localRef")) {
      const auto it = ids_.find(*id);
      if (it == ids_.end()) throw Failure{DiagId::E0822, ref, fmt::format("<{}> names '{}', which no element of the file is", local_name(ref), *id)};
      return it->second;
    }
    if (const std::optional<std::string> guid = attribute(ref, "GUIDRef")) {
      const auto it = guids_.find(*guid);
      if (it == guids_.end()) {
        throw Failure{DiagId::E0822, ref, fmt::format("<{}> names GUID '{}', which no element of the file has", local_name(ref), *guid)};
      }
      return it->second;
    }
    throw Failure{DiagId::E0822, ref, fmt::format("<{}> names no element (no localRef, no GUIDRef)", local_name(ref))};
  }

  // Every localRef names an element of the file (a GUIDRef alone may name one elsewhere).
  void check_references(const xmlNode* n) const {
    for (const xmlNode* c : elements(n)) {
      if (attribute(c, "localRef")) referenced(c);
      check_references(c);
    }
  }
  std::optional<double> tolerance(const xmlNode* root) const {
    const xmlNode* vessel = element(root, "Vessel");
    const xmlNode* t = vessel ? element(vessel, "DistanceTolerance") : nullptr;
    return t ? std::optional<double>(length(t)) : std::nullopt;
  }

  // ---- curves
  void curve(const xmlNode* c, std::vector<Piece>& out) const {
    const std::string_view name = local_name(c);
    if (name == "Line3D") {
      out.push_back(Piece{{point_in(c, "StartPoint"), point_in(c, "EndPoint")}, true});
    } else if (name == "CircumArc3D") {
      const std::optional<Piece> arc = circular_arc(point_in(c, "StartPoint"), point_in(c, "IntermediatePoint"), point_in(c, "EndPoint"));
      out.push_back(arc ? *arc : Piece{{point_in(c, "StartPoint"), point_in(c, "EndPoint")}, true});
    } else if (name == "CircumCircle3D") {
      const std::vector<const xmlNode*> p = elements(required(c, "Positions"), "Point3D");
      if (p.size() != 3) throw Failure{DiagId::E0826, c, fmt::format("<CircumCircle3D> gives {} positions, not 3", p.size())};
      const std::optional<Piece> circle = circle_through(point(p[0]), point(p[1]), point(p[2]));
      if (!circle) throw Failure{DiagId::E0826, c, "<CircumCircle3D>'s three positions are in a line"};
      out.push_back(*circle);
    } else if (name == "Circle3D") {
      const Point center = point_in(c, "Center"), normal = direction_in(c, "Normal");
      const Point u = normal.unitOrthogonal();
      const double r = length_in(c, "Diameter") / 2;
      out.push_back(ellipse(center, u, normal.cross(u), r, r));
    } else if (name == "Ellipse3D") {
      out.push_back(ellipse(point_in(c, "Center"), direction_in(c, "MajorAxis"), direction_in(c, "MinorAxis"),
                            length_in(c, "MajorDiameter") / 2, length_in(c, "MinorDiameter") / 2));
    } else if (name == "PolyLine3D") {
      std::vector<Point> points;
      for (const xmlNode* p : elements(c, "Point3D")) points.push_back(point(p));
      if (attribute(c, "isClosed") == "true" && !points.empty()) points.push_back(points.front());
      for (size_t i = 1; i < points.size(); ++i) out.push_back(Piece{{points[i - 1], points[i]}, true});
    } else if (name == "NURBS3D") {
      Nurbs n;
      const xmlNode* props = required(c, "NURBSproperties");
      const std::vector<double> degree = numbers_in(props, attribute(props, "degree").value_or(""), "its degree");
      n.degree = degree.size() == 1 ? static_cast<int>(degree[0]) : 0;
      const xmlNode* knots = required(c, "KnotVector");
      n.knots = numbers_in(knots, attribute(knots, "value").value_or(""), "its knots");
      const bool rational = attribute(props, "isRational") == "true";
      for (const xmlNode* p : elements(required(c, "ControlPtList"), "ControlPoint")) {
        n.points.push_back(point(p));
        if (rational) {
          const std::vector<double> w = numbers_in(p, attribute(p, "weight").value_or("1"), "its weight");
          n.weights.push_back(w.size() == 1 ? w[0] : 0);
        }
      }
      if (const std::string problem = nurbs_problem(n); !problem.empty()) {
        throw Failure{DiagId::E0826, c, fmt::format("<NURBS3D> is not a curve: {}", problem)};
      }
      for (Piece& p : nurbs_pieces(n)) out.push_back(std::move(p));
    } else if (name == "CompositeCurve3D") {
      for (const xmlNode* part : elements(c)) {
        if (!is_annotation(part)) curve(part, out);
      }
    } else {
      throw Failure{DiagId::E0826, c, fmt::format("<{}> is not a curve weldc reads", name)};
    }
  }
  static bool is_annotation(const xmlNode* n) {
    const std::string_view name = local_name(n);
    return name == "CurveLength" || name == "Description" || name == "CustomProperties";
  }
  std::vector<Piece> curves_in(const xmlNode* container) const {
    std::vector<Piece> pieces;
    for (const xmlNode* c : elements(container)) {
      if (!is_annotation(c)) curve(c, pieces);
    }
    return pieces;
  }
  // The pieces of `container` as closed loops, each piece end to end with the next: some
  // exporters write a contour's pieces in no order, some of them backwards, and some write a
  // plate's holes into its outer contour. Each next piece is one that begins (or, turned, ends)
  // where the last ended; a loop ends where it comes back to its start.
  //
  // A loop that cannot be closed is kept open (open_mm its gap): closed() refuses it where it
  // bounds a plate, holes() closes it by a straight line and says so.
  std::vector<Contour> loops(const xmlNode* container, std::vector<Piece> pieces, const std::string& whose) const {
    if (pieces.empty()) throw Failure{DiagId::E0823, container, fmt::format("the {} has no curve", whose)};
    const auto near = [&](const Point& a, const Point& b) { return (a - b).norm() <= tolerance_mm_; };
    const auto touches = [&](const Point& p) {
      return std::any_of(pieces.begin(), pieces.end(), [&](const Piece& q) { return near(p, q.points.front()) || near(p, q.points.back()); });
    };
    std::vector<Contour> out;
    while (!pieces.empty()) {
      Contour loop;
      loop.line = static_cast<int>(xmlGetLineNo(container));
      loop.pieces.push_back(std::move(pieces.front()));
      pieces.erase(pieces.begin());
      // The first piece may be the one written backwards: turned if only its start goes on.
      if (!touches(loop.pieces[0].points.back()) && touches(loop.pieces[0].points.front())) {
        std::reverse(loop.pieces[0].points.begin(), loop.pieces[0].points.end());
      }
      while (!near(loop.pieces.back().points.back(), loop.pieces.front().points.front())) {
        const Point end = loop.pieces.back().points.back();
        auto next = std::find_if(pieces.begin(), pieces.end(), [&](const Piece& p) { return near(end, p.points.front()); });
        if (next == pieces.end()) {
          next = std::find_if(pieces.begin(), pieces.end(), [&](const Piece& p) { return near(end, p.points.back()); });
          if (next != pieces.end()) std::reverse(next->points.begin(), next->points.end());
        }
        if (next == pieces.end()) {
          loop.open_mm = (end - loop.pieces.front().points.front()).norm();
          break;
        }
        loop.pieces.push_back(std::move(*next));
        pieces.erase(next);
      }
      out.push_back(std::move(loop));
    }
    return out;
  }

  // A plate's boundary: closed, or refused.
  void must_be_closed(const xmlNode* at, const Contour& c, const std::string& whose) const {
    if (c.open_mm > 0) throw Failure{DiagId::E0823, at, fmt::format("the {} is not closed: its ends are {:.1f} mm apart", whose, c.open_mm)};
  }
  // Holes: one left open by its exporter (a slot's arcs missing) closed by a straight line.
  std::vector<Contour> holes(const xmlNode* at, std::vector<Contour> loops, const std::string& whose) {
    for (Contour& h : loops) {
      if (h.open_mm == 0) continue;
      diags_.warning(DiagId::W0821, span_of(at), fmt::format("a hole of {} is not closed: its ends are {:.1f} mm apart", whose, h.open_mm))
          .notes.push_back("it is closed by a straight line between its ends: seams across the gap are interrupted as by such a hole");
      h.pieces.push_back(Piece{{h.pieces.back().points.back(), h.pieces.front().points.front()}, true});
      h.open_mm = 0;
    }
    return loops;
  }

  // ---- holes from the catalogue: a shape in the hole's plane, x along its primary axis.
  std::vector<Piece> hole_shape(const xmlNode* hole2d, const Point& origin, const Point& x, const Point& y) const {
    const auto place = [&](double u, double v) -> Point { return origin + u * x + v * y; };
    const xmlNode* shape = nullptr;
    for (const xmlNode* c : elements(hole2d)) {
      if (!is_annotation(c)) shape = c;
    }
    if (shape == nullptr) throw Failure{DiagId::E0826, hole2d, "<Hole2D> has no shape"};
    const std::string_view name = local_name(shape);
    Piece outline;
    outline.straight = false;
    if (name == "Contour") {
      std::vector<Piece> pieces = curves_in(shape);
      for (Piece& p : pieces) {
        for (Point& q : p.points) q = origin + q.x() * x + q.y() * y + q.z() * x.cross(y);
      }
      return pieces;
    }
    if (name == "ParametricCircle") {
      const double r = length_in(shape, "Diameter") / 2;
      return {ellipse(origin, x, y, r, r)};
    }
    const double w = length_in(shape, "Width") / 2, h = length_in(shape, "Height") / 2;
    if (name == "RectangularHole") {
      const double r = element(shape, "FilletRadius") ? std::min({length_in(shape, "FilletRadius"), w, h}) : 0;
      // Corner by corner, counter-clockwise from (+w, -h + r).
      const double cx[] = {w - r, -w + r, -w + r, w - r}, cy[] = {h - r, h - r, -h + r, -h + r};
      for (int k = 0; k < 4; ++k) {
        const int steps = r > 0 ? 8 : 0;
        for (int s = 0; s <= steps; ++s) {
          const double t = kPi / 2 * (k + static_cast<double>(s) / std::max(steps, 1));
          outline.points.push_back(place(cx[k] + r * std::cos(t), cy[k] + r * std::sin(t)));
        }
      }
    } else if (name == "SuperElliptical") {
      const std::vector<double> e = numbers_in(shape, attribute(shape, "exponent").value_or("2"), "its exponent");
      const double n = e.size() == 1 && e[0] > 0 ? e[0] : 2;
      for (int s = 0; s < 256; ++s) {
        const double t = 2 * kPi * s / 256, c = std::cos(t), si = std::sin(t);
        outline.points.push_back(place(w * std::copysign(std::pow(std::abs(c), 2 / n), c), h * std::copysign(std::pow(std::abs(si), 2 / n), si)));
      }
    } else if (name == "SymmetricalHole") {
      // A slot: straight sides, a half circle at each end of its longer axis.
      const double r = std::min(w, h), along = std::max(w, h) - r;
      const bool wide = w >= h;
      for (int end = 0; end < 2; ++end) {
        for (int s = 0; s <= 16; ++s) {
          const double t = (wide ? -kPi / 2 : 0) + kPi * end + kPi * s / 16;
          const double c = (end == 0 ? along : -along);
          outline.points.push_back(wide ? place(c + r * std::cos(t), r * std::sin(t)) : place(r * std::cos(t), c + r * std::sin(t)));
        }
      }
    } else {
      throw Failure{DiagId::E0826, shape, fmt::format("<{}> is not a hole shape weldc reads", name)};
    }
    outline.points.push_back(outline.points.front());
    return {outline};
  }
  std::vector<Contour> hole(const xmlNode* contour) const {
    const xmlNode* hole2d = referenced(required(contour, "HoleRef"));
    const xmlNode* placed = required(contour, "Transformation");
    const Point origin = point_in(placed, "Origin"), x = direction_in(placed, "PrimaryAxis"), y = direction_in(placed, "SecondaryAxis");
    return loops(contour, hole_shape(hole2d, origin, x, (y - y.dot(x) * x).normalized()),
                 fmt::format("hole '{}'", attribute(contour, "name").value_or(attribute(contour, "id").value_or(""))));
  }

  // ---- parts
  void read_parts(const xmlNode* n) {
    for (const xmlNode* c : elements(n)) {
      const std::string_view name = local_name(c);
      if ((name == "Plate" || name == "Bracket") && attribute(c, "id")) guarded([&] { plate(c); });
      else if (name == "Stiffener" && attribute(c, "id")) guarded([&] { stiffener(c); });
      else if (name == "Seam" && attribute(c, "id")) guarded([&] { seam(c); });
      else if (name == "XRefPlanes" || name == "YRefPlanes" || name == "ZRefPlanes") guarded([&] { ref_planes(c); });
      else read_parts(c);
    }
  }
  std::string panel_of(const xmlNode* n) const {
    const xmlNode* panel = ancestor(n, "Panel");
    return panel ? attribute(panel, "name").value_or(attribute(panel, "id").value_or("")) : "";
  }
  // What every part says of itself: its id, name, panel and line.
  template <class Part>
  void identify(Part& part, const xmlNode* n) const {
    part.id = *attribute(n, "id");
    part.name = attribute(n, "name").value_or("");
    part.panel = panel_of(n);
    part.line = static_cast<int>(xmlGetLineNo(n));
  }
  void plate(const xmlNode* n) {
    Plate p;
    identify(p, n);
    p.bracket = local_name(n) == "Bracket";
    const std::string whose = fmt::format("{} '{}'", p.bracket ? "bracket" : "plate", p.label());
    p.thickness_mm = length_in(required(n, "PlateMaterial"), "Thickness");
    const xmlNode* outer = required(n, "OuterContour");
    // Its outer contour the loop of the largest area (an exporter may write its holes there too).
    std::vector<Contour> outline = loops(outer, curves_in(outer), "outer contour of " + whose);
    const auto widest = std::max_element(outline.begin(), outline.end(), [](const Contour& a, const Contour& b) { return area_of(a) < area_of(b); });
    must_be_closed(outer, *widest, "outer contour of " + whose);
    p.outer = std::move(*widest);
    outline.erase(widest);
    const auto add_holes = [&](const xmlNode* at, std::vector<Contour> more) {
      for (Contour& h : holes(at, std::move(more), whose)) p.holes.push_back(std::move(h));
    };
    add_holes(outer, std::move(outline));
    for (const xmlNode* inner : elements(n, "InnerContour")) add_holes(inner, loops(inner, curves_in(inner), "inner contour of " + whose));
    for (const char* cuts : {"CutBy", "PlateCutBy"}) {
      for (const xmlNode* by : elements(n, cuts)) {
        for (const xmlNode* h : elements(by, "Hole2DContour")) add_holes(h, hole(h));
      }
    }
    // Holes the panel cuts: each in the plates whose face it lies on (seams.cc keeps those).
    if (const xmlNode* panel = ancestor(n, "Panel")) {
      for (const xmlNode* by : elements(panel, "CutBy")) {
        for (const xmlNode* h : elements(by, "Hole2DContour")) add_holes(h, hole(h));
      }
    }
    // Its plane: Newell's normal of the outer contour, through the contour's mean point.
    std::vector<Point> points;
    for (const Piece& piece : p.outer.pieces) points.insert(points.end(), piece.points.begin(), std::prev(piece.points.end()));
    Point normal = Point::Zero(), mean = Point::Zero();
    for (size_t i = 0; i < points.size(); ++i) {
      normal += points[i].cross(points[(i + 1) % points.size()]);
      mean += points[i];
    }
    mean /= static_cast<double>(points.size());
    if (normal.norm() < 1e-9) throw Failure{DiagId::E0823, outer, fmt::format("the outer contour of {} encloses no area", whose)};
    p.normal = normal.normalized();
    p.origin = mean;
    double off = 0;
    for (const Point& q : points) off = std::max(off, std::abs((q - mean).dot(p.normal)));
    if (off > std::max(1.0, tolerance_mm_)) {
      diags_.warning(DiagId::W0820, span_of(n), fmt::format("{} is not flat: its outer contour leaves its best plane by {:.1f} mm", whose, off))
          .notes.push_back("its seams are not looked for: weldc finds seams on planar plates");
      model_.non_planar.push_back({p.id, p.name, off, p.line});
      return;
    }
    model_.plates.push_back(std::move(p));
  }
  void stiffener(const xmlNode* n) {
    Stiffener s;
    identify(s, n);
    s.trace = curves_in(required(n, "TraceLine"));
    if (s.trace.empty()) throw Failure{DiagId::E0826, n, fmt::format("stiffener '{}' has no trace line", s.label())};
    if (const xmlNode* inclination = element(n, "Inclination")) {
      s.web_direction = direction_in(inclination, "WebDirection");
      if (element(inclination, "FlangeDirection")) s.flange_direction = direction_in(inclination, "FlangeDirection");
    }
    if (const xmlNode* ref = element(n, "SectionRef")) {
      const xmlNode* section = referenced(ref);
      for (const xmlNode* shape : elements(section)) {
        if (is_annotation(shape)) continue;
        if (const xmlNode* t = element(shape, "WebThickness")) s.web_thickness_mm = length(t);
        else if (const xmlNode* w = element(shape, "Width"); w && local_name(shape) == "FlatBar") s.web_thickness_mm = length(w);
        if (const xmlNode* h = element(shape, "Height")) s.height_mm = length(h);
      }
    }
    model_.stiffeners.push_back(std::move(s));
  }
  void ref_planes(const xmlNode* n) {
    std::vector<RefPlane>& planes = local_name(n)[0] == 'X' ? model_.x_planes : local_name(n)[0] == 'Y' ? model_.y_planes : model_.z_planes;
    for (const xmlNode* c : elements(n, "RefPlane")) {
      RefPlane plane;
      plane.id = attribute(c, "id").value_or("");
      plane.name = attribute(c, "name").value_or("");
      plane.position_mm = length(required(c, "ReferenceLocation"));
      planes.push_back(std::move(plane));
    }
  }
  void seam(const xmlNode* n) {
    DeclaredSeam s;
    identify(s, n);
    s.trace = curves_in(required(n, "TraceLine"));
    model_.seams.push_back(std::move(s));
  }

  const SourceManager& sources_;
  const int source_;
  Diagnostics& diags_;
  xmlDoc* doc_ = nullptr;
  Model model_;
  double tolerance_mm_ = 1.0;
  std::unordered_map<std::string, const xmlNode*> ids_, guids_;  // elements with an id, by it and by their GUID
  std::map<std::string, std::optional<double>> lengths_;  // unit id: mm per unit, none if not a length
};

}  // namespace

std::optional<Model> read_ocx(const SourceManager& sources, int source, Diagnostics& diags) {
  return Reader(sources, source, diags).run();
}

}  // namespace weldc::ocx
