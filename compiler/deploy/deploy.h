// weldc deploy: a compiled block's jobs handed to each robot system's controller, where its
// index.json says the controller takes them (docs/deploy.md).
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "compiler/front/options.h"

namespace weldc {

struct DeployOptions {
  std::vector<std::string> systems;  // only these (default: every system the block names a controller for)
  std::optional<std::filesystem::path> netrc;
  std::optional<std::filesystem::path> cacert;  // ftps://: the certificates a controller's is checked against
  bool dry_run = false;  // say what would be sent, send nothing
  bool prune = false;    // remove the block's jobs an earlier deploy sent that it no longer has
  int retries = 3;       // tries of each file before its controller is given up
  long timeout_s = 20;
  OutputFormat format = OutputFormat::kText;
};

// Exit status: 0 every robot has its jobs, 1 some have not (each said), 2 usage (no block there).
int run_deploy(const std::filesystem::path& block_folder, const DeployOptions& options, std::ostream& out, std::ostream& err);

}  // namespace weldc
