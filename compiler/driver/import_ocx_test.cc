#include "compiler/driver/import_ocx.h"

#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compiler/driver/cli.h"
#include "compiler/front/workspace.h"
#include "compiler/sema/scope.h"
#include "tests/ocx/example_model.h"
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

// The import of model `text`, written as `name` into scratch folder `dir`.
ImportOcxOptions model_in(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  ImportOcxOptions options;
  options.model = (dir / name).string();
  return options;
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
  ImportOcxOptions options = model_in(dir, "bay.3docx", bay());
  options.seams = (dir / "seams.csv").string();
  const Imported run = import_ocx(options);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, options.model +
                         ": OCX 3.1.0 from weldc ocx_writer: 3 plates, 1 stiffeners, 0 declared seams\n"
                         "5 seams, 7.4 m\n"
                         "  vertical       1 seams        1.5 m\n"
                         "  horizontal     4 seams        5.9 m\n"
                         "0 sections in 0 cells\n"
                         "not covered: 13 pieces of seam (each fillet of a joint apart), 14.8 m\n"
                         "      1      0.2 m  'depth' = 1500 mm is outside the range of section type 'girder_foot': 250 mm .. 420 mm\n"
                         "      4      3.9 m  'depth' = 1500 mm is outside the range of section type 'horizontal_fillet': 250 mm .. 420 mm\n"
                         "      1      1.5 m  'depth' = 1500 mm is outside the range of section type 'vertical_fillet': 250 mm .. 420 mm\n"
                         "      1      1.5 m  'depth' = 1500 mm is outside the range of section type 'vertical_fillet_mirrored': 250 mm .. 420 mm\n"
                         "      5      7.7 m  no section type matches\n"
                         "      1      0.1 m  under a floor and its scallop: girder_foot starts 20 mm clear of it\n"
                         "wrote " + options.seams + "\n");
  // A floor 1 500 mm deep is deeper than any cart's section type reaches: every seam is said
  // not covered, with the range that stops it.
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

