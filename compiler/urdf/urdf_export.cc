#include <cmath>

#include <fmt/format.h>

#include "compiler/urdf/urdf.h"

namespace weldc {
namespace {

constexpr double kMPerMm = 1e-3;

// Every number exactly: the shortest text that reads back to the same double.
std::string exact(double v) { return v == 0 ? "0" : fmt::format("{}", v); }

// <origin xyz="..." rpy="..."/>: URDF's rpy is Rotz(yaw) * Roty(pitch) * Rotx(roll), the
// language's pose (rz, ry, rx).
std::string origin(const Frame& f) {
  const XyzZyx p = xyz_zyx_of(f);
  return fmt::format(R"(<origin xyz="{} {} {}" rpy="{} {} {}"/>)", exact(p.x * kMPerMm), exact(p.y * kMPerMm),
                     exact(p.z * kMPerMm), exact(p.rx), exact(p.ry), exact(p.rz));
}

// A capsule as URDF holds it: a cylinder along its segment and a sphere at each end.
std::string collision(const Capsule& c) {
  std::string out;
  const Vec3 along = c.b - c.a;
  const double length = along.norm();
  if (length > 0) {
    // The cylinder's z along the segment, from its midpoint.
    const Vec3 z = along / length;
    const Vec3 x = std::abs(z.x()) < 0.9 ? Vec3(Vec3::UnitX() - z * z.x()).normalized() : Vec3(Vec3::UnitY() - z * z.y()).normalized();
    Frame f;
    f.R.col(0) = x;
    f.R.col(1) = z.cross(x);
    f.R.col(2) = z;
    f.p = (c.a + c.b) / 2;
    out += fmt::format("    <collision>{}<geometry><cylinder radius=\"{}\" length=\"{}\"/></geometry></collision>\n",
                       origin(f), exact(c.radius * kMPerMm), exact(length * kMPerMm));
  }
  const std::vector<Vec3> ends = length > 0 ? std::vector<Vec3>{c.a, c.b} : std::vector<Vec3>{c.a};
  for (const Vec3& end : ends) {
    Frame f;
    f.p = end;
    out += fmt::format("    <collision>{}<geometry><sphere radius=\"{}\"/></geometry></collision>\n", origin(f),
                       exact(c.radius * kMPerMm));
  }
  return out;
}

std::string link(const std::string& name, const std::vector<Capsule>& capsules = {}, const std::vector<Box>& boxes = {}) {
  if (capsules.empty() && boxes.empty()) return fmt::format("  <link name=\"{}\"/>\n", name);
  std::string out = fmt::format("  <link name=\"{}\">\n", name);
  for (const Capsule& c : capsules) out += collision(c);
  for (const Box& b : boxes) {
    out += fmt::format("    <collision>{}<geometry><box size=\"{} {} {}\"/></geometry></collision>\n", origin(b.pose),
                       exact(b.size.x() * kMPerMm), exact(b.size.y() * kMPerMm), exact(b.size.z() * kMPerMm));
  }
  return out + "  </link>\n";
}

std::string fixed(const std::string& name, const std::string& parent, const std::string& child, const Frame& f) {
  return fmt::format("  <joint name=\"{}\" type=\"fixed\"><parent link=\"{}\"/><child link=\"{}\"/>{}</joint>\n", name, parent,
                     child, origin(f));
}

}  // namespace

std::string export_urdf(const RobotModel& robot) {
  std::string out = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<!-- {}: written by weldc export-urdf. A link per joint and per constant part of its Hayati link\n"
      "     (A_i = Rotz(q_i + dtheta) Trans(a, 0, d) Rotx(alpha) Roty(beta)); joint values are the model's,\n"
      "     a range the model's at the other joints' zero where the controller couples them. -->\n"
      "<robot name=\"{}\">\n",
      robot.name, robot.name);
  out += link("world");
  out += link("base_link", {}, robot.volume.cart);
  out += fixed("world-base_link", "world", "base_link", frame_from(robot.base));
  out += link("frame_0");
  out += fixed("base_link-frame_0", "base_link", "frame_0", frame_from(robot.mount));
  for (int i = 0; i < kAxes; ++i) {
    const HayatiLink& l = robot.links[i];
    const std::string turned = fmt::format("joint_{}_turned", i + 1), frame = fmt::format("frame_{}", i + 1);
    out += link(turned);
    const JointRange range = model_range(robot, Joints::Zero(), i);
    out += fmt::format(
        "  <joint name=\"joint_{}\" type=\"revolute\"><parent link=\"frame_{}\"/><child link=\"{}\"/>{}<axis xyz=\"0 0 1\"/>"
        "<limit lower=\"{}\" upper=\"{}\" effort=\"0\" velocity=\"{}\"/></joint>\n",
        i + 1, i, turned, origin(Frame{rot_z(l.dtheta), Vec3::Zero()}), exact(range.min), exact(range.max),
        exact(robot.max_speed[i]));
    out += link(frame, robot.volume.links[i]);
    out += fixed(fmt::format("joint_{}-frame_{}", i + 1, i + 1), turned, frame,
                 Frame{rot_x(l.alpha) * rot_y(l.beta), Vec3(l.a, 0, l.d)});
  }
  out += link("flange");
  out += fixed("frame_6-flange", "frame_6", "flange", frame_from(robot.flange));
  out += link("tcp", robot.volume.torch);
  out += fixed("flange-tcp", "flange", "tcp", frame_from(robot.tool));
  return out + "</robot>\n";
}

}  // namespace weldc
