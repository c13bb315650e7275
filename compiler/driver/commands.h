// The subcommands of weldc that work on weld files and robots (SPEC §9). Each returns the
// exit code: 0 success, 1 errors in the input, 2 usage error. Output goes to `out`,
// diagnostics to `err` (or to `out` as JSON with --format=json).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace weldc {

enum class OutputFormat { kText, kJson };

struct CommonOptions {
  OutputFormat format = OutputFormat::kText;
  std::vector<std::string> stdlib;  // empty: default_stdlib_path()
};

// weldc check FILE...
int run_check(const std::vector<std::string>& files, const CommonOptions& options, std::ostream& out,
              std::ostream& err);

// weldc fk --robot R --joints j1,...,j6 [--rad]
int run_fk(const std::string& robot, const std::string& joints, bool radians, const CommonOptions& options,
           std::ostream& out, std::ostream& err);

// weldc ik --robot R --pose x,y,z,rz,ry,rx [--seed j1,...,j6] [--rad]
int run_ik(const std::string& robot, const std::string& pose, const std::string& seed, bool radians,
           const CommonOptions& options, std::ostream& out, std::ostream& err);

// weldc teach FILE... --program P --torch T01=rz,ry,rx ...: the teach block of a standard
// program as a pendant would record it on its standard member: each bound point's joints
// from the taught-on robot's IK at its H-point, with the torch orientation given (pose
// angles in [W], degrees), seeded by the point before it; fixed points as written.
int run_teach(const std::vector<std::string>& files, const std::string& program, const std::vector<std::string>& torches,
              const CommonOptions& options, std::ostream& out, std::ostream& err);

}  // namespace weldc
