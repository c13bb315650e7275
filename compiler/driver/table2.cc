#include "compiler/driver/table2.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/front/workspace.h"
#include "compiler/sema/robots.h"
#include "weldc/runtime/ik.h"

namespace weldc {
namespace {

struct Example {
  const char* name;
  Joints exact;
  int paper_updates;
};

std::string degrees(const Joints& q) {
  return fmt::format("{:9.4f} {:9.4f} {:9.4f} {:9.4f} {:9.4f} {:9.4f}", to_deg(q[0]),
                     to_deg(q[1]), to_deg(q[2]), to_deg(q[3]), to_deg(q[4]), to_deg(q[5]));
}

}  // namespace

int run_table2(const std::vector<std::filesystem::path>& stdlib, std::ostream& out, std::ostream& err) {
  Diagnostics diags;
  Workspace ws(diags, stdlib);
  const std::optional<RobotModel> robot = robot_from_argument(ws, "cart01");
  if (!robot) {
    err << render_text(diags, ws.sources());
    return 1;
  }
  const Kinematics cart01(*robot);
  const Joints start = joints_deg(20, -10, 40, -30, 60, -50);
  const Example examples[] = {
      {"example 1", joints_deg(10, -20, 30, -40, 50, -60), 4},
      {"example 2 (theta5 = 0, near the wrist singularity)", joints_deg(10, -20, 30, -40, 0, -60),
       6},
  };
  fmt::print(out, "Table 2 of the paper on cart01: calibrated IK from the paper's start\n");
  fmt::print(out, "joints in degrees; target = forward kinematics of the exact solution\n");
  bool all_ok = true;
  for (const Example& example : examples) {
    const Frame target = cart01.tip(example.exact);
    const IkResult r = solve_ik(cart01, target, start);
    const double joint_error = to_deg((r.joints - example.exact).cwiseAbs().maxCoeff());
    const bool ok = r.ok() && r.iterations <= example.paper_updates && joint_error < 1e-7;
    all_ok = all_ok && ok;
    fmt::print(out, "\n{}\n", example.name);
    fmt::print(out, "  target tip [W]  {:.4f} {:.4f} {:.4f} mm\n", target.p.x(), target.p.y(),
               target.p.z());
    fmt::print(out, "  start          {}\n", degrees(start));
    fmt::print(out, "  exact          {}\n", degrees(example.exact));
    fmt::print(out, "  solved         {}\n", degrees(r.joints));
    fmt::print(out, "  status         {}\n", r.describe());
    fmt::print(out, "  updates        {} (paper: {}), {} forward-kinematics evaluations\n",
               r.iterations, example.paper_updates, r.evaluations);
    fmt::print(out, "  joint error    {:.2e} deg against the exact solution: {}\n", joint_error,
               ok ? "ok" : "FAILED");
  }
  return all_ok ? 0 : 1;
}

}  // namespace weldc
