#include "compiler/ocx/seams.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "compiler/ocx/read.h"
#include "tests/ocx/ocx_writer.h"

namespace weldc::ocx {
namespace {

using testing_ocx::OcxWriter;

std::vector<Seam> seams_of(const OcxWriter& w, SeamSettings settings = {}) {
  SourceManager sources;
  const int source = sources.add("model.3docx", w.text());
  Diagnostics diags;
  const std::optional<Model> model = read_ocx(sources, source, diags);
  EXPECT_TRUE(model) << render_text(diags, sources);
  return model ? find_seams(*model, settings) : std::vector<Seam>{};
}

std::vector<Point> rectangle_xy(double x0, double y0, double x1, double y1, double z) {
  return {Point(x0, y0, z), Point(x1, y0, z), Point(x1, y1, z), Point(x0, y1, z)};
}
std::vector<Point> rectangle_xz(double x0, double z0, double x1, double z1, double y) {
  return {Point(x0, y, z0), Point(x1, y, z0), Point(x1, y, z1), Point(x0, y, z1)};
}

// A girder (a plate in y = 400) standing on a bottom plate (z = 0): one horizontal fillet along
// its foot, clipped to the bottom plate, between the girder's edge and the bottom's face.
TEST(Seams, APlatesEdgeOnAnothersFaceIsATJointClippedToBoth) {
  OcxWriter w;
  w.plate("BOT", "bottom", 20, rectangle_xy(0, 0, 3000, 800, 0));
  w.plate("GIR", "girder", 16, rectangle_xz(-500, 0, 2500, 1500, 400));
  const std::vector<Seam> seams = seams_of(w);
  ASSERT_EQ(seams.size(), 1u);
  const Seam& s = seams[0];
  EXPECT_EQ(s.id, "F0001");
  EXPECT_EQ(s.part_a, "GIR");
  EXPECT_EQ(s.part_b, "BOT");
  EXPECT_EQ(s.name_a, "girder");
  EXPECT_DOUBLE_EQ(s.thickness_a_mm, 16);
  EXPECT_DOUBLE_EQ(s.thickness_b_mm, 20);
  EXPECT_EQ(s.kind, "horizontal");
  EXPECT_NEAR(s.length_mm, 2500, 1e-6) << "from x = 0 (the bottom's end) to 2 500 (the girder's)";
  EXPECT_TRUE(s.path.straight);
  EXPECT_FALSE(s.butt);
}

// A hole in the face across the seam's line interrupts it; a scallop in the edge (a notch in
// the edge plate's contour) too.
TEST(Seams, HolesAndScallopsInterruptASeam) {
  OcxWriter w;
  w.plate("BOT", "bottom", 20, rectangle_xy(0, 0, 3000, 800, 0), {rectangle_xy(1000, 300, 1200, 500, 0)});
  // The girder's foot with a scallop 35 mm high, 70 wide at x = 2000.
  w.plate("GIR", "girder", 16,
          {Point(0, 400, 0), Point(1965, 400, 0), Point(1965, 400, 35), Point(2035, 400, 35), Point(2035, 400, 0), Point(3000, 400, 0),
           Point(3000, 400, 1500), Point(0, 400, 1500)});
  std::vector<Seam> seams = seams_of(w);
  ASSERT_EQ(seams.size(), 3u);
  std::vector<double> lengths;
  for (const Seam& s : seams) lengths.push_back(s.length_mm);
  std::sort(lengths.begin(), lengths.end());
  EXPECT_NEAR(lengths[0], 765, 1e-6);   // 1 200 to 1 965
  EXPECT_NEAR(lengths[1], 965, 1e-6);   // 2 035 to 3 000
  EXPECT_NEAR(lengths[2], 1000, 1e-6);  // 0 to the hole
}

// A box's corner where each plate's edge meets the other: one seam, not two; vertical.
TEST(Seams, ACornerJointIsFoundOnce) {
  OcxWriter w;
  w.plate("LP", "longitudinal bulkhead", 12, rectangle_xz(0, 0, 2000, 1000, 1000));
  w.plate("FR", "floor", 12, {Point(0, -1000, 0), Point(0, 1000, 0), Point(0, 1000, 1000), Point(0, -1000, 1000)});
  const std::vector<Seam> seams = seams_of(w);
  ASSERT_EQ(seams.size(), 1u);
  EXPECT_EQ(seams[0].kind, "vertical");
  EXPECT_NEAR(seams[0].length_mm, 1000, 1e-6);
}

TEST(Seams, AStiffenersWebOnItsPlate) {
  OcxWriter w;
  w.stiffener("L1", Point(0, 300, 0), Point(3000, 300, 0), Point(0, 0, 1), 11, 250);
  w.plate("BOT", "bottom", 20, rectangle_xy(0, 0, 2000, 800, 0));
  const std::vector<Seam> seams = seams_of(w);
  ASSERT_EQ(seams.size(), 1u);
  EXPECT_EQ(seams[0].part_a, "L1");
  EXPECT_DOUBLE_EQ(seams[0].thickness_a_mm, 11);
  EXPECT_NEAR(seams[0].length_mm, 2000, 1e-6) << "clipped to the plate";
  EXPECT_EQ(seams[0].kind, "horizontal");
}

// The same joint by the gravity of the welding position: a longitudinal on the bottom welded
// upright is horizontal; the block turned over (gravity +z), overhead.
TEST(Seams, KindsByGravity) {
  const Piece along_x{{Point(0, 0, 0), Point(1000, 0, 0)}, true};
  const Point up = Point::UnitZ(), down = -Point::UnitZ();
  EXPECT_EQ(kind_of(along_x, up, up, down), "horizontal");
  EXPECT_EQ(kind_of(along_x, up, up, up), "overhead");
  EXPECT_EQ(kind_of(Piece{{Point(0, 0, 0), Point(0, 0, 1000)}, true}, Point::UnitX(), Point::UnitY(), down), "vertical");
  EXPECT_EQ(kind_of(Piece{{Point(0, 0, 0), Point(1000, 0, 1000)}, true}, Point::UnitY(), Point::UnitZ(), down), "inclined");
  OcxWriter w;
  w.stiffener("L1", Point(0, 300, 0), Point(2000, 300, 0), Point(0, 0, 1), 11, 250);
  w.plate("BOT", "bottom", 20, rectangle_xy(0, 0, 2000, 800, 0));
  SeamSettings turned;
  turned.gravity = Point::UnitZ();
  EXPECT_EQ(seams_of(w, turned)[0].kind, "overhead");
}

// A floor standing on the bottom against a girder, with its scallop at their corner and
// without: the scallop takes 35 mm off both seams at the corner.
TEST(Seams, AMissingScallopMakesTheCornerSeamsWhole) {
  for (const bool scallop : {true, false}) {
    OcxWriter w;
    w.plate("BOT", "bottom", 20, rectangle_xy(0, 0, 2000, 2500, 0));
    w.plate("GIR", "girder", 16, rectangle_xz(0, 0, 2000, 1500, 500));
    std::vector<Point> floor{Point(1000, 500, 0), Point(1000, 2500, 0), Point(1000, 2500, 1500), Point(1000, 500, 1500)};
    if (scallop) {
      floor.erase(floor.begin());
      floor.insert(floor.begin(), {Point(1000, 535, 0)});
      floor.insert(floor.end(), {Point(1000, 500, 35), Point(1000, 535, 35)});
    }
    w.plate("FL", "floor", 13, floor);
    std::map<std::string, double> length;  // by the two parts
    for (const Seam& s : seams_of(w)) length[s.part_a + "/" + s.part_b] += s.length_mm;
    EXPECT_NEAR(length["FL/BOT"], scallop ? 1965 : 2000, 1e-6);
    EXPECT_NEAR(length["FL/GIR"], scallop ? 1465 : 1500, 1e-6);
    EXPECT_NEAR(length["GIR/BOT"], 2000, 1e-6);
  }
}

// A bracket (OCX's Bracket) on the bottom against a floor, its plane turned 30 deg about z from
// the floor's normal: its foot on the bottom, horizontal, 400 mm; its edge on the floor,
// vertical, 300 mm; its free edge no seam.
TEST(Seams, ABracketAtANewAngleIsWeldedAlongItsTwoEdges) {
  const double c = std::cos(30 * 3.14159265358979 / 180), s = std::sin(30 * 3.14159265358979 / 180);
  const Point foot(0, 1000, 0), along(c, s, 0);
  OcxWriter w;
  w.plate("BOT", "bottom", 20, rectangle_xy(-1000, 0, 1000, 2000, 0));
  w.plate("FL", "floor", 13, {Point(0, 0, 0), Point(0, 2000, 0), Point(0, 2000, 1500), Point(0, 0, 1500)});
  w.plate("BR", "bracket", 10, {foot, foot + 400 * along, foot + Point(0, 0, 300)}, {}, "Bracket");
  std::map<std::string, Seam> by_parts;
  for (const Seam& seam : seams_of(w)) by_parts[seam.part_a + "/" + seam.part_b] = seam;
  ASSERT_EQ(by_parts.count("BR/BOT"), 1u);
  ASSERT_EQ(by_parts.count("BR/FL"), 1u);
  EXPECT_NEAR(by_parts["BR/BOT"].length_mm, 400, 1e-6);
  EXPECT_EQ(by_parts["BR/BOT"].kind, "horizontal");
  EXPECT_NEAR(by_parts["BR/FL"].length_mm, 300, 1e-6);
  EXPECT_EQ(by_parts["BR/FL"].kind, "vertical");
  EXPECT_DOUBLE_EQ(by_parts["BR/FL"].thickness_a_mm, 10);
  EXPECT_EQ(by_parts.size(), 3u) << "and the floor's foot";
}

// A floor (x = 1000) slotted tight round a longitudinal's web (y = 1500, 12 mm thick, 220 mm
// high) with scallops of 35 mm at its foot: the floor's edge is welded to the web up each side
// above the scallop and over the web's top (the boxing weld); a collar 10 mm thick lapped on the
// floor's +x face, against the web's +y side, is welded to the web and to the floor round its
// edges where it lies on the floor.
TEST(Seams, AFloorSlottedRoundAWebAndACollarLappedOnIt) {
  std::vector<Point> collar;
  for (const Point& p : std::vector<Point>{Point(1011.5, 1506, 40), Point(1011.5, 1626, 40), Point(1011.5, 1626, 220), Point(1011.5, 1506, 220)}) {
    collar.push_back(p);
  }
  OcxWriter model;
  model.stiffener("L1", Point(0, 1500, 0), Point(2000, 1500, 0), Point(0, 0, 1), 12, 220);
  model.plate("BOT", "bottom", 20, rectangle_xy(0, 1000, 2000, 2000, 0));
  model.plate("FL", "floor", 13,
              {Point(1000, 1000, 0), Point(1000, 1459, 0), Point(1000, 1459, 35), Point(1000, 1494, 35), Point(1000, 1494, 220),
               Point(1000, 1506, 220), Point(1000, 1506, 35), Point(1000, 1541, 35), Point(1000, 1541, 0), Point(1000, 2000, 0),
               Point(1000, 2000, 400), Point(1000, 1000, 400)});
  model.plate("COL", "collar", 10, collar);
  std::map<std::string, std::vector<double>> by_parts;
  for (const Seam& s : seams_of(model)) by_parts[s.part_a + " on " + s.part_b].push_back(std::round(s.length_mm * 10) / 10);
  const std::map<std::string, std::vector<double>> expected{
      // The floor's foot either side of the slot; the web's foot the bottom plate's length.
      {"FL on BOT", {459, 459}},
      {"L1 on BOT", {2000}},
      // Up the web's -y side from the scallop, over its top, down its +y side to the scallop.
      {"FL on L1", {185, 12, 185}},
      // The collar against the web; its foot, outer edge and top on the floor.
      {"COL on L1", {180}},
      {"COL on FL", {120, 180, 120}},
  };
  EXPECT_EQ(by_parts, expected);
}

TEST(Seams, ADeclaredButtSeamIsBetweenThePlatesItSplits) {
  OcxWriter w;
  w.plate("A", "bottom fore", 20, rectangle_xy(0, 0, 1000, 800, 0));
  w.plate("B", "bottom aft", 18, rectangle_xy(1000, 0, 2000, 800, 0));
  w.seam("BS1", Point(1000, 0, 0), Point(1000, 800, 0));
  const std::vector<Seam> seams = seams_of(w);
  ASSERT_EQ(seams.size(), 1u) << "parallel plates make no fillet";
  EXPECT_TRUE(seams[0].butt);
  EXPECT_EQ(seams[0].id, "B0001");
  EXPECT_EQ(seams[0].part_a, "A");
  EXPECT_EQ(seams[0].part_b, "B");
  EXPECT_NEAR(seams[0].length_mm, 800, 1e-9);
  EXPECT_EQ(seams[0].kind, "horizontal");
}

}  // namespace
}  // namespace weldc::ocx
