// Robot models and robot systems: checked, and turned into the runtime's
// RobotModel. A model gives all six links and joints, base and tool; a system names its
// model and overrides what its calibration measured.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>

#include "compiler/front/workspace.h"
#include "weldc/runtime/calibration.h"
#include "weldc/runtime/placement.h"
#include "weldc/runtime/robot_model.h"

namespace weldc {

// What the controller back-ends need of a robot system beyond its kinematics.
struct ControllerSettings {
  // Encoder pulses per degree of each controller value (signed: an encoder that counts down
  // as the joint turns positive; 0: not known), and the pulses at its zero.
  std::array<double, kAxes> pulses_per_degree{};
  std::array<double, kAxes> zero_pulse{};
  // How far the joints as a back-end writes them (rounded to its format) may put the tip
  // from the target before weldc warns.
  double tip_tolerance_mm = 0.05;
  // The controller's tool that holds the torch (`tool_frame`), and the user frame a job sets
  // to the section's frame [W] and runs its touches and offsets in (`user_frame`).
  int tool_frame = 1;
  int user_frame = 1;
  // The names of the cell's own functions a job calls where its format has no instruction of
  // its own (URScript): by purpose, "arc_on", "arc_off", "touch", "weave", "home"
  // (`arc_on_call = "weld_on"`); what a system does not name keeps its default
  // (docs/backends.md).
  std::map<std::string, std::string> calls;
  // The I/O those functions switch and watch, where the system names it: the digital output
  // that strikes the arc (`arc_output = 0`) and the digital input a touch is sensed on
  // (`touch_input = 1`), given to the calls as their last argument.
  std::map<std::string, int> io;
};

// How fast its programs may move it: what `weldc lint` holds their speeds to.
struct MotionLimits {
  double max_tip_speed_mm_s = 1000;     // `max_tip_speed`: of any move of the tip
  double max_touch_speed_mm_s = 50;     // `max_touch_speed`: of touch sensing's search
};

// A mesh that draws a link or the base in weldc view (`mesh link 2 { file = ..., pose = ...,
// scale = ... }`): where its file is, as written (`package://PKG/PATH`, or a path, relative
// to the robot's file), and its vertices' place in the link's frame: p = pose * (scale .* v).
struct RobotMesh {
  int link = 0;  // 1 to 6; 0: the base, in [R]
  std::string file;
  std::string written_in;  // the folder of the robot's file, which a relative path starts from
  XyzZyx pose;
  Vec3 scale = Vec3::Ones();  // mm per unit of the file, along its x, y, z
  Span span;                  // of the file's name, for messages
};

// Where a robot system's controller takes its job files (`controller { url, target }`): an
// ftp://, ftps://, sftp:// or file:// address, without credentials (those are the user's
// ~/.netrc's), and the back-end whose files it takes.
struct ControllerAddress {
  std::string url;
  std::string target;
  Span target_span;  // for the back-end's check, where back-ends are known
};

struct RobotSystem {
  RobotModel model;
  ControllerSettings controller;
  std::optional<ControllerAddress> address;  // a system's own; a model has none
  MotionLimits motion;
  // How far its cart may stand from where the jobs assume it (`placement_offset`,
  // `placement_turn`): what `weldc compile` checks every job within.
  Placement placement;
  // What its calibration's touches tell of its accuracy (`covariance` rows and `touched`),
  // for weldc compile to predict every job's tip error; none for a model or a hand-written
  // system.
  std::optional<ModelUncertainty> uncertainty;
  // The predicted tip error (mm RMS) above which weldc compile warns (`accuracy_tolerance`).
  double accuracy_tolerance_mm = 0.1;
  // What weldc view draws the arm with where it finds them (else the capsules of its volume).
  std::vector<RobotMesh> meshes;
};

// A robot model or system, checked: its kinematics and its controller settings (a system
// takes its model's, and may change them).
std::optional<RobotSystem> robot_system(Workspace& workspace, const ast::Robot& robot);

// The robot or system `name` as a RobotModel; diagnostics say why there is none.
std::optional<RobotModel> robot_model(Workspace& workspace, const std::string& name, Span from = {});

// Checks one robot or system declaration (what `weldc check` runs on it).
std::optional<RobotModel> robot_model(Workspace& workspace, const ast::Robot& robot);

// A robot by the command line's --robot: a stdlib name (mini6, cart01) or a .weld file
// declaring one robot or system.
std::optional<RobotModel> robot_from_argument(Workspace& workspace, const std::string& argument);

}  // namespace weldc
