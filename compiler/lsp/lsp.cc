#include "compiler/lsp/lsp.h"

#include <algorithm>
#include <istream>
#include <map>
#include <memory>
#include <set>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compiler/lsp/annotations.h"
#include "compiler/lsp/documents.h"
#include "compiler/lsp/fixes.h"
#include "compiler/lsp/names.h"
#include "compiler/lsp/rename.h"
#include "compiler/lsp/text_ranges.h"
#include "compiler/front/file_reader.h"
#include "compiler/front/format.h"
#include "compiler/front/json_read.h"
#include "compiler/front/json_text.h"
#include "compiler/front/units.h"
#include "compiler/front/workspace.h"
#include "compiler/lint/lint.h"
#include "compiler/sema/check.h"
#include "compiler/sema/functions.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// JSON-RPC's and the protocol's error codes.
constexpr int kParseError = -32700;
constexpr int kInvalidRequest = -32600;
constexpr int kMethodNotFound = -32601;
constexpr int kInvalidParams = -32602;
constexpr int kServerNotInitialized = -32002;
constexpr int kRequestFailed = -32803;

// file:///a/b%20c.weld -> /a/b c.weld; any other URI is taken as a path as it is.
fs::path path_of(const std::string& uri) {
  if (!uri.starts_with("file://")) return uri;
  std::string path;
  for (size_t i = 7; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      path += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      path += uri[i];
    }
  }
  return path;
}

// /a/b c.weld -> file:///a/b%20c.weld
std::string uri_of(const fs::path& path) {
  std::string uri = "file://";
  for (const char c : fs::absolute(path).lexically_normal().string()) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || std::string_view("/-._~").find(c) != std::string_view::npos;
    uri += plain ? std::string(1, c) : fmt::format("%{:02X}", static_cast<unsigned char>(c));
  }
  return uri;
}

// Positions as the protocol counts them: a 0-based line, and UTF-16 code units into it.
size_t utf8_length(unsigned char lead) { return lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4; }

// By the file's index of its lines, so that a position costs its line's length and not the
// text's (an outline of 16 000 sections took 28 s when each position counted lines anew).
std::pair<int, int> line_and_character(const SourceFile& file, uint32_t offset) {
  const std::string& text = file.text();
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(text.size()));
  const int line = file.line_column(offset).line;
  int character = 0;
  for (size_t i = file.line_start(line); i < offset; i += utf8_length(static_cast<unsigned char>(text[i]))) {
    character += utf8_length(static_cast<unsigned char>(text[i])) == 4 ? 2 : 1;
  }
  return {line - 1, character};
}

Json position_of(const SourceFile& file, uint32_t offset) {
  const auto [line, character] = line_and_character(file, offset);
  return Json{{"line", line}, {"character", character}};
}

// The same, written as text: a reply of thousands of them (an outline, the references of a
// section type) is written as it is produced, not built as a tree first.
void write_position(JsonText& out, const SourceFile& file, uint32_t offset) {
  const auto [line, character] = line_and_character(file, offset);
  out.begin_object();
  out.key("line");
  out.count(static_cast<uint64_t>(line));
  out.key("character");
  out.count(static_cast<uint64_t>(character));
  out.end_object();
}

void write_range(JsonText& out, const SourceFile& file, Span span) {
  out.begin_object();
  out.key("start");
  write_position(out, file, span.begin);
  out.key("end");
  write_position(out, file, std::max(span.end, span.begin));
  out.end_object();
}

// The byte offset of a protocol position, clamped to the line's end and the text's.
size_t offset_of(const std::string& text, const Json& position) {
  const long line = position.at("line").get<long>();
  long character = position.at("character").get<long>();
  size_t at = 0;
  for (long l = 0; l < line; ++l) {
    const size_t next = text.find('\n', at);
    if (next == std::string::npos) return text.size();
    at = next + 1;
  }
  while (character > 0 && at < text.size() && text[at] != '\n') {
    const size_t length = utf8_length(static_cast<unsigned char>(text[at]));
    character -= length == 4 ? 2 : 1;
    at = std::min(text.size(), at + length);
  }
  return at;
}

// The byte offsets of a protocol range, its end not before its start.
std::pair<uint32_t, uint32_t> offsets_of(const std::string& text, const Json& range) {
  const auto begin = static_cast<uint32_t>(offset_of(text, range.at("start")));
  return {begin, std::max(begin, static_cast<uint32_t>(offset_of(text, range.at("end"))))};
}

Json range_of(const SourceFile& file, Span span) {
  return Json{{"start", position_of(file, span.begin)}, {"end", position_of(file, std::max(span.end, span.begin))}};
}

// A document's checked state: the workspace that read it, and which source it is.
struct Checked {
  Diagnostics diags;
  Workspace ws;
  int source = -1;

  // `path` and, for a search across files, the other documents `also` (loaded after it).
  Checked(OpenDocuments& documents, const std::vector<fs::path>& stdlib, const fs::path& path,
          const std::vector<fs::path>& also = {})
      : ws(diags, stdlib, &documents) {
    ws.load(path);
    for (const fs::path& other : also) ws.load(other);
    const fs::path identity = documents.identity(path);
    for (int s = 0; s < ws.sources().size(); ++s) {
      if (documents.identity(ws.sources().file(s).path()) == identity) source = s;
      check_file(ws, s);
    }
    // And what a reviewer would say of the document's own programs: lint's rules, but for
    // the range rules (seconds of work). A file without a program (a block of hundreds of
    // sections) has nothing to lint, and lint would check it all again.
    const ast::File* file = source < 0 ? nullptr : ws.file(source);
    if (file == nullptr || std::none_of(file->declarations.begin(), file->declarations.end(), [](const ast::Declaration& d) {
          return std::holds_alternative<ast::Program>(d);
        })) {
      return;
    }
    LintOptions lint;
    lint.ranges = false;
    lint.source = source;
    lint_programs(ws, lint);
  }
};