// One floor (FR45, x = 0, 12 mm, its top 320 mm above its foot) between the centre girder CG
// (y = 0, 16 mm) and y = 2 400, crossed by longitudinals L1 (y = 900, web 12 x 200) and L2
// (y = 1 800, 12 x 210) on the bottom plate (18 mm). The floor is scalloped 35 mm at the
// girder and round each web, slotted tight round the webs, cut out above its joint with the
// girder (250 mm up), and has drain holes 50 mm wide in its foot: 190 mm from L1's slot either
// side, 215 mm from L2's. The girder has a drain hole in its foot 20 + 155 mm beyond the floor's
// scallop, fore. On the fore face, a bracket 10 mm thick, 330 wide, leaning 28 deg, its face on
// the robot's side 165 mm up the floor, and a collar 10 mm thick, 110 wide, on L1's -y side.
struct Variant {
  bool girder_scallop = true;     // else the floor's corner at the girder is not scalloped
  double bracket_incline = 28;    // deg
  bool hole_between = false;      // a hole 60 mm wide in the floor's foot between L1 and L2
  bool frame_tables = true;       // the reference planes of frames and longitudinal positions
};
std::string floor_with_its_sections(const Variant& variant = {}) {
  const double t = 12, face = t / 2, top = 320;
  OcxWriter w;
  // The frame tables: frames 44 and 45, the longitudinal positions C (starboard), G, L1, L2.
  if (variant.frame_tables) {
    w.ref_plane('X', "44", -850);
    w.ref_plane('X', "45", 0);
    for (const auto& [name, y] : std::vector<std::pair<std::string, double>>{{"C", -500}, {"G", 0}, {"L1", 900}, {"L2", 1800}}) w.ref_plane('Y', name, y);
  }
  w.stiffener("L1", Point(-850, 900, 0), Point(850, 900, 0), Point(0, 0, 1), 12, 200);
  w.stiffener("L2", Point(-850, 1800, 0), Point(850, 1800, 0), Point(0, 0, 1), 12, 210);
  w.plate("BOT", "bottom", 18, {Point(-850, -500, 0), Point(850, -500, 0), Point(850, 2400, 0), Point(-850, 2400, 0)});
  std::vector<Point> floor{Point(0, 8, variant.girder_scallop ? 35 : 0), Point(0, 8, 250), Point(0, 38, 250), Point(0, 38, top),
                           Point(0, 2400, top), Point(0, 2400, 0)};
  const auto notch = [&](double y_high, double y_low, double height) {  // along the foot toward -y
    for (const Point& p : {Point(0, y_high, 0), Point(0, y_high, height), Point(0, y_low, height), Point(0, y_low, 0)}) floor.push_back(p);
  };
  const auto slot = [&](double y, double web_h) {
    for (const Point& p : {Point(0, y + 41, 0), Point(0, y + 41, 35), Point(0, y + 6, 35), Point(0, y + 6, web_h), Point(0, y - 6, web_h),
                           Point(0, y - 6, 35), Point(0, y - 41, 35), Point(0, y - 41, 0)}) {
      floor.push_back(p);
    }
  };
  notch(2106, 2056, 25);  // 215 mm beyond L2's slot
  slot(1800, 210);
  notch(1544, 1494, 25);  // 215 mm before it
  if (variant.hole_between) notch(1367.5, 1307.5, 30);
  notch(1181, 1131, 25);  // 190 mm beyond L1's
  slot(900, 200);
  notch(669, 619, 25);  // 190 mm before it
  if (variant.girder_scallop) {
    floor.push_back(Point(0, 43, 0));
    floor.push_back(Point(0, 43, 35));
  } else {
    floor.push_back(Point(0, 8, 0));
  }
  w.plate("FL45", "FR45", t, floor);
  w.plate("CG", "CG", 16,
          {Point(-850, 0, 0), Point(216, 0, 0), Point(216, 0, 25), Point(266, 0, 25), Point(266, 0, 0), Point(850, 0, 0),
           Point(850, 0, top), Point(-850, 0, top)});
  // The bracket's contour is its middle plane: 10 / (2 sin 28 deg) below the face's 165 mm.
  const double incline = variant.bracket_incline * 3.14159265358979323846 / 180, rise = 165 - 10 / (2 * std::sin(incline)), off = rise * std::tan(incline);
  w.plate("BR1", "BR1", 10, {Point(face + off, 285, 0), Point(face + off, 615, 0), Point(face, 615, rise), Point(face, 285, rise)}, {},
          "Bracket");
  w.plate("COL1", "COL1", 10, {Point(face + 5, 784, 40), Point(face + 5, 894, 40), Point(face + 5, 894, 200), Point(face + 5, 784, 200)});
  return w.text();
}

