#include "compiler/lsp/lsp.h"

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// A scripted client: the messages it sends, framed as the protocol frames them.
std::string framed_text(const std::string& body) {
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}
std::string framed(const Json& message) { return framed_text(message.dump()); }
Json request(int id, const std::string& method, Json params = Json::object()) {
  return Json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}};
}
Json notification(const std::string& method, Json params = Json::object()) {
  return Json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}

struct Session {
  int code;
  std::vector<Json> replies;

  // The publishDiagnostics notifications, in order, as (uri, their params).
  std::vector<std::pair<std::string, Json>> published() const {
    std::vector<std::pair<std::string, Json>> out;
    for (const Json& r : replies) {
      if (r.value("method", "") == "textDocument/publishDiagnostics") out.emplace_back(r["params"]["uri"], r["params"]);
    }
    return out;
  }
  // `key` of each item of the result of request `id`: the labels of a completion, the titles
  // of code actions.
  std::vector<std::string> each(int id, const std::string& key) const {
    std::vector<std::string> out;
    const Json whole = reply(id);  // held: a range over a part of a temporary would outlive it
    for (const Json& item : whole["result"]) out.push_back(item[key]);
    return out;
  }
  // The reply to request `id`.
  Json reply(int id) const {
    for (const Json& r : replies) {
      if (r.contains("id") && r["id"] == id) return r;
    }
    return Json{{"missing reply", id}};
  }
  std::string all() const {
    std::string text;
    for (const Json& r : replies) text += r.dump() + "\n";
    return text;
  }
};

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
std::string uri_of(const fs::path& path) { return "file://" + path.lexically_normal().string(); }
std::string opened(const std::string& uri, const std::string& text, int version = 1) {
  return framed(notification("textDocument/didOpen",
                             {{"textDocument", {{"uri", uri}, {"languageId", "weld"}, {"version", version}, {"text", text}}}}));
}
// Request `id` of `method` at a position of the document `uri`.
std::string asked(int id, const std::string& method, const std::string& uri, int line, int character) {
  return framed(request(id, method, {{"textDocument", {{"uri", uri}}}, {"position", {{"line", line}, {"character", character}}}}));
}
std::string changed_to(const std::string& uri, const std::string& text, int version) {
  return framed(notification("textDocument/didChange", {{"textDocument", {{"uri", uri}, {"version", version}}},
                                                        {"contentChanges", {{{"text", text}}}}}));
}

// Runs the server on `input` and splits what it wrote into messages.
Session serve(const std::string& input) {
  std::istringstream in(input);
  std::ostringstream out;
  Session s;
  s.code = run_lsp(in, out, {WELDC_SOURCE_DIR "/stdlib"});
  const std::string text = out.str();
  for (size_t at = 0; at < text.size();) {
    const size_t header_end = text.find("\r\n\r\n", at);
    EXPECT_NE(header_end, std::string::npos) << text.substr(at);
    if (header_end == std::string::npos) break;
    EXPECT_EQ(text.compare(at, 16, "Content-Length: "), 0);
    const size_t length = std::stoul(text.substr(at + 16, header_end - at - 16));
    s.replies.push_back(Json::parse(text.substr(header_end + 4, length)));
    at = header_end + 4 + length;
  }
  return s;
}

// A section type with an error on line 3: a parameter's default of the wrong dimension.
const std::string kSection =
    "section plate_demo \"a demo\" {\n"
    "  param depth : length in 250 mm .. 420 mm = 330 mm \"how deep\"\n"
    "  param width : length in 100 mm .. 200 mm = 150 deg \"how wide\"\n"
    "}\n";