Json location_of(const Workspace& ws, Span span);

// What `weldc check` would say, file by file: each diagnostic in the file its span is in (one
// without a place, in the document itself), its secondary labels where they are.
// A diagnostic as the protocol has it, in the file its span is in (`file`).
Json diagnostic_json(const Checked& checked, const Diagnostic& d, int file) {
  const SourceFile& text = checked.ws.sources().file(file);
  std::string message = d.message;
  for (const std::string& note : d.notes) message += "\nnote: " + note;
  if (!d.help.empty()) message += "\nhelp: " + d.help;
  Json related = Json::array();
  for (const Label& label : d.secondary) {
    if (label.span.valid()) related.push_back(Json{{"location", location_of(checked.ws, label.span)}, {"message", label.message}});
  }
  Json diagnostic{{"range", range_of(text, d.span.valid() ? d.span : Span{file, 0, 0})},
                  {"severity", d.severity() == Severity::Error ? 1 : d.severity() == Severity::Warning ? 2 : 3},
                  {"code", info(d.id).id},
                  {"source", "weldc"},
                  {"message", message}};
  if (!related.empty()) diagnostic["relatedInformation"] = related;
  return diagnostic;
}

std::map<int, Json> diagnostics_by_file(const Checked& checked) {
  std::map<int, Json> out;
  if (checked.source < 0) return out;
  out[checked.source] = Json::array();
  for (const Diagnostic& d : checked.diags.all()) {
    const int file = d.span.valid() ? d.span.file : checked.source;
    auto [it, added] = out.try_emplace(file, Json::array());
    it->second.push_back(diagnostic_json(checked, d, file));
  }
  return out;
}

// The protocol's SymbolKind numbers.
enum SymbolKind { kModule = 2, kNamespace = 3, kClass = 5, kProperty = 7, kField = 8, kFunction = 12, kVariable = 13,
                  kConstant = 14, kObject = 19, kStruct = 23 };

// A DocumentSymbol, its children written between open_symbol and close_symbol.
void open_symbol(JsonText& out, const SourceFile& file, const ast::Name& name, int kind, std::string_view detail) {
  out.begin_object();
  out.key("name");
  out.value(name.text);
  out.key("kind");
  out.count(static_cast<uint64_t>(kind));
  if (!detail.empty()) {
    out.key("detail");
    out.value(detail);
  }
  out.key("range");
  write_range(out, file, name.span);
  out.key("selectionRange");
  write_range(out, file, name.span);
  out.key("children");
  out.begin_array();
}
void close_symbol(JsonText& out) {
  out.end_array();
  out.end_object();
}
void leaf_symbol(JsonText& out, const SourceFile& file, const ast::Name& name, int kind, std::string_view detail) {
  open_symbol(out, file, name, kind, detail);
  close_symbol(out);
}

// The document's outline, as the reply's JSON text.
std::string symbols_of(const Checked& checked) {
  JsonText out = JsonText::compact();
  out.begin_array();
  const ast::File* file = checked.source < 0 ? nullptr : checked.ws.file(checked.source);
  if (file == nullptr) {
    out.end_array();
    return out.text();
  }
  const SourceFile& text = checked.ws.sources().file(checked.source);
  out.reserve(text.text().size() * 2);
  for (const ast::Declaration& decl : file->declarations) {
    std::visit(
        [&](const auto& d) {
          using T = std::decay_t<decltype(d)>;
          if constexpr (std::is_same_v<T, ast::Robot>) {
            leaf_symbol(out, text, d.name, d.system ? kObject : kClass, d.system ? "robot system" : "robot model");
          } else if constexpr (std::is_same_v<T, ast::Section>) {
            open_symbol(out, text, d.name, kStruct, "section type");
            for (const ast::SectionItem& item : d.items) {
              if (const auto* p = std::get_if<ast::Param>(&item)) leaf_symbol(out, text, p->name, kField, "param");
              if (const auto* l = std::get_if<ast::Let>(&item)) leaf_symbol(out, text, l->name, kVariable, "let");
              if (const auto* p = std::get_if<ast::Plate>(&item)) leaf_symbol(out, text, p->name, kObject, "plate");
            }
            close_symbol(out);
          } else if constexpr (std::is_same_v<T, ast::Rules>) {
            open_symbol(out, text, d.section, kNamespace, "rules");
            for (const ast::RulesItem& item : d.items) {
              if (const auto* l = std::get_if<ast::Let>(&item)) leaf_symbol(out, text, l->name, kVariable, "let");
              if (const auto* p = std::get_if<ast::Point>(&item)) leaf_symbol(out, text, p->name, kConstant, "point");
            }
            close_symbol(out);
          } else if constexpr (std::is_same_v<T, ast::Program>) {
            open_symbol(out, text, d.name, kFunction, "program for " + d.section.text);
            for (const ast::TeachPoint& t : d.teach) leaf_symbol(out, text, t.name, kConstant, t.at ? "at " + t.at->text : "fixed");
            for (const ast::Condition& c : d.conditions) leaf_symbol(out, text, c.name, kProperty, "condition");
            close_symbol(out);
          } else if constexpr (std::is_same_v<T, ast::Block>) {
            open_symbol(out, text, d.name, kModule, "block");
            for (const ast::BlockSection& s : d.sections) leaf_symbol(out, text, s.id, kObject, s.type.text);
            close_symbol(out);
          }
        },
        decl);
  }
  out.end_array();
  return out.text();
}

