#include "compiler/calibrate/measurements.h"
#include "compiler/front/numbers.h"

#include <charconv>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "compiler/front/csv.h"

namespace weldc {
namespace {

const std::vector<std::string> kColumns = {"plane", "value_mm", "j1", "j2", "j3", "j4", "j5", "j6"};
const std::vector<std::string> kJigColumns = {"plane", "value_mm", "x_min", "y_min", "z_min",
                                              "x_max", "y_max", "z_max", "approach"};

// A table of named columns, each once and no others, in any order; rows with the wrong
// number of fields are reported and left out. Cells are read with errors at their place.
class Table {
 public:
  Table(const SourceManager& sources, int source, Diagnostics& diags, std::vector<std::string> columns)
      : source_(source), diags_(diags), columns_(std::move(columns)) {
    const int errors = diags.error_count();
    std::string list;
    for (const std::string& c : columns_) list += (list.empty() ? "" : ",") + c;
    const std::vector<CsvRow> rows = split_csv(sources.file(source), source, diags);
    if (diags.error_count() > errors) return;
    if (rows.empty()) {
      diags.error(DiagId::E0601, {source, 0, 0}, fmt::format("the table is empty: it needs the header {}", list));
      return;
    }
    const CsvRow& header = rows.front();
    for (size_t c = 0; c < header.cells.size(); ++c) {
      const CsvCell& cell = header.cells[c];
      if (std::find(columns_.begin(), columns_.end(), cell.text) == columns_.end()) {
        Diagnostic& d = diags.error(DiagId::E0600, span(cell), fmt::format("'{}' is not a column of this table", cell.text));
        if (auto near = closest(cell.text, columns_)) d.help = fmt::format("did you mean '{}'?", *near);
        d.notes.push_back("the columns are " + list);
      } else if (!column_.emplace(cell.text, c).second) {
        diags.error(DiagId::E0600, span(cell), fmt::format("column '{}' is given twice", cell.text));
      }
    }
    for (const std::string& name : columns_) {
      if (!column_.count(name)) {
        diags.error(DiagId::E0601, {source, header.begin, header.end}, fmt::format("the header has no '{}' column", name))
            .notes.push_back("the columns are " + list);
      }
    }
    if (diags.error_count() > errors) return;
    ok_ = true;
    for (size_t r = 1; r < rows.size(); ++r) {
      if (rows[r].cells.size() == header.cells.size()) {
        rows_.push_back(rows[r]);
      } else {
        diags.error(DiagId::E0600, {source, rows[r].begin, rows[r].end},
                    fmt::format("this row has {} fields; the header has {}", rows[r].cells.size(), header.cells.size()));
      }
    }
  }

  bool ok() const { return ok_; }
  const std::vector<CsvRow>& rows() const { return rows_; }
  const CsvCell& cell(const CsvRow& row, const std::string& name) const { return row.cells[column_.at(name)]; }
  Span span(const CsvCell& c) const { return {source_, c.begin, std::max(c.end, c.begin + 1)}; }

  std::optional<double> number(const CsvRow& row, const std::string& name) {
    const CsvCell& c = cell(row, name);
    std::string why;
    const auto v = read_number(c.text, &why);
    if (!v) diags_.error(DiagId::E0602, span(c), fmt::format("{} ({})", why, name));
    return v;
  }
  // x, y or z, as 0, 1, 2.
  std::optional<int> plane(const CsvRow& row) {
    const CsvCell& c = cell(row, "plane");
    if (c.text.size() == 1 && std::string_view("xyz").find(c.text[0]) != std::string_view::npos) return c.text[0] - 'x';
    diags_.error(DiagId::E0602, span(c), fmt::format("the plane must be x, y or z, not '{}'", c.text))
        .notes.push_back("the axis normal to the face: x for a face where the tip's x is known");
    return std::nullopt;
  }

