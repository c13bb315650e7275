#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <fmt/format.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "compiler/front/format.h"
#include "compiler/front/parallel.h"
#include "compiler/urdf/mesh.h"
#include "compiler/urdf/urdf.h"

namespace weldc {
namespace {

constexpr double kMmPerM = 1000;
// Below this a length (mm) or a sine is zero: two axes parallel, a common normal of no length.
constexpr double kParallel = 1e-12;
constexpr double kZeroMm = 1e-9;
// A collision mesh becomes at most this many capsules (an arm's link: a tube, its motor, its
// joint housing, a flange).
constexpr int kCapsulesPerMesh = 4;

// urdfdom says why it refused a file through console_bridge: kept for the diagnostic.
class Captured : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

Frame frame_of(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Frame f;
  f.R = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  f.p = Vec3(pose.position.x, pose.position.y, pose.position.z) * kMmPerM;
  return f;
}

bool finite(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  return std::isfinite(pose.position.x) && std::isfinite(pose.position.y) && std::isfinite(pose.position.z) &&
         std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(w);
}

// The signed angle from `a` to `b` about `axis` (all three unit, a and b square to the axis).
double angle_about(const Vec3& axis, const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).dot(axis), a.dot(b)); }

// `v` made square to the unit `axis` and of unit length; `fallback` where `v` lies along it.
Vec3 square_to(const Vec3& axis, const Vec3& v, const Vec3& fallback) {
  Vec3 out = v - axis * axis.dot(v);
  if (out.norm() < 1e-9) out = fallback - axis * axis.dot(fallback);
  return out.normalized();
}

// A frame from its origin and its z and x axes.
Frame frame_with(const Vec3& origin, const Vec3& z, const Vec3& x) {
  Frame f;
  f.R.col(0) = x;
  f.R.col(1) = z.cross(x);
  f.R.col(2) = z;
  f.p = origin;
  return f;
}

// One joint of the chain at the URDF's zero: its axis, a line in the base link's frame.
struct AxisLine {
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
};

// The Hayati links whose frames' z axes are the joints' axes, each frame's x the common normal
// to the next axis: exact for any chain (beta 0; parallel axes take the normal through the
// frame before, d = 0). `tip` is the tip link's frame at zero; out: the links, R_T_0, 6_T_F.
struct HayatiChain {
  std::array<HayatiLink, kAxes> links;
  Frame mount, flange;
  // +1 where a link frame's z is the joint's URDF axis, -1 where it is turned against it
  // (its alpha kept within a quarter turn: consecutive parallel axes that point apart would
  // take alpha = 180 deg, outside the ideal arm the IK starts from); the controller counts
  // the joint as the URDF does, `controller = -qN`.
  std::array<int, kAxes> sign{1, 1, 1, 1, 1, 1};
};