// What hover shows of a declaration: its kind and name, the lines that declare it, and where.
Json hover_of(const Checked& checked, const NameUse& use) {
  const NamedDeclaration& d = *use.declaration;
  const SourceFile& file = checked.ws.sources().file(d.name.file);
  std::string lines;
  for (const std::string& line : d.source) lines += line + "\n";
  const std::string name = file.text().substr(d.name.begin, d.name.end - d.name.begin);
  const std::string value = fmt::format("{} `{}`\n```weld\n{}```\n{}:{}", d.kind, name, lines, file.path(),
                                        file.line_column(d.name.begin).line);
  return Json{{"contents", {{"kind", "markdown"}, {"value", value}}},
              {"range", range_of(checked.ws.sources().file(checked.source), use.span)}};
}

Json location_of(const Workspace& ws, Span span) {
  const SourceFile& file = ws.sources().file(span.file);
  return Json{{"uri", uri_of(file.path())}, {"range", range_of(file, span)}};
}

// Every use of the declaration `use` names, in every file of the workspace, in file order, as
// the reply's JSON text.
std::string references_of(const Checked& checked, const NameUse& use, bool with_declaration) {
  JsonText out = JsonText::compact();
  out.begin_array();
  const Span target = use.declaration->name;
  for (int source = 0; source < checked.ws.sources().size(); ++source) {
    const SourceFile& file = checked.ws.sources().file(source);
    std::string uri;  // once a file
    for (const NameUse& u : names_of(checked.ws, source)) {
      const Span d = u.declaration->name;
      if (d.file != target.file || d.begin != target.begin) continue;
      const bool is_declaration = u.span.file == d.file && u.span.begin == d.begin;
      if (is_declaration && !with_declaration) continue;
      if (uri.empty()) uri = uri_of(file.path());
      out.begin_object();
      out.key("uri");
      out.value(uri);
      out.key("range");
      write_range(out, file, u.span);
      out.end_object();
    }
  }
  out.end_array();
  return out.text();
}

// The import at `offset`, and the file it reads (when there is one).
std::optional<std::pair<Span, fs::path>> import_at(const Checked& checked, uint32_t offset) {
  const ast::File* file = checked.source < 0 ? nullptr : checked.ws.file(checked.source);
  if (file == nullptr) return std::nullopt;
  for (const ast::Import& import : file->imports) {
    if (offset < import.span.begin || offset > import.span.end) continue;
    std::optional<fs::path> path = import.stdlib ? checked.ws.find_in_stdlib(import.target)
                                                 : fs::path(checked.ws.sources().file(checked.source).path()).parent_path() / import.target;
    std::error_code ignored;
    if (!path || !fs::is_regular_file(*path, ignored)) return std::nullopt;
    return std::pair{import.span, fs::absolute(*path).lexically_normal()};
  }
  return std::nullopt;
}

// The unit written at `offset` (after a number or a list, outside comments and strings), and
// its span.
std::optional<std::pair<Span, Unit>> unit_at(const Checked& checked, uint32_t offset) {
  if (checked.source < 0) return std::nullopt;
  const std::string& text = checked.ws.sources().file(checked.source).text();
  auto unit_char = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '/' || c == '%'; };
  if (offset > text.size()) return std::nullopt;
  uint32_t begin = offset, end = offset;
  while (begin > 0 && unit_char(text[begin - 1])) --begin;
  while (end < text.size() && unit_char(text[end])) ++end;
  const std::optional<Unit> unit = find_unit(std::string_view(text).substr(begin, end - begin));
  if (!unit || begin == 0) return std::nullopt;
  uint32_t before = begin;
  while (before > 0 && (text[before - 1] == ' ' || text[before - 1] == '\t')) --before;
  if (before == 0 || !(std::isdigit(static_cast<unsigned char>(text[before - 1])) || text[before - 1] == ')')) return std::nullopt;
  const size_t line_start = text.rfind('\n', begin);
  bool in_string = false;
  for (size_t i = line_start == std::string::npos ? 0 : line_start + 1; i < begin; ++i) {
    if (text[i] == '"') in_string = !in_string;
    if (!in_string && text.compare(i, 2, "//") == 0) return std::nullopt;
  }
  if (in_string) return std::nullopt;
  return std::pair{Span{checked.source, begin, end}, *unit};
}

// What hover says of a unit: its dimension, and what one of it is in the canonical unit.
Json unit_hover(const Checked& checked, Span span, const Unit& unit) {
  const double one = to_canonical(1, unit);
  const std::string canonical = canonical_unit(unit.dimension);
  std::string value = fmt::format("unit `{}`: {}", unit.name, dimension_name(unit.dimension));
  if (canonical != unit.name) value += fmt::format(", 1 {} = {:g} {}", unit.name, one, canonical.empty() ? "" : canonical);
  while (value.back() == ' ') value.pop_back();
  return Json{{"contents", {{"kind", "markdown"}, {"value", value}}}, {"range", range_of(checked.ws.sources().file(checked.source), span)}};
}

// The name at the request's position in its document, if there is one.
std::optional<NameUse> use_at(const Checked& checked, const Json& params) {
  if (checked.source < 0) return std::nullopt;
  const std::string& text = checked.ws.sources().file(checked.source).text();
  return name_at(names_of(checked.ws, checked.source), static_cast<uint32_t>(offset_of(text, params.at("position"))));
}

// The document's semantic tokens as the protocol packs them: five numbers a token, its line
// and start relative to the token before, its length (UTF-16 units), type and modifiers.
std::string semantic_tokens_of(const Checked& checked) {
  const SourceFile& file = checked.ws.sources().file(checked.source);
  JsonText out = JsonText::compact();
  out.begin_object();
  out.key("data");
  out.begin_array();
  int line = 0, character = 0;
  for (const SemanticToken& t : semantic_tokens(checked.ws, checked.source)) {
    const auto [token_line, start] = line_and_character(file, t.begin);
    const int length = line_and_character(file, t.end).second - start;
    out.count(static_cast<uint64_t>(token_line - line));
    out.count(static_cast<uint64_t>(token_line == line ? start - character : start));
    out.count(static_cast<uint64_t>(length));
    out.count(static_cast<uint64_t>(t.type));
    out.count(static_cast<uint64_t>(t.modifiers));
    line = token_line;
    character = start;
  }
  out.end_array();
  out.end_object();
  return out.text();
}

