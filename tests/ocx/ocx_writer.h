// Test support: OCX 3.1 files written from known dimensions (mm), for the import's tests and
// benchmark. Plates are polygons (Line3D pieces) with rectangular holes, stiffeners straight
// trace lines; the units are the file's own UnitsML "mm" (or the OCX catalogue's metres).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

namespace weldc::testing_ocx {

using Point = Eigen::Vector3d;

class OcxWriter {
 public:
  // In metres (the catalogue's "Um") when `metres`, else in the file's own unit "mm1".
  explicit OcxWriter(bool metres = false) : metres_(metres) {}

  // A panel of one plate: its outline a closed polygon (the first point not repeated).
  void plate(const std::string& id, const std::string& name, double thickness, const std::vector<Point>& outline,
             const std::vector<std::vector<Point>>& holes = {}, const std::string& element = "Plate") {
    std::string& out = panels_;
    out += fmt::format("    <ocx:Panel id=\"panel_{0}\" name=\"{1}\" ocx:GUIDRef=\"g-panel-{0}\">\n      <ocx:ComposedOf>\n", id, name);
    out += fmt::format("        <ocx:{} id=\"{}\" name=\"{}\" ocx:GUIDRef=\"g-{}\">\n", element, id, name, id);
    out += fmt::format("          <ocx:PlateMaterial localRef=\"steel\" ocx:GUIDRef=\"g-steel\" ocx:refType=\"ocx:Material\">\n"
                       "            <ocx:Thickness numericvalue=\"{}\" unit=\"{}\" />\n          </ocx:PlateMaterial>\n",
                       value(thickness), unit());
    out += "          <ocx:OuterContour>\n" + polygon(outline, "            ") + "          </ocx:OuterContour>\n";
    for (const std::vector<Point>& h : holes) out += "          <ocx:InnerContour>\n" + polygon(h, "            ") + "          </ocx:InnerContour>\n";
    out += fmt::format("        </ocx:{}>\n      </ocx:ComposedOf>\n", element);
    out += stiffeners_of_next_panel_;
    stiffeners_of_next_panel_.clear();
    out += "    </ocx:Panel>\n";
  }
  // A stiffener of the next plate's panel along a-b, its web toward `web`, a flat bar.
  void stiffener(const std::string& id, const Point& a, const Point& b, const Point& web, double web_t, double height) {
    std::string& out = stiffeners_of_next_panel_;
    if (out.empty()) out = "      <ocx:StiffenedBy>\n";
    else out.resize(out.size() - std::string("      </ocx:StiffenedBy>\n").size());
    sections_ += fmt::format("      <ocx:BarSection id=\"fb_{0}\" name=\"FB\" ocx:GUIDRef=\"g-fb-{0}\">\n        <ocx:FlatBar>\n"
                             "          <ocx:Height numericvalue=\"{1}\" unit=\"{3}\" />\n          <ocx:Width numericvalue=\"{2}\" unit=\"{3}\" />\n"
                             "        </ocx:FlatBar>\n      </ocx:BarSection>\n",
                             id, value(height), value(web_t), unit());
    out += fmt::format("        <ocx:Stiffener id=\"{0}\" name=\"{0}\" ocx:GUIDRef=\"g-{0}\">\n          <ocx:TraceLine>\n{1}"
                       "          </ocx:TraceLine>\n"
                       "          <ocx:SectionRef localRef=\"fb_{0}\" ocx:GUIDRef=\"g-fb-{0}\" ocx:refType=\"ocx:BarSection\" />\n"
                       "          <ocx:Inclination>\n            <ocx:WebDirection direction=\"{2} {3} {4}\" />\n          </ocx:Inclination>\n"
                       "        </ocx:Stiffener>\n      </ocx:StiffenedBy>\n",
                       id, line(a, b, "            "), web.x(), web.y(), web.z());
  }
  // A reference plane of the frame tables: 'X' (a frame), 'Y' or 'Z', at `position` mm.
  void ref_plane(char axis, const std::string& name, double position) {
    planes_[axis - 'X'] += fmt::format("          <ocx:RefPlane id=\"rp{0}\" name=\"{1}\" ocx:GUIDRef=\"g-rp{0}\">\n"
                                       "            <ocx:ReferenceLocation numericvalue=\"{2}\" unit=\"{3}\" />\n          </ocx:RefPlane>\n",
                                       ++lines_, name, value(position), unit());
  }
  // A butt seam the model declares along a-b.
  void seam(const std::string& id, const Point& a, const Point& b) {
    seams_ += fmt::format("    <ocx:Panel id=\"seams_{0}\" name=\"seams {0}\" ocx:GUIDRef=\"g-seams-{0}\">\n      <ocx:SplitBy>\n"
                          "        <ocx:Seam id=\"{0}\" name=\"{0}\" ocx:GUIDRef=\"g-{0}\">\n          <ocx:TraceLine>\n{1}"
                          "          </ocx:TraceLine>\n        </ocx:Seam>\n      </ocx:SplitBy>\n    </ocx:Panel>\n",
                          id, line(a, b, "            "));
  }