// The sections of that floor's two faces, every parameter measured, named by the frame tables
// (S45FG: frame 45's fore face at G; cell B45G: the bay aft-bounded by frame 45, above G); what
// no section welds, with why.
TEST(ImportOcx, AFloorsSectionsAreRecognisedAndWrittenAsAManifest) {
  const fs::path dir = testing_files::scratch("weldc-import-ocx-sections");
  ImportOcxOptions options = model_in(dir, "floor.3docx", floor_with_its_sections());
  options.output = (dir / "FR45.weld").string();
  const Imported run = import_ocx(options);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, options.model +
                         ": OCX 3.1.0 from weldc ocx_writer: 5 plates, 2 stiffeners, 0 declared seams\n"
                         "24 seams, 9.2 m\n"
                         "  vertical       7 seams        1.2 m\n"
                         "  horizontal    17 seams        7.9 m\n"
                         "12 sections in 4 cells\n"
                         "  bracket_toe                  1\n"
                         "  collar_plate                 1\n"
                         "  combined                     4\n"
                         "  girder_foot                  1\n"
                         "  horizontal_fillet            3\n"
                         "  vertical_fillet              1\n"
                         "  vertical_fillet_mirrored     1\n"
                         "not covered: 20 pieces of seam (each fillet of a joint apart), 12.5 m\n"
                         "      2      0.6 m  'length' = 294 mm is outside the range of section type 'horizontal_fillet': 300 mm .. 560 mm\n"
                         "      1      0.6 m  behind a bracket\n"
                         "      2      0.7 m  bracket_toe welds the bracket's foot only\n"
                         "      2      0.3 m  collar_plate welds the collar's top edge on the floor only\n"
                         "      2      0.0 m  horizontal_fillet welds 300 mm .. 560 mm from one placement\n"
                         "      9     10.0 m  no section type matches\n"
                         "      1      0.3 m  under a bracket\n"
                         "      1      0.1 m  under a floor and its scallop: girder_foot starts 20 mm clear of it\n"
                         "wrote " + options.output + "\n");
  // Fore (+x): the girder on the cart's +x (x = -y), so vertical_fillet and the girder's foot to
  // its drain hole (266 - 6 - 35 - 20 - 50 = 155 mm); the bracket (its face's height and lean
  // from its middle plane); L1 and L2 combined (the drain holes 190 and 215 mm off their
  // slots), L1's collar; the floor's foot between the drain holes (313 mm), not the one behind
  // the bracket nor the 294 mm beyond L2 (too short). Aft (-x): the girder on the cart's -x,
  // mirrored, and no girder foot (girder_foot has no mirrored type); the foot between the
  // girder's scallop and L1's drain hole (576 mm) centred 560 mm, the longest one placement
  // welds.
  EXPECT_EQ(testing_files::read(dir / "FR45.weld"),
            "// FR45: written by weldc import-ocx from \"floor.3docx\". Every section's dimensions are measured from\n"
            "// the model; what is not geometry (fillet legs, welding values) is its type's and program's default.\n"
            "\n"
            "import programs/bracket_toe\n"
            "import programs/collar_plate\n"
            "import programs/combined\n"
            "import programs/girder_foot\n"
            "import programs/horizontal_fillet\n"
            "import programs/vertical_fillet\n"
            "import programs/vertical_fillet_mirrored\n"
            "import robots/cart01\n"
            "\n"
            "block FR45 \"from floor.3docx\" {\n"
            "  cell B44G  { x = -425 mm, y = 450 mm }\n"
            "  cell B44L1 { x = -425 mm, y = 1350 mm }\n"
            "  cell B45G  { x = 425 mm,  y = 450 mm }\n"
            "  cell B45L1 { x = 425 mm,  y = 1350 mm }\n"
            "  section S45FG : vertical_fillet { depth = 320 mm, floor_t = 12 mm, girder_t = 16 mm, scallop = 35 mm, seam = 250 mm } robot cart01 cell B45G\n"
            "  section S45FGF : girder_foot { depth = 320 mm, floor_t = 12 mm, girder_t = 16 mm, scallop = 35 mm, length = 155 mm } robot cart01 cell B45G\n"
            "  section S45FL1 : combined { depth = 320 mm, floor_t = 12 mm, web_t = 12 mm, web_h = 200 mm, scallop = 35 mm, fillet = 190 mm } robot cart01 cell B45G\n"
            "  section S45FL1C : collar_plate { depth = 320 mm, floor_t = 12 mm, web_t = 12 mm, web_h = 200 mm, collar_t = 10 mm, collar_w = 110 mm } robot cart01 cell B45G\n"
            "  section S45FL2 : combined { depth = 320 mm, floor_t = 12 mm, web_t = 12 mm, web_h = 210 mm, scallop = 35 mm, fillet = 215 mm } robot cart01 cell B45L1\n"
            "  section S45FB : bracket_toe { depth = 320 mm, floor_t = 12 mm, bracket_t = 10 mm, height = 165 mm, incline = 28 deg, width = 330 mm } robot cart01 cell B45G\n"
            "  section S45FL1H : horizontal_fillet { depth = 320 mm, floor_t = 12 mm, bottom_t = 18 mm, length = 313 mm } robot cart01 cell B45L1\n"
            "  section S45AGM : vertical_fillet_mirrored { depth = 320 mm, floor_t = 12 mm, girder_t = 16 mm, scallop = 35 mm, seam = 250 mm } robot cart01 cell B44G\n"
            "  section S45AL1 : combined { depth = 320 mm, floor_t = 12 mm, web_t = 12 mm, web_h = 200 mm, scallop = 35 mm, fillet = 190 mm } robot cart01 cell B44G\n"
            "  section S45AL2 : combined { depth = 320 mm, floor_t = 12 mm, web_t = 12 mm, web_h = 210 mm, scallop = 35 mm, fillet = 215 mm } robot cart01 cell B44L1\n"
            "  section S45AGH : horizontal_fillet  { depth = 320 mm, floor_t = 12 mm, bottom_t = 18 mm, length = 560 mm } robot cart01 cell B44G\n"
            "  section S45AL1H : horizontal_fillet { depth = 320 mm, floor_t = 12 mm, bottom_t = 18 mm, length = 313 mm } robot cart01 cell B44L1\n"
            "}\n");
  // As it is, it compiles: every section simulated on cart01 and its jobs written.
  std::ostringstream out, err;
  EXPECT_EQ(run_cli({"compile", options.output, "-o", (dir / "out").string(), "-j", "1"}, out, err, false), 0) << err.str();
  EXPECT_EQ(err.str(), "");
  // As JSON: each section's seams, each piece not covered where it is.
  options.common.format = OutputFormat::kJson;
  options.output.clear();
  const nlohmann::ordered_json report = nlohmann::ordered_json::parse(import_ocx(options).out);
  ASSERT_EQ(report["sections"].size(), 12u);
  EXPECT_EQ(report["sections"][1].dump(),
            R"({"id":"S45FGF","type":"girder_foot","cell":"B45G","values":{"depth":"320 mm","floor_t":"12 mm","girder_t":"16 mm","scallop":"35 mm","length":"155 mm"},"seams":["F0015"]})");
  EXPECT_EQ(report["not_covered"][0].dump(), R"({"seam":"F0001","side":"+x","from_mm":0.0,"to_mm":294.0,"why":"'length' = 294 mm is outside the range of section type 'horizontal_fillet': 300 mm .. 560 mm"})");
}

