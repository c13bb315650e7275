// weldc import-urdf and weldc export-urdf: a robot model from a URDF file, and a robot (a model
// or a calibrated system) as URDF (compiler/urdf/urdf.h, docs/robots.md).
#pragma once

#include <ostream>
#include <string>

#include "compiler/driver/options.h"
#include "compiler/urdf/urdf.h"

namespace weldc {

struct ImportUrdfOptions {
  std::string urdf;     // the .urdf file
  UrdfImportOptions chain;
  std::string output;   // the .weld file to write
  CommonOptions common;
};

// weldc import-urdf FILE.urdf [--base LINK] [--tip LINK] [--name NAME] -o ROBOT.weld
int run_import_urdf(const ImportUrdfOptions& options, std::ostream& out, std::ostream& err);

// weldc export-urdf ROBOT -o FILE.urdf: ROBOT as --robot takes it (a stdlib name or a .weld file)
int run_export_urdf(const std::string& robot, const std::string& output, const CommonOptions& options, std::ostream& out,
                    std::ostream& err);

}  // namespace weldc
