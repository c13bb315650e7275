#include "compiler/lsp/names.h"

#include <algorithm>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "compiler/front/units.h"
#include "compiler/sema/scope.h"

namespace weldc {
namespace {

// The line a span starts on, without its indentation.
std::string line_of(const Workspace& ws, Span span) {
  const SourceFile& file = ws.sources().file(span.file);
  const std::string_view line = file.line(file.line_column(span.begin).line);
  const size_t start = line.find_first_not_of(" \t");
  return std::string(start == std::string_view::npos ? line : line.substr(start));
}

// P1 -> 1, P030 -> 30; not a P variable: none.
std::optional<int> p_variable_number(const std::string& name) {
  if (name.size() < 2 || name.size() > 4 || name[0] != 'P') return std::nullopt;
  int number = 0;
  for (size_t i = 1; i < name.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return std::nullopt;
    number = number * 10 + (name[i] - '0');
  }
  return number;
}

class Namer {
 public:
  Namer(const Workspace& ws, int source) : ws_(ws), source_(source) {}

  std::vector<NameUse> run() {
    const ast::File* file = ws_.file(source_);
    if (file == nullptr) return {};
    for (const ast::Declaration& decl : file->declarations) {
      std::visit([&](const auto& d) { visit(d); }, decl);
    }
    std::sort(uses_.begin(), uses_.end(), [](const NameUse& a, const NameUse& b) { return a.span.begin < b.span.begin; });
    return std::move(uses_);
  }

 private:
  using Declared = std::shared_ptr<const NamedDeclaration>;
  Declared declared(const ast::Name& name, std::string kind, std::vector<std::string> extra = {}) const {
    std::vector<std::string> lines = {line_of(ws_, name.span)};
    lines.insert(lines.end(), extra.begin(), extra.end());
    return std::make_shared<const NamedDeclaration>(NamedDeclaration{name.span, std::move(kind), std::move(lines)});
  }
  void use(Span span, const Declared& declaration) {
    if (span.file == source_) uses_.push_back({span, declaration});
  }

  void robot_use(const ast::Name& name) {
    if (const auto robot = ws_.robot(name.text)) use(name.span, robot_declaration(*robot.decl));
  }
  // Each robot's, section type's and program's declaration made once a file, however many
  // sections name it.
  const Declared& robot_declaration(const ast::Robot& r) {
    Declared& made = robots_[&r];
    if (made) return made;
    std::vector<std::string> links;
    for (const ast::Numbered& link : r.links) links.push_back(line_of(ws_, link.number_span));
    return made = declared(r.name, r.system ? "robot system" : "robot model", links);
  }
  void section_type_use(const ast::Name& name) {
    if (const auto type = ws_.section(name.text)) use(name.span, section_type_declaration(*type.decl));
  }
  const Declared& section_type_declaration(const ast::Section& s) {
    Declared& made = section_types_[&s];
    return made ? made : made = declared(s.name, "section type");
  }

  // The names an expression can refer to where it is: parameters and lets, by name.
  using Visible = std::map<std::string, Declared>;
  void expression(const ast::ExprPtr& e, const Visible& scope) {
    if (!e) return;
    std::visit(
        [&](const auto& n) {
          using T = std::decay_t<decltype(n)>;
          if constexpr (std::is_same_v<T, ast::Reference>) {
            if (const auto it = scope.find(n.name); it != scope.end()) use(e->span, it->second);
          } else if constexpr (std::is_same_v<T, ast::List>) {
            for (const ast::ExprPtr& item : n.items) expression(item, scope);
          } else if constexpr (std::is_same_v<T, ast::Call>) {
            for (const ast::ExprPtr& arg : n.args) expression(arg, scope);
          } else if constexpr (std::is_same_v<T, ast::Member>) {
            expression(n.object, scope);
          } else if constexpr (std::is_same_v<T, ast::Unary>) {
            expression(n.operand, scope);
          } else if constexpr (std::is_same_v<T, ast::Binary>) {
            expression(n.lhs, scope);
            expression(n.rhs, scope);
          }
        },
        e->node);
  }
  // A section type's parameters and lets, as its own expressions and its rules' see them (made
  // once a file).
  const Visible& section_scope(const ast::Section& s) {
    const auto [it, added] = scopes_.try_emplace(&s);
    Visible& scope = it->second;
    if (!added) return scope;
    for (const ast::SectionItem& item : s.items) {
      if (const auto* p = std::get_if<ast::Param>(&item)) scope.emplace(p->name.text, declared(p->name, "param"));
      if (const auto* l = std::get_if<ast::Let>(&item)) scope.emplace(l->name.text, declared(l->name, "let"));
      if (const auto* p = std::get_if<ast::Plate>(&item)) scope.emplace(p->name.text, declared(p->name, "plate"));
    }
    return scope;
  }

