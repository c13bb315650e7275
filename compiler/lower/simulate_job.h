// A section's job run through the path simulator (runtime/simulator.h) as its controller
// would run it: every move from where the last one ended, touches cast against the section's
// plates, P variables set by touches and get-positions, the tip zone allowed on the plates
// while touch-sensing, leaving a touch's contact and welding. A fault refuses the job with
// its place (the instruction, how far along, the joint or part) and amount. Then, within the
// placement tolerance, the same job with the cart displaced: robust, or the first offset that
// breaks it and why.
#pragma once

#include <optional>
#include <vector>

#include "compiler/front/diagnostics.h"
#include "compiler/lower/job.h"
#include "weldc/runtime/placement.h"
#include "weldc/runtime/simulator.h"

namespace weldc {

// The samples of one instruction: trace[first, end).
struct TraceSegment {
  size_t first = 0, end = 0;
  size_t instruction = 0;  // index into the program's body
};

// What a picture of a job's path is drawn from (weldc sketch, weldc view): its samples, which
// instruction made each, and where and why the simulation stopped, if it did.
struct PathRecord {
  std::vector<PathSample> trace;
  std::vector<TraceSegment> segments;
  std::string refusal;             // the refusal's message; empty: the job ran to its end
  std::optional<Vec3> refused_at;  // where the tip was then, in [W]
};

struct SimulationOptions {
  SimulationLimits limits;
  std::optional<Placement> placement;  // none: not checked
  PathRecord* record = nullptr;        // none: the path is not kept
};

// The simulation of `job` on `robot` (its robot system) among `plates`, or nothing after
// reporting the fault to `diags` against `section` (the section's id in its block).
std::optional<job::Simulation> simulate_job(const job::Job& job, const Kinematics& robot,
                                            const std::vector<Obstacle>& plates, const SimulationOptions& options,
                                            Span section, Diagnostics& diags);

}  // namespace weldc
