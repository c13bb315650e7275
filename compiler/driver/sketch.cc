// weldc sketch: a standard program on its standard member as an SVG, a plan and an elevation:
// the section's plates, the rules' H-points, and the torch tip's path as the path simulator
// runs the program on the robot it was taught on (welds, moves and touches apart). What the
// docs of each section type show, generated from the language rather than drawn by hand.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/driver/commands.h"
#include "compiler/build/disk.h"
#include "compiler/front/workspace.h"
#include "compiler/front/xml_text.h"
#include "compiler/lower/lower.h"
#include "compiler/lower/section_job.h"
#include "compiler/sema/robots.h"
#include "compiler/sema/scope.h"

namespace weldc {
namespace {

// The convex hull of points in the plane, counter-clockwise from the lowest-leftmost
// (Andrew's monotone chain); points on an edge are left out.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // the lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 1e-9) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // the upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 1e-9) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

// One view: [W] projected on two of its axes, fitted into a panel of the page.
class Panel {
 public:
  Panel(int u, int v, Vec3 lo, Vec3 hi, double left, double top, double width, double height)
      : u_(u), v_(v), lo_(lo), left_(left), top_(top), height_(height) {
    scale_ = std::min(width / (hi[u] - lo[u]), height / (hi[v] - lo[v]));
    width_ = (hi[u] - lo[u]) * scale_;
    height_ = (hi[v] - lo[v]) * scale_;
  }
  double x(const Vec3& p) const { return left_ + (p[u_] - lo_[u_]) * scale_; }
  double y(const Vec3& p) const { return top_ + height_ - (p[v_] - lo_[v_]) * scale_; }
  std::string point(const Vec3& p) const { return fmt::format("{:.1f},{:.1f}", x(p), y(p)); }
  std::string frame(const std::string& id) const {
    return fmt::format("<clipPath id=\"{}\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/></clipPath>\n"
                       "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#999\"/>\n",
                       id, left_, top_, width_, height_, left_, top_, width_, height_);
  }
  // A plate's outline in this view: its box's eight corners projected, and their convex hull
  // (a rectangle for a plate along [W]'s axes).
  std::string plate(const Box& box, const std::string& clip) const {
    std::vector<Eigen::Vector2d> corners;
    for (int k = 0; k < 8; ++k) {
      const Vec3 local(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
      const Vec3 c = box.pose * Vec3(local.cwiseProduct(box.size));
      corners.emplace_back(x(c), y(c));
    }
    std::string points;
    for (const Eigen::Vector2d& c : convex_hull(corners)) points += fmt::format("{}{:.1f},{:.1f}", points.empty() ? "" : " ", c.x(), c.y());
    return fmt::format("<polygon clip-path=\"url(#{})\" points=\"{}\" fill=\"#bbb\" fill-opacity=\"0.45\" stroke=\"#666\"/>\n",
                       clip, points);
  }
  double left() const { return left_; }
  double top() const { return top_; }

 private:
  int u_, v_;
  Vec3 lo_;
  double left_, top_, height_, scale_ = 1, width_ = 0;
};


const char* colour_of(const job::Instruction& in) {
  if (std::holds_alternative<job::Touch>(in.op)) return "#2a2";
  return in.arc ? "#d22" : "#36c";
}

std::string svg_of(const ast::Program& p, const std::vector<Obstacle>& plates, const Scope& hpoints,
                   const job::Program& program, const PathRecord& path) {
  const std::vector<PathSample>& trace = path.trace;
  const std::string refusal = xml_escaped(path.refusal);
  // The region of interest: the H-points and the path, with a margin.
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  auto include = [&](const Vec3& q) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  for (const auto& [name, v] : hpoints) include(Vec3(v.x[0], v.x[1], v.x[2]));
  for (const PathSample& s : trace) include(s.tip.p);
  lo -= Vec3::Constant(80);
  hi += Vec3::Constant(80);
  const Panel plan(0, 1, lo, hi, 20, 50, 420, 360), elevation(0, 2, lo, hi, 470, 50, 420, 360);
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"910\" height=\"470\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"910\" height=\"470\" fill=\"white\"/>\n"
      "<text x=\"20\" y=\"22\" font-size=\"15\">{} on {} ({}), taught on {}</text>\n"
      "<text x=\"20\" y=\"42\">plan, looking down (x right, y up)</text>\n"
      "<text x=\"470\" y=\"42\">elevation, looking along +y (x right, z up)</text>\n",
      p.name.text, p.section.text, "its standard member", p.taught_on ? p.taught_on->text : "?");
  for (const auto& [panel, id] : {std::pair{&plan, "plan"}, std::pair{&elevation, "elevation"}}) {
    svg += panel->frame(id);
    for (const Obstacle& plate : plates) svg += panel->plate(plate.box, id);
    for (const TraceSegment& seg : path.segments) {
      std::string points;
      const size_t first = seg.first > 0 ? seg.first - 1 : seg.first;  // joined to the move before
      const size_t stride = std::max<size_t>(1, (seg.end - first) / 200);
      for (size_t i = first; i < seg.end; i += stride) points += panel->point(trace[i].tip.p) + " ";
      points += panel->point(trace[seg.end - 1].tip.p);
      svg += fmt::format("<polyline clip-path=\"url(#{})\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"/>\n",
                         id, points, colour_of(program.body[seg.instruction]),
                         program.body[seg.instruction].arc ? 2.5 : 1.2);
    }
    for (const auto& [name, v] : hpoints) {
      const Vec3 h(v.x[0], v.x[1], v.x[2]);
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\"/><text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
                         panel->x(h), panel->y(h), panel->x(h) + 5, panel->y(h) - 5, name);
    }
    if (path.refused_at) {
      const Vec3& at = *path.refused_at;
      svg += fmt::format("<path d=\"M{:.1f},{:.1f}l8,8m0,-8l-8,8\" stroke=\"#d00\" stroke-width=\"2\"/>\n", panel->x(at) - 4,
                         panel->y(at) - 4);
    }
  }
  svg += "<text x=\"20\" y=\"432\"><tspan fill=\"#d22\">weld (arc on)</tspan>   <tspan fill=\"#36c\">move</tspan>   "
         "<tspan fill=\"#2a2\">touch</tspan>   grey: plates   dots: H-points</text>\n";
  if (!refusal.empty()) svg += fmt::format("<text x=\"20\" y=\"452\" fill=\"#d00\">x: the simulation stops here: {}</text>\n", refusal);
  svg += "</svg>\n";
  return svg;
}

}  // namespace