// The variants, worked out by hand: without the scallop at the girder the corner's seam starts
// at the bottom (no type welds a corner without its scallop); a bracket leaning 35 deg is beyond
// bracket_toe's range; a hole in the floor's foot between the drain holes leaves two pieces of
// 125 mm either side of it, too short for a horizontal fillet. The rest is as before. Without
// frame tables, sections and cells are named by the parts.
TEST(ImportOcx, AMissingScallopABracketAtANewAngleAndAHoleAcrossASeam) {
  const fs::path dir = testing_files::scratch("weldc-import-ocx-variants");
  ImportOcxOptions options = model_in(dir, "floor.3docx", floor_with_its_sections({false, 35, true, false}));
  options.common.format = OutputFormat::kJson;
  const nlohmann::ordered_json report = nlohmann::ordered_json::parse(import_ocx(options).out);
  std::vector<std::string> ids;
  for (const auto& section : report["sections"]) ids.push_back(section["id"]);
  EXPECT_EQ(ids, (std::vector<std::string>{"FR45F_L1", "FR45F_L1_collar", "FR45F_L2", "FR45A_L1", "FR45A_L2", "FR45A_CG_L1_1", "FR45A_CG_L1_2"}));
  std::set<std::string> why;
  for (const auto& n : report["not_covered"]) {
    why.insert(fmt::format("{} {} {:.1f}..{:.1f}: {}", n["seam"].get<std::string>(), n["side"].get<std::string>(), n["from_mm"].get<double>(),
                           n["to_mm"].get<double>(), n["why"].get<std::string>()));
  }
  const auto has = [&](const std::string& text) { return why.count(text) > 0; };
  // The corner from the bottom up, either face (seam F0009: 250 mm).
  EXPECT_TRUE(has("F0009 +x 0.0..250.0: 'scallop' = 0 mm is outside the range of section type 'vertical_fillet': 25 mm .. 50 mm"));
  EXPECT_TRUE(has("F0009 -x 0.0..250.0: 'scallop' = 0 mm is outside the range of section type 'vertical_fillet_mirrored': 25 mm .. 50 mm"));
  // The girder's foot from x = -850 to its drain hole (216): under the floor from its aft face
  // (-6) to 20 mm beyond its fore face (26), then what girder_foot would have welded.
  EXPECT_TRUE(has("F0016 +y 844.0..876.0: under floor 'FR45' and its scallop: girder_foot starts 20 mm clear of it"));
  EXPECT_TRUE(has("F0016 +y 876.0..1066.0: 'scallop' = 0 mm is outside the range of section type 'girder_foot': 25 mm .. 50 mm"));
  // The bracket's foot on the robot's side; under it.
  EXPECT_TRUE(has("F0018 +x 0.0..330.0: 'incline' = 35 deg is outside the range of section type 'bracket_toe': 20 deg .. 30 deg"));
  EXPECT_TRUE(has("F0018 -x 0.0..330.0: under bracket 'BR1'"));
  // Either side of the new hole (1 181 .. 1 307.5 and 1 367.5 .. 1 494), on both faces.
  for (const char* text : {"F0004 +x", "F0004 -x", "F0005 +x", "F0005 -x"}) {
    EXPECT_TRUE(has(std::string(text) + " 0.0..126.5: 'length' = 126.5 mm is outside the range of section type 'horizontal_fillet': 300 mm .. 560 mm")) << text;
  }
  // Without the scallop the aft foot between the girder and L1's drain hole is 611 mm: two of
  // 305.5 (above).
}

