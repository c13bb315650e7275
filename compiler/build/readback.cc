#include "compiler/build/readback.h"

#include <cmath>

#include <fmt/format.h>

namespace weldc {

std::optional<double> written_deviation(const job::Job& job, const Backend& target, const std::vector<OutputFile>& files,
                                        const Kinematics& robot, Diagnostics& diags, Span where) {
  const std::optional<std::vector<Joints>> written = target.written_joints(job, files);
  if (!written || written->size() != job.points.size()) {
    diags.error(DiagId::E0711, where,
                fmt::format("section '{}': the files of target '{}' do not read back to the job's {} teaching points",
                            job.section, target.name(), job.points.size()));
    return std::nullopt;
  }
  double worst = 0;
  const job::Point* worst_point = nullptr;
  for (size_t i = 0; i < written->size(); ++i) {
    const double d = (robot.tip((*written)[i]).p - job.points[i].tip.p).norm();
    if (std::isnan(d) || d > worst) {
      worst = d;
      worst_point = &job.points[i];
    }
    if (std::isnan(d)) break;  // nothing is worse
  }
  if (worst_point != nullptr && !(worst <= job.controller.tip_tolerance_mm)) {
    Diagnostic& d = diags.warning(
        DiagId::W0701, where,
        fmt::format("section '{}': the joints target '{}' writes put the tip of '{}' {:.3f} mm from its target, beyond "
                    "the tolerance {:g} mm of '{}'",
                    job.section, target.name(), worst_point->name, worst, job.controller.tip_tolerance_mm, job.robot));
    d.primary_label = fmt::format("target '{}'", target.name());
    d.notes.push_back("the format rounds the joints; the rounded joints are what the controller drives to");
    d.help = fmt::format("a format with more decimals, or tip_tolerance = ... mm in robot system '{}'", job.robot);
  }
  return worst;
}

}  // namespace weldc