 private:
  int source_;
  Diagnostics& diags_;
  std::vector<std::string> columns_;
  std::map<std::string, size_t> column_;
  std::vector<CsvRow> rows_;
  bool ok_ = false;
};

}  // namespace

std::optional<std::vector<MeasuredTouch>> read_measurements(const SourceManager& sources, int source,
                                                            const RobotModel& robot, Diagnostics& diags) {
  const int errors = diags.error_count();
  Table table(sources, source, diags, kColumns);
  if (!table.ok()) return std::nullopt;
  std::vector<MeasuredTouch> out;
  std::map<std::array<double, kAxes + 2>, const CsvRow*> first_row;
  std::map<const CsvRow*, std::vector<const CsvRow*>> repeats;  // a touch's first row: its repeats
  std::vector<const CsvRow*> repeated;                          // first rows with repeats, in order
  for (const CsvRow& row : table.rows()) {
    MeasuredTouch t;
    t.line = row.line;
    const auto plane = table.plane(row);
    const auto value = table.number(row, "value_mm");
    bool ok = plane && value;
    // As the pendant recorded them: the controller's values.
    Joints recorded;
    for (int i = 0; i < kAxes && ok; ++i) {
      const std::string name = fmt::format("j{}", i + 1);
      const auto degrees = table.number(row, name);
      if (!degrees) {
        ok = false;
        break;
      }
      recorded[i] = deg(*degrees);
      if (!robot.limits[i].contains(recorded[i])) {
        diags.error(DiagId::E0303, table.span(table.cell(row, name)),
                    fmt::format("joint {} at {:g} deg is outside the range of '{}', {:g} .. {:g} deg", i + 1, *degrees,
                                robot.name, to_deg(robot.limits[i].min), to_deg(robot.limits[i].max)));
        ok = false;
      }
    }
    if (!ok) continue;
    t.touch.joints = robot.controller.to_model(recorded);
    t.touch.axis = *plane;
    t.touch.value_mm = *value;
    // A row copied twice would pass for two measurements and make the fit look surer than it is.
    std::array<double, kAxes + 2> key{static_cast<double>(t.touch.axis), t.touch.value_mm};
    for (int i = 0; i < kAxes; ++i) key[i + 2] = t.touch.joints[i];
    const auto [first, inserted] = first_row.try_emplace(key, &row);
    if (!inserted) {
      auto& again = repeats[first->second];
      if (again.empty()) repeated.push_back(first->second);
      again.push_back(&row);
      continue;
    }
    out.push_back(t);
  }
  // One error a repeated touch, however many times it is pasted.
  for (const CsvRow* row : repeated) {
    const std::vector<const CsvRow*>& again = repeats[row];
    Diagnostic& d = diags.error(DiagId::E0604, table.span(table.cell(*again[0], "plane")),
                                fmt::format("this touch is line {}'s again: the same face, value and joints", row->line));
    d.secondary.push_back({table.span(table.cell(*row, "plane")), "the first"});
    if (again.size() > 1) {
      std::string lines;
      for (size_t i = 0; i < again.size() && i < 5; ++i) lines += fmt::format("{}{}", i ? ", " : "", again[i]->line);
      if (again.size() > 5) lines += fmt::format(" ... {}", again.back()->line);
      d.notes.push_back(fmt::format("it is given {} times in all: on lines {} again", again.size() + 1, lines));
    }
    d.notes.push_back("a repeated row would count as another, independent measurement: remove it, or measure again");
  }
  if (diags.error_count() > errors) return std::nullopt;
  return out;
}

std::optional<std::vector<JigFace>> read_jig(const SourceManager& sources, int source, Diagnostics& diags) {
  const int errors = diags.error_count();
  Table table(sources, source, diags, kJigColumns);
  if (!table.ok()) return std::nullopt;
  std::vector<JigFace> out;
  for (const CsvRow& row : table.rows()) {
    JigFace face;
    const auto plane = table.plane(row);
    const auto value = table.number(row, "value_mm");
    bool ok = plane && value;
    for (int k = 0; k < 3 && ok; ++k) {
      const auto lo = table.number(row, fmt::format("{}_min", "xyz"[k]));
      const auto hi = table.number(row, fmt::format("{}_max", "xyz"[k]));
      ok = lo && hi;
      if (ok) {
        face.lo[k] = *lo;
        face.hi[k] = *hi;
      }
    }
    const CsvCell& approach = table.cell(row, "approach");
    if (approach.text != "+" && approach.text != "-") {
      diags.error(DiagId::E0602, table.span(approach), fmt::format("the approach must be + or -, not '{}'", approach.text))
          .notes.push_back("+: the torch moves toward +plane to touch the face");
      ok = false;
    }
    if (!ok) continue;
    face.axis = *plane;
    face.value_mm = *value;
    face.approach = approach.text == "+" ? 1 : -1;
    out.push_back(face);
  }
  if (out.empty() && diags.error_count() == errors) {
    diags.error(DiagId::E0601, {source, 0, 0}, "the jig has no faces: a row a face");
  }
  if (diags.error_count() > errors) return std::nullopt;
  return out;
}

std::string measurement_table(const std::vector<PlaneTouch>& touches, const JointConvention& counted) {
  std::string csv = "plane,value_mm,j1,j2,j3,j4,j5,j6\n";
  for (const PlaneTouch& t : touches) {
    csv += fmt::format("{},{:.4f}", "xyz"[t.axis], t.value_mm);
    const Joints recorded = counted.to_controller(t.joints);
    for (int i = 0; i < kAxes; ++i) csv += fmt::format(",{:.5f}", to_deg(recorded[i]));
    csv += "\n";
  }
  return csv;
}

}  // namespace weldc
