#include "compiler/ocx/read.h"

#include <gtest/gtest.h>

#include "tests/ocx/ocx_writer.h"

namespace weldc::ocx {
namespace {

using testing_ocx::OcxWriter;

struct Read {
  std::optional<Model> model;
  std::string diagnostics;
};
Read read(const std::string& text) {
  SourceManager sources;
  const int source = sources.add("model.3docx", text);
  Diagnostics diags;
  Read r;
  r.model = read_ocx(sources, source, diags);
  r.diagnostics = render_text(diags, sources);
  return r;
}
// The first line of what is said: where and what.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

std::string one_plate(bool metres) {
  OcxWriter w(metres);
  w.stiffener("S1", Point(500, 0, 0), Point(500, 800, 0), Point(0, 0, 1), 10, 150);
  w.plate("P1", "floor", 12, {Point(0, 0, 0), Point(2000, 0, 0), Point(2000, 800, 0), Point(0, 800, 0)},
          {{Point(900, 300, 0), Point(1100, 300, 0), Point(1100, 500, 0), Point(900, 500, 0)}});
  w.seam("SEAM1", Point(1000, 0, 0), Point(1000, 800, 0));
  return w.text();
}

TEST(ReadOcx, APlateItsHoleAndItsStiffenerInTheFilesUnits) {
  for (const bool metres : {false, true}) {
    const Read r = read(one_plate(metres));
    ASSERT_TRUE(r.model) << r.diagnostics;
    EXPECT_EQ(r.diagnostics, "");
    const Model& m = *r.model;
    EXPECT_EQ(m.schema_version, "3.1.0");
    EXPECT_EQ(m.originating_system, "weldc ocx_writer");
    ASSERT_EQ(m.plates.size(), 1u);
    const Plate& p = m.plates[0];
    EXPECT_EQ(p.id, "P1");
    EXPECT_EQ(p.name, "floor");
    EXPECT_EQ(p.panel, "floor");
    EXPECT_DOUBLE_EQ(p.thickness_mm, 12);
    ASSERT_EQ(p.outer.pieces.size(), 4u);
    EXPECT_LT((p.outer.pieces[1].points[0] - Point(2000, 0, 0)).norm(), 1e-9) << "millimetres, whatever the file's unit";
    EXPECT_NEAR(std::abs(p.normal.z()), 1, 1e-12);
    ASSERT_EQ(p.holes.size(), 1u);
    ASSERT_EQ(m.stiffeners.size(), 1u);
    EXPECT_DOUBLE_EQ(m.stiffeners[0].web_thickness_mm, 10);
    EXPECT_DOUBLE_EQ(m.stiffeners[0].height_mm, 150);
    EXPECT_EQ(m.stiffeners[0].panel, "floor");
    ASSERT_EQ(m.seams.size(), 1u);
    EXPECT_EQ(m.seams[0].id, "SEAM1");
  }
}

// Each mistake at its line and column, and nothing read.
TEST(ReadOcx, BadFilesAreRefusedWhereTheyAreWrong) {
  const std::string good = one_plate(false);
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  const auto refused = [](const std::string& text) {
    const Read r = read(text);
    EXPECT_FALSE(r.model);
    return first_line(r.diagnostics);
  };
  EXPECT_EQ(refused("not xml at all"), "model.3docx:1:1: error: not XML: start tag expected, '<' not found [E0820]");
  EXPECT_EQ(refused(replaced("</ocx:Vessel>", "</ocx:Vesel>")),
            "model.3docx:81:15: error: not XML: opening and ending tag mismatch: Vessel line 4 and Vesel [E0820]");
  EXPECT_EQ(refused("<?xml version=\"1.0\"?>\n<robot name=\"r\"/>\n"),
            "model.3docx:2:2: error: not OCX: its root element is <robot>, not <ocxXML> [E0821]");
  EXPECT_EQ(refused(replaced("schemaVersion=\"3.1.0\"", "schemaVersion=\"2.8.6\"")),
            "model.3docx:2:2: error: OCX schema version '2.8.6' is not one weldc reads [E0821]");
  EXPECT_EQ(refused(replaced("localRef=\"fb_S1\"", "localRef=\"fb_S9\"")),
            "model.3docx:62:12: error: <SectionRef> names 'fb_S9', which no element of the file is [E0822]");
  EXPECT_EQ(refused(replaced("<ocx:EndPoint coordinates=\"0 0 0\"", "<ocx:EndPoint coordinates=\"0 10 0\"")),
            "model.3docx:12:12: error: the outer contour of plate 'floor' is not closed: its ends are 10.0 mm apart [E0823]");
  EXPECT_EQ(refused(replaced("coordinates=\"2000 0 0\"", "coordinates=\"2000 NaN 0\"")),
            "model.3docx:16:18: error: its coordinates holds a number that is not finite: '2000 NaN 0' [E0824]");
  EXPECT_EQ(refused(replaced("<ocx:Thickness numericvalue=\"12\" unit=\"mm1\"", "<ocx:Thickness numericvalue=\"12\" unit=\"kg1\"")),
            "model.3docx:10:14: error: unit 'kg1' of <Thickness> is not a length [E0825]");
  std::string no_material = good;
  no_material.erase(no_material.find("          <ocx:PlateMaterial"), no_material.find("</ocx:PlateMaterial>\n") + 21 - no_material.find("          <ocx:PlateMaterial"));
  EXPECT_EQ(refused(no_material), "model.3docx:8:10: error: <Plate> has no <PlateMaterial> [E0826]");
}

// A hole its exporter left open (3DEXPERIENCE drops a slot's arcs): closed by a straight line,
// said, and the plate read.
TEST(ReadOcx, AnOpenHoleIsClosedAndSaid) {
  std::string text = one_plate(false);
  const size_t inner = text.find("<ocx:InnerContour>");
  const size_t last = text.rfind("<ocx:Line3D", text.find("</ocx:InnerContour>"));
  ASSERT_GT(last, inner);
  const size_t line_start = text.rfind('\n', last) + 1;
  text.erase(line_start, text.find("</ocx:Line3D>", last) + 14 - line_start);
  const Read r = read(text);
  ASSERT_TRUE(r.model) << r.diagnostics;
  EXPECT_EQ(first_line(r.diagnostics), "model.3docx:32:12: warning: a hole of plate 'floor' is not closed: its ends are 200.0 mm apart [W0821]");
  ASSERT_EQ(r.model->plates[0].holes.size(), 1u);
  EXPECT_EQ(r.model->plates[0].holes[0].pieces.size(), 4u) << "three pieces and the line that closes it";
}

TEST(ReadOcx, APlateThatIsNotFlatIsReportedNotRead) {
  OcxWriter w;
  w.plate("P1", "twisted", 12, {Point(0, 0, 0), Point(2000, 0, 0), Point(2000, 800, 40), Point(0, 800, 0)});
  const Read r = read(w.text());
  ASSERT_TRUE(r.model) << r.diagnostics;
  EXPECT_TRUE(r.model->plates.empty());
  ASSERT_EQ(r.model->non_planar.size(), 1u);
  EXPECT_EQ(r.model->non_planar[0].id, "P1");
  EXPECT_EQ(first_line(r.diagnostics), "model.3docx:8:10: warning: plate 'twisted' is not flat: its outer contour leaves its best plane by 10.0 mm [W0820]");
}

}  // namespace
}  // namespace weldc::ocx