  void visit(const ast::Robot& r) {
    use(r.name.span, robot_declaration(r));
    if (r.system) {
      if (const auto model = ws_.robot(r.system->model.text)) use(r.system->model.span, robot_declaration(*model.decl));
    }
  }
  void visit(const ast::Section& s) {
    use(s.name.span, section_type_declaration(s));
    Visible scope;
    for (const ast::SectionItem& item : s.items) {
      // In order: an item sees what is declared before it, and itself is its declaration.
      std::visit(
          [&](const auto& i) {
            using T = std::decay_t<decltype(i)>;
            if constexpr (std::is_same_v<T, ast::Param>) {
              expression(i.low, scope);
              expression(i.high, scope);
              expression(i.default_value, scope);
              scope.emplace(i.name.text, declared(i.name, "param"));
              use(i.name.span, scope.at(i.name.text));
            } else if constexpr (std::is_same_v<T, ast::Let>) {
              expression(i.value, scope);
              scope.emplace(i.name.text, declared(i.name, "let"));
              use(i.name.span, scope.at(i.name.text));
            } else if constexpr (std::is_same_v<T, ast::Plate>) {
              expression(i.shape, scope);
              scope.emplace(i.name.text, declared(i.name, "plate"));
              use(i.name.span, scope.at(i.name.text));
            } else {
              expression(i.condition, scope);
            }
          },
          item);
    }
  }
  void visit(const ast::Rules& r) {
    section_type_use(r.section);
    Visible scope;
    if (const auto type = ws_.section(r.section.text)) scope = section_scope(*type.decl);
    for (const ast::RulesItem& item : r.items) {
      if (const auto* l = std::get_if<ast::Let>(&item)) {
        expression(l->value, scope);
        scope.insert_or_assign(l->name.text, declared(l->name, "let"));
        use(l->name.span, scope.at(l->name.text));
      }
      if (const auto* p = std::get_if<ast::Point>(&item)) {
        expression(p->position, scope);
        use(p->name.span, declared(p->name, "H-point"));
      }
    }
  }
  void visit(const ast::Program& p) {
    use(p.name.span, program_declaration(p));
    section_type_use(p.section);
    if (p.taught_on) robot_use(*p.taught_on);
    std::map<std::string, Declared> points, conditions;
    const auto rules = ws_.rules_for(p.section.text);
    // The H-points where the program was proven: what its bound points were taught at.
    std::optional<weldc::Scope> member;
    if (const auto type = ws_.section(p.section.text); type && rules && p.proven_on) {
      Diagnostics ignored;  // the checker reports what is wrong with them
      member = standard_member_points(ignored, *type.decl, *rules.decl, *p.proven_on);
    }
    for (const ast::TeachPoint& t : p.teach) {
      points.emplace(t.name.text, declared(t.name, "teaching point"));
      use(t.name.span, points.at(t.name.text));
      if (!t.at || !rules) continue;
      for (const ast::RulesItem& item : rules.decl->items) {
        const auto* h = std::get_if<ast::Point>(&item);
        if (h == nullptr || h->name.text != t.at->text) continue;
        std::vector<std::string> at_member;
        if (member && member->count(h->name.text)) {
          at_member.push_back(fmt::format("// at {}'s standard member: {}", p.name.text, value_text(member->at(h->name.text))));
        }
        use(t.at->span, declared(h->name, "H-point", at_member));
      }
    }
    // A `teach on MODEL` block's points are the main teach's, on another arm.
    for (const ast::TeachVariant& v : p.variants) {
      robot_use(v.robot);
      for (const ast::TeachPoint& t : v.points) {
        if (const auto it = points.find(t.name.text); it != points.end()) use(t.name.span, it->second);
        if (!t.at || !rules) continue;
        for (const ast::RulesItem& item : rules.decl->items) {
          const auto* h = std::get_if<ast::Point>(&item);
          if (h != nullptr && h->name.text == t.at->text) use(t.at->span, declared(h->name, "H-point"));
        }
      }
    }
    for (const ast::Condition& c : p.conditions) {
      conditions.emplace(c.name.text, declared(c.name, "welding condition"));
      use(c.name.span, conditions.at(c.name.text));
    }
    // The standard member's values name the section type's parameters.
    if (const auto type = ws_.section(p.section.text); type && p.proven_on) {
      const Visible& params = section_scope(*type.decl);
      for (const ast::Field& f : p.proven_on->items) {
        if (const auto it = params.find(f.key.text); it != params.end()) use(f.key.span, it->second);
      }
    }
    // A P variable is declared where the body first sets it (a touch's result, getp), and is
    // one by its number: P1 and P01 are the same.
    std::map<int, Declared> variables;
    auto variable = [&](const ast::Name& n, bool sets) {
      const std::optional<int> number = p_variable_number(n.text);
      if (!number) return false;
      auto it = variables.find(*number);
      if (it == variables.end() && sets) {
        it = variables.emplace(*number, declared(n, "P variable", {fmt::format("// the controller's position variable {}", *number)})).first;
      }
      if (it != variables.end()) use(n.span, it->second);
      return true;
    };
    auto point = [&](const ast::Name& n) {
      if (const auto it = points.find(n.text); it != points.end()) use(n.span, it->second);
      else variable(n, false);
    };
    for (const ast::Instruction& in : p.body) {
      std::visit(
          [&](const auto& op) {
            using T = std::decay_t<decltype(op)>;
            if constexpr (std::is_same_v<T, ast::MoveJ> || std::is_same_v<T, ast::MoveL>) {
              point(op.target);
            } else if constexpr (std::is_same_v<T, ast::MoveC>) {
              point(op.via);
              point(op.target);
            } else if constexpr (std::is_same_v<T, ast::ArcOn>) {
              if (const auto it = conditions.find(op.condition.text); it != conditions.end()) use(op.condition.span, it->second);
            } else if constexpr (std::is_same_v<T, ast::Touch> || std::is_same_v<T, ast::GetP>) {
              variable(op.result, true);
            }
          },
          in.op);
    }
  }
  void visit(const ast::Block& b) {
    use(b.name.span, declared(b.name, "block"));
    for (const ast::BlockSection& s : b.sections) {
      use(s.id.span, declared(s.id, "section of block " + b.name.text));
      section_type_use(s.type);
      robot_use(s.robot);
      if (s.program) {
        if (const auto program = ws_.program(s.program->text)) use(s.program->span, program_declaration(*program.decl));
      }
      if (const auto type = ws_.section(s.type.text)) {
        const Visible& params = section_scope(*type.decl);
        for (const ast::Field& f : s.values.items) {
          if (const auto it = params.find(f.key.text); it != params.end()) use(f.key.span, it->second);
        }
      }
    }
  }