// A block manifest's sections with their values (mm, deg), its defaults filled in, and each
// one's cell.
std::vector<testing_ocx::KnownSection> sections_of(const fs::path& manifest, const std::string& block,
                                                   std::map<std::string, std::string>* cells) {
  Diagnostics diags;
  Workspace ws(diags, stdlib_search_path());
  EXPECT_GE(ws.load(manifest), 0) << render_text(diags, ws.sources());
  std::vector<testing_ocx::KnownSection> out;
  const Declared<ast::Block> b = ws.block(block);
  if (!b) return out;
  for (const ast::BlockSection& s : b.decl->sections) {
    const Declared<ast::Section> type = ws.section(s.type.text);
    const std::optional<Scope> values = type ? parameter_values(diags, *type.decl, s.values, "the manifest") : std::nullopt;
    if (!values) continue;
    testing_ocx::KnownSection known{s.id.text, s.type.text, {}};
    for (const auto& [name, value] : *values) {
      known.values[name] = value.dimension == Dimension::of(Dimension::kAngle) ? value.x[0] * 180 / 3.14159265358979323846 : value.x[0];
    }
    out.push_back(std::move(known));
    if (s.cell) (*cells)[s.id.text] = s.cell->text;
  }
  EXPECT_FALSE(diags.has_errors()) << render_text(diags, ws.sources());
  return out;
}

