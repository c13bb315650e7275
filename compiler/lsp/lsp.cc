#include "compiler/lsp/lsp.h"

#include <algorithm>
#include <istream>
#include <map>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compiler/lsp/names.h"
#include "compiler/front/file_reader.h"
#include "compiler/front/format.h"
#include "compiler/front/json_read.h"
#include "compiler/front/workspace.h"
#include "compiler/lint/lint.h"
#include "compiler/sema/check.h"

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

// The open documents, in front of the file system: what the editor shows is what is
// checked, saved or not, and the files it imports are read from disk as usual.
class OpenDocuments : public FileReader {
 public:
  std::map<fs::path, std::string> text;  // by identity

  Result read(const fs::path& path, std::uintmax_t max_bytes) override {
    if (const auto it = text.find(disk_.identity(path)); it != text.end()) {
      Result r;
      if (it->second.size() > max_bytes) {
        r.status = Status::kTooLarge;
        r.size = it->second.size();
      } else {
        r.status = Status::kRead;
        r.text = it->second;
      }
      return r;
    }
    return disk_.read(path, max_bytes);
  }
  bool is_file(const fs::path& path) override { return text.count(disk_.identity(path)) > 0 || disk_.is_file(path); }
  fs::path identity(const fs::path& path) override { return disk_.identity(path); }

 private:
  RealFileReader disk_;
};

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

Json position_of(const std::string& text, uint32_t offset) {
  int line = 0;
  size_t start = 0;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      start = i + 1;
    }
  }
  int character = 0;
  for (size_t i = start; i < offset && i < text.size(); i += utf8_length(static_cast<unsigned char>(text[i]))) {
    character += utf8_length(static_cast<unsigned char>(text[i])) == 4 ? 2 : 1;
  }
  return Json{{"line", line}, {"character", character}};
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