  const Declared& program_declaration(const ast::Program& p) {
    Declared& made = programs_[&p];
    return made ? made : made = declared(p.name, "standard program");
  }

  const Workspace& ws_;
  int source_;
  std::vector<NameUse> uses_;
  std::map<const ast::Robot*, Declared> robots_;
  std::map<const ast::Section*, Declared> section_types_;
  std::map<const ast::Program*, Declared> programs_;
  std::map<const ast::Section*, Visible> scopes_;
};

}  // namespace

std::string value_text(const Value& v) {
  if (v.kind != Value::Kind::kVector) return format_value(v);
  return fmt::format("({:g}, {:g}, {:g}) {}", v.x[0], v.x[1], v.x[2], canonical_unit(v.dimension));
}

std::vector<NameUse> names_of(const Workspace& ws, int source) { return Namer(ws, source).run(); }

std::optional<NameUse> name_at(const std::vector<NameUse>& uses, uint32_t offset) {
  for (const NameUse& u : uses) {
    if (u.span.begin <= offset && offset <= u.span.end) return u;
  }
  return std::nullopt;
}

namespace {

// The protocol's CompletionItemKind numbers.
enum CompletionKind { kFunctionItem = 3, kField = 5, kClassItem = 7, kUnit = 11, kValue = 12, kVariableItem = 6,
                      kStructItem = 22, kConstant = 21 };

// The program `offset` is in: the last one declared before it.
const ast::Program* program_at(const ast::File& file, uint32_t offset) {
  const ast::Program* found = nullptr;
  for (const ast::Declaration& decl : file.declarations) {
    const auto* p = std::get_if<ast::Program>(&decl);
    if (p != nullptr && p->name.span.begin <= offset) found = p;
  }
  return found;
}

// A number as written just before the cursor (`330 `, `1.5e3`), or a list's closing `)`; what
// comes before it is the pattern's that uses it.
constexpr size_t kMaxCompletionContext = 1024;

const std::string kNumber = R"(\d+(?:\.\d*)?(?:[eE][+-]?\d+)?)";
const std::string kNumberEnd = "(?:" + kNumber + R"(|\))[ \t]*$)";

// The units of `want` (all of them when the place does not say), each with its dimension.
void add_units(std::vector<Completion>& out, std::optional<Dimension> want) {
  for (const Unit& u : all_units()) {
    const bool offered = std::any_of(out.begin(), out.end(), [&](const Completion& c) { return c.label == u.name; });
    if ((!want || u.dimension == *want) && !offered) out.push_back({std::string(u.name), kUnit, dimension_name(u.dimension)});
  }
}

// A section type's parameters not given in `given` (the text of its values so far), or, after
// `name = 330`, the units of that parameter.
void add_values(std::vector<Completion>& out, const Workspace& ws, const ast::Section& type, const std::string& given) {
  static const std::regex after_value(R"((\w+)[ \t]*=[ \t]*)" + kNumberEnd);
  static const std::regex at_name(R"((?:^|,)[ \t]*$)");
  std::smatch m;
  if (std::regex_search(given, m, after_value)) {
    for (const ast::SectionItem& item : type.items) {
      const auto* p = std::get_if<ast::Param>(&item);
      if (p != nullptr && p->name.text == m[1].str()) add_units(out, dimension_named(p->dimension.text));
    }
    return;
  }
  if (!std::regex_search(given, at_name)) return;
  for (const ast::SectionItem& item : type.items) {
    const auto* p = std::get_if<ast::Param>(&item);
    if (p == nullptr || std::regex_search(given, std::regex("\\b" + p->name.text + "[ \t]*="))) continue;
    out.push_back({p->name.text, kField, line_of(ws, p->name.span)});
  }
}

// What a program's body may move to: its teaching points, then the P variables its body sets.
void add_targets(std::vector<Completion>& out, const Workspace& ws, const ast::Program& program) {
  for (const ast::TeachPoint& t : program.teach) out.push_back({t.name.text, kConstant, line_of(ws, t.name.span)});
  std::set<std::string> variables;
  for (const ast::Instruction& in : program.body) {
    if (const auto* touch = std::get_if<ast::Touch>(&in.op)) variables.insert(touch->result.text);
    if (const auto* getp = std::get_if<ast::GetP>(&in.op)) variables.insert(getp->result.text);
  }
  for (const std::string& v : variables) out.push_back({v, kVariableItem, "P variable"});
}

}  // namespace

std::vector<Completion> completions_at(const Workspace& ws, int source, std::string before, uint32_t offset) {
  const ast::File* file = ws.file(source);
  // The word being typed is not context, nor what is far before it on a long line (the
  // patterns below recurse a character at a time: a line of a megabyte would end the stack).
  before.erase(before.find_last_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_/%") + 1);
  if (before.size() > kMaxCompletionContext) before.erase(0, before.size() - kMaxCompletionContext);
  std::vector<Completion> out;
  const ast::Program* program = file != nullptr ? program_at(*file, offset) : nullptr;
  auto section_type = [&](const std::string& name) { return ws.section(name); };
  std::smatch m;
  static const std::regex in_section_values(R"(\bsection[ \t]+\w+[ \t]*:[ \t]*(\w+)[ \t]*\{([^}]*)$)");
  static const std::regex after_section_values(R"(\bsection[ \t]+\w+[ \t]*:[ \t]*(\w+)[ \t]*\{[^}]*\}.*\b(robot|program|cell)[ \t]+$)");
  static const std::regex after_section_colon(R"(\bsection[ \t]+\w+[ \t]*:[ \t]*$)");
  static const std::regex in_proven_on(R"(\bproven[ \t]+on[ \t]*\{([^}]*)$)");
  static const std::regex after_taught_on(R"(\b(?:taught|teach)[ \t]+on[ \t]+$)");
  static const std::regex after_move(R"(\b(?:movej|movel|movec(?:[ \t]+\w+)?)[ \t]+$)");
  static const std::regex after_at(R"(\bat[ \t]+$)");
  static const std::regex after_arc_on(R"(\barc[ \t]+on[ \t]+$)");
  static const std::regex after_number(R"((?:(?:^|[^\w.]))" + kNumber + R"(|\))[ \t]*$)");
  static const std::regex param_declaration(R"(\bparam[ \t]+\w+[ \t]*:[ \t]*(\w+)\b)");
  static const std::regex condition_field(R"((\w+)[ \t]*=[ \t]*)" + kNumberEnd);
  static const std::regex speed_value(R"(\b(home|movej|movel|movec|imov|touch)\b.*\bspeed[ \t]+)" + kNumberEnd);
  static const std::regex within_value(R"(\bwithin[ \t]+)" + kNumberEnd);
  static const std::regex joints_or_offset(R"(\b(joints|imov)[ \t]*\([^()]*\)[ \t]*$)");
  if (std::regex_search(before, m, in_section_values)) {
    if (const auto type = section_type(m[1].str())) add_values(out, ws, *type.decl, m[2].str());
  } else if (std::regex_search(before, m, after_section_values)) {
    if (m[2] == "robot") {
      for (const std::string& name : ws.robot_names()) {
        const auto robot = ws.robot(name);
        if (robot.decl->system) out.push_back({name, kClassItem, line_of(ws, robot.decl->name.span)});
      }
    } else if (m[2] == "cell") {
      // The cells of the block the cursor is in: the last to begin before it (the document as
      // last parsed may end the block before the line being written).
      if (file == nullptr) return out;
      const ast::Block* block = nullptr;
      for (const ast::Declaration& decl : file->declarations) {
        const auto* b = std::get_if<ast::Block>(&decl);
        if (b != nullptr && b->span.begin <= offset) block = b;
      }
      if (block != nullptr) {
        for (const ast::Cell& c : block->cells) out.push_back({c.name.text, kVariableItem, line_of(ws, c.name.span)});
      }
    } else {
      for (const ast::Program* p : ws.programs_for(m[1].str())) out.push_back({p->name.text, kFunctionItem, line_of(ws, p->name.span)});
    }
  } else if (std::regex_search(before, after_section_colon)) {
    for (const std::string& name : ws.section_names()) out.push_back({name, kStructItem, line_of(ws, ws.section(name).decl->name.span)});
  } else if (std::regex_search(before, m, in_proven_on)) {
    if (program == nullptr) return out;
    if (const auto type = section_type(program->section.text)) add_values(out, ws, *type.decl, m[1].str());
  } else if (std::regex_search(before, after_taught_on)) {
    for (const std::string& name : ws.robot_names()) {
      const auto robot = ws.robot(name);
      if (!robot.decl->system) out.push_back({name, kClassItem, line_of(ws, robot.decl->name.span)});
    }
  } else if (program != nullptr && std::regex_search(before, after_move)) {
    add_targets(out, ws, *program);
  } else if (std::regex_search(before, after_number)) {
    std::optional<Dimension> want;
    if (std::regex_search(before, m, param_declaration)) {
      want = dimension_named(m[1].str());
    } else if (std::regex_search(before, m, speed_value)) {
      // Joint moves and home take a percentage of the robot's speed too.
      if (m[1] == "home" || m[1] == "movej") out.push_back({"%", kUnit, "of the robot's speed"});
      want = dimension_named("speed");
    } else if (std::regex_search(before, within_value)) {
      want = dimension_named("length");
    } else if (std::regex_search(before, m, joints_or_offset)) {
      want = dimension_named(m[1] == "joints" ? "angle" : "length");
    } else if (program != nullptr && std::regex_search(before, m, condition_field) &&
               std::find(kConditionFields.begin(), kConditionFields.end(), m[1].str()) != kConditionFields.end()) {
      want = condition_dimension(m[1].str());
    }
    add_units(out, want);
  } else if (file != nullptr && std::regex_search(before, after_at)) {
    const auto rules = program ? ws.rules_for(program->section.text) : Declared<ast::Rules>{};
    if (!rules) return out;
    for (const ast::RulesItem& item : rules.decl->items) {
      if (const auto* h = std::get_if<ast::Point>(&item)) out.push_back({h->name.text, kConstant, line_of(ws, h->name.span)});
    }
  } else if (program != nullptr && std::regex_search(before, after_arc_on)) {
    for (const ast::Condition& c : program->conditions) out.push_back({c.name.text, kValue, line_of(ws, c.name.span)});
  }
  return out;
}

}  // namespace weldc