// The example block B21P from the OCX model of its structure (tests/ocx/example_model.h, by the
// rules examples/blocks/generate.py writes it by): the same sections, of the same types, in the
// same cells, every value within 0.1 mm (0.01 deg) — those the model was built from and those it
// was not (the horizontal fillets' lengths and depths, the depths where the cart stands at the
// girder and at a bracket).
TEST(ImportOcx, TheExampleBlockComesBackFromAModelOfItsStructure) {
  std::map<std::string, std::string> cells, found_cells;
  const std::vector<testing_ocx::KnownSection> example = sections_of(WELDC_SOURCE_DIR "/examples/blocks/B21P.weld", "B21P", &cells);
  ASSERT_EQ(example.size(), 248u);
  const fs::path dir = testing_files::scratch("weldc-import-ocx-example");
  ImportOcxOptions options = model_in(dir, "B21P.3docx", testing_ocx::example_model(example));
  options.output = (dir / "B21P.weld").string();
  const Imported run = import_ocx(options);
  ASSERT_EQ(run.code, 0) << run.err;
  // What no section welds: the longitudinals' and girder's feet along the block (no type), the
  // brackets' tops and what is behind and under them, the collars' other edges, the starboard
  // floor pieces' feet (too short), the girder's foot under each floor.
  EXPECT_EQ(run.out.substr(run.out.find('\n') + 1),
            "448 seams, 126.5 m\n"
            "  vertical     128 seams       21.0 m\n"
            "  horizontal   320 seams      105.4 m\n"
            "248 sections in 63 cells\n"
            "  bracket_toe                 16\n"
            "  collar_plate                 8\n"
            "  combined                    96\n"
            "  girder_foot                 16\n"
            "  horizontal_fillet           80\n"
            "  vertical_fillet             16\n"
            "  vertical_fillet_mirrored    16\n"
            "not covered: 264 pieces of seam (each fillet of a joint apart), 135.9 m\n"
            "     16      4.2 m  'length' = 265 mm is outside the range of section type 'horizontal_fillet': 300 mm .. 560 mm\n"
            "     16      9.6 m  behind a bracket\n"
            "     32      9.9 m  bracket_toe welds the bracket's foot only\n"
            "     16      2.3 m  collar_plate welds the collar's top edge on the floor only\n"
            "    152    103.8 m  no section type matches\n"
            "     16      5.0 m  under a bracket\n"
            "     16      1.1 m  under a floor and its scallop: girder_foot starts 20 mm clear of it\n"
            "wrote " + options.output + "\n");
  const std::vector<testing_ocx::KnownSection> found = sections_of(options.output, "B21P", &found_cells);
  std::map<std::string, const testing_ocx::KnownSection*> by_id;
  for (const auto& s : found) by_id[s.id] = &s;
  for (const testing_ocx::KnownSection& s : example) {
    const auto it = by_id.find(s.id);
    if (it == by_id.end()) {
      ADD_FAILURE() << s.id << " is not found";
      continue;
    }
    EXPECT_EQ(it->second->type, s.type) << s.id;
    EXPECT_EQ(found_cells[s.id], cells[s.id]) << s.id;
    for (const auto& [name, value] : s.values) {
      EXPECT_NEAR(it->second->values.at(name), value, name == "incline" ? 0.01 : 0.1) << s.id << " " << name;
    }
    by_id.erase(it);
  }
  for (const auto& [id, s] : by_id) ADD_FAILURE() << id << " (" << s->type << ") is found but not in the example";
}

// A model that does not read: said at its line, and no table written.
TEST(ImportOcx, ABadModelWritesNothing) {
  const fs::path dir = testing_files::scratch("weldc-import-ocx-bad");
  std::string text = bay();
  text.replace(text.find("coordinates=\"2000 0 0\""), 22, "coordinates=\"2000 nan 0\"");
  ImportOcxOptions options = model_in(dir, "bay.3docx", text);
  options.seams = (dir / "seams.csv").string();
  const Imported run = import_ocx(options);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.err.find("error: its coordinates holds a number that is not finite: '2000 nan 0' [E0824]"), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_FALSE(fs::exists(dir / "seams.csv"));
}

}  // namespace
}  // namespace weldc
