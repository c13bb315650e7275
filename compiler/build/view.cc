#include "compiler/build/view.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace weldc {

extern const char kViewPage[];  // view/page.html, built in (view_page.cc.in)

namespace {

using Json = nlohmann::ordered_json;

// Rounded for the page: what a picture needs, not what a controller needs.
double rounded(double v, double unit) { return std::round(v / unit) * unit; }
Json mm(const Vec3& p) { return {rounded(p.x(), 0.1), rounded(p.y(), 0.1), rounded(p.z(), 0.1)}; }

// A frame as 12 numbers: its rotation row by row, then its origin.
Json frame_json(const Frame& f) {
  Json out = Json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.push_back(rounded(f.R(r, c), 1e-9));
  }
  for (int r = 0; r < 3; ++r) out.push_back(rounded(f.p[r], 1e-6));
  return out;
}

Json capsules_json(const std::vector<Capsule>& capsules) {
  Json out = Json::array();
  for (const Capsule& c : capsules) out.push_back({{"a", mm(c.a)}, {"b", mm(c.b)}, {"r", rounded(c.radius, 0.1)}});
  return out;
}

Json box_json(const Box& box) { return {{"pose", frame_json(box.pose)}, {"size", mm(box.size)}}; }

// Bytes as base64 (RFC 4648, padded): how a mesh file travels inside the page, which opens
// from the file system, where a script may not read other files.
std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = static_cast<uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

Json meshes_json(const std::vector<DrawnMesh>* meshes) {
  Json out = Json::array();
  if (meshes == nullptr) return out;
  for (const DrawnMesh& m : *meshes) {
    out.push_back({{"link", m.link}, {"pose", frame_json(m.pose)}, {"scale", {m.scale.x(), m.scale.y(), m.scale.z()}},
                   {"stl", base64(m.stl)}});
  }
  return out;
}

// The robot as the page's forward kinematics needs it, exactly as runtime/kinematics does it:
// W_T_E = base * A_1(q_1) ... A_6(q_6) * tool, A_i = Rotz(q_i + dtheta_i) * constant_i.
Json robot_json(const Kinematics& kinematics, const std::vector<DrawnMesh>* meshes) {
  const RobotModel& robot = kinematics.robot();
  Json links = Json::array();
  for (int i = 0; i < kAxes; ++i) {
    links.push_back({{"dtheta", robot.links[i].dtheta},
                     {"constant", frame_json(kinematics.link_constant(i))},
                     {"capsules", capsules_json(robot.volume.links[i])}});
  }
  Json cart = Json::array();
  for (const Box& b : robot.volume.cart) cart.push_back(box_json(b));
  return {{"base", frame_json(kinematics.base())}, {"tool", frame_json(kinematics.tool())}, {"links", links},
          {"torch", capsules_json(robot.volume.torch)}, {"tip_zone_mm", robot.volume.tip_zone_mm}, {"cart", cart},
          {"meshes", meshes_json(meshes)}};
}

const char* kind_of(const job::Instruction& in) {
  if (std::holds_alternative<job::Touch>(in.op)) return "touch";
  return in.arc ? "weld" : "move";
}

// At most this many samples of a job go to the page (each segment's ends always): enough for
// a smooth animation, few enough that a block of a hundred sections loads at once.
constexpr size_t kMostSamples = 600;

Json path_json(const job::Program& program, const PathRecord& path, Json* touches) {
  const std::vector<PathSample>& trace = path.trace;
  std::vector<bool> keep(trace.size(), false);
  const size_t stride = std::max<size_t>(1, (trace.size() + kMostSamples - 1) / kMostSamples);
  for (size_t i = 0; i < trace.size(); i += stride) keep[i] = true;
  for (const TraceSegment& s : path.segments) {
    keep[s.first] = true;
    keep[s.end - 1] = true;
  }
  std::vector<size_t> index(trace.size() + 1, 0);  // kept samples before i
  Json t = Json::array(), q = Json::array(), p = Json::array();
  for (size_t i = 0; i < trace.size(); ++i) {
    index[i + 1] = index[i] + (keep[i] ? 1 : 0);
    if (!keep[i]) continue;
    t.push_back(rounded(trace[i].time_s, 0.001));
    for (int j = 0; j < kAxes; ++j) q.push_back(rounded(trace[i].joints[j], 1e-6));
    for (const double v : mm(trace[i].tip.p)) p.push_back(v);
  }
  Json segments = Json::array();
  for (const TraceSegment& s : path.segments) {
    const job::Instruction& in = program.body[s.instruction];
    Json seg{{"from", index[s.first]}, {"to", index[s.end]}, {"kind", kind_of(in)},
             {"label", fmt::format("{} (line {})", job::describe(program, in), in.line)}};
    if (in.arc) seg["condition"] = *in.arc;
    segments.push_back(std::move(seg));
    if (const job::Touch* touch = std::get_if<job::Touch>(&in.op)) {
      const Vec3& start = trace[s.first > 0 ? s.first - 1 : s.first].tip.p;
      const bool refused_here = !path.refusal.empty() && &s == &path.segments.back();
      touches->push_back({{"from", mm(start)}, {"direction", mm(touch->direction())}, {"within_mm", touch->within_mm},
                          {"contact", refused_here ? Json(nullptr) : mm(trace[s.end - 1].tip.p)}});
    }
  }
  return {{"t", t}, {"q", q}, {"p", p}, {"segments", segments}};
}

