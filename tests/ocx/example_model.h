// Test support: the OCX model of an example block (examples/blocks/generate.py's B21P), built
// from its manifest's dimensions by the structure generate.py's block_rows describes: for each
// frame a floor either side of the centre girder, its top edge through its heights at the
// girder and at each longitudinal, slotted round L1 .. L6 with 35 mm scallops, drain holes 30 mm
// wide `fillet` mm either side of each slot, its joint with the girder cut out above `seam`;
// girder plates, longitudinals and bottom plates from half a bay aft of each floor to half a bay
// fore; the girder's foot drained where each girder foot section ends; a bracket on each face
// between the girder and L1; a collar on L1's fore face. Contours are the plates' middle planes.
// What the manifest does not fix (the horizontal fillets' lengths and depths, the brackets' and
// corners' depths) is not read: the import must find it from the geometry.
#pragma once

#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/ocx/ocx_writer.h"

namespace weldc::testing_ocx {

// A section of the manifest: its id (S45FG: frame 45, fore face, at the girder) and its values
// (mm, angles in deg).
struct KnownSection {
  std::string id, type;
  std::map<std::string, double> values;
};

inline std::string example_model(const std::vector<KnownSection>& sections) {
  constexpr double kFrames = 850, kLongitudinals = 900, kScallop = 35, kDrain = 30, kPi = 3.14159265358979323846;
  std::map<std::string, const KnownSection*> by_id;
  std::set<int> frames;
  for (const KnownSection& s : sections) {
    by_id[s.id] = &s;
    std::smatch m;
    if (std::regex_match(s.id, m, std::regex(R"(S(\d+)[FA].*)"))) frames.insert(std::stoi(m[1]));
  }
  const auto v = [&](int frame, const std::string& rest, const std::string& name) {
    return by_id.at("S" + std::to_string(frame) + rest)->values.at(name);
  };
  const int first = *frames.begin(), last = *frames.rbegin();
  OcxWriter w;
  w.ref_plane('X', std::to_string(first - 1), -kFrames);
  for (int f = first; f <= last + 1; ++f) w.ref_plane('X', std::to_string(f), (f - first) * kFrames);
  w.ref_plane('Y', "C", -kLongitudinals);
  w.ref_plane('Y', "G", 0);
  for (int i = 1; i <= 6; ++i) w.ref_plane('Y', "L" + std::to_string(i), i * kLongitudinals);

  for (int f = first; f <= last; ++f) {
    const std::string n = std::to_string(f);
    const double x = (f - first) * kFrames;
    const double aft = f == first ? x - kFrames : x - kFrames / 2, fore = f == last ? x + kFrames : x + kFrames / 2;
    const double t = v(f, "FG", "floor_t"), g = v(f, "FG", "girder_t"), face = t / 2;
    double tops[7] = {v(f, "FGM", "depth")};
    double web_t[7], web_h[7], fillet[7];
    for (int i = 1; i <= 6; ++i) {
      const std::string l = "FL" + std::to_string(i);
      tops[i] = v(f, l, "depth");
      web_t[i] = v(f, l, "web_t");
      web_h[i] = v(f, l, "web_h");
      fillet[i] = v(f, l, "fillet");
    }
    const auto top = [&](double y) {
      if (y <= 0) return tops[0];
      const int k = std::min(static_cast<int>(y / kLongitudinals), 5);
      return tops[k] + (y - k * kLongitudinals) / kLongitudinals * (tops[k + 1] - tops[k]);
    };
    // The longitudinals, each frame's from half a bay aft to half a bay fore.
    for (int i = 1; i <= 6; ++i) {
      w.stiffener("L" + std::to_string(i) + "_" + n, Point(aft, i * kLongitudinals, 0), Point(fore, i * kLongitudinals, 0), Point(0, 0, 1),
                  web_t[i], web_h[i]);
    }
    w.plate("BOT" + n, "bottom " + n, v(f, "FL1H", "bottom_t"),
            {Point(aft, -kLongitudinals, 0), Point(fore, -kLongitudinals, 0), Point(fore, 7 * kLongitudinals, 0), Point(aft, 7 * kLongitudinals, 0)});
    // The floor's port piece: up the girder's face from the scallop to the cut-out, the top edge
    // out to beyond L6, back along the foot through each slot and drain hole.
    const double seam_port = v(f, "FG", "seam"), end = 6 * kLongitudinals + web_t[6] / 2 + kScallop + fillet[6];
    std::vector<Point> floor{Point(x, g / 2, kScallop), Point(x, g / 2, seam_port), Point(x, g / 2 + 30, seam_port), Point(x, g / 2 + 30, top(g / 2 + 30))};
    for (int i = 1; i <= 6; ++i) floor.push_back(Point(x, i * kLongitudinals, tops[i]));
    floor.push_back(Point(x, end, tops[6]));
    floor.push_back(Point(x, end, 0));
    for (int i = 6; i >= 1; --i) {
      const double y = i * kLongitudinals, half = web_t[i] / 2;
      const auto notch = [&](double from, double to, double height) {
        for (const Point& p : {Point(x, from, 0), Point(x, from, height), Point(x, to, height), Point(x, to, 0)}) floor.push_back(p);
      };
      if (i < 6) notch(y + half + kScallop + fillet[i] + kDrain, y + half + kScallop + fillet[i], 25);
      for (const Point& p : {Point(x, y + half + kScallop, 0), Point(x, y + half + kScallop, kScallop), Point(x, y + half, kScallop),
                             Point(x, y + half, web_h[i]), Point(x, y - half, web_h[i]), Point(x, y - half, kScallop),
                             Point(x, y - half - kScallop, kScallop), Point(x, y - half - kScallop, 0)}) {
        floor.push_back(p);
      }
      notch(y - half - kScallop - fillet[i], y - half - kScallop - fillet[i] - kDrain, 25);
    }
    floor.push_back(Point(x, g / 2 + kScallop, 0));
    floor.push_back(Point(x, g / 2 + kScallop, kScallop));
    w.plate("FL" + n + "P", "floor " + n + " port", t, floor);
    // Its starboard piece, to the block's edge.
    const double seam_starboard = v(f, "FGM", "seam"), edge = -g / 2 - 300;
    w.plate("FL" + n + "S", "floor " + n + " starboard", t,
            {Point(x, -g / 2, kScallop), Point(x, -g / 2 - kScallop, kScallop), Point(x, -g / 2 - kScallop, 0), Point(x, edge, 0),
             Point(x, edge, tops[0]), Point(x, -g / 2 - 30, tops[0]), Point(x, -g / 2 - 30, seam_starboard), Point(x, -g / 2, seam_starboard)});
    // The girder, drained where the girder foot sections end: fore on its port side, aft on its
    // starboard side (one hole through the girder, both sides' seams interrupted).
    const double fore_drain = x + face + kScallop + 20 + v(f, "FGF", "length"), aft_drain = x - face - kScallop - 20 - v(f, "AGF", "length");
    w.plate("GIR" + n, "girder " + n, g,
            {Point(aft, 0, 0), Point(aft_drain - kDrain, 0, 0), Point(aft_drain - kDrain, 0, 25), Point(aft_drain, 0, 25), Point(aft_drain, 0, 0),
             Point(fore_drain, 0, 0), Point(fore_drain, 0, 25), Point(fore_drain + kDrain, 0, 25), Point(fore_drain + kDrain, 0, 0),
             Point(fore, 0, 0), Point(fore, 0, 420), Point(aft, 0, 420)});
    // A bracket on each face, centred between the girder and L1; its robot-side face `height`
    // up the floor.
    for (const char* side : {"F", "A"}) {
      const double sign = side[0] == 'F' ? 1 : -1, bt = v(f, std::string(side) + "B", "bracket_t");
      const double incline = v(f, std::string(side) + "B", "incline") * kPi / 180, width = v(f, std::string(side) + "B", "width");
      const double rise = v(f, std::string(side) + "B", "height") - bt / (2 * std::sin(incline)), off = rise * std::tan(incline);
      const double y0 = kLongitudinals / 2 - width / 2, y1 = kLongitudinals / 2 + width / 2, at = x + sign * face;
      w.plate("BR" + n + side, "bracket " + n + side, bt,
              {Point(at + sign * off, y0, 0), Point(at + sign * off, y1, 0), Point(at, y1, rise), Point(at, y0, rise)}, {}, "Bracket");
    }
    // The collar on the fore face, on L1's -y side (the cart's +x there).
    const double ct = v(f, "FL1C", "collar_t"), cw = v(f, "FL1C", "collar_w"), cx = x + face + ct / 2, side_b = kLongitudinals - web_t[1] / 2;
    w.plate("COL" + n, "collar " + n, ct,
            {Point(cx, side_b - cw, 40), Point(cx, side_b, 40), Point(cx, side_b, web_h[1]), Point(cx, side_b - cw, web_h[1])});
  }
  return w.text();
}

}  // namespace weldc::testing_ocx
