// What the commands of weldc share on the command line: how a command reports, argument
// parsing. Each command returns the exit code: 0 success, 1 errors in the input, 2 usage error.
// Output goes to `out`, diagnostics to `err` (or to `out` as JSON with --format=json).
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compiler/front/diagnostics.h"
#include "compiler/front/options.h"
#include "compiler/front/workspace.h"
#include "weldc/runtime/placement.h"
#include "weldc/runtime/robot_model.h"

namespace weldc {

// Writes the run's diagnostics, errors and warnings alike, as the options ask; returns 1 if
// there were errors, else 0.
int report(const Diagnostics& diags, const SourceManager& sources, const CommonOptions& options, std::ostream& out,
           std::ostream& err);

// "weldc CMD: error: MESSAGE" and the hint to --help; returns 2.
int usage_error(std::ostream& err, const std::string& command, const std::string& message);

// "1.5,-2,3": exactly `count` finite numbers, or why not.
std::optional<std::vector<double>> numbers(const std::string& text, size_t count, std::string* why);

// Loads and checks `files` in `ws`, and finds the standard program `name` among them: it, or
// null with the reason in the workspace's diagnostics (the files' errors, or no such program).
const ast::Program* checked_program(Workspace& ws, const std::vector<std::string>& files, const std::string& name);

// "8mm,1deg": a placement tolerance, an offset and a turn each with its unit, or why not.
std::optional<Placement> placement_from(const std::string& text, std::string* why);

// The folders of $ROS_PACKAGE_PATH, in its order (ROS's separator, ':'): where `package://`
// meshes are looked for after --package-path's.
std::vector<std::string> ros_package_path();

// Six joints given in degrees (or radians with `radians`), in radians.
Joints joints_from(const std::vector<double>& values, bool radians);

}  // namespace weldc
