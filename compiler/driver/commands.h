// The commands of weldc that work on weld files and robots: check (check.cc), fk and ik
// (kinematics.cc), teach (teach.cc), sketch (sketch.cc), lint (lint.cc).
// Each returns the exit code (options.h).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "compiler/driver/options.h"

namespace weldc {

// weldc check FILE...
int run_check(const std::vector<std::string>& files, const CommonOptions& options, std::ostream& out,
              std::ostream& err);

// How the joints given and printed are counted (--joints-as): as the robot's controller
// counts them (its pendant, its job files; the default), or as its model does.
enum class JointsAs { kController, kModel };

// weldc fk --robot R --joints j1,...,j6 [--rad] [--joints-as model|controller]
int run_fk(const std::string& robot, const std::string& joints, bool radians, JointsAs as, const CommonOptions& options,
           std::ostream& out, std::ostream& err);

// Where `weldc ik` starts: the joints text of --seed (its configuration kept) or of --near (the
// solution nearest it, in any configuration); neither: a search from the middle of the ranges.
struct IkStartText {
  std::string seed;
  std::string near;
};

// weldc ik --robot R --pose x,y,z,rz,ry,rx [--seed j1,...,j6 | --near j1,...,j6] [--rad]
//   [--joints-as model|controller]
int run_ik(const std::string& robot, const std::string& pose, const IkStartText& start, bool radians, JointsAs as,
           const CommonOptions& options, std::ostream& out, std::ostream& err);

// weldc teach FILE... --program P --torch T01=rz,ry,rx ... [--in-place | --check]: the teach
// block of a standard program as a pendant would record it on its standard member: each bound
// point's joints from the taught-on robot's IK at its H-point, with the torch orientation given
// (pose angles in [W], degrees), seeded by the point before it; fixed points as written.
// Printed; or written into the program's file (--in-place: only the joints change, comments
// and layout are kept, and a file in weldc fmt's layout stays in it); or compared with it
// (--check: exit 1 and each point that differs).
//
// --robot R teaches the program on an arm of another model: its `teach on MODEL` block (inserted
// after the teach, or rewritten where it is), each fixed point carried by its torch pose (one
// already in the block stays as written), each bound point jogged to its H-point with the
// torch as the teach holds it (or as --torch gives it), from the arm's home.
struct TeachOptions {
  std::vector<std::string> torches;
  bool in_place = false;
  bool check = false;
  std::string robot;
};
int run_teach(const std::vector<std::string>& files, const std::string& program, const TeachOptions& teach,
              const CommonOptions& options, std::ostream& out, std::ostream& err);

// weldc sketch FILE... --program P [-o FILE.svg]: the program on its standard member as an SVG
// (plan and elevation: plates, H-points, the simulated tip path; a refusal marked where it
// happens).
int run_sketch(const std::vector<std::string>& files, const std::string& program, const std::string& output,
               const CommonOptions& options, std::ostream& out, std::ostream& err);

// weldc lint FILE... [--robots SYS,...] [--format=text|json|sarif] [--sarif-root DIR] [--deny warnings]
//            [--rule ID,...] [--margins] [-j N]:
// the standard programs the files hold and import, against the rules of docs/lint.md.
struct LintCommandOptions {
  CommonOptions common;
  bool sarif = false;          // --format=sarif (common.format says text or json otherwise)
  std::string sarif_root;      // --sarif-root: %SRCROOT%, the files named relative to it (default: the current folder)
  bool deny_warnings = false;  // --deny warnings: a warning fails the run
  std::vector<std::string> rules;   // --rule: only these
  std::vector<std::string> robots;  // --robots: the robot systems the range rules try
  bool margins = false;             // --margins: a range-margin note per program and system
  int threads = 0;                  // -j; 0: every core
};
int run_lint(const std::vector<std::string>& files, const LintCommandOptions& options, std::ostream& out,
             std::ostream& err);

}  // namespace weldc