TEST(Lsp, InitializeOpenChangeAndShutDown) {
  const fs::path dir = testing_files::scratch("weldc-lsp");
  const std::string uri = "file://" + (dir / "plate%20demo.weld").string();
  const Json open = notification("textDocument/didOpen",
                                 {{"textDocument", {{"uri", uri}, {"languageId", "weld"}, {"version", 1}, {"text", kSection}}}});
  // The error fixed by an incremental change: "150 deg" becomes "150 mm" (line 3, 0-based 2).
  const Json change = notification(
      "textDocument/didChange",
      {{"textDocument", {{"uri", uri}, {"version", 2}}},
       {"contentChanges", {{{"range", {{"start", {{"line", 2}, {"character", 49}}}, {"end", {{"line", 2}, {"character", 52}}}}},
                            {"text", "mm"}}}}});
  const Session s = serve(framed(request(1, "initialize", {{"capabilities", Json::object()}})) +
                          framed(notification("initialized")) + framed(open) +
                          framed(request(2, "textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})) +
                          framed(change) + framed(request(3, "shutdown")) + framed(notification("exit")));
  EXPECT_EQ(s.code, 0);
  ASSERT_EQ(s.replies.size(), 5u);

  EXPECT_EQ(s.replies[0]["id"], 1);
  EXPECT_EQ(s.replies[0]["result"]["capabilities"],
            Json::parse(R"({"textDocumentSync": {"openClose": true, "change": 2}, "documentSymbolProvider": true,
                            "hoverProvider": true, "definitionProvider": true, "referencesProvider": true,
                            "documentFormattingProvider": true,
                            "completionProvider": {"triggerCharacters": [" ", "{", ","]},
                            "documentHighlightProvider": true, "foldingRangeProvider": true,
                            "signatureHelpProvider": {"triggerCharacters": ["(", ","]}, "workspaceSymbolProvider": true,
                            "renameProvider": {"prepareProvider": true},
                            "codeActionProvider": {"codeActionKinds": ["quickfix", "refactor.rewrite"]},
                            "semanticTokensProvider": {"legend": {"tokenTypes": ["namespace", "type", "class", "function",
                                "parameter", "variable", "enumMember", "event", "unit"], "tokenModifiers": ["declaration"]},
                                "full": true},
                            "inlayHintProvider": true})"));
  EXPECT_EQ(s.replies[0]["result"]["serverInfo"]["name"], "weldc");

  // On open: check's error, at the unit, with its id.
  EXPECT_EQ(s.replies[1]["method"], "textDocument/publishDiagnostics");
  EXPECT_EQ(s.replies[1]["params"]["uri"], uri);
  const Json& diagnostics = s.replies[1]["params"]["diagnostics"];
  ASSERT_EQ(diagnostics.size(), 1u) << diagnostics.dump(2);
  EXPECT_EQ(diagnostics[0]["severity"], 1);
  EXPECT_EQ(diagnostics[0]["source"], "weldc");
  EXPECT_EQ(diagnostics[0]["range"], Json::parse(R"({"start": {"line": 2, "character": 45}, "end": {"line": 2, "character": 52}})"));
  EXPECT_EQ(diagnostics[0]["code"], "E0302");
  EXPECT_EQ(diagnostics[0]["message"], "the default of 'width' must be a length, not an angle");

  // The outline: the section type and its parameters.
  EXPECT_EQ(s.replies[2]["id"], 2);
  const Json& symbols = s.replies[2]["result"];
  ASSERT_EQ(symbols.size(), 1u);
  EXPECT_EQ(symbols[0]["name"], "plate_demo");
  EXPECT_EQ(symbols[0]["kind"], 23);
  EXPECT_EQ(symbols[0]["range"], Json::parse(R"({"start": {"line": 0, "character": 8}, "end": {"line": 0, "character": 18}})"));
  ASSERT_EQ(symbols[0]["children"].size(), 2u);
  EXPECT_EQ(symbols[0]["children"][1]["name"], "width");
  EXPECT_EQ(symbols[0]["children"][1]["detail"], "param");

  // After the change: clean.
  EXPECT_EQ(s.replies[3]["method"], "textDocument/publishDiagnostics");
  EXPECT_EQ(s.replies[3]["params"]["diagnostics"], Json::array());
  EXPECT_EQ(s.replies[4]["id"], 3);
  EXPECT_EQ(s.replies[4]["result"], nullptr);
}

// A change that breaks the syntax is said at once, where it is; imports are read from the
// standard library as check reads them.
TEST(Lsp, ADidChangeWithASyntaxErrorIsDiagnosed) {
  const std::string uri = "file:///nonexistent/weldc-lsp/demo.weld";
  const Json open = notification("textDocument/didOpen",
                                 {{"textDocument", {{"uri", uri}, {"languageId", "weld"}, {"version", 1},
                                                    {"text", "import robots/mini6\n"}}}});
  const Json change = notification("textDocument/didChange",
                                   {{"textDocument", {{"uri", uri}, {"version", 2}}},
                                    {"contentChanges", {{{"text", "import robots/mini6\nsection {\n"}}}}});
  const Session s = serve(framed(request(1, "initialize")) + framed(open) + framed(change) +
                          framed(request(2, "shutdown")) + framed(notification("exit")));
  ASSERT_EQ(s.replies.size(), 4u);
  EXPECT_EQ(s.replies[1]["params"]["diagnostics"], Json::array()) << s.replies[1].dump(2);
  const Json& broken = s.replies[2]["params"]["diagnostics"];
  ASSERT_EQ(broken.size(), 1u) << broken.dump(2);
  EXPECT_EQ(broken[0]["range"], Json::parse(R"({"start": {"line": 1, "character": 8}, "end": {"line": 1, "character": 9}})"));
  EXPECT_EQ(broken[0]["code"], "E0100");
  EXPECT_EQ(broken[0]["message"], "expected a name");
}

// Bad input is answered, never a crash or a hang: a request before initialize, malformed
// JSON, a header without a length, a message over the limit, an unknown method, parameters
// that are not the protocol's, and exit without shutdown (exit code 1).
TEST(Lsp, BadInputIsAnsweredAndTheServerGoesOn) {
  const std::string huge_header = "Content-Length: " + std::to_string(kMaxLspMessage + 1) + "\r\n\r\n";
  const Session s = serve(framed(request(1, "textDocument/documentSymbol")) + "Content-Length: 7\r\n\r\n{\"id\":1" +
                          "Content-Type: x\r\n\r\n" + huge_header + std::string(kMaxLspMessage + 1, ' ') +
                          framed(request(2, "initialize")) + framed(request(3, "textDocument/moniker")) +
                          framed(request(4, "textDocument/didOpen")) + framed(notification("exit")));
  EXPECT_EQ(s.code, 1) << "exit without shutdown";
  ASSERT_EQ(s.replies.size(), 7u);
  EXPECT_EQ(s.replies[0]["error"]["code"], -32002);
  EXPECT_EQ(s.replies[0]["id"], 1);
  EXPECT_EQ(s.replies[1]["error"], Json::parse(R"({"code": -32700, "message": "the message is not read: not JSON"})"));
  EXPECT_EQ(s.replies[2]["error"],
            Json::parse(R"({"code": -32700, "message": "a message without a valid Content-Length header"})"));
  EXPECT_EQ(s.replies[3]["error"]["code"], -32600);
  EXPECT_EQ(s.replies[3]["error"]["message"], "a message of 67108865 bytes: weldc lsp reads at most 64 MiB");
  EXPECT_EQ(s.replies[4]["id"], 2);
  EXPECT_EQ(s.replies[5]["error"], Json::parse(R"({"code": -32601, "message": "weldc lsp does not do 'textDocument/moniker'"})"));
  EXPECT_EQ(s.replies[6]["id"], 4);
  EXPECT_EQ(s.replies[6]["error"]["code"], -32602) << "a didOpen without its document";
}

// A message nested 150 000 deep (300 KB) before `initialize`: refused unread, and the
// server goes on (it used to die in nlohmann's recursive copy of the value).
TEST(Lsp, AMessageNestedTooDeepIsRefusedAndTheServerGoesOn) {
  const std::string deep = "{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"initialize\",\"params\":" +
                           std::string(150000, '[') + std::string(150000, ']') + "}";
  const Session s = serve(framed_text(deep) + framed(request(2, "initialize")) + framed(request(3, "shutdown")) +
                          framed(notification("exit")));
  EXPECT_EQ(s.code, 0);
  ASSERT_EQ(s.replies.size(), 3u);
  EXPECT_EQ(s.replies[0]["error"],
            Json::parse(R"({"code": -32700, "message": "the message is not read: nested more than 64 deep"})"));
  EXPECT_EQ(s.replies[1]["id"], 2);
  EXPECT_TRUE(s.replies[1].contains("result"));
}

// Round 3, minor: a request whose id is an object was executed, `shutdown` too; a didChange of
// a document never opened created it (and published its diagnostics).
TEST(Lsp, ARequestWithAnObjectIdIsRefusedAndAChangeOfNoOpenDocumentIgnored) {
  Json shutdown = request(2, "shutdown");
  shutdown["id"] = Json{{"x", 1}};
  const std::string uri = "file:///nowhere/never-opened.weld";
  const Json change = notification("textDocument/didChange",
                                   {{"textDocument", {{"uri", uri}, {"version", 2}}}, {"contentChanges", {{{"text", "x"}}}}});
  const Session s = serve(framed(request(1, "initialize")) + framed(shutdown) + framed(change) +
                          framed(request(3, "textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})) +
                          framed(request(4, "shutdown")) + framed(notification("exit")));
  EXPECT_EQ(s.code, 0);
  ASSERT_EQ(s.replies.size(), 4u);
  EXPECT_EQ(s.replies[1], Json::parse(R"({"jsonrpc": "2.0", "id": null,
                                          "error": {"code": -32600, "message": "a request's id is a number or a string"}})"));
  EXPECT_EQ(s.replies[2]["id"], 3) << "still running: the shutdown was not executed; no diagnostics published";
  EXPECT_EQ(s.replies[2]["result"], Json::array());
  EXPECT_EQ(s.replies[3]["id"], 4);
}

// Round 3, 11: an error in a file the document imports (a syntax error; an import cycle) was
// published as an empty list for the document and nothing for the file, where `weldc check`
// reports it. Now each file that has diagnostics gets them, and a file fixed is told so.
TEST(Lsp, AnImportedFilesErrorsArePublishedInThatFile) {
  const fs::path dir = testing_files::scratch("weldc-lsp");
  std::ofstream(dir / "broken.weld") << "section broken \"no end\" {\n  param depth : length in 1 mm .. 2 mm = 1 mm\n";
  std::ofstream(dir / "a.weld") << "import \"b.weld\"\n";
  std::ofstream(dir / "b.weld") << "import \"a.weld\"\n";
  const std::string uri = "file://" + (dir / "main.weld").string();
  auto open = [&](const std::string& text, int version) {
    return framed(notification("textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"languageId", "weld"},
                                                                           {"version", version}, {"text", text}}}}));
  };
  const Session s = serve(framed(request(1, "initialize")) + open("import \"broken.weld\"\n", 1) +
                          framed(notification("textDocument/didClose", {{"textDocument", {{"uri", uri}}}})) +
                          open("import \"a.weld\"\n", 2) + framed(request(2, "shutdown")) + framed(notification("exit")));
  ASSERT_EQ(s.replies.size(), 8u) << [&] { std::string all; for (const Json& r : s.replies) all += r.dump() + "\n"; return all; }();
  auto published = [&](size_t i) { return std::pair{s.replies[i]["params"]["uri"], s.replies[i]["params"]["diagnostics"]}; };
  // The syntax error, in broken.weld; the document itself clean.
  EXPECT_EQ(published(1).first, uri);
  EXPECT_EQ(published(1).second, Json::array());
  EXPECT_EQ(published(2).first, "file://" + (dir / "broken.weld").string());
  ASSERT_EQ(published(2).second.size(), 1u);
  EXPECT_EQ(published(2).second[0]["code"], "E0100");
  EXPECT_EQ(published(2).second[0]["range"]["start"]["line"], 2);
  // Closed: both cleared.
  EXPECT_EQ(published(3), std::pair(Json(uri), Json::array()));
  EXPECT_EQ(published(4), std::pair(Json("file://" + (dir / "broken.weld").string()), Json::array()));
  // The cycle a.weld -> b.weld -> a.weld, said where b.weld imports a.weld.
  EXPECT_EQ(published(5).first, uri);
  EXPECT_EQ(published(6).first, "file://" + (dir / "b.weld").string());
  ASSERT_EQ(published(6).second.size(), 1u);
  EXPECT_EQ(published(6).second[0]["code"], "E0203");
  EXPECT_EQ(published(6).second[0]["message"],
            "import cycle: a.weld imports b.weld imports a.weld\nhelp: move what both files need into a third one that imports neither");
}

// A block whose robot system is broken on disk, not open: check's error is published for the
// system's file, and a requirement's label in the section type's file is related information.
TEST(Lsp, ABlocksErrorsInTheFilesItReadsAreShownWhereTheyAre) {
  const fs::path dir = testing_files::scratch("weldc-lsp");
  fs::create_directories(dir / "systems");
  std::string system = text_of(fs::path(WELDC_SOURCE_DIR) / "examples/blocks/systems/cart02.weld");
  system.replace(system.find("beta = 0.351 deg"), 16, "beta = 0.351 mm");
  std::ofstream(dir / "systems/cart02.weld") << system;
  const fs::path corner_v = fs::path(WELDC_SOURCE_DIR) / "tests/cases/imports/lib/corner_v.weld";
  const std::string block =
      "import \"systems/cart02.weld\"\n"
      "import \"" + corner_v.string() + "\"\n"
      "block B \"demo\" {\n"
      "  section S1 : corner_v { height = 420 mm, floor_t = 10 mm } robot cart02\n"
      "}\n";
  const std::string uri = uri_of(dir / "B.weld");
  const Session s = serve(framed(request(1, "initialize")) + opened(uri, block, 7) + framed(notification("exit")));
  const auto published = s.published();
  ASSERT_EQ(published.size(), 2u) << s.all();
  EXPECT_EQ(published[0].first, uri);
  EXPECT_EQ(published[0].second["version"], 7);
  const Json& requirement = published[0].second["diagnostics"];
  ASSERT_EQ(requirement.size(), 1u) << requirement.dump(2);
  EXPECT_EQ(requirement[0]["code"], "E0307");
  EXPECT_EQ(requirement[0]["relatedInformation"],
            Json::parse(R"([{"location": {"uri": ")" + uri_of(corner_v) +
                        R"(", "range": {"start": {"line": 7, "character": 10}, "end": {"line": 7, "character": 41}}},
                            "message": "this is false for these values"}])"));
  // The system's file is not open: its list has no version.
  EXPECT_EQ(published[1].first, uri_of(dir / "systems/cart02.weld"));
  EXPECT_FALSE(published[1].second.contains("version"));
  ASSERT_EQ(published[1].second["diagnostics"].size(), 1u);
  EXPECT_EQ(published[1].second["diagnostics"][0]["code"], "E0302");
  EXPECT_EQ(published[1].second["diagnostics"][0]["message"], "'beta' must be an angle, not a length");
  EXPECT_EQ(published[1].second["diagnostics"][0]["range"]["start"], Json::parse(R"({"line": 7, "character": 74})"));
}

