// The declarations a block's sections share (section types, rules, standard programs, robot
// systems), checked and prepared once for the whole run, and a section's resolved from them.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compiler/build/options.h"
#include "compiler/build/view.h"
#include "compiler/build/work.h"
#include "compiler/front/workspace.h"
#include "compiler/lower/job.h"
#include "compiler/lower/section_job.h"
#include "compiler/sema/robots.h"
#include "weldc/runtime/kinematics.h"

namespace weldc {

class Resources {
 public:
  // Every declaration of `ws` but the blocks checked; the blocks of the files `given` listed.
  // `robot_for_all`, if given, welds every section in place of its own robot system.
  Resources(Workspace& ws, const std::vector<int>& given, const CompileOptions& options,
            const RobotModel* robot_for_all = nullptr);

  std::vector<const ast::Block*> blocks;

  // Resolves what a section needs, or reports to `w.diags` why it cannot be compiled; welded
  // by the robot system `robot` names in place of its own, if given (weldc plan's candidates).
  void resolve(Work& w, const ast::Name* robot = nullptr);
  // W0703 for each robot system the sections named whose links have no volume, at the first
  // manifest line naming it: its path simulation measures no clearance of the arm itself.
  void warn_of_systems_without_link_volumes(Diagnostics& diags) const;
  // The meshes of the robot systems the sections named, found and read for weldc view (from
  // options.package_paths, then beside each robot's file); W0704 for each system with meshes
  // that cannot be drawn, which the page draws by their links' capsules.
  void find_meshes(Diagnostics& diags);

 private:
  // A robot system ready for the sections: its kinematics and its controller.
  // The points carried to arms of other models, solved once for every section.
  CarryMemo carries_;
  struct LoadedSystem {
    Kinematics kinematics;
    ControllerSettings controller;
    SimulationOptions simulation;
    std::optional<ModelUncertainty> uncertainty;
    double accuracy_tolerance_mm = 0.1;
    Span first_named;  // the first manifest line naming it
    std::vector<RobotMesh> meshes;
    std::vector<DrawnMesh> drawn;  // its meshes found and read (find_meshes)
    std::optional<ControllerAddress> address;  // where its controller takes its jobs, if it says
  };

  // The standard program a section is welded by: the one it names, or its type's only one.
  const ast::Program* program_of(const ast::BlockSection& s, Diagnostics& diags);
  const SectionParameters* checked_parameters_of(const ast::Section& type);
  const job::Program* lowered_program(const ast::Program& p);
  const LoadedSystem* robot_system(const ast::Name& name, Diagnostics& diags);

  Workspace& ws_;
  const CompileOptions& options_;
  std::set<std::string> bad_;  // "kind:name" of declarations with errors
  std::map<std::string, std::optional<job::Program>> programs_;
  std::map<const ast::Section*, std::optional<SectionParameters>> parameters_;
  std::map<std::string, std::unique_ptr<LoadedSystem>> robots_;
  std::map<std::string, Diagnostic> refusals_;  // by robot system: why the build refuses it, where the checker cannot see
  std::unique_ptr<LoadedSystem> robot_for_all_;
};

}  // namespace weldc