HayatiChain hayati_from_axes(const std::array<AxisLine, kAxes>& axes, const Frame& tip) {
  HayatiChain out;
  // Frame 0 on joint 1's axis: the base link's own frame where its z is that axis.
  const Vec3 z0 = axes[0].direction;
  const Vec3 origin0 = axes[0].point - z0 * z0.dot(axes[0].point);  // the axis's point nearest the base's origin
  Frame frame = frame_with(origin0, z0, square_to(z0, Vec3::UnitX(), Vec3::UnitY()));
  if ((frame.R - Mat3::Identity()).cwiseAbs().maxCoeff() < kParallel && origin0.norm() < kZeroMm) frame = Frame{};
  out.mount = frame;
  for (int i = 0; i < kAxes; ++i) {
    const Vec3 z = frame.R.col(2), x = frame.R.col(0);
    Vec3 next_z, foot, next_x;
    double a = 0, d = 0;
    if (i + 1 < kAxes) {
      const AxisLine& next = axes[i + 1];
      next_z = next.direction;
      if (z.dot(next_z) < 0) {
        next_z = -next_z;
        out.sign[i + 1] = -1;
      }
      const Vec3 w = frame.p - next.point;
      const Vec3 n = z.cross(next_z);
      if (n.norm() > kParallel) {
        // The common normal: the points of the two lines nearest each other.
        const double b = z.dot(next_z), dz = z.dot(w), dn = next_z.dot(w), det = 1 - b * b;
        d = (b * dn - dz) / det;
        const double t = (dn - b * dz) / det;
        foot = next.point + t * next_z;
        const Vec3 normal = foot - (frame.p + d * z);
        a = normal.norm();
        next_x = a > kZeroMm ? Vec3(normal / a) : Vec3(n.normalized());
        if (a <= kZeroMm) a = 0;
      } else {
        // Parallel: the normal through this frame's origin (d = 0).
        foot = next.point + next_z * next_z.dot(frame.p - next.point);
        const Vec3 normal = foot - frame.p;
        a = normal.norm();
        next_x = a > kZeroMm ? Vec3(normal / a) : x;
        if (a <= kZeroMm) a = 0;
      }
    } else {
      // Frame 6 on joint 6's axis, its x the tip link's (or its y, where that is the axis).
      next_z = z;
      d = z.dot(tip.p - frame.p);
      foot = frame.p + d * z;
      next_x = square_to(z, tip.R.col(0), tip.R.col(1));
    }
    HayatiLink& link = out.links[i];
    link.dtheta = angle_about(z, x, next_x);
    link.a = a;
    link.d = d;
    link.alpha = angle_about(next_x, z, next_z);
    link.beta = 0;
    frame = frame_with(foot, next_z, next_x);
  }
  out.flange = frame.inverse() * tip;
  return out;
}

// Where `element name="value"` is written in the file: the span of the value, else none.
Span span_of(const SourceManager& sources, int source, std::string_view element, const std::string& value) {
  const std::string& text = sources.file(source).text();
  const std::string needle = "\"" + value + "\"";
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    const size_t open = text.rfind('<', at);
    if (open == std::string::npos || text.compare(open + 1, element.size(), element) != 0) continue;
    if (text.find('>', open) < at) continue;
    return {source, static_cast<uint32_t>(at + 1), static_cast<uint32_t>(at + 1 + value.size())};
  }
  return {source, 0, 0};
}

// A number as the language writes it, exactly: the shortest that reads back to the same double.
// What is left of rounding in the common normals (below 1e-9 mm or deg) is 0.
std::string exact(double v) {
  if (std::abs(v) < 1e-9) return "0";
  return fmt::format("{}", v);
}

std::string pose_text(const Frame& f) {
  const XyzZyx p = xyz_zyx_of(f);
  return fmt::format("pose({} mm, {} mm, {} mm, {} deg, {} deg, {} deg)", exact(p.x), exact(p.y), exact(p.z),
                     exact(to_deg(p.rz)), exact(to_deg(p.ry)), exact(to_deg(p.rx)));
}

// A solid's number, to a micrometre: what a clearance needs, without the last bits of the
// frames' arithmetic.
std::string micrometres(double v) { return exact(std::round(v * 1e3) / 1e3); }

std::string point_text(const Vec3& v) {
  return fmt::format("({}, {}, {}) mm", micrometres(v.x()), micrometres(v.y()), micrometres(v.z()));
}

// A drawn mesh's place: to the micrometre and the billionth of a degree, what a picture needs.
std::string drawn_pose_text(const Frame& f) {
  const XyzZyx p = xyz_zyx_of(f);
  const auto degrees = [](double rad) { return exact(std::round(to_deg(rad) * 1e9) / 1e9); };
  return fmt::format("pose({} mm, {} mm, {} mm, {} deg, {} deg, {} deg)", micrometres(p.x), micrometres(p.y),
                     micrometres(p.z), degrees(p.rz), degrees(p.ry), degrees(p.rx));
}

