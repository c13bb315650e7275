#include "compiler/front/format.h"

#include <algorithm>
#include <functional>
#include <limits>

#include <fmt/format.h>

#include "compiler/front/parse.h"

namespace weldc {

std::string quoted(std::string_view value) {
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

namespace {

constexpr int kIndent = 2;
// The table of a program's teaching points (whose rows start with each point's own name).
constexpr const char* kTeachTable = "teach";

// One line of the output before alignment. A row of a table (consecutive lines with the
// same non-empty `table`, indent and number of cells) has its cells padded to the widest of
// their column; any other line is its cells joined by spaces.
struct Line {
  enum class Kind { kCode, kComment, kEmpty };
  Kind kind = Kind::kCode;
  int indent = 0;
  std::vector<std::string> cells;
  std::string table;
  std::string comment;  // a comment trailing the code, aligned with those of the lines around
};

// Columns are counted in characters, as an editor shows them, not in bytes.
size_t width(std::string_view text) {
  return static_cast<size_t>(std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string with_unit(std::string text, const std::string& unit) {
  return unit.empty() ? text : text + ' ' + unit;
}

std::string expr(const ast::Expr& e);

std::string joined(const std::vector<ast::ExprPtr>& items) {
  std::string out;
  for (const ast::ExprPtr& item : items) out += (out.empty() ? "" : ", ") + expr(*item);
  return out;
}

// Groups are List nodes in the tree, so an expression prints as it was parsed with no
// precedence to restore.
std::string expr(const ast::Expr& e) {
  return std::visit(
      [](const auto& n) -> std::string {
        using T = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<T, ast::Number>) {
          return with_unit(n.text, n.unit);
        } else if constexpr (std::is_same_v<T, ast::List>) {
          return with_unit("(" + joined(n.items) + ")", n.unit);
        } else if constexpr (std::is_same_v<T, ast::Call>) {
          return with_unit(n.function.text + "(" + joined(n.args) + ")", n.unit);
        } else if constexpr (std::is_same_v<T, ast::Reference>) {
          return n.name;
        } else if constexpr (std::is_same_v<T, ast::String>) {
          return quoted(n.value);
        } else if constexpr (std::is_same_v<T, ast::Member>) {
          return expr(*n.object) + "." + n.field.text;
        } else if constexpr (std::is_same_v<T, ast::Unary>) {
          return std::string(1, n.op) + expr(*n.operand);
        } else {
          static_assert(std::is_same_v<T, ast::Binary>);
          return expr(*n.lhs) + " " + n.op + " " + expr(*n.rhs);
        }
      },
      e.node);
}

std::string field(const ast::Field& f) {
  if (!f.value) return f.key.text;
  return f.key.text + " = " + expr(*f.value) + (f.high ? " .. " + expr(*f.high) : "");
}

std::string described(std::string text, const std::string& description) {
  return description.empty() ? text : text + ' ' + quoted(description);
}

class Printer {
 public:
  Printer(const ast::File& file, const SourceFile& source) : file_(file), source_(source) {}

  std::string print() {
    // Imports and declarations in the order they were written: the comments are printed in
    // the order of the source, so an import moved ahead of a declaration would take that
    // declaration's comments with it. One empty line before each declaration, and before an
    // import that follows one.
    struct TopLevel {
      uint32_t begin;
      const ast::Import* import;
      const ast::Declaration* declaration;
    };
    std::vector<TopLevel> order;
    for (const ast::Import& i : file_.imports) order.push_back({i.span.begin, &i, nullptr});
    for (const ast::Declaration& d : file_.declarations) order.push_back({declaration_span(d).begin, nullptr, &d});
    std::stable_sort(order.begin(), order.end(), [](const TopLevel& a, const TopLevel& b) { return a.begin < b.begin; });
    bool after_declaration = false;
    for (const TopLevel& item : order) {
      if (item.import) {
        if (after_declaration) pending_empty_ = true;
        code(item.import->span, {"import " + (item.import->stdlib ? item.import->target : quoted(item.import->target))});
        after_declaration = false;
      } else {
        if (&item != &order.front()) pending_empty_ = true;
        std::visit([&](const auto& decl) { declaration(decl); }, *item.declaration);
        after_declaration = true;
      }
    }
    leading(std::numeric_limits<uint32_t>::max(), true);
    return render();
  }

 private:
  static Span declaration_span(const ast::Declaration& d) {
    return std::visit([](const auto& decl) { return decl.span; }, d);
  }

  int line_of(uint32_t offset) const { return source_.line_column(offset).line; }

  // The trivia before `before`: a comment on the line the last code ended on trails it; any
  // other is a line of its own. Empty lines count only between lines (one kept for many)
  // and only when `empty_lines` (not inside an item printed on one line).
  void leading(uint32_t before, bool empty_lines) {
    for (; next_ < file_.trivia.size() && file_.trivia[next_].span.begin < before; ++next_) {
      const ast::Trivia& t = file_.trivia[next_];
      if (t.kind == ast::Trivia::Kind::kEmptyLine) {
        if (empty_lines && started_) pending_empty_ = true;
        continue;
      }
      if (last_code_ && lines_[*last_code_].comment.empty() && line_of(t.span.begin) == last_code_line_) {
        lines_[*last_code_].comment = t.text;
        continue;
      }
      push_pending_empty();
      lines_.push_back({Line::Kind::kComment, indent_, {t.text}, "", ""});
      last_code_.reset();
      started_ = true;
    }
  }

  void push_pending_empty() {
    if (pending_empty_ && started_) lines_.push_back({Line::Kind::kEmpty, 0, {}, "", ""});
    pending_empty_ = false;
  }

  // A line of code for the item at `span`: the comments inside the item come before it.
  void code(Span span, std::vector<std::string> cells, std::string table = "") {
    leading(span.begin, true);
    leading(span.end, false);
    push_pending_empty();
    lines_.push_back({Line::Kind::kCode, indent_, std::move(cells), std::move(table), ""});
    last_code_ = lines_.size() - 1;
    last_code_line_ = line_of(span.end > span.begin ? span.end - 1 : span.begin);
    started_ = true;
  }

  // `head {`, the items `body` prints, `}`; `head {}` when there are none and no comment
  // inside. `span` is the whole construct's, its last byte the closing brace.
  void braced(Span span, const std::string& head, bool empty, const std::function<void()>& body) {
    // The trivia are in source order: look only at those inside the span.
    auto t = std::lower_bound(file_.trivia.begin(), file_.trivia.end(), span.begin,
                              [](const ast::Trivia& x, uint32_t at) { return x.span.begin < at; });
    bool has_comment = false;
    for (; t != file_.trivia.end() && t->span.begin < span.end && !has_comment; ++t) {
      has_comment = t->kind == ast::Trivia::Kind::kComment;
    }
    if (empty && !has_comment) {
      code(span, {head + " {}"});
      return;
    }
    code({span.file, span.begin, span.begin}, {head + " {"});
    indent_ += kIndent;
    started_ = false;
    body();
    leading(span.end - 1, true);
    pending_empty_ = false;
    indent_ -= kIndent;
    code({span.file, span.end - 1, span.end}, {"}"});
  }

  // `head { a = 1, b = 2 } tail` as a row of the table of its kind and keys: rows one after
  // another with the same keys line up their opening braces and their fields.
  // `kind` names the table (default: the head's first word).
  void fields_row(Span span, const std::string& head, const ast::Fields& fields, const std::string& tail = "",
                  const std::string& kind = "") {
    const std::string end = tail.empty() ? "}" : "} " + tail;
    if (fields.items.empty()) {
      code(span, {head + " {" + end});
      return;
    }
    std::vector<std::string> cells = {head};
    std::string table = (kind.empty() ? head.substr(0, head.find(' ')) : kind) + "|";
    for (size_t i = 0; i < fields.items.size(); ++i) {
      cells.push_back((i == 0 ? "{ " : "") + field(fields.items[i]) + (i + 1 < fields.items.size() ? "," : " " + end));
      table += fields.items[i].key.text + ",";
    }
    code(span, std::move(cells), std::move(table));
  }

  // --- declarations

  void declaration(const ast::Robot& r) {
    std::string head = "robot " + r.name.text;
    if (r.system) {
      const ast::SystemHeader& h = *r.system;
      head = fmt::format("system {} : {} calibrated {} from {}", r.name.text, h.model.text, h.date, quoted(h.source));
    }
    // The robot's items, which the tree keeps by kind, in the order they were written.
    std::vector<std::pair<uint32_t, std::function<void()>>> items;
    for (const ast::Numbered& l : r.links) {
      items.emplace_back(l.span.begin, [&] { fields_row(l.span, fmt::format("link {}", l.number), l.fields); });
    }
    for (const ast::Numbered& j : r.joints) {
      items.emplace_back(j.span.begin, [&] {
        fields_row(j.span, fmt::format("joint {}{}", j.number, j.assumed ? " assumed" : ""), j.fields);
      });
    }
    for (const ast::Volume& v : r.volumes) {
      items.emplace_back(v.span.begin, [&] {
        const std::string part = v.part == ast::Volume::Part::kLink    ? fmt::format("link {}", v.link)
                                 : v.part == ast::Volume::Part::kTorch ? "torch"
                                                                       : "cart";
        fields_row(v.span, fmt::format("volume {}{}", part, v.assumed ? " assumed" : ""), v.fields);
      });
    }
    for (const ast::Mesh& m : r.meshes) {
      items.emplace_back(m.span.begin, [&] {
        fields_row(m.span, m.link == 0 ? std::string("mesh base") : fmt::format("mesh link {}", m.link), m.fields);
      });
    }
    for (const ast::HomePosition& h : r.homes) {
      items.emplace_back(h.span.begin, [&] { code(h.span, {fmt::format("home {} = {}", h.number, expr(*h.joints))}); });
    }
    for (const ast::CovarianceRow& c : r.covariance) {
      items.emplace_back(c.span.begin, [&] { code(c.span, {fmt::format("covariance {} = {}", c.parameter.text, expr(*c.row))}); });
    }
    for (const ast::ControllerAddress& c : r.controllers) {
      items.emplace_back(c.span.begin, [&] { fields_row(c.span, "controller", c.fields); });
    }
    for (const ast::Field& p : r.properties) {
      items.emplace_back(p.span.begin, [&] { code(p.span, {field(p)}); });
    }
    std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    braced(r.span, described(head, r.description), items.empty(), [&] {
      for (const auto& item : items) item.second();
    });
  }

  void declaration(const ast::Section& s) {
    braced(s.span, described("section " + s.name.text, s.description), s.items.empty(), [&] {
      for (const ast::SectionItem& item : s.items) std::visit([&](const auto& i) { section_item(i); }, item);
    });
  }

  void section_item(const ast::Param& p) {
    code(p.span,
         {"param " + p.name.text, ": " + p.dimension.text,
          p.low ? "in " + expr(*p.low) + " .. " + expr(*p.high) : "",
          p.default_value ? "= " + expr(*p.default_value) : "", p.description.empty() ? "" : quoted(p.description)},
         "param");
  }
  void section_item(const ast::Let& l) { code(l.span, {"let " + l.name.text + " = " + expr(*l.value)}); }
  void section_item(const ast::Require& r) {
    code(r.span, {described("require " + expr(*r.condition), r.message)});
  }
  void section_item(const ast::Plate& p) { code(p.span, {"plate " + p.name.text + " = " + expr(*p.shape)}); }
  void section_item(const ast::Point& p) { code(p.span, {"point " + p.name.text + " = " + expr(*p.position)}); }

  void declaration(const ast::Rules& r) {
    braced(r.span, "rules for " + r.section.text, r.items.empty(), [&] {
      for (const ast::RulesItem& item : r.items) std::visit([&](const auto& i) { section_item(i); }, item);
    });
  }

  void teach_points(const std::vector<ast::TeachPoint>& points) {
    for (const ast::TeachPoint& t : points) {
      code(t.span, {t.name.text, t.at ? "at " + t.at->text : "fixed", t.joints ? expr(*t.joints) : ""}, kTeachTable);
    }
  }

  void declaration(const ast::Program& p) {
    std::vector<std::pair<uint32_t, std::function<void()>>> items;
    if (p.proven_on) {
      items.emplace_back(p.proven_span.begin, [&] { fields_row(p.proven_span, "proven on", *p.proven_on); });
    }
    if (p.taught_on) {
      items.emplace_back(p.taught_span.begin, [&] { code(p.taught_span, {"taught on " + p.taught_on->text}); });
    }
    if (p.teach_span.valid()) {
      items.emplace_back(p.teach_span.begin, [&] {
        braced(p.teach_span, "teach", p.teach.empty(), [&] { teach_points(p.teach); });
      });
    }
    for (const ast::TeachVariant& v : p.variants) {
      items.emplace_back(v.span.begin, [&] {
        braced(v.span, "teach on " + v.robot.text, v.points.empty(), [&] { teach_points(v.points); });
      });
    }
    for (const ast::Condition& c : p.conditions) {
      items.emplace_back(c.span.begin, [&] { fields_row(c.span, "condition " + c.name.text, c.fields); });
    }
    if (p.do_span.valid()) {
      items.emplace_back(p.do_span.begin, [&] {
        braced(p.do_span, "do", p.body.empty(), [&] {
          for (const ast::Instruction& in : p.body) code(in.span, {instruction(in)});
        });
      });
    }
    std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    braced(p.span, described("program " + p.name.text + " for " + p.section.text, p.description), items.empty(),
           [&] {
             for (const auto& item : items) item.second();
           });
  }

  static std::string speed(const ast::ExprPtr& s) { return s ? "speed " + expr(*s) : "weave"; }
  static std::string pl(const std::optional<int>& n) { return n ? fmt::format(" pl {}", *n) : ""; }

  static std::string instruction(const ast::Instruction& in) {
    return std::visit(
        [](const auto& op) -> std::string {
          using T = std::decay_t<decltype(op)>;
          if constexpr (std::is_same_v<T, ast::Home>) {
            return fmt::format("home {} {}", op.number, speed(op.speed));
          } else if constexpr (std::is_same_v<T, ast::MoveJ>) {
            return "movej " + op.target.text + " " + speed(op.speed) + pl(op.pl);
          } else if constexpr (std::is_same_v<T, ast::MoveL>) {
            return "movel " + op.target.text + " " + speed(op.speed) + pl(op.pl);
          } else if constexpr (std::is_same_v<T, ast::MoveC>) {
            return "movec " + op.via.text + " " + op.target.text + " " + speed(op.speed);
          } else if constexpr (std::is_same_v<T, ast::IMov>) {
            return "imov " + expr(*op.offset) + " " + speed(op.speed);
          } else if constexpr (std::is_same_v<T, ast::Touch>) {
            return fmt::format("touch {}{} {} within {} -> {}", op.sign, op.axis, speed(op.speed), expr(*op.within),
                               op.result.text);
          } else if constexpr (std::is_same_v<T, ast::GetP>) {
            return "getp " + op.result.text;
          } else if constexpr (std::is_same_v<T, ast::ArcOn>) {
            return "arc on " + op.condition.text;
          } else {
            static_assert(std::is_same_v<T, ast::ArcOff>);
            return op.end ? fmt::format("arc off end {}", *op.end) : "arc off";
          }
        },
        in.op);
  }

  void declaration(const ast::Block& b) {
    // Cells and sections in the order written.
    std::vector<std::pair<uint32_t, std::function<void()>>> items;
    for (const ast::Cell& c : b.cells) {
      items.emplace_back(c.span.begin, [&] { fields_row(c.span, "cell " + c.name.text, c.position, "", "cell"); });
    }
    if (b.moves) items.emplace_back(b.moves_span.begin, [&] { fields_row(b.moves_span, "moves", *b.moves); });
    for (const ast::Precedence& p : b.precedences) {
      items.emplace_back(p.span.begin, [&] { code(p.span, {"weld " + p.first.text + " before " + p.then.text}); });
    }
    for (const ast::BlockSection& s : b.sections) {
      // The rows of one section type, one after another, line up.
      items.emplace_back(s.span.begin, [&] {
        fields_row(s.span, "section " + s.id.text + " : " + s.type.text, s.values,
                   "robot " + s.robot.text + (s.program ? " program " + s.program->text : "") + (s.cell ? " cell " + s.cell->text : "") +
                       (s.order ? fmt::format(" order {}", *s.order) : ""),
                   "section " + s.type.text);
      });
    }
    std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    braced(b.span, described("block " + b.name.text, b.description), items.empty(), [&] {
      for (const auto& item : items) item.second();
    });
  }

  // --- alignment

  std::string render() {
    std::vector<std::string> text(lines_.size());
    for (size_t i = 0; i < lines_.size();) {
      size_t end = i + 1;
      if (!lines_[i].table.empty()) {
        while (end < lines_.size() && lines_[end].kind == Line::Kind::kCode && lines_[end].table == lines_[i].table &&
               lines_[end].indent == lines_[i].indent && lines_[end].cells.size() == lines_[i].cells.size()) {
          ++end;
        }
      }
      std::vector<size_t> widths(lines_[i].cells.size(), 0);
      for (size_t k = i; k < end; ++k) {
        for (size_t c = 0; c < widths.size(); ++c) widths[c] = std::max(widths[c], width(lines_[k].cells[c]));
      }
      for (size_t k = i; k < end; ++k) {
        std::string& out = text[k];
        for (size_t c = 0; c < widths.size(); ++c) {
          if (widths[c] == 0) continue;  // a column empty in every row takes no room
          if (!out.empty()) out += ' ';
          out += lines_[k].cells[c];
          if (c + 1 < widths.size()) out.append(widths[c] - width(lines_[k].cells[c]), ' ');
        }
        while (!out.empty() && out.back() == ' ') out.pop_back();
      }
      i = end;
    }
    // Trailing comments of consecutive lines of one kind (the same first word and indent:
    // lets, points, volumes; or rows of one teach table) line up two spaces after the longest.
    auto kind = [&](size_t k) {
      if (lines_[k].table == kTeachTable) return std::string_view(kTeachTable);
      return std::string_view(text[k]).substr(0, text[k].find(' '));
    };
    for (size_t i = 0; i < lines_.size();) {
      size_t end = i;
      size_t column = 0;
      while (end < lines_.size() && lines_[end].kind == Line::Kind::kCode && !lines_[end].comment.empty() &&
             lines_[end].indent == lines_[i].indent && kind(end) == kind(i)) {
        column = std::max(column, width(text[end]));
        ++end;
      }
      for (size_t k = i; k < end; ++k) {
        text[k].append(column + 2 - width(text[k]), ' ');
        text[k] += lines_[k].comment;
      }
      i = std::max(end, i + 1);
    }
    std::string out;
    for (size_t i = 0; i < lines_.size(); ++i) {
      if (lines_[i].kind == Line::Kind::kEmpty) {
        out += '\n';
        continue;
      }
      const std::string& body = lines_[i].kind == Line::Kind::kComment ? lines_[i].cells.front() : text[i];
      out.append(static_cast<size_t>(lines_[i].indent), ' ');
      out += body;
      out += '\n';
    }
    return out;
  }

  const ast::File& file_;
  const SourceFile& source_;
  std::vector<Line> lines_;
  size_t next_ = 0;               // the first trivia not printed yet
  int indent_ = 0;
  bool started_ = false;          // a line printed since the file or the body began
  bool pending_empty_ = false;    // an empty line to print before the next line
  std::optional<size_t> last_code_;  // the last line, if it is code a comment may trail
  int last_code_line_ = 0;        // the source line that code ended on
};

}  // namespace

std::string format(const ast::File& file, const SourceFile& source) { return Printer(file, source).print(); }

std::optional<std::string> format_source(const SourceManager& sources, int source, Diagnostics& diags) {
  const std::optional<ast::File> file = parse(sources, source, diags);
  if (!file) return std::nullopt;
  return format(*file, sources.file(source));
}

}  // namespace weldc