// The rules open with an unsaved edit: the program is checked against the editor's rules, and
// each edit of them publishes the program's diagnostics anew (and the edit undone, cleared).
TEST(Lsp, AnOpenImportIsReadAsTheEditorHoldsItAndWhatImportsItIsCheckedAgain) {
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  const fs::path rules = fs::path(WELDC_SOURCE_DIR) / "stdlib/rules/vertical_fillet.weld";
  const std::string saved = text_of(rules);
  std::string renamed = saved;
  renamed.replace(renamed.find("point H1 "), 9, "point H1a ");
  const Session s = serve(framed(request(1, "initialize")) + opened(uri_of(program), text_of(program)) +
                          opened(uri_of(rules), renamed, 1) + changed_to(uri_of(rules), saved, 2) +
                          framed(notification("exit")));
  const auto published = s.published();
  ASSERT_EQ(published.size(), 5u) << s.all();
  EXPECT_EQ(published[0].first, uri_of(program));
  EXPECT_EQ(published[0].second["diagnostics"], Json::array());
  // The rules opened with H1 renamed: their own list, then the program's, against them.
  EXPECT_EQ(published[1].first, uri_of(rules));
  EXPECT_EQ(published[1].second["version"], 1);
  EXPECT_EQ(published[2].first, uri_of(program));
  ASSERT_EQ(published[2].second["diagnostics"].size(), 1u) << published[2].second.dump(2);
  EXPECT_EQ(published[2].second["diagnostics"][0]["code"], "E0502");
  EXPECT_EQ(published[2].second["diagnostics"][0]["message"],
            "H-point 'H1' is not defined in the rules for 'vertical_fillet'\n"
            "note: the rules for 'vertical_fillet' define 'H1a', 'H2', 'H3', 'H4'\nhelp: did you mean 'H1a'?");
  // The edit undone: both clean again.
  EXPECT_EQ(published[3].first, uri_of(rules));
  EXPECT_EQ(published[3].second["version"], 2);
  EXPECT_EQ(published[4].first, uri_of(program));
  EXPECT_EQ(published[4].second["diagnostics"], Json::array());
}