bool is_identity(const Frame& f) { return f.p.norm() < kZeroMm && (f.R - Mat3::Identity()).cwiseAbs().maxCoeff() < kParallel; }

// The language's name for `urdf_name`: letters, digits and '_', not starting with a digit.
std::string identifier(const std::string& urdf_name) {
  std::string out;
  for (const char c : urdf_name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "robot_" + out;
  return out;
}

// "Unable to parse ..." as weldc's messages begin: "unable to parse ...".
std::string lowercase_first(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

class Importer {
 public:
  Importer(const SourceManager& sources, int source, const UrdfImportOptions& options, Diagnostics& diags)
      : sources_(sources), source_(source), options_(options), diags_(diags) {}

  std::optional<std::string> run() {
    const std::string& text = sources_.file(source_).text();
    tinyxml2::XMLDocument xml;
    if (xml.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
      const int line = std::max(1, xml.ErrorLineNum());
      // "XML_ERROR_MISMATCHED_ELEMENT": "mismatched element".
      std::string why = xml.ErrorName();
      if (why.starts_with("XML_ERROR_")) why = why.substr(10);
      std::transform(why.begin(), why.end(), why.begin(), [](char c) { return c == '_' ? ' ' : static_cast<char>(std::tolower(c)); });
      diags_.error(DiagId::E0810, at_line(line), fmt::format("not XML: {}", why));
      return std::nullopt;
    }
    if (xml.RootElement() == nullptr || std::string(xml.RootElement()->Name()) != "robot") {
      diags_.error(DiagId::E0810, at_line(xml.RootElement() ? xml.RootElement()->GetLineNum() : 1),
                   "not URDF: its root element is not <robot>");
      return std::nullopt;
    }
    Captured captured;
    console_bridge::useOutputHandler(&captured);
    model_ = urdf::parseURDF(text);
    console_bridge::restorePreviousOutputHandler();
    if (!model_) {
      // urdfdom names the element it stopped at: "... for joint [joint_4]".
      Span at = at_line(1);
      for (const std::string& m : captured.messages) {
        for (const char* element : {"joint", "link"}) {
          const size_t named = m.find(fmt::format("{} [", element));
          const size_t end = named == std::string::npos ? named : m.find(']', named);
          if (end != std::string::npos) {
            const size_t from = named + std::string_view(element).size() + 2;
            at = span_of(sources_, source_, element, m.substr(from, end - from));
          }
        }
      }
      Diagnostic& d = diags_.error(DiagId::E0810, at,
                                   captured.messages.empty() ? std::string("urdfdom does not read it as URDF")
                                                             : "urdfdom does not read it: " + lowercase_first(captured.messages.front()));
      for (size_t i = 1; i < captured.messages.size(); ++i) d.notes.push_back(captured.messages[i]);
      return std::nullopt;
    }
    if (!chain()) return std::nullopt;
    return write();
  }

  // Where a mesh's `filename` is: a relative one beside the URDF.
  std::string mesh_path(const std::string& filename, std::vector<std::string>& tried) const {
    return find_mesh(filename, options_.package_paths, std::filesystem::path(sources_.file(source_).path()).parent_path(),
                     tried);
  }

 private:
  Span at_line(int line) const {
    const std::string& text = sources_.file(source_).text();
    size_t at = 0;
    for (int l = 1; l < line && at != std::string::npos; ++l) at = text.find('\n', at) + 1;
    if (at == std::string::npos || at > text.size()) at = 0;
    return {source_, static_cast<uint32_t>(at), static_cast<uint32_t>(at)};
  }
  Span joint_span(const std::string& name) const { return span_of(sources_, source_, "joint", name); }
  Span link_span(const std::string& name) const { return span_of(sources_, source_, "link", name); }

  // The links from the base to the tip and the joints between them.
  bool chain() {
    urdf::LinkConstSharedPtr base = options_.base.empty() ? model_->getRoot() : model_->getLink(options_.base);
    if (!base) {
      diags_.error(DiagId::E0811, at_line(1), fmt::format("--base: the URDF has no link '{}'", options_.base));
      return false;
    }
    std::vector<urdf::JointConstSharedPtr> path;  // from the base out
    if (!options_.tip.empty()) {
      urdf::LinkConstSharedPtr link = model_->getLink(options_.tip);
      if (!link) {
        diags_.error(DiagId::E0811, at_line(1), fmt::format("--tip: the URDF has no link '{}'", options_.tip));
        return false;
      }
      while (link && link->name != base->name) {
        if (!link->parent_joint) {
          diags_.error(DiagId::E0811, link_span(options_.tip),
                       fmt::format("link '{}' does not follow link '{}'", options_.tip, base->name));
          return false;
        }
        path.push_back(link->parent_joint);
        link = model_->getLink(link->parent_joint->parent_link_name);
      }
      std::reverse(path.begin(), path.end());
      tip_ = options_.tip;
    } else {
      urdf::LinkConstSharedPtr link = base;
      while (!link->child_joints.empty()) {
        if (link->child_joints.size() > 1) {
          std::string names;
          for (const auto& j : link->child_joints) names += fmt::format("{}'{}'", names.empty() ? "" : ", ", j->child_link_name);
          Diagnostic& d = diags_.error(DiagId::E0811, link_span(link->name),
                                       fmt::format("link '{}' branches: to {}", link->name, names));
          d.help = "give the chain's last link: --tip LINK";
          return false;
        }
        path.push_back(link->child_joints.front());
        link = model_->getLink(path.back()->child_link_name);
      }
      tip_ = link->name;
    }
    base_ = base->name;
    // Each joint's frame at zero in the base link's, fixed joints folded into the next.
    Frame at = Frame{};
    int revolute = 0;
    for (const urdf::JointConstSharedPtr& joint : path) {
      if (!finite(joint->parent_to_joint_origin_transform)) {
        diags_.error(DiagId::E0813, joint_span(joint->name), fmt::format("joint '{}' has an origin that is not a finite number", joint->name));
        return false;
      }
      at = at * frame_of(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) continue;
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
        const char* kind = joint->type == urdf::Joint::PRISMATIC ? "prismatic"
                           : joint->type == urdf::Joint::FLOATING ? "floating"
                           : joint->type == urdf::Joint::PLANAR   ? "planar"
                                                                  : "of no known type";
        diags_.error(DiagId::E0812, joint_span(joint->name), fmt::format("joint '{}' is {}: weldc's arms have six revolute joints", joint->name, kind));
        return false;
      }
      if (joint->mimic) {
        diags_.error(DiagId::E0812, joint_span(joint->name),
                     fmt::format("joint '{}' mimics joint '{}': weldc's arms have six joints that each turn on their own",
                                 joint->name, joint->mimic->joint_name));
        return false;
      }
      const Vec3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!axis.allFinite() || axis.norm() < 1e-12) {
        diags_.error(DiagId::E0813, joint_span(joint->name), fmt::format("joint '{}' has no axis: ({}, {}, {})", joint->name,
                                                                         axis.x(), axis.y(), axis.z()));
        return false;
      }
      if (revolute < kAxes) {
        axes_[revolute] = {at.p, (at.R * axis.normalized()).normalized()};
        joints_[revolute] = joint;
      }
      ++revolute;
    }
    if (revolute != kAxes) {
      Diagnostic& d = diags_.error(DiagId::E0811, link_span(tip_),
                                   fmt::format("the chain from '{}' to '{}' has {} revolute joint{}, not six", base_, tip_,
                                               revolute, revolute == 1 ? "" : "s"));
      d.help = "give the chain's ends: --base LINK --tip LINK";
      return false;
    }
    tip_frame_ = at;
    return true;
  }

  // The link frames of the moving links at zero, in the base link's: for their geometry.
  std::optional<std::string> write() {
    const HayatiChain hayati = hayati_from_axes(axes_, tip_frame_);
    const std::string name = options_.name.empty() ? identifier(model_->getName()) : options_.name;
    const std::string file = sources_.file(source_).path();
    std::string out = fmt::format(
        "// {}: written by weldc import-urdf from {} (links '{}' to '{}'), exactly: each joint's axis is\n"
        "// a link frame's z, the joints are the URDF's. Give the controller's conventions (docs/robots.md),\n"
        "// the home, the torch and where the base stands.\n\n",
        name, file, base_, tip_);
    out += fmt::format("robot {} \"{} (imported from URDF)\" {{\n", name, model_->getName());
    for (int i = 0; i < kAxes; ++i) {
      const HayatiLink& l = hayati.links[i];
      out += fmt::format("  link {} {{ dtheta = {} deg, a = {} mm, d = {} mm, alpha = {} deg, beta = 0 deg }}\n", i + 1,
                         exact(to_deg(l.dtheta)), exact(l.a), exact(l.d), exact(to_deg(l.alpha)));
    }
    out += "\n";
    for (int i = 0; i < kAxes; ++i) {
      const urdf::Joint& j = *joints_[i];
      const bool continuous = j.type == urdf::Joint::CONTINUOUS || !j.limits || j.limits->upper <= j.limits->lower;
      const double low = continuous ? -360 : to_deg(j.limits->lower), high = continuous ? 360 : to_deg(j.limits->upper);
      const bool speed_known = j.limits && j.limits->velocity > 0;
      out += fmt::format("  joint {}{} {{ {}range = {} deg .. {} deg, speed = {} deg/s }}  // '{}'\n", i + 1,
                         speed_known ? "" : " assumed", hayati.sign[i] < 0 ? fmt::format("controller = -q{}, ", i + 1) : "",
                         exact(low), exact(high), speed_known ? exact(to_deg(j.limits->velocity)) : "180", j.name);
    }
    out += "\n";
    if (!volumes(hayati, out)) return std::nullopt;
    if (!is_identity(hayati.mount)) out += "  mount = " + pose_text(hayati.mount) + "  // frame 0 on joint 1's axis\n";
    if (!is_identity(hayati.flange)) {
      out += fmt::format("  flange = {}  // link '{}' in frame 6\n", pose_text(hayati.flange), tip_);
    }
    out += "  base = pose(0 mm, 0 mm, 0 mm, 0 deg, 0 deg, 0 deg)\n";
    out += "  tool = pose(0 mm, 0 mm, 0 mm, 0 deg, 0 deg, 0 deg)\n";
    out += "}\n";
    return out;
  }

  // Each moving link's collision cylinders, spheres, boxes and STL meshes as capsules in its
  // Hayati frame, then the meshes weldc view draws the arm with; false after reporting a mesh
  // that does not read.
  bool volumes(const HayatiChain& hayati, std::string& out) {
    // Hayati frame i at zero, in the base link's: the mount, then each link at q = 0.
    std::array<Frame, kAxes> frames;
    Frame f = hayati.mount;
    for (int i = 0; i < kAxes; ++i) {
      const HayatiLink& l = hayati.links[i];
      f = f * Frame{rot_z(l.dtheta), Vec3::Zero()} * Frame{rot_x(l.alpha), Vec3(l.a, 0, l.d)};
      frames[i] = f;
    }
    // The URDF links that move with joint i: its child and those fixed to it.
    std::map<std::string, std::pair<int, Frame>> moving;  // link -> (joint index, its frame at zero)
    collect(model_->getLink(base_), -1, Frame{}, moving);
    std::vector<std::string> left_out;  // "'link_2' (link_2.dae: weldc reads STL meshes)"
    std::vector<std::string> tried;     // where the meshes not found were looked for
    Span left_out_at;
    int capsules = 0;
    // The moving links' collision solids in their Hayati frames, in the order they are written;
    // the meshes among them fitted first, each on a thread of its own (each is independent of
    // the others, and its capsules the same on any thread).
    struct Solid {
      std::string link;
      int joint;
      Frame in_link;
      const urdf::Geometry* geometry;
    };
    std::vector<Solid> solids;
    for (const auto& [link_name, where] : moving) {
      const auto& [joint, at] = where;
      if (joint < 0) continue;  // the base link's solids: the cart's, not the arm's
      for (const urdf::CollisionSharedPtr& c : model_->getLink(link_name)->collision_array) {
        if (!c || !c->geometry) continue;
        solids.push_back({link_name, joint, frames[joint].inverse() * at * frame_of(c->origin), c->geometry.get()});
      }
    }
    std::vector<const Solid*> meshes;
    for (const Solid& solid : solids) {
      if (solid.geometry->type == urdf::Geometry::MESH) meshes.push_back(&solid);
    }
    std::vector<MeshVolume> fitted(meshes.size());
    parallel_for(meshes.size(), threads_or_all(0), [&](size_t i) {
      fitted[i] = mesh_volume(static_cast<const urdf::Mesh&>(*meshes[i]->geometry), meshes[i]->in_link);
    });
    size_t next_mesh = 0;
    for (const Solid& solid : solids) {
      const std::string& link_name = solid.link;
      const int joint = solid.joint;
      const Frame& in_link = solid.in_link;
      const urdf::Geometry& g = *solid.geometry;
      Capsule capsule;
      std::string comment = fmt::format("'{}'", link_name);
      if (g.type == urdf::Geometry::CYLINDER) {
        const auto& cyl = static_cast<const urdf::Cylinder&>(g);
        capsule = {in_link * Vec3(0, 0, -cyl.length / 2 * kMmPerM), in_link * Vec3(0, 0, cyl.length / 2 * kMmPerM),
                   cyl.radius * kMmPerM};
      } else if (g.type == urdf::Geometry::SPHERE) {
        capsule = {in_link.p, in_link.p, static_cast<const urdf::Sphere&>(g).radius * kMmPerM};
      } else if (g.type == urdf::Geometry::BOX) {
        // Along its longest edge, wide enough for the other two.
        const auto& box = static_cast<const urdf::Box&>(g);
        Vec3 size(box.dim.x, box.dim.y, box.dim.z);
        size *= kMmPerM;
        int longest = 0;
        size.maxCoeff(&longest);
        Vec3 half = Vec3::Zero();
        half[longest] = size[longest] / 2;
        Vec3 rest = size / 2;
        rest[longest] = 0;
        capsule = {in_link * Vec3(-half), in_link * half, rest.norm()};
      } else {
        const MeshVolume& m = fitted[next_mesh++];
        if (m.kind == MeshVolume::kUnreadable) {
          const auto& mesh = static_cast<const urdf::Mesh&>(g);
          Diagnostic& d = diags_.error(DiagId::E0814, span_of(sources_, source_, "mesh", mesh.filename),
                                       fmt::format("the collision mesh '{}' does not read as STL",
                                                   std::filesystem::path(mesh.filename).filename().string()));
          d.notes.push_back(m.note);
          return false;
        }
        if (m.kind == MeshVolume::kLeftOut) {
          if (left_out.empty()) left_out_at = link_span(link_name);
          left_out.push_back(fmt::format("'{}' ({})", link_name, m.note));
          tried.insert(tried.end(), m.tried.begin(), m.tried.end());
          continue;
        }
        for (size_t k = 0; k + 1 < m.capsules.size(); ++k) {
          write_volume(out, joint, m.capsules[k], fmt::format("{}: {}", comment, k == 0 ? m.note : m.more));
          ++capsules;
        }
        capsule = m.capsules.back();
        comment += ": " + (m.capsules.size() == 1 ? m.note : m.more);
      }
      write_volume(out, joint, capsule, comment);
      ++capsules;
    }
    if (capsules > 0) out += "\n";
    if (!left_out.empty()) {
      std::string list;
      for (const std::string& m : left_out) list += fmt::format("{}{}", list.empty() ? "" : ", ", m);
      Diagnostic& d = diags_.warning(DiagId::W0810, left_out_at, fmt::format("the collision meshes of {} are left out", list));
      d.notes.push_back(capsules == 0 ? "with no link volumes, weldc compile checks only the torch and the cart (W0703)"
                                      : "those links have no volume: their clearance is not checked");
      if (!tried.empty()) {
        std::string where;
        for (const std::string& t : tried) where += fmt::format("{}{}", where.empty() ? "" : ", ", t);
        d.notes.push_back("looked for at " + where);
      }
      d.help = "give --package-path DIR (or $ROS_PACKAGE_PATH) for package:// meshes, or each link's capsules: "
               "volume link N { from = (x, y, z) mm, to = (x, y, z) mm, radius = R }";
    }
    drawn_meshes(frames, moving, out);
    return true;
  }

  // The meshes that draw each link (and the base link) in weldc view: its visual STL meshes
  // where they are found, else its collision ones; each in its link's Hayati frame (the base's
  // in [R]), millimetres per unit of the file as its scale. A link with neither is drawn by its
  // capsules.
  void drawn_meshes(const std::array<Frame, kAxes>& frames, const std::map<std::string, std::pair<int, Frame>>& moving,
                    std::string& out) {
    std::string lines;
    for (const auto& [link_name, where] : moving) {
      const auto& [joint, at] = where;
      const Frame link_frame = joint < 0 ? Frame{} : frames[joint];
      const urdf::LinkConstSharedPtr link = model_->getLink(link_name);
      auto found = [&](const urdf::GeometrySharedPtr& g) {
        if (!g || g->type != urdf::Geometry::MESH) return false;
        const auto& mesh = static_cast<const urdf::Mesh&>(*g);
        std::vector<std::string> tried;
        return mesh.filename.size() > 4 && std::equal(mesh.filename.end() - 4, mesh.filename.end(), ".stl",
                                                      [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; }) &&
               !mesh_path(mesh.filename, tried).empty();
      };
      std::vector<std::pair<urdf::GeometrySharedPtr, urdf::Pose>> chosen;
      for (const urdf::VisualSharedPtr& v : link->visual_array) {
        if (v && found(v->geometry)) chosen.emplace_back(v->geometry, v->origin);
      }
      if (chosen.empty()) {
        for (const urdf::CollisionSharedPtr& c : link->collision_array) {
          if (c && found(c->geometry)) chosen.emplace_back(c->geometry, c->origin);
        }
      }
      for (const auto& [geometry, origin] : chosen) {
        const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
        const Frame pose = link_frame.inverse() * at * frame_of(origin);
        lines += fmt::format("  mesh {} {{ file = {}, pose = {}, scale = ({}, {}, {}) }}  // '{}'\n",
                             joint < 0 ? std::string("base") : fmt::format("link {}", joint + 1), weldc::quoted(mesh.filename),
                             drawn_pose_text(pose), exact(mesh.scale.x * kMmPerM), exact(mesh.scale.y * kMmPerM),
                             exact(mesh.scale.z * kMmPerM), link_name);
      }
    }
    if (!lines.empty()) out += lines + "\n";
  }

  static void write_volume(std::string& out, int joint, const Capsule& c, const std::string& comment) {
    out += fmt::format("  volume link {} {{ from = {}, to = {}, radius = {} mm }}  // {}\n", joint + 1, point_text(c.a),
                       point_text(c.b), micrometres(c.radius), comment);
  }

  // A collision mesh as capsules holding every vertex, in its link's Hayati frame, `note` its
  // file and their volume against the mesh's convex hull (`more` for the others); or left out
  // (not STL, not found: the note says which); or unreadable (the note says where and why).
  // Any thread may run it: it reads the mesh's file and says nothing to the diagnostics.
  struct MeshVolume {
    enum Kind { kCapsules, kLeftOut, kUnreadable } kind = kCapsules;
    std::vector<Capsule> capsules;
    std::string note, more;
    std::vector<std::string> tried;  // where a mesh not found was looked for
  };
  MeshVolume mesh_volume(const urdf::Mesh& mesh, const Frame& in_link) {
    MeshVolume out;
    const std::string name = std::filesystem::path(mesh.filename).filename().string();
    std::string extension = std::filesystem::path(mesh.filename).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](char c) { return static_cast<char>(std::tolower(c)); });
    if (extension != ".stl") {
      out.kind = MeshVolume::kLeftOut;
      out.note = fmt::format("{}: weldc reads STL meshes", name);
      return out;
    }
    const std::string path = mesh_path(mesh.filename, out.tried);
    if (path.empty()) {
      out.kind = MeshVolume::kLeftOut;
      out.note = fmt::format("{}: not found", name);
      return out;
    }
    std::string why;
    const std::optional<StlMesh> stl = read_stl(path, &why);
    if (!stl) {
      out.kind = MeshVolume::kUnreadable;
      out.note = fmt::format("{}: {}", path, why);
      return out;
    }
    const Vec3 scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
    std::vector<Triangle> triangles = stl->triangles;
    for (Triangle& t : triangles) {
      for (Vec3& v : t) v = in_link * Vec3(v.cwiseProduct(scale) * kMmPerM);
    }
    out.capsules = bounding_capsules(triangles, kCapsulesPerMesh);
    double volume = 0;
    for (Capsule& c : out.capsules) {
      // Written to the micrometre: the radius rounded up and widened by the ends' rounding, so
      // that every vertex stays inside.
      c.radius = std::ceil(c.radius * 1e3) / 1e3 + 1e-3;
      volume += capsule_volume(c);
    }
    const std::string what = out.capsules.size() == 1 ? fmt::format("{}, {} triangles", name, triangles.size())
                                                      : fmt::format("{}, {} triangles, {} capsules", name, triangles.size(),
                                                                    out.capsules.size());
    if (const std::optional<double> hull = convex_hull_volume(distinct_vertices(triangles))) {
      out.note = fmt::format("{}: {:.2f} times its convex hull ({:.3g} of {:.3g} l)", what, volume / *hull, volume / 1e6,
                             *hull / 1e6);
    } else {
      out.note = fmt::format("{}, flat: {:.3g} l", what, volume / 1e6);
    }
    out.more = fmt::format("{}, the same mesh", name);
    return out;
  }

  void collect(const urdf::LinkConstSharedPtr& link, int joint, const Frame& at,
               std::map<std::string, std::pair<int, Frame>>& moving) {
    moving[link->name] = {joint, at};
    if (link->name == tip_) return;
    for (const urdf::JointSharedPtr& child : link->child_joints) {
      int next = joint;
      for (int i = 0; i < kAxes; ++i) {
        if (joints_[i] == child) next = i;
      }
      const bool on_chain = next != joint;
      if (!on_chain && child->type != urdf::Joint::FIXED) continue;  // a branch that moves on its own
      collect(model_->getLink(child->child_link_name), next, at * frame_of(child->parent_to_joint_origin_transform), moving);
    }
  }

  const SourceManager& sources_;
  int source_;
  const UrdfImportOptions& options_;
  Diagnostics& diags_;
  urdf::ModelInterfaceSharedPtr model_;
  std::string base_, tip_;
  std::array<AxisLine, kAxes> axes_;
  std::array<urdf::JointConstSharedPtr, kAxes> joints_;
  Frame tip_frame_;
};

}  // namespace

std::optional<std::string> import_urdf(const SourceManager& sources, int source, const UrdfImportOptions& options,
                                       Diagnostics& diags) {
  return Importer(sources, source, options, diags).run();
}

}  // namespace weldc
