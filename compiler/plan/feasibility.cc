#include "compiler/plan/feasibility.h"

#include "compiler/build/work.h"
#include "compiler/front/parallel.h"
#include "compiler/lower/section_job.h"

namespace weldc::plan {

std::vector<std::vector<Candidate>> feasibility(Resources& resources, const ast::Block& block,
                                                const std::vector<std::string>& systems, int threads) {
  const size_t count = block.sections.size() * systems.size();
  std::vector<Work> work(count);
  for (size_t i = 0; i < block.sections.size(); ++i) {
    const ast::BlockSection& s = block.sections[i];
    for (size_t k = 0; k < systems.size(); ++k) {
      Work& w = work[i * systems.size() + k];
      w.section = &s;
      w.inputs.block = block.name.text;
      const ast::Name system{systems[k], s.robot.span};
      resources.resolve(w, &system);
    }
  }
  std::vector<std::vector<Candidate>> of(block.sections.size(), std::vector<Candidate>(systems.size()));
  parallel_for(count, threads, [&](size_t n) {
    Work& w = work[n];
    Candidate& c = of[n / systems.size()][n % systems.size()];
    if (w.resolved) {
      if (const std::optional<job::Job> job = compile_section(w.inputs, w.diags)) {
        c.weld_s = job->simulation ? job->simulation->cycle_s : job->estimated_cycle_s;
        return;
      }
    }
    for (const Diagnostic& d : w.diags.all()) {
      if (d.severity() == Severity::Error) {
        c.reason = d.message;
        break;
      }
    }
    if (c.reason.empty()) c.reason = "it cannot be compiled";
  });
  return of;
}

}  // namespace weldc::plan
