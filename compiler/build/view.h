// weldc view, and --view DIR of compile and simulate: one HTML page per block that shows each
// section's plates, H-points and teaching points, its touches and seams, and its robot's
// solids animated along the simulated job, the nearest approach and any refusal marked. The
// page opens from the file system with no network: three.js is copied beside it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compiler/build/disk.h"
#include "compiler/lower/section_job.h"

namespace weldc {

// A mesh the page draws a robot's link with (else the link's capsules): its STL file's bytes,
// which three.js's STL loader reads on the page, and where its vertices are in the link's
// frame: p = pose * (scale .* v).
struct DrawnMesh {
  int link = 0;  // 1 to 6; 0: the base, in [R]
  Frame pose;
  Vec3 scale = Vec3::Ones();
  std::string stl;
};

// What the page shows of one section.
struct ViewSection {
  std::string id, type, robot;
  const job::Program* program = nullptr;     // none: the section never got that far
  const Kinematics* robot_system = nullptr;  // none: not loaded
  const std::vector<DrawnMesh>* meshes = nullptr;  // its robot's, found (none: capsules)
  const SectionScene* scene = nullptr;       // none: nothing to draw
  const job::Simulation* simulation = nullptr;  // none: refused (or not simulated)
  std::string refusal;                       // the first error's message, if refused
};

// The page of block `block`, its data inlined.
// `plan_svg`: the chart of the block's plan, where the manifest orders its robots' jobs (none:
// the page has no plan tab).
std::string view_page(const std::string& block, const std::vector<ViewSection>& sections, const std::string& plan_svg = "");

// Writes `page` to DIR/<stem>.html, and three.js beside it, each file all at once.
bool write_view(Disk& disk, const std::filesystem::path& dir, const std::string& stem, const std::string& page,
                std::string* error);

}  // namespace weldc
