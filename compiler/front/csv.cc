#include "compiler/front/csv.h"

namespace weldc {

std::vector<CsvRow> split_csv(const SourceFile& file, int source, Diagnostics& diags) {
  auto span = [&](uint32_t begin, uint32_t end) { return Span{source, begin, end}; };
  std::vector<CsvRow> rows;
  const std::string& text = file.text();
  for (int line = 1; line <= file.line_count(); ++line) {
    const uint32_t start = file.line_start(line);
    const std::string_view content = file.line(line);
    if (content.find_first_not_of(" \t") == std::string_view::npos) continue;
    CsvRow row;
    row.line = line;
    row.begin = start;
    row.end = start + static_cast<uint32_t>(content.size());
    uint32_t i = start;
    while (true) {
      CsvCell cell;
      while (i < row.end && (text[i] == ' ' || text[i] == '\t')) ++i;
      if (i < row.end && text[i] == '"') {
        const uint32_t open = i++;
        cell.begin = i;
        bool closed = false;
        while (i < row.end) {
          if (text[i] == '"') {
            if (i + 1 < row.end && text[i + 1] == '"') {
              cell.text += '"';
              i += 2;
              continue;
            }
            closed = true;
            break;
          }
          cell.text += text[i++];
        }
        cell.end = i;
        if (!closed) {
          diags.error(DiagId::E0600, span(open, open + 1), "this quoted field is not closed on its line");
          return {};
        }
        ++i;  // the closing quote
        while (i < row.end && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i < row.end && text[i] != ',') {
          diags.error(DiagId::E0600, span(i, i + 1), "expected ',' after a quoted field");
          return {};
        }
      } else {
        cell.begin = i;
        while (i < row.end && text[i] != ',') ++i;
        uint32_t end = i;
        while (end > cell.begin && (text[end - 1] == ' ' || text[end - 1] == '\t')) --end;
        cell.end = end;
        cell.text = text.substr(cell.begin, end - cell.begin);
      }
      row.cells.push_back(std::move(cell));
      if (i >= row.end) break;
      ++i;  // the comma
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace weldc