Json section_json(const ViewSection& s) {
  Json out{{"id", s.id}, {"type", s.type}, {"robot", s.robot}};
  out["program"] = s.program != nullptr ? Json(s.program->name) : Json(nullptr);
  if (s.program != nullptr) {
    Json conditions = Json::array();
    for (const job::Condition& c : s.program->conditions) conditions.push_back(c.name);
    out["conditions"] = conditions;
  }
  out["refusal"] = s.refusal.empty() ? Json(nullptr) : Json(s.refusal);
  if (s.simulation != nullptr) {
    const job::Simulation& sim = *s.simulation;
    out["simulated_cycle_s"] = rounded(sim.cycle_s, 0.1);
    out["arc_s"] = rounded(sim.arc_time_s, 0.1);
    out["least_singular_value"] = rounded(sim.least_singular_value, 1e-4);
    if (sim.nearest.measured()) {
      out["nearest"] = {{"mm", rounded(sim.nearest.mm, 0.1)}, {"between", {sim.nearest.part, sim.nearest.other}},
                        {"at", sim.nearest_at}, {"tip", mm(sim.nearest_tip)}};
    }
    out["placement"] = sim.placement.empty() ? Json(nullptr) : Json(sim.placement);
  }
  Json plates = Json::array(), hpoints = Json::array(), points = Json::array(), touches = Json::array();
  if (s.scene != nullptr) {
    for (const Obstacle& o : s.scene->plates) {
      Json plate = box_json(o.box);
      plate["name"] = o.name;
      plates.push_back(std::move(plate));
    }
    for (const auto& [name, at] : s.scene->hpoints) hpoints.push_back({{"name", name}, {"at", mm(at)}});
    for (const auto& [name, at] : s.scene->points) points.push_back({{"name", name}, {"at", mm(at)}});
    if (s.program != nullptr && !s.scene->path.trace.empty()) out["path"] = path_json(*s.program, s.scene->path, &touches);
    if (s.scene->path.refused_at) out["refused_at"] = mm(*s.scene->path.refused_at);
  }
  out["plates"] = plates;
  out["hpoints"] = hpoints;
  out["points"] = points;
  out["touches"] = touches;
  return out;
}

// What may stand inside an inline <script>: no '<' at all, so that nothing in it ends the
// script (`</script>`) or opens the HTML parser's escaped states (`<!--`, which kept the page
// from ever loading). In JSON a '<' is only ever inside a string, where \u003c is the same.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::optional<std::string> read_whole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string view_page(const std::string& block, const std::vector<ViewSection>& sections, const std::string& plan_svg) {
  Json robots = Json::object(), list = Json::array();
  for (const ViewSection& s : sections) {
    if (s.robot_system != nullptr && !robots.contains(s.robot)) robots[s.robot] = robot_json(*s.robot_system, s.meshes);
    list.push_back(section_json(s));
  }
  Json data{{"block", block}, {"robots", robots}, {"sections", list}};
  if (!plan_svg.empty()) data["plan_svg"] = plan_svg;
  std::string page = kViewPage;
  const std::string slot = "/*WELDC_DATA*/null";
  page.replace(page.find(slot), slot.size(), script_safe(data.dump()));
  return page;
}

bool write_view(Disk& disk, const std::filesystem::path& dir, const std::string& stem, const std::string& page,
                std::string* error) {
  const std::filesystem::path three_dir = WELDC_THREE_JS_DIR;
  const std::pair<const char*, const char*> scripts[] = {
      {"three.min.js", "three.min.js"},
      {"examples/js/controls/OrbitControls.js", "OrbitControls.js"},
      {"examples/js/renderers/CSS2DRenderer.js", "CSS2DRenderer.js"},
      {"examples/js/loaders/STLLoader.js", "STLLoader.js"},
  };
  // `dir` is the user's, reached however they reached it; the folder of three.js inside it is
  // weldc's own, never a link planted there to write elsewhere.
  if (!disk.make_dirs(dir, error) || !disk.make_own_folder(dir / "three", error)) return false;
  for (const auto& [from, to] : scripts) {
    const std::optional<std::string> text = read_whole(three_dir / from);
    if (!text) {
      *error = fmt::format("cannot read '{}' (three.js, from Debian's libjs-three)", (three_dir / from).string());
      return false;
    }
    if (!write_file_atomically(disk, dir / "three" / to, *text, error)) return false;
  }
  return write_file_atomically(disk, dir / (stem + ".html"), page, error);
}

}  // namespace weldc