// Signature help for the call the cursor is in: the function's parameters, the one being
// written marked; null outside a call of the language's functions.
Json signature_help(const std::string& text, size_t offset) {
  const std::optional<CallAt> call = call_at(text, offset);
  if (!call) return Json(nullptr);
  const auto& functions = language_functions();
  const auto f = std::find_if(functions.begin(), functions.end(), [&](const FunctionSignature& s) { return s.name == call->function; });
  if (f == functions.end()) return Json(nullptr);
  std::string label = std::string(f->name) + "(";
  Json parameters = Json::array();
  for (size_t i = 0; i < f->parameters.size(); ++i) {
    if (i > 0) label += ", ";
    parameters.push_back(Json{{"label", {label.size(), label.size() + f->parameters[i].size()}}});
    label += f->parameters[i];
  }
  label += ")";
  return Json{{"signatures", {{{"label", label}, {"documentation", f->value}, {"parameters", parameters}}}},
              {"activeSignature", 0},
              {"activeParameter", std::min<int>(call->argument, static_cast<int>(f->parameters.size()) - 1)}};
}

// A query's letters in a name in order, case aside (`vfs` finds vertical_fillet_std), as
// editors' symbol searches match.
bool matches(std::string_view query, std::string_view name) {
  size_t at = 0;
  for (const char c : name) {
    if (at < query.size() && std::tolower(static_cast<unsigned char>(c)) == std::tolower(static_cast<unsigned char>(query[at]))) ++at;
  }
  return at == query.size();
}

class Server {
 public:
  Server(std::ostream& out, const std::vector<fs::path>& stdlib) : out_(out), stdlib_(stdlib) {}

  // Handles one message; false once the client has said `exit`.
  bool handle(const Json& message) {
    if (!message.is_object() || !message.contains("method") || !message["method"].is_string()) {
      // A reply to a request of ours (we send none), or not a message at all.
      if (!message.is_object() || !message.contains("result")) reply_error(Json(nullptr), kInvalidRequest, "not a JSON-RPC message");
      return true;
    }
    const std::string method = message["method"];
    const bool request = message.contains("id");
    const Json id = request ? message["id"] : Json(nullptr);
    // JSON-RPC's ids are numbers or strings: a request with another is not executed (not even
    // `shutdown`), and is answered with a null id, its own being no id.
    if (request && !id.is_number_integer() && !id.is_string()) {
      reply_error(Json(nullptr), kInvalidRequest, "a request's id is a number or a string");
      return true;
    }
    const Json params = message.value("params", Json::object());
    if (method == "exit") {
      exit_code_ = shut_down_ ? 0 : 1;
      return false;
    }
    if (!initialized_ && method != "initialize") {
      if (request) reply_error(id, kServerNotInitialized, "the server is not initialized: send 'initialize' first");
      return true;
    }
    if (shut_down_) {
      if (request) reply_error(id, kInvalidRequest, fmt::format("'{}' after 'shutdown'", method));
      return true;
    }
    try {
      dispatch(method, request, id, params);
    } catch (const Json::exception& e) {
      if (request) reply_error(id, kInvalidParams, fmt::format("the parameters of '{}' are not as the protocol says: {}", method, e.what()));
    }
    return true;
  }

