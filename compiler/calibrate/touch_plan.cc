#include "compiler/calibrate/touch_plan.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "compiler/build/build.h"

namespace weldc {

std::optional<TouchPlanReport> plan_calibration(Workspace& ws, const std::vector<int>& manifests, const RobotModel& robot,
                                                const std::vector<JigFace>& jig, int count, double noise_mm,
                                                uint64_t seed) {
  // Candidates solved from the welding postures (near them: they teach the model there) and,
  // fewer, from the middle of the ranges (as touches at random are).
  constexpr int kNearCandidates = 2000, kOtherCandidates = 500;
  const WeldingPostures postures = welding_postures(ws, manifests, robot);
  TouchPlanReport report;
  report.sections = postures.sections;
  report.postures = static_cast<int>(postures.joints.size());
  report.refused = postures.refused;
  if (postures.joints.empty()) {
    ws.diagnostics().error(DiagId::E0706, {}, fmt::format("no section of the manifest compiles for '{}': there is no "
                                                          "welding posture to plan the touches for",
                                                          robot.name));
    return std::nullopt;
  }
  const Kinematics kinematics(robot);
  std::vector<PlaneTouch> candidates = candidate_touches(kinematics, jig, postures.joints, kNearCandidates, seed);
  const std::vector<PlaneTouch> others = candidate_touches(kinematics, jig, {}, kOtherCandidates, seed + 1);
  candidates.insert(candidates.end(), others.begin(), others.end());
  report.candidates = static_cast<int>(candidates.size());
  auto predicted = [&](const std::vector<PlaneTouch>& touches) {
    return predicted_tip_error(kinematics, expected_uncertainty(robot, touches, noise_mm), postures.joints);
  };
  auto chosen = [&](PlanCriterion criterion) {
    std::vector<PlaneTouch> touches;
    for (int k : plan_touches(robot, candidates, postures.joints, count, noise_mm, criterion)) touches.push_back(candidates[k]);
    return touches;
  };
  report.touches = chosen(PlanCriterion::kTipError);
  // Face by face, as a technician touches them.
  std::stable_sort(report.touches.begin(), report.touches.end(), [](const PlaneTouch& a, const PlaneTouch& b) {
    return std::pair(a.axis, a.value_mm) < std::pair(b.axis, b.value_mm);
  });
  report.predicted_mm = predicted(report.touches);
  report.observability_mm = predicted(chosen(PlanCriterion::kObservability));
  report.random_mm = predicted(std::vector<PlaneTouch>(others.begin(), others.begin() + std::min<size_t>(count, others.size())));
  return report;
}

}  // namespace weldc
