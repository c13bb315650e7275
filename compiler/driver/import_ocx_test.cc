#include "compiler/driver/import_ocx.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/ocx/ocx_writer.h"
#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using testing_ocx::OcxWriter;
using testing_ocx::Point;

struct Imported {
  int code;
  std::string out, err;
};
Imported import_ocx(ImportOcxOptions options) {
  std::ostringstream out, err;
  const int code = run_import_ocx(options, out, err);
  return {code, out.str(), err.str()};
}

// A bay of a double bottom: the bottom plate with a longitudinal; the girder along it; a floor
// across, cut at the girder with a scallop at the corner, and slotted where the longitudinal
// passes through it.
std::string bay() {
  OcxWriter w;
  w.stiffener("L1", Point(0, 1500, 0), Point(2000, 1500, 0), Point(0, 0, 1), 11, 250);
  w.plate("BOT", "bottom", 20, {Point(0, 0, 0), Point(2000, 0, 0), Point(2000, 2500, 0), Point(0, 2500, 0)});
  w.plate("FL", "floor", 13,
          {Point(1000, 500, 35), Point(1000, 535, 35), Point(1000, 535, 0), Point(1000, 1480, 0), Point(1000, 1480, 260),
           Point(1000, 1520, 260), Point(1000, 1520, 0), Point(1000, 2500, 0), Point(1000, 2500, 1500), Point(1000, 500, 1500)});
  w.plate("GIR", "girder", 16, {Point(0, 500, 0), Point(2000, 500, 0), Point(2000, 500, 1500), Point(0, 500, 1500)});
  return w.text();
}

TEST(ImportOcx, TheSeamsOfABayByKindAndAsATable) {
  const fs::path dir = testing_files::scratch("weldc-import-ocx");
  std::ofstream(dir / "bay.3docx") << bay();
  ImportOcxOptions options;
  options.model = (dir / "bay.3docx").string();
  options.seams = (dir / "seams.csv").string();
  const Imported run = import_ocx(options);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, options.model +
                         ": OCX 3.1.0 from weldc ocx_writer: 3 plates, 1 stiffeners, 0 declared seams\n"
                         "5 seams, 7.4 m\n"
                         "  vertical       1 seams        1.5 m\n"
                         "  horizontal     4 seams        5.9 m\n"
                         "wrote " + options.seams + "\n");
  // The floor's foot on the bottom in two, either side of the longitudinal's slot, and from its
  // scallop on; the floor's edge on the girder, vertical, from its scallop up; the girder's
  // foot; the longitudinal's, through the floor.
  EXPECT_EQ(testing_files::read(dir / "seams.csv"),
            "seam,kind,length_mm,part_a,part_b,thickness_a_mm,thickness_b_mm,x0_mm,y0_mm,z0_mm,x1_mm,y1_mm,z1_mm\n"
            "F0001,horizontal,945.0,FL,BOT,13,20,1000.0,535.0,0.0,1000.0,1480.0,0.0\n"
            "F0002,horizontal,980.0,FL,BOT,13,20,1000.0,1520.0,0.0,1000.0,2500.0,0.0\n"
            "F0003,vertical,1465.0,FL,GIR,13,16,1000.0,500.0,1500.0,1000.0,500.0,35.0\n"
            "F0004,horizontal,2000.0,GIR,BOT,16,20,0.0,500.0,0.0,2000.0,500.0,0.0\n"
            "F0005,horizontal,2000.0,L1,BOT,11,20,0.0,1500.0,0.0,2000.0,1500.0,0.0\n");
  // As JSON: the parts' names and the totals.
  options.common.format = OutputFormat::kJson;
  const nlohmann::json report = nlohmann::json::parse(import_ocx(options).out);
  EXPECT_EQ(report["totals"]["seams"], 5);
  EXPECT_EQ(report["seams"][0]["part_a"]["name"], "floor");
  EXPECT_EQ(report["diagnostics"].size(), 0u);
  // Only the girder's panel, only the seams whose middle is in a region.
  options.common.format = OutputFormat::kText;
  options.seams.clear();
  options.panels = {"girder"};
  EXPECT_NE(import_ocx(options).out.find("0 seams, 0.0 m"), std::string::npos) << "the girder alone is welded to nothing";
  options.panels = {"girder", "bottom"};
  EXPECT_NE(import_ocx(options).out.find("2 seams, 4.0 m"), std::string::npos) << "its foot and the longitudinal";
  options.panels = {"grider"};
  const Imported misspelt = import_ocx(options);
  EXPECT_EQ(misspelt.code, 1);
  EXPECT_EQ(misspelt.err, "weldc: error: --panel: the model has no panel 'grider' (did you mean 'girder'?) [E0900]\n1 error\n");
  options.panels.clear();
  options.region = "0..1500,0..1600,0..100";
  EXPECT_NE(import_ocx(options).out.find("3 seams, 4.9 m"), std::string::npos) << "the girder's foot, the floor's first, the longitudinal";
  options.region = "0..1500";
  EXPECT_EQ(import_ocx(options).code, 2);
}

// A model that does not read: said at its line, and no table written.
TEST(ImportOcx, ABadModelWritesNothing) {
  const fs::path dir = testing_files::scratch("weldc-import-ocx-bad");
  std::string text = bay();
  text.replace(text.find("coordinates=\"2000 0 0\""), 22, "coordinates=\"2000 nan 0\"");
  std::ofstream(dir / "bay.3docx") << text;
  ImportOcxOptions options;
  options.model = (dir / "bay.3docx").string();
  options.seams = (dir / "seams.csv").string();
  const Imported run = import_ocx(options);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("error: its coordinates holds a number that is not finite: '2000 nan 0' [E0824]"), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_FALSE(fs::exists(dir / "seams.csv"));
}

}  // namespace
}  // namespace weldc