  void reply_error(const Json& id, int code, const std::string& message) {
    send(Json{{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
  }

  int exit_code() const { return exit_code_; }

 private:
  void dispatch(const std::string& method, bool request, const Json& id, const Json& params) {
    if (method == "initialize") {
      if (initialized_) return reply_error(id, kInvalidRequest, "'initialize' was sent already");
      initialized_ = true;
      // The workspace's folder: where a rename looks for the files that name what it renames.
      if (params.contains("workspaceFolders") && params["workspaceFolders"].is_array() && !params["workspaceFolders"].empty()) {
        root_ = path_of(params["workspaceFolders"][0].at("uri").get<std::string>());
      } else if (params.value("rootUri", Json(nullptr)).is_string()) {
        root_ = path_of(params["rootUri"].get<std::string>());
      } else if (params.value("rootPath", Json(nullptr)).is_string()) {
        root_ = params["rootPath"].get<std::string>();
      }
      reply(id, Json{{"capabilities",
                      {{"textDocumentSync", {{"openClose", true}, {"change", 2}}},
                       {"documentSymbolProvider", true},
                       {"hoverProvider", true},
                       {"definitionProvider", true},
                       {"referencesProvider", true},
                       {"documentFormattingProvider", true},
                       {"completionProvider", {{"triggerCharacters", {" ", "{", ","}}}},
                       {"documentHighlightProvider", true},
                       {"foldingRangeProvider", true},
                       {"signatureHelpProvider", {{"triggerCharacters", {"(", ","}}}},
                       {"workspaceSymbolProvider", true},
                       {"renameProvider", {{"prepareProvider", true}}},
                       {"codeActionProvider", {{"codeActionKinds", {"quickfix", "refactor.rewrite"}}}},
                       {"semanticTokensProvider",
                        {{"legend", {{"tokenTypes", semantic_token_types()}, {"tokenModifiers", semantic_token_modifiers()}}},
                         {"full", true}}},
                       {"inlayHintProvider", true}}},
                     {"serverInfo", {{"name", "weldc"}, {"version", WELDC_VERSION}}}});
    } else if (method == "shutdown") {
      shut_down_ = true;
      reply(id, Json(nullptr));
    } else if (method == "textDocument/didOpen") {
      const Json& doc = params.at("textDocument");
      const std::string uri = doc.at("uri");
      const fs::path identity = documents_.identity(path_of(uri));
      documents_.text[identity] = doc.at("text").get<std::string>();
      open_[identity] = OpenDocument{uri, doc.value("version", Json(nullptr))};
      changed(identity);
    } else if (method == "textDocument/didChange") {
      const std::string uri = params.at("textDocument").at("uri");
      // A document never opened is not the server's to change (the protocol's rule): ignored.
      const fs::path identity = documents_.identity(path_of(uri));
      const auto open = documents_.text.find(identity);
      if (open == documents_.text.end()) return;
      open_[identity].version = params["textDocument"].value("version", Json(nullptr));
      std::string& text = open->second;
      for (const Json& change : params.at("contentChanges")) {
        if (!change.contains("range")) {
          text = change.at("text").get<std::string>();
          continue;
        }
        const size_t begin = offset_of(text, change["range"].at("start"));
        const size_t end = std::max(begin, offset_of(text, change["range"].at("end")));
        text.replace(begin, end - begin, change.at("text").get<std::string>());
      }
      changed(identity);
    } else if (method == "textDocument/didClose") {
      const std::string uri = params.at("textDocument").at("uri");
      const fs::path identity = documents_.identity(path_of(uri));
      documents_.text.erase(identity);
      open_.erase(identity);
      last_parsed_.erase(identity);
      reads_.erase(identity);
      notify("textDocument/publishDiagnostics", Json{{"uri", uri}, {"diagnostics", Json::array()}});
      for (const std::string& other : published_[uri]) {
        notify("textDocument/publishDiagnostics", Json{{"uri", other}, {"diagnostics", Json::array()}});
      }
      published_.erase(uri);
      changed(identity);  // what imports it reads the disk's again
    } else if (method == "textDocument/documentSymbol") {
      const std::string uri = params.at("textDocument").at("uri");
      reply_text(id, symbols_of(checked_for(uri)));
    } else if (method == "textDocument/hover" || method == "textDocument/definition") {
      const std::string uri = params.at("textDocument").at("uri");
      const Checked& checked = checked_for(uri);
      const bool hover = method == "textDocument/hover";
      if (const std::optional<NameUse> use = use_at(checked, params)) {
        return reply(id, hover ? hover_of(checked, *use) : location_of(checked.ws, use->declaration->name));
      }
      if (checked.source < 0) return reply(id, Json(nullptr));
      const SourceFile& file = checked.ws.sources().file(checked.source);
      const auto offset = static_cast<uint32_t>(offset_of(file.text(), params.at("position")));
      if (const auto import = import_at(checked, offset)) {
        // The file it reads: its top, or, for hover, where it was found.
        if (!hover) return reply(id, Json{{"uri", uri_of(import->second)}, {"range", {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 0}, {"character", 0}}}}}});
        return reply(id, Json{{"contents", {{"kind", "markdown"}, {"value", fmt::format("file `{}`", import->second.string())}}},
                              {"range", range_of(file, import->first)}});
      }
      if (const auto unit = unit_at(checked, offset); unit && hover) return reply(id, unit_hover(checked, unit->first, unit->second));
      reply(id, Json(nullptr));
    } else if (method == "textDocument/references") {
      // Among the open documents and what they import: a file no open one imports is not read.
      const std::string uri = params.at("textDocument").at("uri");
      const Checked& checked = with_every_open(path_of(uri));
      const std::optional<NameUse> use = use_at(checked, params);
      const bool with_declaration = params.value("context", Json::object()).value("includeDeclaration", false);
      reply_text(id, use ? references_of(checked, *use, with_declaration) : "[]");
    } else if (method == "textDocument/completion") {
      const std::string uri = params.at("textDocument").at("uri");
      const fs::path path = documents_.identity(path_of(uri));
      const auto open = documents_.text.find(path);
      if (open == documents_.text.end()) return reply(id, Json::array());  // completes what the editor shows
      const std::string& text = open->second;
      const size_t offset = offset_of(text, params.at("position"));
      const size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1) + 1;  // npos + 1 is 0
      // The declarations of the last version that parsed: what is being typed seldom does.
      // When that is the text as it is, its check is the document's own.
      std::unique_ptr<Checked> of_last_parsed;
      const auto last = last_parsed_.find(path);
      if (last != last_parsed_.end() && last->second != text) {
        OpenDocuments parsed = documents_;
        parsed.text[path] = last->second;
        of_last_parsed = std::make_unique<Checked>(parsed, stdlib_, path);
      }
      const Checked& checked = of_last_parsed ? *of_last_parsed : checked_for(uri);
      Json items = Json::array();
      if (checked.source >= 0) {
        for (const Completion& c : completions_at(checked.ws, checked.source, text.substr(line_start, offset - line_start),
                                                  static_cast<uint32_t>(offset))) {
          items.push_back(Json{{"label", c.label}, {"kind", c.kind}, {"detail", c.detail}});
        }
      }
      reply(id, items);
    } else if (method == "textDocument/documentHighlight") {
      // The uses of the name at the cursor in this document: its declaration written, the rest read.
      const std::string uri = params.at("textDocument").at("uri");
      const Checked& checked = checked_for(uri);
      Json highlights = Json::array();
      if (checked.source >= 0) {
        const SourceFile& file = checked.ws.sources().file(checked.source);
        const std::vector<NameUse> uses = names_of(checked.ws, checked.source);
        const std::optional<NameUse> use = name_at(uses, static_cast<uint32_t>(offset_of(file.text(), params.at("position"))));
        for (const NameUse& u : use ? uses : std::vector<NameUse>{}) {
          const Span d = u.declaration->name, target = use->declaration->name;
          if (d.file != target.file || d.begin != target.begin) continue;
          const bool declaration = u.span.file == u.declaration->name.file && u.span.begin == u.declaration->name.begin;
          highlights.push_back(Json{{"range", range_of(file, u.span)}, {"kind", declaration ? 3 : 2}});
        }
      }
      reply(id, highlights);
    } else if (method == "textDocument/foldingRange") {
      const auto open = documents_.text.find(documents_.identity(path_of(params.at("textDocument").at("uri"))));
      if (open == documents_.text.end()) return reply_error(id, kRequestFailed, "the document is not open");
      Json ranges = Json::array();
      for (const FoldingRange& r : folding_ranges(open->second)) {
        Json range{{"startLine", r.start_line}, {"endLine", r.end_line}};
        if (!r.kind.empty()) range["kind"] = r.kind;
        ranges.push_back(std::move(range));
      }
      reply(id, ranges);
    } else if (method == "textDocument/signatureHelp") {
      const auto open = documents_.text.find(documents_.identity(path_of(params.at("textDocument").at("uri"))));
      if (open == documents_.text.end()) return reply(id, Json(nullptr));
      reply(id, signature_help(open->second, offset_of(open->second, params.at("position"))));
    } else if (method == "workspace/symbol") {
      reply_text(id, workspace_symbols(params.at("query").get<std::string>()));
    } else if (method == "textDocument/semanticTokens/full") {
      const Checked& checked = checked_for(params.at("textDocument").at("uri"));
      reply_text(id, checked.source < 0 ? "{\"data\":[]}" : semantic_tokens_of(checked));
    } else if (method == "textDocument/inlayHint") {
      const Checked& checked = checked_for(params.at("textDocument").at("uri"));
      Json hints = Json::array();
      if (checked.source >= 0) {
        const SourceFile& file = checked.ws.sources().file(checked.source);
        const auto [begin, end] = offsets_of(file.text(), params.at("range"));
        for (const InlayHint& h : inlay_hints(checked.ws, checked.source, begin, end)) {
          hints.push_back(Json{{"position", position_of(file, h.at)}, {"label", h.label}, {"kind", h.kind}, {"paddingLeft", h.kind == 2}});
        }
      }
      reply(id, hints);
    } else if (method == "textDocument/codeAction") {
      const std::string uri = params.at("textDocument").at("uri");
      const Checked& checked = checked_for(uri);
      Json actions = Json::array();
      if (checked.source >= 0) {
        const SourceFile& file = checked.ws.sources().file(checked.source);
        const auto [begin, end] = offsets_of(file.text(), params.at("range"));
        std::vector<CodeAction> found = code_actions(checked.ws, checked.diags, checked.source, begin, end);
        if (std::optional<CodeAction> teach = teach_untaught(documents_, stdlib_, path_of(uri), begin, end)) {
          // The diagnostic it answers: the program's points not taught yet (E0505).
          for (size_t i = 0; i < checked.diags.all().size(); ++i) {
            if (checked.diags.all()[i].id == DiagId::E0505 && checked.diags.all()[i].span.file == checked.source) teach->diagnostic = static_cast<int>(i);
          }
          found.push_back(std::move(*teach));
        }
        for (const CodeAction& a : found) {
          Json action{{"title", a.title}, {"kind", a.kind}};
          if (a.disabled.empty()) {
            Json edits = Json::array();
            for (const TextEdit& e : a.edits) edits.push_back(Json{{"range", range_of(file, e.span)}, {"newText", e.text}});
            action["edit"] = {{"changes", {{uri, edits}}}};
          } else {
            action["disabled"] = {{"reason", a.disabled}};
          }
          if (a.diagnostic >= 0) action["diagnostics"] = Json::array({diagnostic_json(checked, checked.diags.all()[a.diagnostic], checked.source)});
          if (a.preferred) action["isPreferred"] = true;
          actions.push_back(std::move(action));
        }
      }
      reply(id, actions);
    } else if (method == "textDocument/prepareRename") {
      const std::string uri = params.at("textDocument").at("uri");
      const auto open = documents_.text.find(documents_.identity(path_of(uri)));
      if (open == documents_.text.end()) return reply_error(id, kRequestFailed, "the document is not open");
      const auto offset = static_cast<uint32_t>(offset_of(open->second, params.at("position")));
      const Checked& checked = checked_for(uri);
      const auto target = rename_target(checked.ws, checked.source, offset);
      if (const auto* why = std::get_if<std::string>(&target)) return reply_error(id, kRequestFailed, *why);
      const RenameTarget& t = std::get<RenameTarget>(target);
      SourceManager sources;
      const SourceFile& file = sources.file(sources.add(path_of(uri), open->second));
      reply(id, Json{{"range", range_of(file, Span{0, t.begin, t.end})}, {"placeholder", t.name}});
    } else if (method == "textDocument/rename") {
      const std::string uri = params.at("textDocument").at("uri");
      const auto open = documents_.text.find(documents_.identity(path_of(uri)));
      if (open == documents_.text.end()) return reply_error(id, kRequestFailed, "the document is not open");
      const auto offset = static_cast<uint32_t>(offset_of(open->second, params.at("position")));
      const auto plan = plan_rename(documents_, stdlib_, path_of(uri), offset, params.at("newName").get<std::string>(),
                                    rename_candidates());
      if (const auto* why = std::get_if<std::string>(&plan)) return reply_error(id, kRequestFailed, *why);
      Json changes = Json::object();
      for (const Renaming::File& f : std::get<Renaming>(plan).files) {
        SourceManager sources;
        const SourceFile& file = sources.file(sources.add(f.path, f.text));
        Json edits = Json::array();
        for (const auto& [begin, end] : f.spans) {
          edits.push_back(Json{{"range", range_of(file, Span{0, begin, end})}, {"newText", params["newName"]}});
        }
        changes[uri_of(f.path)] = std::move(edits);
      }
      reply(id, Json{{"changes", std::move(changes)}});
    } else if (method == "textDocument/formatting") {
      format(id, params.at("textDocument").at("uri"));
    } else if (request) {
      reply_error(id, kMethodNotFound, fmt::format("weldc lsp does not do '{}'", method));
    }
    // Other notifications ($/cancelRequest, initialized, didSave, ...) need nothing.
  }

  // The document in weldc fmt's layout: one edit that replaces it all, none if it is already.
  // A document that does not parse is not formatted (its diagnostics say why).
  void format(const Json& id, const std::string& uri) {
    const auto open = documents_.text.find(documents_.identity(path_of(uri)));
    if (open == documents_.text.end()) return reply_error(id, kRequestFailed, "the document is not open");
    const std::string& text = open->second;
    SourceManager sources;
    Diagnostics diags;
    const int source = sources.add(path_of(uri), text);
    const std::optional<std::string> formatted = format_source(sources, source, diags);
    if (!formatted) {
      const Diagnostic& error = diags.all().front();
      const int line = sources.file(source).line_column(error.span.begin).line;
      return reply_error(id, kRequestFailed, fmt::format("not formatted: line {}: {}", line, error.message));
    }
    if (*formatted == text) return reply(id, Json::array());
    const SourceFile& file = sources.file(source);
    const Json whole = {{"start", position_of(file, 0)}, {"end", position_of(file, static_cast<uint32_t>(text.size()))}};
    reply(id, Json::array({{{"range", whole}, {"newText", *formatted}}}));
  }

  // The document's diagnostics, and those of every file it reads that has any (an import that
  // does not parse, a robot system's error): what `weldc check` of it says, each in its file.
  // A file that had some from this document and has none now is told so.
  // An open document that another imports publishes its own list (what its own check says,
  // lint's findings included), so the importer leaves it alone.
  void publish(const std::string& uri) {
    const fs::path identity = documents_.identity(path_of(uri));
    const Checked& checked = checked_for(uri);
    if (checked.source >= 0 && checked.ws.file(checked.source) != nullptr) {
      last_parsed_[identity] = checked.ws.sources().file(checked.source).text();
    }
    std::set<fs::path>& reads = reads_[identity];
    reads.clear();
    for (int s = 0; s < checked.ws.sources().size(); ++s) reads.insert(documents_.identity(checked.ws.sources().file(s).path()));
    std::set<std::string> others;
    for (auto& [file, diagnostics] : diagnostics_by_file(checked)) {
      if (file == checked.source) {
        publish_list(uri, identity, std::move(diagnostics));
        continue;
      }
      const fs::path path = checked.ws.sources().file(file).path();
      if (open_.count(documents_.identity(path))) continue;
      const std::string file_uri = uri_of(path);
      others.insert(file_uri);
      publish_list(file_uri, {}, std::move(diagnostics));
    }
    if (checked.source < 0) publish_list(uri, identity, Json::array());
    for (const std::string& before : published_[uri]) {
      if (!others.count(before)) publish_list(before, {}, Json::array());
    }
    published_[uri] = std::move(others);
  }
  // With the version of the document it was checked at, when it is an open one.
  void publish_list(const std::string& uri, const fs::path& identity, Json diagnostics) {
    Json params{{"uri", uri}, {"diagnostics", std::move(diagnostics)}};
    if (const auto open = open_.find(identity); open != open_.end() && open->second.version.is_number_integer()) {
      params["version"] = open->second.version;
    }
    notify("textDocument/publishDiagnostics", std::move(params));
  }

  // After `document` was opened, edited or closed: its diagnostics, and those of every open
  // document whose last check read it (a program whose rules are being edited), anew.
  void changed(const fs::path& document) {
    checked_.clear();
    with_open_.clear();
    if (const auto open = open_.find(document); open != open_.end()) publish(open->second.uri);
    for (const auto& [identity, open] : open_) {
      const auto reads = reads_.find(identity);
      if (identity != document && reads != reads_.end() && reads->second.count(document)) publish(open.uri);
    }
  }

  // Where a rename looks: the open documents and the weld files and tables under the
  // workspace's folder (hidden folders aside), of its first kMaxRenameEntries entries (a
  // workspace opened at / is not walked whole).
  std::vector<fs::path> rename_candidates() const {
    static constexpr size_t kMaxRenameEntries = 100000;
    std::vector<fs::path> out;
    for (const auto& [path, text] : documents_.text) out.push_back(path);
    if (root_.empty()) return out;
    std::error_code error;
    fs::recursive_directory_iterator it(root_, fs::directory_options::skip_permission_denied, error), end;
    for (size_t seen = 0; !error && it != end && seen < kMaxRenameEntries; it.increment(error), ++seen) {
      const std::string name = it->path().filename().string();
      if (it->is_directory(error) && name.starts_with(".")) {
        it.disable_recursion_pending();
        continue;
      }
      const std::string extension = it->path().extension().string();
      if (it->is_regular_file(error) && (extension == ".weld" || extension == ".csv")) out.push_back(it->path());
    }
    return out;
  }

  // The declarations whose names match `query`, in the open documents and the files they
  // import, as SymbolInformation: at most kMaxWorkspaceSymbols of them (a ship's blocks hold
  // hundreds of thousands of sections; the editor asks again as the query grows).
  std::string workspace_symbols(const std::string& query) {
    static constexpr size_t kMaxWorkspaceSymbols = 500;
    JsonText out = JsonText::compact();
    out.begin_array();
    if (documents_.text.empty()) {
      out.end_array();
      return out.text();
    }
    const Checked& checked = with_every_open(documents_.text.begin()->first);
    size_t written = 0;
    auto symbol = [&](const SourceFile& file, const ast::Name& name, int kind, const std::string& container) {
      if (written == kMaxWorkspaceSymbols || !matches(query, name.text)) return;
      ++written;
      out.begin_object();
      out.key("name");
      out.value(name.text);
      out.key("kind");
      out.count(static_cast<uint64_t>(kind));
      out.key("location");
      out.begin_object();
      out.key("uri");
      out.value(uri_of(file.path()));
      out.key("range");
      write_range(out, file, name.span);
      out.end_object();
      if (!container.empty()) {
        out.key("containerName");
        out.value(container);
      }
      out.end_object();
    };
    for (int source = 0; source < checked.ws.sources().size(); ++source) {
      const ast::File* file = checked.ws.file(source);
      if (file == nullptr) continue;
      const SourceFile& text = checked.ws.sources().file(source);
      for (const ast::Declaration& decl : file->declarations) {
        std::visit(
            [&](const auto& d) {
              using T = std::decay_t<decltype(d)>;
              if constexpr (std::is_same_v<T, ast::Robot>) {
                symbol(text, d.name, d.system ? kObject : kClass, "");
              } else if constexpr (std::is_same_v<T, ast::Section>) {
                symbol(text, d.name, kStruct, "");
                for (const ast::SectionItem& item : d.items) {
                  if (const auto* p = std::get_if<ast::Param>(&item)) symbol(text, p->name, kField, d.name.text);
                }
              } else if constexpr (std::is_same_v<T, ast::Rules>) {
                for (const ast::RulesItem& item : d.items) {
                  if (const auto* p = std::get_if<ast::Point>(&item)) symbol(text, p->name, kConstant, "rules for " + d.section.text);
                }
              } else if constexpr (std::is_same_v<T, ast::Program>) {
                symbol(text, d.name, kFunction, "");
                for (const ast::Condition& c : d.conditions) symbol(text, c.name, kProperty, d.name.text);
              } else if constexpr (std::is_same_v<T, ast::Block>) {
                symbol(text, d.name, kModule, "");
                for (const ast::BlockSection& b : d.sections) symbol(text, b.id, kObject, d.name.text);
              }
            },
            decl);
      }
    }
    out.end_array();
    return out.text();
  }

  // `document` checked with every open document loaded after it, until one changes.
  const Checked& with_every_open(const fs::path& document) {
    std::unique_ptr<Checked>& cached = with_open_[documents_.identity(document)];
    if (!cached) {
      std::vector<fs::path> open;
      for (const auto& [path, text] : documents_.text) open.push_back(path);
      cached = std::make_unique<Checked>(documents_, stdlib_, document, open);
    }
    return *cached;
  }

  // The document checked as the open documents are now: once for its diagnostics, and reused
  // by every request until an open document changes (an outline of 16 000 sections then costs
  // its own work alone, not a check of the block).
  const Checked& checked_for(const std::string& uri) {
    std::unique_ptr<Checked>& checked = checked_[documents_.identity(path_of(uri))];
    if (!checked) checked = std::make_unique<Checked>(documents_, stdlib_, path_of(uri));
    return *checked;
  }

  void reply(const Json& id, Json result) { send(Json{{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}}); }
  // A reply whose result is written already, as JSON text.
  void reply_text(const Json& id, const std::string& result) {
    send_body("{\"jsonrpc\":\"2.0\",\"id\":" + id.dump() + ",\"result\":" + result + "}");
  }
  void notify(const std::string& method, Json params) {
    send(Json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
  }
  void send(const Json& message) { send_body(message.dump()); }
  void send_body(const std::string& body) {
    out_ << "Content-Length: " << body.size() << "\r\n\r\n" << body;
    out_.flush();
  }

  std::ostream& out_;
  std::vector<fs::path> stdlib_;
  fs::path root_;  // the workspace's folder, if the editor named one
  OpenDocuments documents_;
  struct OpenDocument {
    std::string uri;  // as the editor names it
    Json version;     // the editor's, as of its last change (null if it gave none)
  };
  std::map<fs::path, OpenDocument> open_;  // by identity
  std::map<fs::path, std::set<fs::path>> reads_;  // by open document: the files its last check read
  std::map<fs::path, std::string> last_parsed_;  // each document's last text that parsed
  std::map<fs::path, std::unique_ptr<Checked>> checked_;  // by document, until an open document changes
  std::map<fs::path, std::unique_ptr<Checked>> with_open_;  // the same, with every open document loaded after it
  std::map<std::string, std::set<std::string>> published_;  // by document: the other files it gave diagnostics
  bool initialized_ = false;
  bool shut_down_ = false;
  int exit_code_ = 1;
};

}  // namespace