// Hover and go to definition on the standard program of the vertical fillet, opened as an
// editor opens it: a teaching point in the body, an H-point in another file, a condition.
TEST(Lsp, HoverAndDefinitionNameTheDeclaration) {
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  std::ifstream in(program);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string uri = "file://" + program.string();
  auto at = [&](int id, const std::string& method, int line, int character) { return asked(id, method, uri, line, character); };
  const Session s = serve(
      framed(request(1, "initialize")) +
      framed(notification("textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"languageId", "weld"}, {"version", 1}, {"text", text}}}})) +
      at(2, "textDocument/hover", 22, 11) +       // movel T01 ...: on the T of T01
      at(3, "textDocument/definition", 13, 11) +  // T01 at H1: on H1
      at(4, "textDocument/hover", 36, 13) +       // arc on vup
      at(5, "textDocument/definition", 8, 32) +   // program ... for vertical_fillet
      at(6, "textDocument/hover", 21, 2) +        // no name there
      at(7, "textDocument/references", 13, 5) +   // T01, where it is taught
      at(8, "textDocument/hover", 13, 11) +       // T01 at H1: on H1
      framed(request(9, "shutdown")) + framed(notification("exit")));
  ASSERT_EQ(s.replies.size(), 10u);
  // Its uses in the body (movel T01 ...), not its declaration.
  std::vector<int> lines;
  for (const Json& location : s.replies[7]["result"]) {
    EXPECT_EQ(location["uri"], uri);
    lines.push_back(location["range"]["start"]["line"].get<int>() + 1);
  }
  std::vector<int> expected;
  std::istringstream program_lines(text);
  int n = 0;
  for (std::string line; std::getline(program_lines, line);) {
    ++n;
    if (line.find(" T01 ") != std::string::npos && line.find(" at ") == std::string::npos) expected.push_back(n);
  }
  EXPECT_EQ(lines, expected);
  EXPECT_FALSE(lines.empty());
  EXPECT_EQ(s.replies[1]["params"]["diagnostics"], Json::array());
  EXPECT_EQ(s.replies[2]["result"]["contents"]["value"],
            "teaching point `T01`\n```weld\nT01 at H1 joints(-63.74, 10.55, 27.51, -86.30, -57.73, -43.67) deg\n```\n" +
                program.string() + ":14");
  EXPECT_EQ(s.replies[2]["result"]["range"], Json::parse(R"({"start": {"line": 22, "character": 10}, "end": {"line": 22, "character": 13}})"));
  const fs::path rules = fs::path(WELDC_SOURCE_DIR) / "stdlib/rules/vertical_fillet.weld";
  EXPECT_EQ(s.replies[3]["result"],
            (Json{{"uri", "file://" + rules.lexically_normal().string()},
                  {"range", Json::parse(R"({"start": {"line": 6, "character": 8}, "end": {"line": 6, "character": 10}})")}}));
  EXPECT_EQ(s.replies[4]["result"]["contents"]["value"].get<std::string>().substr(0, 32), "welding condition `vup`\n```weld\n");
  // An H-point's hover says where it is at the program's standard member.
  EXPECT_NE(s.replies[8]["result"]["contents"]["value"].get<std::string>().find(
                "// at vertical_fillet_std's standard member: (550, 400, -235) mm"),
            std::string::npos)
      << s.replies[8].dump(2);
  EXPECT_EQ(s.replies[5]["result"]["uri"],
            "file://" + (fs::path(WELDC_SOURCE_DIR) / "stdlib/sections/vertical_fillet.weld").lexically_normal().string());
  EXPECT_EQ(s.replies[5]["result"]["range"]["start"], Json::parse(R"({"line": 5, "character": 8})"));
  EXPECT_EQ(s.replies[6]["result"], nullptr);
}

// Hover and definition on what names no declaration of a section type or a program: the
// standard member's values (its parameters), an import (the file it reads), a P variable
// (where the body sets it) and a unit (what it is).
TEST(Lsp, HoverAndDefinitionKnowTheStandardMemberImportsPVariablesAndUnits) {
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  const std::string uri = uri_of(program);
  auto at = [&](int id, const std::string& method, int line, int character) { return asked(id, method, uri, line, character); };
  const Session s = serve(framed(request(1, "initialize")) + opened(uri, text_of(program)) +
                          at(2, "textDocument/definition", 9, 15) +   // proven on { depth = ...
                          at(3, "textDocument/definition", 5, 9) +    // import rules/vertical_fillet
                          at(4, "textDocument/hover", 5, 9) +
                          at(5, "textDocument/hover", 28, 10) +       // getp P01
                          at(6, "textDocument/definition", 35, 11) +  // movel P01 ...
                          at(7, "textDocument/hover", 35, 24) +       // ... speed 50 mm/s
                          at(8, "textDocument/hover", 41, 20) +       // home 1 speed 20 %
                          at(9, "textDocument/hover", 9, 27) +        // depth = 330 mm
                          at(10, "textDocument/hover", 0, 30) +       // a comment
                          framed(notification("exit")));
  const fs::path stdlib = fs::path(WELDC_SOURCE_DIR) / "stdlib";
  EXPECT_EQ(s.reply(2)["result"],
            (Json{{"uri", uri_of(stdlib / "sections/vertical_fillet.weld")},
                  {"range", Json::parse(R"({"start": {"line": 6, "character": 8}, "end": {"line": 6, "character": 13}})")}}))
      << s.all();
  EXPECT_EQ(s.reply(3)["result"],
            (Json{{"uri", uri_of(stdlib / "rules/vertical_fillet.weld")},
                  {"range", Json::parse(R"({"start": {"line": 0, "character": 0}, "end": {"line": 0, "character": 0}})")}}));
  EXPECT_EQ(s.reply(4)["result"]["contents"]["value"], "file `" + (stdlib / "rules/vertical_fillet.weld").lexically_normal().string() + "`");
  EXPECT_EQ(s.reply(5)["result"]["contents"]["value"],
            "P variable `P01`\n```weld\ngetp P01\n// the controller's position variable 1\n```\n" + program.string() + ":29");
  EXPECT_EQ(s.reply(6)["result"]["range"], Json::parse(R"({"start": {"line": 28, "character": 9}, "end": {"line": 28, "character": 12}})"));
  EXPECT_EQ(s.reply(7)["result"]["contents"]["value"], "unit `mm/s`: speed");
  EXPECT_EQ(s.reply(7)["result"]["range"], Json::parse(R"({"start": {"line": 35, "character": 23}, "end": {"line": 35, "character": 27}})"));
  EXPECT_EQ(s.reply(8)["result"]["contents"]["value"], "unit `%`: number, 1 % = 0.01");
  EXPECT_EQ(s.reply(9)["result"]["contents"]["value"], "unit `mm`: length");
  EXPECT_EQ(s.reply(10)["result"], nullptr);
}

// The requests an editor sends as the cursor moves and the file is read: the uses of a name
// highlighted, the folds, the signature of the call being written, symbols across files.
TEST(Lsp, HighlightsFoldsSignaturesAndWorkspaceSymbols) {
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  const std::string uri = uri_of(program);
  auto at = [&](int id, const std::string& method, int line, int character) { return asked(id, method, uri, line, character); };
  const Session s = serve(framed(request(1, "initialize")) + opened(uri, text_of(program)) +
                          at(2, "textDocument/documentHighlight", 13, 5) +  // T01, where it is taught
                          framed(request(3, "textDocument/foldingRange", {{"textDocument", {{"uri", uri}}}})) +
                          at(4, "textDocument/signatureHelp", 13, 33) +  // joints(-63.74, 10.55|
                          at(5, "textDocument/signatureHelp", 13, 3) +   // no call
                          framed(request(6, "workspace/symbol", {{"query", "vfstd"}})) +
                          framed(request(7, "workspace/symbol", {{"query", "H3"}})) + framed(notification("exit")));
  EXPECT_EQ(s.reply(2)["result"], Json::parse(R"([
      {"range": {"start": {"line": 13, "character": 4}, "end": {"line": 13, "character": 7}}, "kind": 3},
      {"range": {"start": {"line": 22, "character": 10}, "end": {"line": 22, "character": 13}}, "kind": 2}])"))
      << s.all();
  EXPECT_EQ(s.reply(3)["result"], Json::parse(R"([
      {"startLine": 0, "endLine": 4, "kind": "comment"}, {"startLine": 5, "endLine": 6, "kind": "imports"},
      {"startLine": 8, "endLine": 42}, {"startLine": 11, "endLine": 16}, {"startLine": 19, "endLine": 41}])"));
  EXPECT_EQ(s.reply(4)["result"]["signatures"][0]["label"], "joints(j1, j2, j3, j4, j5, j6)");
  EXPECT_EQ(s.reply(4)["result"]["signatures"][0]["parameters"][1]["label"], Json::parse("[11, 13]"));
  EXPECT_EQ(s.reply(4)["result"]["activeParameter"], 1);
  EXPECT_EQ(s.reply(5)["result"], nullptr);
  EXPECT_EQ(s.reply(6)["result"], (Json::parse(R"([{"name": "vertical_fillet_std", "kind": 12, "location": {"uri": ")" + uri +
                                                R"(", "range": {"start": {"line": 8, "character": 8}, "end": {"line": 8, "character": 27}}}}])")));
  ASSERT_EQ(s.reply(7)["result"].size(), 1u);
  EXPECT_EQ(s.reply(7)["result"][0]["containerName"], "rules for vertical_fillet");
  EXPECT_EQ(s.reply(7)["result"][0]["location"]["uri"], uri_of(fs::path(WELDC_SOURCE_DIR) / "stdlib/rules/vertical_fillet.weld"));
}

