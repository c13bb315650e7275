// What weldc reads of an OCX model (Open Class 3D Exchange, schema 3.0 and 3.1): its plates and
// brackets with their contours, its stiffeners with their trace lines, the butt seams it
// declares, in millimetres in the model's frame. Curves are kept as pieces: a straight piece is
// its two ends, a curved one a polyline within kChordMm of the curve.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace weldc::ocx {

using Point = Eigen::Vector3d;

// How far a curve's polyline may be from the curve, mm.
inline constexpr double kChordMm = 0.1;

struct Piece {
  std::vector<Point> points;  // two for a straight piece
  bool straight = true;
};

struct Contour {
  std::vector<Piece> pieces;  // end to end
  int line = 0;               // the contour's element in the file
  double open_mm = 0;         // while read: the gap between its ends where no piece closes it
};

// A plate or a bracket: a planar face, bounded by its outer contour, with holes.
struct Plate {
  std::string id, name, panel;
  bool bracket = false;
  double thickness_mm = 0;
  Contour outer;
  std::vector<Contour> holes;  // inner contours and holes (cut-outs, slots, scallops inside)
  Point origin = Point::Zero(), normal = Point::UnitZ();  // its plane, fitted to the outer contour
  int line = 0;
  const std::string& label() const { return name.empty() ? id : name; }
};

struct Stiffener {
  std::string id, name, panel;
  std::vector<Piece> trace;
  Point web_direction = Point::Zero();
  Point flange_direction = Point::Zero();  // where its flange (an angle's, a T's) turns; zero for a flat bar
  double web_thickness_mm = 0, height_mm = 0;  // from its section in the catalogue, if it says
  int line = 0;
  const std::string& label() const { return name.empty() ? id : name; }
};

// A butt seam the model declares (a plate split along it).
struct DeclaredSeam {
  std::string id, name, panel;
  std::vector<Piece> trace;
  int line = 0;
};

// A plate that is not flat: read, reported, its seams not looked for.
struct NonPlanar {
  std::string id, name;
  double off_mm = 0;  // how far its contour leaves the best plane
  int line = 0;
};

// A reference plane of the ship's frame tables: a frame (x), a longitudinal (y) or a vertical
// (z) position, by its name.
struct RefPlane {
  std::string id, name;
  double position_mm = 0;
  const std::string& label() const { return name.empty() ? id : name; }
};

struct Model {
  std::string schema_version, originating_system;
  std::vector<RefPlane> x_planes, y_planes, z_planes;  // in the file's order
  std::vector<Plate> plates;
  std::vector<Stiffener> stiffeners;
  std::vector<DeclaredSeam> seams;
  std::vector<NonPlanar> non_planar;
};

}  // namespace weldc::ocx
