#include "compiler/lsp/fixes.h"

#include <regex>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "compiler/lower/pendant.h"
#include "compiler/sema/robots.h"
#include "compiler/sema/scope.h"

namespace weldc {
namespace {

bool touches(Span span, uint32_t begin, uint32_t end) { return span.begin <= end && begin <= span.end; }

std::string_view text_of(const Workspace& ws, Span span) {
  return std::string_view(ws.sources().file(span.file).text()).substr(span.begin, span.end - span.begin);
}

// `// lint: allow RULE "…"` on a line of its own above the finding, indented as its line.
TextEdit allow_above(const Workspace& ws, Span finding, const char* rule) {
  const SourceFile& file = ws.sources().file(finding.file);
  const uint32_t line_start = file.line_start(file.line_column(finding.begin).line);
  const std::string_view line = std::string_view(file.text()).substr(line_start);
  const std::string indent(line.substr(0, line.find_first_not_of(" \t")));
  return {Span{finding.file, line_start, line_start}, fmt::format("{}// lint: allow {} \"…\"\n", indent, rule)};
}

}  // namespace

std::vector<std::string> defaults_not_given(const Workspace& ws, const ast::BlockSection& section) {
  std::vector<std::string> missing;
  const auto type = ws.section(section.type.text);
  if (!type) return missing;
  Diagnostics ignored;  // what is wrong with the type is the type's diagnostics'
  const std::optional<SectionParameters> params = checked_parameters(ignored, *type.decl);
  if (!params) return missing;
  for (const ast::SectionItem& item : type.decl->items) {
    const auto* p = std::get_if<ast::Param>(&item);
    if (p == nullptr || !p->default_value) continue;
    const bool given = std::any_of(section.values.items.begin(), section.values.items.end(),
                                   [&](const ast::Field& f) { return f.key.text == p->name.text; });
    if (given) continue;
    const ParameterInfo& info = params->at(p->name.text);
    const std::string value = std::holds_alternative<ast::Number>(p->default_value->node)
                                  ? std::string(text_of(ws, p->default_value->span))
                                  : format_value(Value::number(*info.default_value, info.dimension));
    missing.push_back(fmt::format("{} = {}", p->name.text, value));
  }
  return missing;
}

namespace {

// The parameters `section` leaves to their defaults, written out: `{ a = 1 mm, b = 12 mm }`.
std::optional<CodeAction> defaults_written(const Workspace& ws, const ast::BlockSection& section) {
  const std::vector<std::string> missing = defaults_not_given(ws, section);
  if (missing.empty()) return std::nullopt;
  CodeAction action{fmt::format("write the defaults of section '{}': {}", section.id.text, fmt::join(missing, ", ")),
                    "refactor.rewrite", -1, false, {}, {}};
  const std::string list = fmt::format("{}", fmt::join(missing, ", "));
  if (section.values.items.empty()) {
    action.edits.push_back({section.values.span, "{ " + list + " }"});
  } else {
    const uint32_t after = section.values.items.back().span.end;
    action.edits.push_back({Span{section.values.span.file, after, after}, ", " + list});
  }
  return action;
}

}  // namespace

std::vector<CodeAction> code_actions(const Workspace& ws, const Diagnostics& diags, int source, uint32_t begin, uint32_t end) {
  std::vector<CodeAction> out;
  static const std::regex did_you_mean("^did you mean '([^']+)'\\?$");
  for (size_t i = 0; i < diags.all().size(); ++i) {
    const Diagnostic& d = diags.all()[i];
    if (!d.span.valid() || d.span.file != source || !touches(d.span, begin, end)) continue;
    const int index = static_cast<int>(i);
    std::smatch m;
    if (std::regex_match(d.help, m, did_you_mean)) {
      out.push_back({fmt::format("change '{}' to '{}'", text_of(ws, d.span), m[1].str()), "quickfix", index, true,
                     {{d.span, m[1].str()}}, {}});
    }
    for (const Diagnostic::Fix& fix : d.fixes) out.push_back({fix.title, "quickfix", index, true, {{fix.span, fix.replacement}}, {}});
    if (info(d.id).lint) {
      out.push_back({fmt::format("allow '{}' here, with the reason", info(d.id).id), "quickfix", index, false,
                     {allow_above(ws, d.span, info(d.id).id)}, {}});
    }
  }
  if (const ast::File* file = ws.file(source)) {
    for (const ast::Declaration& decl : file->declarations) {
      const auto* block = std::get_if<ast::Block>(&decl);
      if (block == nullptr || block->header) continue;  // a table's rows are not rewritten
      for (const ast::BlockSection& section : block->sections) {
        if (!touches(section.span, begin, end)) continue;
        if (auto action = defaults_written(ws, section)) out.push_back(std::move(*action));
      }
    }
  }
  return out;
}

std::optional<CodeAction> teach_untaught(FileReader& reader, const std::vector<std::filesystem::path>& stdlib,
                                         const std::filesystem::path& document, uint32_t begin, uint32_t end) {
  // A workspace of its own: what the robot's model reports is not the document's diagnostics.
  Diagnostics diags;
  Workspace ws(diags, stdlib, &reader);
  const int source = ws.load(document);
  const ast::File* file = source < 0 ? nullptr : ws.file(source);
  if (file == nullptr) return std::nullopt;
  for (const ast::Declaration& decl : file->declarations) {
    const auto* p = std::get_if<ast::Program>(&decl);
    if (p == nullptr) continue;
    std::vector<const ast::TeachPoint*> untaught;
    for (const ast::TeachPoint& t : p->teach) {
      if (t.at && !t.joints && touches(t.span, begin, end)) untaught.push_back(&t);
    }
    if (untaught.empty()) continue;
    std::vector<std::string> names;
    for (const ast::TeachPoint* t : untaught) names.push_back(t->name.text);
    CodeAction action{fmt::format("teach {} at the standard member", fmt::join(names, ", ")), "quickfix", -1, false, {}, ""};
    auto disabled = [&](std::string why) {
      action.disabled = std::move(why);
      return action;
    };
    const auto type = ws.section(p->section.text);
    const auto rules = ws.rules_for(p->section.text);
    if (!type || !rules || !p->proven_on || !p->taught_on) return disabled("the program needs its rules, `proven on` and `taught on` first");
    const std::optional<Scope> member = standard_member_points(diags, *type.decl, *rules.decl, *p->proven_on);
    const std::optional<RobotModel> model = robot_model(ws, p->taught_on->text, p->taught_on->span);
    if (!member || !model) return disabled("its standard member or its robot has errors: see the diagnostics");
    const Kinematics kinematics(*model);
    const JointConvention& counted = model->controller;
    Evaluator eval = constant_evaluator(diags);
    // Each point's joints as written (the model's), and each taught bound point's torch.
    std::vector<std::optional<Joints>> written(p->teach.size());
    std::vector<std::optional<Mat3>> torch(p->teach.size());
    for (size_t i = 0; i < p->teach.size(); ++i) {
      const ast::TeachPoint& t = p->teach[i];
      const std::optional<Value> v = t.joints ? eval.eval(*t.joints) : std::nullopt;
      if (!v || v->kind != Value::Kind::kJoints) continue;
      Joints q;
      for (int k = 0; k < kAxes; ++k) q[k] = v->x[k];
      written[i] = counted.to_model(q);
      if (t.at) torch[i] = kinematics.tip(*written[i]).R;
    }
    std::optional<Joints> previous;
    std::optional<Mat3> last_torch;
    for (size_t i = 0; i < p->teach.size(); ++i) {
      const ast::TeachPoint& t = p->teach[i];
      if (written[i]) {
        previous = written[i];
        if (torch[i]) last_torch = torch[i];
        continue;
      }
      if (!t.at) continue;
      std::optional<Mat3> orientation = last_torch;
      for (size_t j = i + 1; !orientation && j < p->teach.size(); ++j) orientation = torch[j];
      if (!orientation) return disabled("no bound point is taught yet, so no torch to take: weldc teach --torch POINT=rz,ry,rx");
      const auto h = member->find(t.at->text);
      if (h == member->end()) return disabled(fmt::format("'{}' is not an H-point of the rules", t.at->text));
      const Frame target{*orientation, Eigen::Vector3d(h->second.x[0], h->second.x[1], h->second.x[2])};
      const IkResult r = jog(kinematics, previous, target);
      if (!r.ok()) return disabled(fmt::format("'{}' at '{}' on '{}' with the torch before it: {}", t.name.text, t.at->text, model->name, r.describe()));
      const Joints shown = round_as_pendant(counted.to_controller(r.joints));
      previous = counted.to_model(shown);
      last_torch = orientation;
      if (std::find(untaught.begin(), untaught.end(), &t) == untaught.end()) continue;
      action.edits.push_back({Span{source, t.at->span.end, t.at->span.end}, " " + joints_text(shown)});
    }
    return action;
  }
  return std::nullopt;
}

}  // namespace weldc