// Rename across the files that name a declaration: a robot system in its file, a block and a
// table under the workspace's folder; refused, with the reason, where the new name is taken,
// a keyword, not a name, or the name a P variable's number.
TEST(Lsp, RenameEditsEveryFileThatNamesItOrSaysWhyNot) {
  const fs::path dir = testing_files::scratch("weldc-lsp-rename");
  fs::create_directories(dir / "systems");
  fs::copy_file(fs::path(WELDC_SOURCE_DIR) / "examples/blocks/systems/cart02.weld", dir / "systems/cart02.weld");
  std::ofstream(dir / "B.weld") << "import programs/vertical_fillet\nimport robots/cart01\nimport \"systems/cart02.weld\"\n"
                                   "block B \"demo\" {\n"
                                   "  section S1 : vertical_fillet { depth = 330 mm } robot cart02\n"
                                   "  section S2 : vertical_fillet { depth = 340 mm } robot cart01\n"
                                   "}\n";
  std::ofstream(dir / "T.csv") << "section,type,robot,depth [mm]\nS1,vertical_fillet,cart02,330\nS2,vertical_fillet,cart02,340\n";
  std::ofstream(dir / "unrelated.weld") << "// cart02 is named in a comment only\n";
  const std::string system = uri_of(dir / "systems/cart02.weld");
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  auto at = [&](int id, const std::string& method, const std::string& uri, int line, int character, const std::string& name = "") {
    Json params{{"textDocument", {{"uri", uri}}}, {"position", {{"line", line}, {"character", character}}}};
    if (!name.empty()) params["newName"] = name;
    return framed(request(id, method, params));
  };
  const Session s = serve(framed(request(1, "initialize", {{"rootUri", uri_of(dir)}})) +
                          opened(system, text_of(dir / "systems/cart02.weld")) + opened(uri_of(program), text_of(program)) +
                          at(2, "textDocument/prepareRename", system, 5, 9) +
                          at(3, "textDocument/rename", system, 5, 9, "cart12") +
                          at(4, "textDocument/rename", system, 5, 9, "cart01") +
                          at(5, "textDocument/rename", system, 5, 9, "movel") +
                          at(6, "textDocument/rename", system, 5, 9, "9x") +
                          at(7, "textDocument/rename", uri_of(program), 28, 10, "P09") +   // getp P01
                          at(8, "textDocument/rename", uri_of(program), 13, 5, "T11") +    // T01 at H1
                          at(9, "textDocument/prepareRename", system, 0, 5) +              // a comment
                          framed(notification("exit")));
  EXPECT_EQ(s.reply(2)["result"], Json::parse(R"({"range": {"start": {"line": 5, "character": 7}, "end": {"line": 5, "character": 13}},
                                                  "placeholder": "cart02"})"))
      << s.all();
  const Json changes = s.reply(3)["result"]["changes"];
  auto edit = [](int line, int from, int to) {
    return Json{{"range", {{"start", {{"line", line}, {"character", from}}}, {"end", {{"line", line}, {"character", to}}}}},
                {"newText", "cart12"}};
  };
  EXPECT_EQ(changes, (Json{{system, {edit(5, 7, 13)}},
                           {uri_of(dir / "B.weld"), {edit(4, 56, 62)}},
                           {uri_of(dir / "T.csv"), {edit(1, 19, 25), edit(2, 19, 25)}}}))
      << changes.dump(2);
  EXPECT_EQ(s.reply(4)["error"]["message"],
            "renaming 'cart02' to 'cart01' would make " + (dir / "systems/cart02.weld").string() +
                ":6: robot system 'cart01' is declared twice [E0201]");
  EXPECT_EQ(s.reply(5)["error"]["message"], "'movel' cannot name a robot system: it is one of the language's keywords");
  EXPECT_EQ(s.reply(6)["error"]["message"], "'9x' is not a name: a letter or _, then letters, digits and _");
  EXPECT_EQ(s.reply(7)["error"]["message"],
            "a P variable is the controller's position variable by its number: renumber it where it is set and used");
  // A teaching point: where it is taught and every move to it, in its program alone.
  const Json point = s.reply(8)["result"]["changes"];
  ASSERT_EQ(point.size(), 1u) << s.reply(8).dump(2);
  EXPECT_EQ(point[uri_of(program)].size(), 2u);
  EXPECT_EQ(s.reply(9)["error"]["message"], "there is no name here that weldc can rename");
}