int run_lsp(std::istream& in, std::ostream& out, const std::vector<fs::path>& stdlib) {
  Server server(out, stdlib);
  for (;;) {
    // The header: lines up to an empty one; only Content-Length matters.
    std::optional<size_t> length;
    bool malformed = false;
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty()) break;
      const std::string key = "content-length:";
      std::string lower = line.substr(0, key.size());
      for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (lower != key) continue;
      try {
        size_t used = 0;
        const std::string value = line.substr(key.size());
        length = std::stoull(value, &used);
        if (value.find_first_not_of(" \t", used) != std::string::npos) malformed = true;
      } catch (const std::exception&) {
        malformed = true;
      }
    }
    if (!in) return server.exit_code();  // the end of the stream, or of it inside a header
    if (!length || malformed) {
      server.reply_error(Json(nullptr), kParseError, "a message without a valid Content-Length header");
      continue;
    }
    if (*length > kMaxLspMessage) {
      in.ignore(static_cast<std::streamsize>(*length));
      server.reply_error(Json(nullptr), kInvalidRequest,
                         fmt::format("a message of {} bytes: weldc lsp reads at most {} MiB", *length, kMaxLspMessage >> 20));
      continue;
    }
    std::string body(*length, '\0');
    in.read(body.data(), static_cast<std::streamsize>(*length));
    if (static_cast<size_t>(in.gcount()) != *length) return server.exit_code();  // cut off
    std::string why;
    std::optional<Json> message = read_json<Json>(body, kMaxLspMessageDepth, &why);
    if (!message) {
      server.reply_error(Json(nullptr), kParseError, "the message is not read: " + why);
      continue;
    }
    if (!server.handle(*message)) return server.exit_code();
  }
}

}  // namespace weldc