Json range_of(const std::string& text, Span span) {
  return Json{{"start", position_of(text, span.begin)}, {"end", position_of(text, std::max(span.end, span.begin))}};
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

Json diagnostics_of(const Checked& checked, const std::string& uri) {
  Json out = Json::array();
  if (checked.source < 0) return out;
  const std::string& text = checked.ws.sources().file(checked.source).text();
  for (const Diagnostic& d : checked.diags.all()) {
    if (d.span.file != checked.source) continue;
    std::string message = d.message;
    for (const std::string& note : d.notes) message += "\nnote: " + note;
    if (!d.help.empty()) message += "\nhelp: " + d.help;
    Json related = Json::array();
    for (const Label& label : d.secondary) {
      if (label.span.file != checked.source) continue;
      related.push_back(Json{{"location", {{"uri", uri}, {"range", range_of(text, label.span)}}}, {"message", label.message}});
    }
    Json diagnostic{{"range", range_of(text, d.span)},
                    {"severity", d.severity() == Severity::Error ? 1 : d.severity() == Severity::Warning ? 2 : 3},
                    {"code", info(d.id).id},
                    {"source", "weldc"},
                    {"message", message}};
    if (!related.empty()) diagnostic["relatedInformation"] = related;
    out.push_back(std::move(diagnostic));
  }
  return out;
}

// The protocol's SymbolKind numbers.
enum SymbolKind { kModule = 2, kNamespace = 3, kClass = 5, kProperty = 7, kField = 8, kFunction = 12, kVariable = 13,
                  kConstant = 14, kObject = 19, kStruct = 23 };

Json symbol(const std::string& text, const ast::Name& name, int kind, std::string detail, Json children = Json::array()) {
  const Json range = range_of(text, name.span);
  Json s{{"name", name.text}, {"kind", kind}, {"range", range}, {"selectionRange", range}, {"children", children}};
  if (!detail.empty()) s["detail"] = std::move(detail);
  return s;
}

Json symbols_of(const Checked& checked) {
  Json out = Json::array();
  const ast::File* file = checked.source < 0 ? nullptr : checked.ws.file(checked.source);
  if (file == nullptr) return out;
  const std::string& text = checked.ws.sources().file(checked.source).text();
  for (const ast::Declaration& decl : file->declarations) {
    std::visit(
        [&](const auto& d) {
          using T = std::decay_t<decltype(d)>;
          Json children = Json::array();
          if constexpr (std::is_same_v<T, ast::Robot>) {
            out.push_back(symbol(text, d.name, d.system ? kObject : kClass, d.system ? "robot system" : "robot model"));
          } else if constexpr (std::is_same_v<T, ast::Section>) {
            for (const ast::SectionItem& item : d.items) {
              if (const auto* p = std::get_if<ast::Param>(&item)) children.push_back(symbol(text, p->name, kField, "param"));
              if (const auto* l = std::get_if<ast::Let>(&item)) children.push_back(symbol(text, l->name, kVariable, "let"));
              if (const auto* p = std::get_if<ast::Plate>(&item)) children.push_back(symbol(text, p->name, kObject, "plate"));
            }
            out.push_back(symbol(text, d.name, kStruct, "section type", children));
          } else if constexpr (std::is_same_v<T, ast::Rules>) {
            for (const ast::RulesItem& item : d.items) {
              if (const auto* l = std::get_if<ast::Let>(&item)) children.push_back(symbol(text, l->name, kVariable, "let"));
              if (const auto* p = std::get_if<ast::Point>(&item)) children.push_back(symbol(text, p->name, kConstant, "point"));
            }
            out.push_back(symbol(text, d.section, kNamespace, "rules", children));
          } else if constexpr (std::is_same_v<T, ast::Program>) {
            for (const ast::TeachPoint& t : d.teach) {
              children.push_back(symbol(text, t.name, kConstant, t.at ? "at " + t.at->text : "fixed"));
            }
            for (const ast::Condition& c : d.conditions) children.push_back(symbol(text, c.name, kProperty, "condition"));
            out.push_back(symbol(text, d.name, kFunction, "program for " + d.section.text, children));
          } else if constexpr (std::is_same_v<T, ast::Block>) {
            for (const ast::BlockSection& s : d.sections) children.push_back(symbol(text, s.id, kObject, s.type.text));
            out.push_back(symbol(text, d.name, kModule, "block", children));
          }
        },
        decl);
  }
  return out;
}

// What hover shows of a declaration: its kind and name, the lines that declare it, and where.
Json hover_of(const Checked& checked, const NameUse& use) {
  const NamedDeclaration& d = use.declaration;
  const SourceFile& file = checked.ws.sources().file(d.name.file);
  std::string lines;
  for (const std::string& line : d.source) lines += line + "\n";
  const std::string name = file.text().substr(d.name.begin, d.name.end - d.name.begin);
  const std::string value = fmt::format("{} `{}`\n```weld\n{}```\n{}:{}", d.kind, name, lines, file.path(),
                                        file.line_column(d.name.begin).line);
  const std::string& text = checked.ws.sources().file(checked.source).text();
  return Json{{"contents", {{"kind", "markdown"}, {"value", value}}}, {"range", range_of(text, use.span)}};
}

Json location_of(const Workspace& ws, Span span) {
  const SourceFile& file = ws.sources().file(span.file);
  return Json{{"uri", uri_of(file.path())}, {"range", range_of(file.text(), span)}};
}

// Every use of the declaration `use` names, in every file of the workspace, in file order.
Json references_of(const Checked& checked, const NameUse& use, bool with_declaration) {
  Json out = Json::array();
  const Span target = use.declaration.name;
  for (int source = 0; source < checked.ws.sources().size(); ++source) {
    for (const NameUse& u : names_of(checked.ws, source)) {
      const Span d = u.declaration.name;
      if (d.file != target.file || d.begin != target.begin) continue;
      const bool is_declaration = u.span.file == d.file && u.span.begin == d.begin;
      if (!is_declaration || with_declaration) out.push_back(location_of(checked.ws, u.span));
    }
  }
  return out;
}

// The name at the request's position in its document, if there is one.
std::optional<NameUse> use_at(const Checked& checked, const Json& params) {
  if (checked.source < 0) return std::nullopt;
  const std::string& text = checked.ws.sources().file(checked.source).text();
  return name_at(names_of(checked.ws, checked.source), static_cast<uint32_t>(offset_of(text, params.at("position"))));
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
      initialized_ = true;
      reply(id, Json{{"capabilities",
                      {{"textDocumentSync", {{"openClose", true}, {"change", 2}}},
                       {"documentSymbolProvider", true},
                       {"hoverProvider", true},
                       {"definitionProvider", true},
                       {"referencesProvider", true},
                       {"documentFormattingProvider", true},
                       {"completionProvider", Json::object()}}},
                     {"serverInfo", {{"name", "weldc"}, {"version", WELDC_VERSION}}}});
    } else if (method == "shutdown") {
      shut_down_ = true;
      reply(id, Json(nullptr));
    } else if (method == "textDocument/didOpen") {
      const Json& doc = params.at("textDocument");
      const std::string uri = doc.at("uri");
      documents_.text[documents_.identity(path_of(uri))] = doc.at("text").get<std::string>();
      publish(uri);
    } else if (method == "textDocument/didChange") {
      const std::string uri = params.at("textDocument").at("uri");
      std::string& text = documents_.text[documents_.identity(path_of(uri))];
      for (const Json& change : params.at("contentChanges")) {
        if (!change.contains("range")) {
          text = change.at("text").get<std::string>();
          continue;
        }
        const size_t begin = offset_of(text, change["range"].at("start"));
        const size_t end = std::max(begin, offset_of(text, change["range"].at("end")));
        text.replace(begin, end - begin, change.at("text").get<std::string>());
      }
      publish(uri);
    } else if (method == "textDocument/didClose") {
      const std::string uri = params.at("textDocument").at("uri");
      documents_.text.erase(documents_.identity(path_of(uri)));
      last_parsed_.erase(documents_.identity(path_of(uri)));
      notify("textDocument/publishDiagnostics", Json{{"uri", uri}, {"diagnostics", Json::array()}});
    } else if (method == "textDocument/documentSymbol") {
      const std::string uri = params.at("textDocument").at("uri");
      reply(id, symbols_of(Checked(documents_, stdlib_, path_of(uri))));
    } else if (method == "textDocument/hover" || method == "textDocument/definition") {
      const std::string uri = params.at("textDocument").at("uri");
      const Checked checked(documents_, stdlib_, path_of(uri));
      const std::optional<NameUse> use = use_at(checked, params);
      if (!use) reply(id, Json(nullptr));
      else reply(id, method == "textDocument/hover" ? hover_of(checked, *use) : location_of(checked.ws, use->declaration.name));
    } else if (method == "textDocument/references") {
      // Among the open documents and what they import: a file no open one imports is not read.
      const std::string uri = params.at("textDocument").at("uri");
      std::vector<fs::path> open;
      for (const auto& [path, text] : documents_.text) open.push_back(path);
      const Checked checked(documents_, stdlib_, path_of(uri), open);
      const std::optional<NameUse> use = use_at(checked, params);
      const bool with_declaration = params.value("context", Json::object()).value("includeDeclaration", false);
      reply(id, use ? references_of(checked, *use, with_declaration) : Json::array());
    } else if (method == "textDocument/completion") {
      const std::string uri = params.at("textDocument").at("uri");
      const fs::path path = documents_.identity(path_of(uri));
      const auto open = documents_.text.find(path);
      if (open == documents_.text.end()) return reply(id, Json::array());  // completes what the editor shows
      const std::string& text = open->second;
      const size_t offset = offset_of(text, params.at("position"));
      const size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1) + 1;  // npos + 1 is 0
      // The declarations of the last version that parsed: what is being typed seldom does.
      OpenDocuments parsed = documents_;
      if (const auto it = last_parsed_.find(path); it != last_parsed_.end()) parsed.text[path] = it->second;
      const Checked checked(parsed, stdlib_, path);
      Json items = Json::array();
      if (checked.source >= 0) {
        for (const Completion& c : completions_at(checked.ws, checked.source, text.substr(line_start, offset - line_start),
                                                  static_cast<uint32_t>(offset))) {
          items.push_back(Json{{"label", c.label}, {"kind", c.kind}, {"detail", c.detail}});
        }
      }
      reply(id, items);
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
    const Json whole = {{"start", position_of(text, 0)}, {"end", position_of(text, static_cast<uint32_t>(text.size()))}};
    reply(id, Json::array({{{"range", whole}, {"newText", *formatted}}}));
  }

  void publish(const std::string& uri) {
    const Checked checked(documents_, stdlib_, path_of(uri));
    if (checked.source >= 0 && checked.ws.file(checked.source) != nullptr) {
      last_parsed_[documents_.identity(path_of(uri))] = checked.ws.sources().file(checked.source).text();
    }
    notify("textDocument/publishDiagnostics", Json{{"uri", uri}, {"diagnostics", diagnostics_of(checked, uri)}});
  }

  void reply(const Json& id, Json result) { send(Json{{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}}); }
  void notify(const std::string& method, Json params) {
    send(Json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
  }
  void send(const Json& message) {
    const std::string body = message.dump();
    out_ << "Content-Length: " << body.size() << "\r\n\r\n" << body;
    out_.flush();
  }

  std::ostream& out_;
  std::vector<fs::path> stdlib_;
  OpenDocuments documents_;
  std::map<fs::path, std::string> last_parsed_;  // each document's last text that parsed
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