// Code actions: a "did you mean" applied, the unit a bare number lacks, a lint finding
// allowed above its line, a block section's defaulted parameters written out.
TEST(Lsp, CodeActionsFixWhatTheDiagnosticsSay) {
  const std::string uri = "file://" WELDC_SOURCE_DIR "/stdlib/programs/lsp-fixes.weld";
  const std::string block =
      "import programs/vertical_fillet\n"
      "import robots/cart01\n"
      "block B \"demo\" {\n"
      "  section S1 : vertical_fillet { depth = 330 mm, seam = 240 mm } robot cart07\n"
      "  section S2 : vertical_fillet { depth = 330 } robot cart01\n"
      "}\n";
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  std::string with_spare = text_of(program);
  with_spare.insert(with_spare.find("  do {"), "  condition spare { current = 150 A, voltage = 20 V, speed = 12 cm/min, file = 13 }\n");
  auto actions = [&](int id, const std::string& u, int line, int from, int to) {
    return framed(request(id, "textDocument/codeAction",
                          {{"textDocument", {{"uri", u}}},
                           {"range", {{"start", {{"line", line}, {"character", from}}}, {"end", {{"line", line}, {"character", to}}}}},
                           {"context", {{"diagnostics", Json::array()}}}}));
  };
  const Session s = serve(framed(request(1, "initialize")) + opened(uri, block) + opened(uri_of(program), with_spare) +
                          actions(2, uri, 3, 72, 72) +   // on cart07
                          actions(3, uri, 4, 41, 41) +   // on 330
                          actions(4, uri_of(program), 19, 12, 12) +  // on spare
                          framed(notification("exit")));
  auto titles = [&](int id) { return s.each(id, "title"); };
  using Titles = std::vector<std::string>;
  EXPECT_EQ(titles(2), (Titles{"change 'cart07' to 'cart01'",
                               "write the defaults of section 'S1': floor_t = 12 mm, girder_t = 12 mm, scallop = 35 mm"}))
      << s.all();
  const Json robot = s.reply(2)["result"][0];
  EXPECT_EQ(robot["kind"], "quickfix");
  EXPECT_EQ(robot["isPreferred"], true);
  EXPECT_EQ(robot["diagnostics"][0]["code"], "E0200");
  EXPECT_EQ(robot["edit"]["changes"][uri], Json::parse(R"([{"range": {"start": {"line": 3, "character": 71}, "end": {"line": 3, "character": 77}},
                                                             "newText": "cart01"}])"));
  EXPECT_EQ(s.reply(2)["result"][1]["edit"]["changes"][uri][0]["newText"], ", floor_t = 12 mm, girder_t = 12 mm, scallop = 35 mm");
  EXPECT_EQ(s.reply(2)["result"][1]["kind"], "refactor.rewrite");
  EXPECT_EQ(titles(3)[0], "write it in mm: 330 mm");
  EXPECT_EQ(s.reply(3)["result"][0]["edit"]["changes"][uri], Json::parse(R"([{"range": {"start": {"line": 4, "character": 44}, "end": {"line": 4, "character": 44}},
                                                                                 "newText": " mm"}])"));
  EXPECT_EQ(titles(4), (Titles{"allow 'unused-condition' here, with the reason"}));
  EXPECT_EQ(s.reply(4)["result"][0]["edit"]["changes"][uri_of(program)],
            Json::parse(R"([{"range": {"start": {"line": 19, "character": 0}, "end": {"line": 19, "character": 0}},
                             "newText": "  // lint: allow unused-condition \"…\"\n"}])"));
}

// The quick fix that teaches a point not taught yet: T02's joints taken away, the fix jogs it
// back from T01 with T01's torch (the program's points share one) to within the pendant's
// 0.01 deg of what weldc teach wrote; with no point taught, disabled with the reason.
TEST(Lsp, AnUntaughtPointIsTaughtByAQuickFix) {
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  const std::string taught = text_of(program);
  const std::string t02 = "    T02 at H2 joints(-9.53, 14.94, 5.68, -48.42, -75.94, -17.19) deg";
  ASSERT_NE(taught.find(t02), std::string::npos);
  std::string one_untaught = taught;
  one_untaught.replace(one_untaught.find(t02), t02.size(), "    T02 at H2");
  std::string none_taught = std::regex_replace(taught, std::regex("(T0[1-4] at H[1-4]) joints\\([^)]*\\) deg"), "$1");
  const std::string one = "file://" WELDC_SOURCE_DIR "/stdlib/programs/lsp-teach-one.weld";
  const std::string none = "file://" WELDC_SOURCE_DIR "/stdlib/programs/lsp-teach-none.weld";
  auto actions = [&](int id, const std::string& u, int line) {
    return framed(request(id, "textDocument/codeAction",
                          {{"textDocument", {{"uri", u}}},
                           {"range", {{"start", {{"line", line}, {"character", 5}}}, {"end", {{"line", line}, {"character", 5}}}}},
                           {"context", {{"diagnostics", Json::array()}}}}));
  };
  const Session s = serve(framed(request(1, "initialize")) + opened(one, one_untaught) + opened(none, none_taught) +
                          actions(2, one, 14) + actions(3, none, 14) + actions(4, one, 13) + framed(notification("exit")));
  const Json fix = s.reply(2)["result"];
  ASSERT_EQ(fix.size(), 1u) << s.all();
  EXPECT_EQ(fix[0]["title"], "teach T02 at the standard member");
  EXPECT_EQ(fix[0]["diagnostics"][0]["code"], "E0505");
  const Json edit = fix[0]["edit"]["changes"][one][0];
  EXPECT_EQ(edit["range"], Json::parse(R"({"start": {"line": 14, "character": 13}, "end": {"line": 14, "character": 13}})"));
  std::smatch m;
  const std::string inserted = edit["newText"];
  ASSERT_TRUE(std::regex_match(inserted, m, std::regex(" joints\\(([-0-9., ]+)\\) deg"))) << inserted;
  const std::vector<double> was = {-9.53, 14.94, 5.68, -48.42, -75.94, -17.19};
  std::istringstream numbers(std::regex_replace(m[1].str(), std::regex(","), " "));
  for (const double expected : was) {
    double got = 0;
    numbers >> got;
    EXPECT_NEAR(got, expected, 0.0101) << inserted;
  }
  EXPECT_EQ(s.reply(3)["result"][0]["disabled"]["reason"],
            "no bound point is taught yet, so no torch to take: weldc teach --torch POINT=rz,ry,rx");
  EXPECT_FALSE(s.reply(3)["result"][0].contains("edit"));
  EXPECT_EQ(s.reply(4)["result"], Json::array()) << "T01 is taught: nothing to teach there";
}