  std::string text() const {
    std::string frames;
    for (int axis = 0; axis < 3; ++axis) {
      if (planes_[axis].empty()) continue;
      frames += fmt::format("        <ocx:{0}RefPlanes>\n{1}        </ocx:{0}RefPlanes>\n", static_cast<char>('X' + axis), planes_[axis]);
    }
    if (!frames.empty()) frames = "    <ocx:CoordinateSystem id=\"cs\" ocx:GUIDRef=\"g-cs\">\n      <ocx:FrameTables>\n" + frames + "      </ocx:FrameTables>\n    </ocx:CoordinateSystem>\n";
    return fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<ocx:ocxXML xmlns:ocx=\"https://3docx.org/fileadmin//ocx_schema//V310//OCX_Schema.xsd\" schemaVersion=\"3.1.0\">\n"
        "  <ocx:Header name=\"test\" author=\"weldc tests\" organization=\"weldc\" originating_system=\"weldc ocx_writer\" "
        "application_version=\"1\" time_stamp=\"2026-12-24T00:00:00\" />\n"
        "  <ocx:Vessel id=\"vessel\" name=\"test\" ocx:GUIDRef=\"g-vessel\">\n"
        "    <ocx:DistanceTolerance numericvalue=\"{}\" unit=\"{}\" />\n"
        "{}{}{}  </ocx:Vessel>\n"
        "  <ocx:ClassCatalogue>\n    <ocx:MaterialCatalogue>\n      <ocx:Material id=\"steel\" name=\"steel\" ocx:GUIDRef=\"g-steel\" />\n"
        "    </ocx:MaterialCatalogue>\n    <ocx:XSectionCatalogue id=\"sections\">\n{}    </ocx:XSectionCatalogue>\n  </ocx:ClassCatalogue>\n"
        "  <unitsml:UnitsML xmlns:unitsml=\"urn:oasis:names:tc:unitsml:schema:xsd:UnitsMLSchema_lite-0.9.18\">\n    <unitsml:UnitSet>\n"
        "      <unitsml:Unit xml:id=\"mm1\">\n        <unitsml:UnitName xml:lang=\"en-us\">millimeter</unitsml:UnitName>\n"
        "        <unitsml:UnitSymbol type=\"mm\" />\n      </unitsml:Unit>\n"
        "      <unitsml:Unit xml:id=\"kg1\">\n        <unitsml:UnitName xml:lang=\"en-us\">kilogram</unitsml:UnitName>\n"
        "        <unitsml:UnitSymbol type=\"kg\" />\n      </unitsml:Unit>\n    </unitsml:UnitSet>\n  </unitsml:UnitsML>\n"
        "</ocx:ocxXML>\n",
        value(1), unit(), frames, panels_, seams_, sections_);
  }

 private:
  std::string unit() const { return metres_ ? "Um" : "mm1"; }
  std::string value(double mm) const { return fmt::format("{}", metres_ ? mm / 1000 : mm); }
  std::string point(const char* element, const Point& p) const {
    return fmt::format("<ocx:{} coordinates=\"{} {} {}\" unit=\"{}\" />", element, value(p.x()), value(p.y()), value(p.z()), unit());
  }
  std::string line(const Point& a, const Point& b, const std::string& indent) const {
    return fmt::format("{0}<ocx:Line3D id=\"l{1}\" ocx:GUIDRef=\"g-l{1}\">\n{0}  {2}\n{0}  {3}\n{0}</ocx:Line3D>\n", indent, ++lines_,
                       point("StartPoint", a), point("EndPoint", b));
  }
  std::string polygon(const std::vector<Point>& p, const std::string& indent) const {
    std::string out = fmt::format("{}<ocx:CompositeCurve3D id=\"c{}\" ocx:GUIDRef=\"g-c{}\">\n", indent, lines_, lines_);
    ++lines_;
    for (size_t i = 0; i < p.size(); ++i) out += line(p[i], p[(i + 1) % p.size()], indent + "  ");
    return out + indent + "</ocx:CompositeCurve3D>\n";
  }

  bool metres_;
  mutable int lines_ = 0;
  std::string panels_, seams_, sections_, stiffeners_of_next_panel_;
  std::string planes_[3];  // the frame tables' X, Y and Z planes
};

// A double bottom of `bays` bays along x (floors 850 mm apart, 1 500 mm deep), 5 400 mm wide:
// a bottom plate a bay with five longitudinals on it; a floor a bay, slotted for the
// longitudinals and scalloped at the girder; a girder a bay along y = 2 700.
inline std::string double_bottom(int bays) {
  OcxWriter w;
  const double spacing = 850, width = 5400, depth = 1500, girder = 2700;
  for (int b = 0; b < bays; ++b) {
    const double x0 = b * spacing, x1 = x0 + spacing;
    const std::string n = std::to_string(b);
    for (int l = 0; l < 5; ++l) {
      const double y = 600 + l * 900 + (l >= 2 ? 450 : 0);
      w.stiffener("L" + n + "_" + std::to_string(l), Point(x0, y, 0), Point(x1, y, 0), Point(0, 0, 1), 11, 250);
    }
    w.plate("BOT" + n, "bottom " + n, 20, {Point(x0, 0, 0), Point(x1, 0, 0), Point(x1, width, 0), Point(x0, width, 0)});
    std::vector<Point> floor{Point(x1, 0, 0)};
    for (int l = 0; l < 5; ++l) {
      const double y = 600 + l * 900 + (l >= 2 ? 450 : 0);
      for (const Point& p : {Point(x1, y - 20, 0), Point(x1, y - 20, 260), Point(x1, y + 20, 260), Point(x1, y + 20, 0)}) floor.push_back(p);
      if (l == 1) {
        for (const Point& p : {Point(x1, girder - 35, 0), Point(x1, girder - 35, 35), Point(x1, girder + 35, 35), Point(x1, girder + 35, 0)}) {
          floor.push_back(p);
        }
      }
    }
    for (const Point& p : {Point(x1, width, 0), Point(x1, width, depth), Point(x1, 0, depth)}) floor.push_back(p);
    w.plate("FL" + n, "floor " + n, 13, floor);
    w.plate("GIR" + n, "girder " + n, 16, {Point(x0, girder, 0), Point(x1, girder, 0), Point(x1, girder, depth), Point(x0, girder, depth)});
  }
  return w.text();
}

}  // namespace weldc::testing_ocx