int run_sketch(const std::vector<std::string>& files, const std::string& program_name, const std::string& output,
               const CommonOptions& options, std::ostream& out, std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options));
  const ast::Program* program = checked_program(ws, files, program_name);
  if (program == nullptr) return report(diags, ws.sources(), options, out, err);
  const ast::Program& p = *program;
  const Declared<ast::Section> section = ws.section(p.section.text);
  const Declared<ast::Rules> rules = ws.rules_for(p.section.text);
  if (!section || !rules || !p.proven_on || !p.taught_on) {
    diags.error(DiagId::E0706, p.name.span, fmt::format("program '{}' has no section type, rules or standard member here", p.name.text))
        .help = fmt::format("give the files with section '{}' and 'rules for {}' too", p.section.text, p.section.text);
    return report(diags, ws.sources(), options, out, err);
  }
  // The standard member as a section of its own, welded by the robot the program was taught on.
  const ast::BlockSection member{{"standard", p.name.span}, p.section, {}, *p.taught_on, p.name, std::nullopt, std::nullopt, {}, p.name.span};
  Scope plate_values;
  const auto hpoints = standard_member_points(diags, *section.decl, *rules.decl, *p.proven_on, &plate_values);
  const std::optional<RobotModel> model = robot_model(ws, p.taught_on->text, p.taught_on->span);
  const std::optional<job::Program> lowered = hpoints && model ? lower_program(ws, p) : std::nullopt;
  if (!lowered || diags.has_errors()) return report(diags, ws.sources(), options, out, err);

  const Kinematics robot(*model);
  SectionInputs in;
  in.block = "sketch";
  in.section = &member;
  in.values = &*p.proven_on;
  in.type = section.decl;
  in.rules = rules.decl;
  in.program = &*lowered;
  in.robot = &robot;
  in.controller.limits = model->limits;
  const std::optional<job::Job> job = compile_section(in, diags);
  if (!job) return report(diags, ws.sources(), options, out, err);

  const std::vector<Obstacle> plates = plates_of(plate_values);
  PathRecord path;
  SimulationOptions simulation;
  simulation.record = &path;
  Diagnostics refused;  // a refusal is drawn where it happens, not reported as this command's error
  simulate_job(*job, robot, plates, simulation, member.id.span, refused);
  const std::string svg = svg_of(p, plates, *hpoints, *lowered, path);
  if (output.empty()) {
    out << svg;
  } else {
    RealDisk disk;
    std::string error;
    if (!write_file_atomically(disk, output, svg, &error)) diags.error(DiagId::E0709, {}, error);
  }
  return report(diags, ws.sources(), options, out, err);
}

}  // namespace weldc