// Semantic tokens say what each name is (declared or used) and where the units are; inlay
// hints show an H-point's place at the standard member, a let's kind of value, and a block
// section's defaulted parameters.
TEST(Lsp, SemanticTokensAndInlayHints) {
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  const fs::path rules = fs::path(WELDC_SOURCE_DIR) / "stdlib/rules/vertical_fillet.weld";
  const std::string block_uri = "file://" WELDC_SOURCE_DIR "/stdlib/programs/lsp-hints.weld";
  const std::string block =
      "import programs/vertical_fillet\nimport robots/cart01\nblock B \"demo\" {\n"
      "  section S1 : vertical_fillet { depth = 330 mm, seam = 240 mm } robot cart01\n}\n";
  auto whole = [](int id, const std::string& uri, int lines) {
    return framed(request(id, "textDocument/inlayHint",
                          {{"textDocument", {{"uri", uri}}},
                           {"range", {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", lines}, {"character", 0}}}}}}));
  };
  const Session s = serve(framed(request(1, "initialize")) + opened(uri_of(program), text_of(program)) +
                          opened(uri_of(rules), text_of(rules)) + opened(block_uri, block) +
                          framed(request(2, "textDocument/semanticTokens/full", {{"textDocument", {{"uri", uri_of(program)}}}})) +
                          whole(3, uri_of(program), 15) + whole(4, uri_of(rules), 100) + whole(5, block_uri, 10) +
                          framed(notification("exit")));
  const Json legend = s.reply(1)["result"]["capabilities"]["semanticTokensProvider"]["legend"];
  EXPECT_EQ(legend["tokenTypes"], Json::parse(R"(["namespace", "type", "class", "function", "parameter", "variable",
                                                  "enumMember", "event", "unit"])"));
  // Decoded: line, character, length, type, declared.
  const std::vector<int> data = s.reply(2)["result"]["data"];
  ASSERT_EQ(data.size() % 5, 0u);
  std::map<std::pair<int, int>, std::pair<std::string, bool>> tokens;
  int line = 0, character = 0;
  for (size_t i = 0; i < data.size(); i += 5) {
    character = data[i] == 0 ? character + data[i + 1] : data[i + 1];
    line += data[i];
    tokens[{line, character}] = {legend["tokenTypes"][data[i + 3]], data[i + 4] == 1};
  }
  using Token = std::pair<std::string, bool>;
  EXPECT_EQ(tokens[std::pair(8, 8)], Token("function", true));     // program vertical_fillet_std
  EXPECT_EQ(tokens[std::pair(8, 32)], Token("type", false));       // for vertical_fillet
  EXPECT_EQ(tokens[std::pair(9, 14)], Token("parameter", false));  // proven on { depth
  EXPECT_EQ(tokens[std::pair(9, 26)], Token("unit", false));       // 330 mm
  EXPECT_EQ(tokens[std::pair(10, 12)], Token("class", false));     // taught on mini6
  EXPECT_EQ(tokens[std::pair(13, 4)], Token("enumMember", true));  // T01 at H1
  EXPECT_EQ(tokens[std::pair(13, 11)], Token("enumMember", false));
  EXPECT_EQ(tokens[std::pair(22, 10)], Token("enumMember", false));  // movel T01
  EXPECT_EQ(tokens[std::pair(28, 9)], Token("variable", true));      // getp P01
  EXPECT_EQ(tokens[std::pair(36, 11)], Token("event", false));       // arc on vup
  EXPECT_EQ(tokens.count(std::pair(0, 3)), 0u) << "nothing in a comment";

  const Json hints = s.reply(3)["result"];
  ASSERT_EQ(hints.size(), 2u) << hints.dump(2);  // T01 at H1, T02 at H2, up to line 15
  EXPECT_EQ(hints[0], Json::parse(R"({"position": {"line": 13, "character": 13}, "label": " = (550, 400, -235) mm",
                                      "kind": 1, "paddingLeft": false})"));
  const Json lets = s.reply(4)["result"];
  ASSERT_EQ(lets.size(), 2u) << lets.dump(2);
  EXPECT_EQ(lets[0]["label"], ": length");
  EXPECT_EQ(lets[0]["position"], Json::parse(R"({"line": 4, "character": 11})"));
  EXPECT_EQ(s.reply(5)["result"], Json::parse(R"([{"position": {"line": 3, "character": 64},
                                                   "label": "floor_t = 12 mm, girder_t = 12 mm, scallop = 35 mm",
                                                   "kind": 2, "paddingLeft": true}])"));
}

// Completion where the text before the cursor says what comes: a block section's parameters
// not given yet, H-points after `at`, conditions after `arc on`, units after a number.
TEST(Lsp, CompletionOffersWhatMayComeThere) {
  const std::string uri = "file://" WELDC_SOURCE_DIR "/stdlib/programs/lsp-demo.weld";
  const std::string parsed =
      "import programs/vertical_fillet\n"
      "import robots/cart01\n"
      "block B \"demo\" {\n"
      "  section S1 : vertical_fillet { depth = 330 mm } robot cart01\n"
      "}\n"
      "program demo_std for vertical_fillet \"demo\" {\n"
      "  teach {\n"
      "    T01 at H1\n"
      "  }\n"
      "  condition vup { speed = 12 cm/min }\n"
      "  do {\n"
      "    arc on vup\n"
      "    movel T01 speed 10 mm/s\n"
      "  }\n"
      "}\n";
  // Being typed, it does not parse: what is offered comes from the version before.
  const std::string text =
      "import programs/vertical_fillet\n"
      "import robots/cart01\n"
      "block B \"demo\" {\n"
      "  section S1 : vertical_fillet { depth = 330 mm, \n"
      "}\n"
      "program demo_std for vertical_fillet \"demo\" {\n"
      "  teach {\n"
      "    T01 at \n"
      "  }\n"
      "  condition vup { speed = 12 cm/min }\n"
      "  do {\n"
      "    arc on v\n"
      "    movel T01 speed 10 m\n"
      "  }\n"
      "}\n";
  auto at = [&](int id, int line, int character) {
    return framed(request(id, "textDocument/completion",
                          {{"textDocument", {{"uri", uri}}}, {"position", {{"line", line}, {"character", character}}}}));
  };
  const Session s = serve(
      framed(request(1, "initialize")) +
      framed(notification("textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"languageId", "weld"}, {"version", 1}, {"text", parsed}}}})) +
      framed(notification("textDocument/didChange", {{"textDocument", {{"uri", uri}, {"version", 2}}}, {"contentChanges", {{{"text", text}}}}})) +
      at(2, 3, 49) + at(3, 7, 11) + at(4, 11, 12) + at(5, 12, 24) + at(6, 12, 14) + framed(notification("exit")));
  ASSERT_EQ(s.replies.size(), 8u);
  EXPECT_NE(s.replies[2]["params"]["diagnostics"], Json::array()) << "the text being typed does not parse";
  auto labels = [](const Json& items) {
    std::vector<std::string> out;
    for (const Json& item : items) out.push_back(item["label"]);
    return out;
  };
  EXPECT_EQ(labels(s.replies[3]["result"]), (std::vector<std::string>{"floor_t", "girder_t", "scallop", "seam"}));
  EXPECT_EQ(s.replies[3]["result"][0]["kind"], 5);
  EXPECT_EQ(labels(s.replies[4]["result"]), (std::vector<std::string>{"H1", "H2", "H3", "H4"}));
  EXPECT_EQ(labels(s.replies[5]["result"]), std::vector<std::string>{"vup"});
  // After a move's speed, the units of a speed.
  EXPECT_EQ(labels(s.replies[6]["result"]), (std::vector<std::string>{"mm/s", "cm/min", "m/min"}));
  EXPECT_EQ(s.replies[6]["result"][0]["detail"], "speed");
  EXPECT_EQ(s.replies[7]["result"], Json::array()) << "after a teaching point's name, nothing";
}

// Lint's rules are among the diagnostics (but for the range rules): a condition no arc uses.
// Completion in the places a block and a program leave open: a section's values just after
// `{`, its robot, its program, its cell, its type, the standard member's values, the robot a program is
// taught on, a move's target, and units of the dimension the place wants.
TEST(Lsp, CompletionKnowsEveryPlaceOfABlockAndAProgram) {
  const std::string uri = "file://" WELDC_SOURCE_DIR "/stdlib/programs/lsp-demo.weld";
  const std::string head =
      "import programs/vertical_fillet\n"
      "import robots/cart01\n"
      "block B \"demo\" {\n";
  const std::string program_head =
      "}\n"
      "program demo_std for vertical_fillet \"demo\" {\n"
      "  teach {\n"
      "    T01 at H1\n"
      "  }\n";
  const std::string parsed = head + "  cell B45G { x = 425 mm, y = 450 mm }\n  cell B45L1 { x = 425 mm, y = 1350 mm }\n" +
                             "  section S1 : vertical_fillet { depth = 330 mm } robot cart01\n" + program_head +
                             "  condition vup { speed = 12 cm/min }\n"
                             "  do {\n"
                             "    touch +y speed 10 mm/s within 100 mm -> P30\n"
                             "  }\n"
                             "}\n";
  const std::vector<std::string> probes = {
      "  section S1 : vertical_fillet {",                                        // 3
      "  section S2 : vertical_fillet { depth = 330 mm } robot ",                // 4
      "  section S3 : vertical_fillet { depth = 330 mm } robot cart01 program ",  // 5
      "  section S4 : ",                                                          // 6
      "  section S5 : vertical_fillet { depth = 330 ",                            // 7
      "  section S6 : vertical_fillet { depth = 330 mm } robot cart01 cell ",     // 8
  };
  const std::vector<std::string> program_probes = {
      "  proven on { depth = 330 mm, ",                // 14
      "  taught on ",                                  // 15
      "  condition vup { speed = 12 cm/min, current = 150 ",  // 16
      "  do {",                                        // 17
      "    touch +y speed 10 mm/s within 100 mm -> P30",  // 18
      "    movel ",                                    // 19
      "    movej T01 speed 20 ",                       // 20
      "    touch +y speed 10 mm/s within 100 ",        // 21
      "    imov (0, -10, 0) ",                         // 22
  };
  std::string text = head;
  for (const std::string& p : probes) text += p + "\n";
  text += program_head;
  for (const std::string& p : program_probes) text += p + "\n";
  auto at = [&](int id, int line, const std::string& probe) {
    return framed(request(id, "textDocument/completion", {{"textDocument", {{"uri", uri}}},
                                                          {"position", {{"line", line}, {"character", probe.size()}}}}));
  };
  std::string requests;
  for (size_t i = 0; i < probes.size(); ++i) requests += at(10 + static_cast<int>(i), 3 + static_cast<int>(i), probes[i]);
  for (size_t i = 0; i < program_probes.size(); ++i) {
    if (i == 3 || i == 4) continue;
    requests += at(20 + static_cast<int>(i), 14 + static_cast<int>(i), program_probes[i]);
  }
  const Session s = serve(framed(request(1, "initialize")) + opened(uri, parsed) + changed_to(uri, text, 2) + requests +
                          framed(notification("exit")));
  auto labels = [&](int id) { return s.each(id, "label"); };
  using Labels = std::vector<std::string>;
  EXPECT_EQ(labels(10), (Labels{"depth", "floor_t", "girder_t", "scallop", "seam"}));
  EXPECT_EQ(labels(11), (Labels{"cart01"}));
  EXPECT_EQ(labels(12), (Labels{"demo_std", "vertical_fillet_std"}));
  EXPECT_EQ(labels(13), (Labels{"vertical_fillet"}));
  EXPECT_EQ(labels(14), (Labels{"mm", "cm", "m"}));
  EXPECT_EQ(labels(15), (Labels{"B45G", "B45L1"}));
  EXPECT_EQ(labels(20), (Labels{"floor_t", "girder_t", "scallop", "seam"}));
  EXPECT_EQ(labels(21), (Labels{"mini6"}));
  EXPECT_EQ(labels(22), (Labels{"A"}));
  EXPECT_EQ(labels(25), (Labels{"T01", "P30"}));
  EXPECT_EQ(s.reply(25)["result"][1]["detail"], "P variable");
  EXPECT_EQ(labels(26), (Labels{"%", "mm/s", "cm/min", "m/min"}));
  EXPECT_EQ(labels(27), (Labels{"mm", "cm", "m"}));
  EXPECT_EQ(labels(28), (Labels{"mm", "cm", "m"}));
}

TEST(Lsp, LintFindingsAreDiagnosedToo) {
  const fs::path program = fs::path(WELDC_SOURCE_DIR) / "stdlib/programs/vertical_fillet.weld";
  std::ifstream in(program);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("  do {");
  text.insert(at, "  condition spare { current = 150 A, voltage = 20 V, speed = 12 cm/min, file = 13 }\n");
  const std::string uri = "file://" + program.string();
  const Session s = serve(
      framed(request(1, "initialize")) +
      framed(notification("textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"languageId", "weld"}, {"version", 1}, {"text", text}}}})) +
      framed(notification("exit")));
  ASSERT_EQ(s.replies.size(), 2u);
  const Json& diagnostics = s.replies[1]["params"]["diagnostics"];
  ASSERT_EQ(diagnostics.size(), 1u) << diagnostics.dump(2);
  EXPECT_EQ(diagnostics[0]["code"], "unused-condition");
  EXPECT_EQ(diagnostics[0]["severity"], 2);
  EXPECT_EQ(diagnostics[0]["range"]["start"], Json::parse(R"({"line": 19, "character": 12})"));
}

// Formatting through weldc fmt: one edit replacing the document; none when it is formatted;
// a refusal, with the line, when it does not parse.
TEST(Lsp, FormattingGivesTheDocumentInWeldcFmtsLayout) {
  const std::string uri = "file:///nowhere/rules.weld";
  auto open = [](const std::string& u, const std::string& text) {
    return framed(notification("textDocument/didOpen", {{"textDocument", {{"uri", u}, {"languageId", "weld"}, {"version", 1}, {"text", text}}}}));
  };
  auto formatting = [](int id, const std::string& u) {
    return framed(request(id, "textDocument/formatting",
                          {{"textDocument", {{"uri", u}}}, {"options", {{"tabSize", 2}, {"insertSpaces", true}}}}));
  };
  const Session s = serve(framed(request(1, "initialize")) + open(uri, "rules for s {\n let a=1 mm // one\n}") +
                          formatting(2, uri) + open("file:///nowhere/tidy.weld", "rules for s {\n  let a = 1 mm\n}\n") +
                          formatting(3, "file:///nowhere/tidy.weld") +
                          open("file:///nowhere/broken.weld", "rules for s {\n  let = 1 mm\n}\n") +
                          formatting(4, "file:///nowhere/broken.weld") + formatting(5, "file:///nowhere/closed.weld"));
  std::map<int, Json> replies;
  for (const Json& r : s.replies) {
    if (r.contains("id")) replies[r["id"].get<int>()] = r;
  }
  EXPECT_EQ(replies[2]["result"], Json::parse(R"([{"range": {"start": {"line": 0, "character": 0},
                                                              "end": {"line": 2, "character": 1}},
                                                    "newText": "rules for s {\n  let a = 1 mm  // one\n}\n"}])"));
  EXPECT_EQ(replies[3]["result"], Json::array());
  EXPECT_EQ(replies[4]["error"], Json::parse(R"({"code": -32803, "message": "not formatted: line 2: expected a name"})"));
  EXPECT_EQ(replies[5]["error"], Json::parse(R"({"code": -32803, "message": "the document is not open"})"));
}

// The end of the input ends the server, even inside a message.
TEST(Lsp, TheEndOfTheInputEndsTheServer) {
  EXPECT_EQ(serve("").code, 1);
  EXPECT_EQ(serve("Content-Length: 100\r\n\r\n{\"jsonrpc\"").code, 1);
  EXPECT_EQ(serve("Content-Len").code, 1);
}

}  // namespace
}  // namespace weldc
