#include "compiler/front/csv_manifest.h"
#include "compiler/front/numbers.h"

#include <charconv>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "compiler/front/csv.h"
#include "compiler/front/units.h"

namespace weldc {
namespace {

bool is_word(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

class Reader {
 public:
  Reader(const SourceFile& file, int source, Diagnostics& diags) : file_(file), source_(source), diags_(diags) {}

  std::optional<ast::File> read() {
    const int errors = diags_.error_count();
    std::vector<CsvRow> rows = split_csv(file_, source_, diags_);
    if (diags_.error_count() > errors) return std::nullopt;
    if (rows.empty()) {
      diags_.error(DiagId::E0601, {source_, 0, 0}, "the table is empty: it needs a header and a row a section");
      return std::nullopt;
    }
    if (!read_header(rows.front())) return std::nullopt;
    ast::Block block;
    block.name = {std::filesystem::path(file_.path()).stem().string(), {source_, 0, 0}};
    block.header = span(rows.front().begin, rows.front().end);
    for (const Column& c : columns_) {
      if (!is_fixed_column(c.name)) {
        block.columns.push_back({c.name, c.unit, c.unit_span});
      }
    }
    for (size_t r = 1; r < rows.size(); ++r) {
      if (auto s = section(rows[r], block.cells)) block.sections.push_back(std::move(*s));
    }
    if (diags_.error_count() > errors) return std::nullopt;
    ast::File out;
    out.source = source_;
    out.declarations.emplace_back(std::move(block));
    return out;
  }

 private:
  Span span(uint32_t begin, uint32_t end) const { return {source_, begin, end}; }


  bool read_header(const CsvRow& header) {
    bool ok = true;
    std::map<std::string, Span> seen;
    for (size_t c = 0; c < header.cells.size(); ++c) {
      const CsvCell& cell = header.cells[c];
      std::string name = cell.text;
      std::string unit;
      Span unit_span;
      uint32_t name_end = cell.end;
      if (const size_t open = name.find('['); open != std::string::npos) {
        const size_t close = name.find(']', open);
        if (close == std::string::npos || close + 1 != name.size()) {
          diags_.error(DiagId::E0600, span(cell.begin + open, cell.end), "a unit in the header is written [unit] at the end");
          ok = false;
          continue;
        }
        unit = name.substr(open + 1, close - open - 1);
        unit_span = span(cell.begin + open + 1, cell.begin + close);
        name = name.substr(0, open);
        while (!name.empty() && name.back() == ' ') name.pop_back();
        name_end = cell.begin + static_cast<uint32_t>(name.size());
        if (!find_unit(unit)) {
          diags_.error(DiagId::E0300, unit_span, fmt::format("unknown unit '{}'", unit));
          ok = false;
        }
      }
      if (!is_word(name)) {
        diags_.error(DiagId::E0600, span(cell.begin, cell.end), fmt::format("'{}' is not a column name", cell.text));
        ok = false;
        continue;
      }
      const Span where = span(cell.begin, name_end);
      if (const auto [it, inserted] = seen.emplace(name, where); !inserted) {
        Diagnostic& d = diags_.error(DiagId::E0201, where, fmt::format("column '{}' is there twice", name));
        d.secondary.push_back({it->second, "first here"});
        ok = false;
        continue;
      }
      columns_.push_back({name, unit, where, unit_span});
    }
    for (const char* required : {"section", "type", "robot"}) {
      if (!seen.count(required)) {
        diags_.error(DiagId::E0601, span(header.begin, header.end), fmt::format("the header has no '{}' column", required))
            .help = "the header names section, type, robot, optionally program and cell, then the parameters";
        ok = false;
      }
    }
    // A cell's place comes with it: the columns cell, cell_x and cell_y go together.
    const bool any_cell = seen.count("cell") || seen.count("cell_x") || seen.count("cell_y");
    for (const char* needed : {"cell", "cell_x", "cell_y"}) {
      if (any_cell && !seen.count(needed)) {
        diags_.error(DiagId::E0601, span(header.begin, header.end), fmt::format("the header has no '{}' column", needed))
            .help = "a table with cells has the columns cell, cell_x and cell_y: each row's cell and where it is in the block";
        ok = false;
      }
    }
    return ok;
  }

  std::optional<ast::Name> word(const CsvCell& cell, const char* what) {
    if (is_word(cell.text)) return ast::Name{cell.text, span(cell.begin, cell.end)};
    diags_.error(DiagId::E0602, span(cell.begin, std::max(cell.end, cell.begin + 1)),
                 cell.text.empty() ? fmt::format("no {} in this row", what) : fmt::format("'{}' is not a {} name", cell.text, what));
    return std::nullopt;
  }

  // "640", "640 mm", "12.5mm": the number, and the unit if the cell has one.
  ast::ExprPtr number(const CsvCell& cell, const std::string& header_unit) {
    std::string why;
    const std::optional<ReadNumber> read = read_number_prefix(cell.text, &why);
    if (!read) {
      diags_.error(DiagId::E0602, span(cell.begin, cell.end), why);
      return nullptr;
    }
    const double value = read->value;
    const size_t number_end = read->length;
    // "320,5": a spreadsheet's decimal comma, which would read as 320 in the unit ",5".
    if (number_end + 1 < cell.text.size() && cell.text[number_end] == ',' &&
        std::isdigit(static_cast<unsigned char>(cell.text[number_end + 1]))) {
      std::string point = cell.text;
      point[number_end] = '.';
      Diagnostic& d = diags_.error(DiagId::E0602, span(cell.begin, cell.end),
                                   fmt::format("'{}' is not a number: weldc reads no decimal comma", cell.text));
      const bool has_unit = point.find_first_not_of("0123456789.+-") != std::string::npos;
      d.help = fmt::format("write '{}'", has_unit || header_unit.empty() ? point : point + " " + header_unit);
      return nullptr;
    }
    const size_t unit_start = std::min(cell.text.find_first_not_of(' ', number_end), cell.text.size());
    const std::string unit = cell.text.substr(unit_start);
    auto e = std::make_unique<ast::Expr>();
    e->span = span(cell.begin, cell.end);
    ast::Number n{value, unit.empty() ? header_unit : unit, {}, cell.text.substr(0, number_end)};
    n.unit_span = unit.empty() ? e->span : span(cell.begin + static_cast<uint32_t>(unit_start), cell.end);
    e->node = std::move(n);
    return e;
  }

  // The columns that are not a section type's parameters.
  static bool is_fixed_column(const std::string& name) {
    return name == "section" || name == "type" || name == "robot" || name == "program" || name == "cell" || name == "cell_x" ||
           name == "cell_y" || name == "order";
  }

  // The section of `row`; its cell declared in `cells` the first time a row names it, with its
  // place (later rows must give the same place).
  std::optional<ast::BlockSection> section(const CsvRow& row, std::vector<ast::Cell>& cells) {
    if (row.cells.size() != columns_.size()) {
      const uint32_t at = row.cells.size() > columns_.size() ? row.cells[columns_.size()].begin : row.end;
      diags_.error(DiagId::E0600, span(at, std::max(at + 1, row.end)),
                   fmt::format("this row has {} fields, the header {}", row.cells.size(), columns_.size()));
      return std::nullopt;
    }
    ast::BlockSection s;
    s.span = span(row.begin, row.end);
    s.values.span = s.span;
    bool ok = true;
    for (size_t c = 0; c < columns_.size(); ++c) {
      const Column& column = columns_[c];
      const CsvCell& cell = row.cells[c];
      if (column.name == "section" || column.name == "type" || column.name == "robot") {
        auto n = word(cell, column.name == "section" ? "section" : column.name == "type" ? "section type" : "robot system");
        if (!n) {
          ok = false;
        } else {
          (column.name == "section" ? s.id : column.name == "type" ? s.type : s.robot) = std::move(*n);
        }
      } else if (column.name == "program") {
        if (cell.text.empty()) continue;
        if (auto n = word(cell, "program")) s.program = std::move(*n); else ok = false;
      } else if (column.name == "cell") {
        if (cell.text.empty()) continue;
        if (auto n = word(cell, "cell")) s.cell = std::move(*n); else ok = false;
      } else if (column.name == "cell_x" || column.name == "cell_y") {
        continue;  // read with the cell, below
      } else if (column.name == "order") {
        // Its place in its robot's order (weldc plan writes it); the cell's place kept where it
        // is empty, for the plan to write into.
        s.order_span = span(cell.begin, cell.end);
        if (cell.text.empty()) continue;
        int place = 0;
        const auto [end, ec] = std::from_chars(cell.text.data(), cell.text.data() + cell.text.size(), place);
        if (ec != std::errc() || end != cell.text.data() + cell.text.size()) {
          diags_.error(DiagId::E0602, span(cell.begin, cell.end),
                       fmt::format("'{}' is not a place in an order: a whole number, 1 or more", cell.text));
          ok = false;
          continue;
        }
        s.order = place;
      } else if (!cell.text.empty()) {  // an empty cell: the parameter's default
        ast::ExprPtr value = number(cell, column.unit);
        if (!value) {
          ok = false;
          continue;
        }
        s.values.items.push_back({ast::Name{column.name, column.span}, std::move(value), nullptr, {}});
      }
    }
    if (!ok) return std::nullopt;
    if (s.cell && !cell_place(row, *s.cell, cells)) return std::nullopt;
    return s;
  }

  // The place `row` gives its cell `name`: the cell declared with it, or checked against the
  // place the first row naming it gave.
  bool cell_place(const CsvRow& row, const ast::Name& name, std::vector<ast::Cell>& cells) {
    ast::Fields position;
    position.span = span(row.begin, row.end);
    for (size_t c = 0; c < columns_.size(); ++c) {
      const Column& column = columns_[c];
      if (column.name != "cell_x" && column.name != "cell_y") continue;
      const CsvCell& cell = row.cells[c];
      if (cell.text.empty()) {
        diags_.error(DiagId::E0602, span(cell.begin, std::max(cell.end, cell.begin + 1)),
                     fmt::format("no {} for cell '{}' in this row", column.name, name.text));
        return false;
      }
      ast::ExprPtr value = number(cell, column.unit);
      if (!value) return false;
      position.items.push_back({ast::Name{column.name == "cell_x" ? "x" : "y", column.span}, std::move(value), nullptr, {}});
    }
    const auto first = std::find_if(cells.begin(), cells.end(), [&](const ast::Cell& c) { return c.name.text == name.text; });
    if (first == cells.end()) {
      cells.push_back({name, std::move(position), span(row.begin, row.end)});
      return true;
    }
    for (size_t i = 0; i < position.items.size(); ++i) {
      const auto& given = std::get<ast::Number>(position.items[i].value->node);
      const auto& before = std::get<ast::Number>(first->position.items[i].value->node);
      if (given.value == before.value && given.unit == before.unit) continue;
      Diagnostic& d = diags_.error(DiagId::E0201, position.items[i].value->span,
                                   fmt::format("cell '{}' is given another place than where it was first", name.text));
      d.secondary.push_back({first->position.items[i].value->span, "first given here"});
      d.help = "every row of a cell gives it the same cell_x and cell_y";
      return false;
    }
    return true;
  }

  struct Column {
    std::string name, unit;
    Span span, unit_span;
  };

  const SourceFile& file_;
  int source_;
  Diagnostics& diags_;
  std::vector<Column> columns_;
};

}  // namespace

std::optional<ast::File> parse_csv_manifest(const SourceManager& sources, int source, Diagnostics& diags) {
  return Reader(sources.file(source), source, diags).read();
}

}  // namespace weldc
