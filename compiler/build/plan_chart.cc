#include "compiler/build/plan_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

#include "compiler/front/xml_text.h"

namespace weldc {
namespace {

// Colours told apart at a glance (Okabe and Ito's, then a few more), one a section type, one a
// robot system, in the order of their names.
constexpr const char* kPalette[] = {"#e69f00", "#56b4e9", "#009e73", "#f0e442", "#0072b2", "#d55e00",
                                    "#cc79a7", "#999933", "#882255", "#44aa99", "#aa4499", "#117733"};
constexpr size_t kColours = sizeof kPalette / sizeof kPalette[0];


std::string clock(double s) {
  const long minutes = std::lround(s / 60);
  return fmt::format("{}:{:02}", minutes / 60, minutes % 60);
}

// A tick every so long that the axis has about eight.
double tick_spacing(double span_s) {
  for (const double s : {300.0, 600.0, 900.0, 1800.0, 3600.0, 7200.0, 14400.0}) {
    if (span_s / s <= 10) return s;
  }
  return 28800;
}

}  // namespace

std::string chart_svg(const Chart& chart) {
  constexpr double kLeft = 90, kWidth = 1000, kRow = 26, kTop = 40;
  std::set<std::string> type_names;
  for (const ChartRow& r : chart.rows) {
    for (const ChartBar& b : r.bars) {
      if (!b.type.empty()) type_names.insert(b.type);
    }
  }
  std::map<std::string, const char*> colour_of_type;
  for (const std::string& t : type_names) colour_of_type[t] = kPalette[colour_of_type.size() % kColours];
  const double span = std::max(chart.finish_s, 1.0);
  const double scale = kWidth / span;
  const double gantt_bottom = kTop + kRow * static_cast<double>(chart.rows.size());
  const double legend_top = gantt_bottom + 30;

  // The block from above: the cells' centres fitted into the width, x to the right, y up.
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, min_y = min_x, max_y = -min_x, pitch = min_x;
  for (size_t i = 0; i < chart.cells.size(); ++i) {
    const CellPoint& a = chart.cells[i].at;
    min_x = std::min(min_x, a.x_mm), max_x = std::max(max_x, a.x_mm);
    min_y = std::min(min_y, a.y_mm), max_y = std::max(max_y, a.y_mm);
    for (size_t j = 0; j < i; ++j) {
      const CellPoint& b = chart.cells[j].at;
      const double d = std::max(std::abs(a.x_mm - b.x_mm), std::abs(a.y_mm - b.y_mm));
      if (d > 0) pitch = std::min(pitch, d);
    }
  }
  if (!std::isfinite(pitch)) pitch = 1000;
  const double map_top = legend_top + 40;
  const double map_scale =
      chart.cells.empty() ? 0 : std::min(kWidth / (max_x - min_x + pitch), 400 / (max_y - min_y + pitch));
  const double map_height = chart.cells.empty() ? 0 : (max_y - min_y + pitch) * map_scale + 30;
  const double height = map_top + map_height + 10;

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" font-family=\"sans-serif\" font-size=\"11\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{:.0f}\" y=\"20\" font-size=\"14\">block {}: the plan, {} robot systems, done at {} (h:min)</text>\n",
      kLeft + kWidth + 20, height, kLeft, xml_escaped(chart.block), chart.rows.size(), clock(chart.finish_s));
  // The time axis.
  const double tick = tick_spacing(span);
  for (double t = 0; t <= span + 1e-9; t += tick) {
    const double x = kLeft + t * scale;
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.0f}\" x2=\"{0:.1f}\" y2=\"{2:.0f}\" stroke=\"#ddd\"/>"
                       "<text x=\"{0:.1f}\" y=\"{3:.0f}\" text-anchor=\"middle\" fill=\"#666\">{4}</text>\n",
                       x, kTop - 4, gantt_bottom, gantt_bottom + 14, clock(t));
  }
  for (size_t r = 0; r < chart.rows.size(); ++r) {
    const ChartRow& row = chart.rows[r];
    const double y = kTop + kRow * static_cast<double>(r);
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", kLeft - 6, y + kRow / 2 + 4,
                       xml_escaped(row.system));
    for (const ChartBar& b : row.bars) {
      const double x = kLeft + b.start_s * scale, w = std::max(0.5, (b.end_s - b.start_s) * scale);
      const bool move = b.type.empty();
      svg += fmt::format("<rect x=\"{:.2f}\" y=\"{:.1f}\" width=\"{:.2f}\" height=\"{:.1f}\" fill=\"{}\" stroke=\"white\" "
                         "stroke-width=\"0.5\"><title>{}{} {}-{} s</title></rect>\n",
                         x, y + (move ? kRow * 0.35 : 3), w, move ? kRow * 0.3 : kRow - 6, move ? "#bbbbbb" : colour_of_type.at(b.type),
                         move ? "move to " : "", xml_escaped(b.label) + (move ? "" : " (" + xml_escaped(b.type) + ")"),
                         std::lround(b.start_s), std::lround(b.end_s));
    }
  }
  const double finish_x = kLeft + chart.finish_s * scale;
  svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.0f}\" x2=\"{0:.1f}\" y2=\"{2:.0f}\" stroke=\"#c00\" stroke-width=\"2\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3:.0f}\" text-anchor=\"end\" fill=\"#c00\">done {4}</text>\n",
                     finish_x, kTop - 8, gantt_bottom + 2, kTop - 12, clock(chart.finish_s));
  // The legend: the section types, and the moves.
  double lx = kLeft;
  for (const auto& [type, colour] : colour_of_type) {
    svg += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{:.0f}\" y=\"{:.0f}\">{}</text>\n",
                       lx, legend_top, colour, lx + 16, legend_top + 10, xml_escaped(type));
    lx += 26 + 6.5 * static_cast<double>(type.size());
  }
  svg += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"12\" height=\"4\" fill=\"#bbbbbb\"/><text x=\"{:.0f}\" y=\"{:.0f}\">a move of the cart</text>\n",
                     lx, legend_top + 4, lx + 16, legend_top + 10);
  if (!chart.cells.empty()) {
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"13\">the block from above: each cell in its robot's colour (x to the right, y up)</text>\n",
                       kLeft, map_top - 8);
    for (const ChartCell& c : chart.cells) {
      const double side = pitch * map_scale;
      const double x = kLeft + (c.at.x_mm - min_x) * map_scale, y = map_top + (max_y - c.at.y_mm) * map_scale;
      const char* colour = c.row < 0 ? "#eeeeee" : kPalette[static_cast<size_t>(c.row) % kColours];
      svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\" stroke=\"white\"><title>{}: {}</title></rect>"
                         "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"9\">{}</text>\n",
                         x, y, side, side, colour, xml_escaped(c.name), c.row < 0 ? "not planned" : xml_escaped(chart.rows[c.row].system),
                         x + side / 2, y + side / 2 + 3, xml_escaped(c.name));
    }
    // Which colour is which robot.
    double rx = kLeft;
    const double ry = map_top + (max_y - min_y + pitch) * map_scale + 14;
    for (size_t r = 0; r < chart.rows.size(); ++r) {
      svg += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{:.0f}\" y=\"{:.0f}\">{}</text>\n",
                         rx, ry, kPalette[r % kColours], rx + 16, ry + 10, xml_escaped(chart.rows[r].system));
      rx += 30 + 6.5 * static_cast<double>(chart.rows[r].system.size());
    }
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace weldc
