#include "runtime/testdata/paper_robots.h"

namespace weldc {
namespace {

HayatiLink link_deg(double dtheta, double a, double d, double alpha, double beta) {
  return {deg(dtheta), a, d, deg(alpha), deg(beta)};
}

XyzZyx pose_deg(double x, double y, double z, double rz, double ry, double rx) {
  return {x, y, z, deg(rz), deg(ry), deg(rx)};
}

}  // namespace

RobotModel paper_mini6() {
  RobotModel r;
  r.name = "mini6";
  r.model = "mini6";
  r.links = {link_deg(0, 0, 0, -90, 0),   link_deg(0, 350, 0, 0, 0),
             link_deg(0, 0, 80, -90, 0),  link_deg(0, 0, 350, 90, 0),
             link_deg(0, 0, -80, -90, 0), link_deg(0, 0, 0, 0, 0)};
  r.limits = {JointRange{deg(-170), deg(170)}, JointRange{deg(-120), deg(100)},
              JointRange{deg(-90), deg(200)},  JointRange{deg(-190), deg(190)},
              JointRange{deg(-135), deg(135)}, JointRange{deg(-360), deg(360)}};
  r.max_speed = {deg(180), deg(180), deg(180), deg(360), deg(360), deg(360)};
  r.base = pose_deg(430, 810, 340, -90, 0, 0);
  r.tool = pose_deg(0, 0, 410, 0, -18, 0);
  return r;
}

RobotModel paper_cart01() {
  RobotModel r = paper_mini6();
  r.name = "cart01";
  r.model = "mini6";
  r.links = {link_deg(0, 0, 0, -90.494, 0),          link_deg(0.482, 349.515, 0, 0, 0.737),
             link_deg(-0.248, 0, 80, -88.474, 0),    link_deg(-0.341, 2.549, 350.911, 89.474, 0),
             link_deg(0.075, 0, -80, -89.951, 0),    link_deg(0, 0, 0, 0, 0)};
  r.base = pose_deg(428.174, 814.422, 343.116, -90.369, -1.256, 0.279);
  r.tool = pose_deg(0.287, 2.941, 428.771, 0, -18, 0);
  return r;
}

}  // namespace weldc
