// The paper's Table 2, example 1, on the nominal mini6 built here: forward kinematics, then
// the calibrated IK from the paper's start back to the exact solution.
#include <cstdio>

#include <weldc/runtime/ik.h>
#include <weldc/runtime/kinematics.h>

int main() {
  using namespace weldc;
  RobotModel mini6;
  mini6.name = "mini6";
  const double alpha[kAxes] = {-90, 0, -90, 90, -90, 0}, a[kAxes] = {0, 350, 0, 0, 0, 0}, d[kAxes] = {0, 0, 80, 350, -80, 0};
  for (int i = 0; i < kAxes; ++i) {
    mini6.links[i] = {0, a[i], d[i], deg(alpha[i]), 0};
    mini6.limits[i] = {deg(-360), deg(360)};
  }
  mini6.base = {430, 810, 340, deg(-90), 0, 0};
  mini6.tool = {0, 0, 410, 0, deg(-18), 0};
  const Kinematics robot(mini6);
  const Joints exact = joints_deg(10, -20, 30, -40, 50, -60);
  const IkResult r = solve_ik(robot, robot.tip(exact), joints_deg(20, -10, 40, -30, 60, -50));
  const double error = (r.joints - exact).cwiseAbs().maxCoeff();
  std::printf("%s, joint error %.1e rad\n", r.describe().c_str(), error);
  return r.ok() && error < 1e-9 ? 0 : 1;
}
