#include "compiler/build/build_cache.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <xxhash.h>

#include "compiler/front/json_text.h"
#include "compiler/front/json_read.h"

namespace weldc {

using Json = nlohmann::ordered_json;

namespace {

// Bumped whenever a record's layout changes: an older file is then not read at all.
constexpr int kCacheFormat = 4;

// How deep weldc's own files nest (a record's job files and its messages are the deepest, at 8): a file
// nested deeper is not one of them.
constexpr int kMaxFileDepth = 16;

// 32 hexadecimal digits, high half first: a hash of each file written, so by hand rather than
// through a format string parsed each time.
std::string hex(const XXH128_hash_t& h) {
  static constexpr std::string_view kDigits = "0123456789abcdef";
  std::string out(32, '0');
  for (int i = 0; i < 16; ++i) {
    out[15 - i] = kDigits[(h.high64 >> (4 * i)) & 0xf];
    out[31 - i] = kDigits[(h.low64 >> (4 * i)) & 0xf];
  }
  return out;
}

// What the cache file says of a file it remembers, the members of that file's object, and
// whether a file read back is that one.
void write_file_hash(JsonText& out, std::string_view contents) {
  out.key("bytes");
  out.count(contents.size());
  out.key("xxh3");
  out.value(content_hash(contents));
}

bool as_written(const Json& recorded, const std::string& contents) {
  return recorded.at("bytes") == contents.size() && recorded.at("xxh3") == content_hash(contents);
}

// Fed piece by piece, each piece ended so that ("ab","c") and ("a","bc") differ.
class Hasher {
 public:
  Hasher() { XXH3_128bits_reset(state_); }
  Hasher(const Hasher& other) { XXH3_copyState(state_, other.state_); }
  Hasher& operator=(const Hasher&) = delete;
  ~Hasher() { XXH3_freeState(state_); }
  void add(std::string_view piece) {
    const uint64_t size = piece.size();
    XXH3_128bits_update(state_, &size, sizeof size);
    XXH3_128bits_update(state_, piece.data(), piece.size());
  }
  std::string digest() const { return hex(XXH3_128bits_digest(state_)); }

 private:
  XXH3_state_t* state_ = XXH3_createState();
};

std::string_view text_of(const SourceFile& file, Span span) {
  return std::string_view(file.text()).substr(span.begin, span.end - span.begin);
}

// The hash of the running executable's bytes, read once a process (a test or the fuzzer runs
// many compiles).
const std::optional<std::string>& own_executable_hash() {
  static const std::optional<std::string> hash = []() -> std::optional<std::string> {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!in && !in.eof()) return std::nullopt;
    return content_hash(bytes.str());
  }();
  return hash;
}

bool is_manifest(const std::vector<int>& manifests, int source) {
  return std::find(manifests.begin(), manifests.end(), source) != manifests.end();
}

// --- a message's places, as a later run finds them again

// Inside the section: from its start, which moves with it. In a file other than a manifest:
// where it is, the file's whole text being part of the key. Anywhere else: not kept.
std::optional<Json> place(Span span, const ast::BlockSection& section, const Workspace& ws,
                          const std::vector<int>& manifests) {
  if (!span.valid()) return Json(nullptr);
  if (span.file == section.span.file && span.begin >= section.span.begin && span.end <= section.span.end) {
    return Json{{"in", "section"}, {"begin", span.begin - section.span.begin}, {"end", span.end - section.span.begin}};
  }
  if (is_manifest(manifests, span.file)) return std::nullopt;
  return Json{{"in", ws.real_path(span.file)}, {"begin", span.begin}, {"end", span.end}};
}

std::optional<Span> found_again(const Json& place, const ast::BlockSection& section, const Workspace& ws) {
  if (place.is_null()) return Span{};
  const std::string in = place.at("in").get<std::string>();
  const uint32_t begin = place.at("begin").get<uint32_t>(), end = place.at("end").get<uint32_t>();
  if (begin > end) return std::nullopt;
  if (in == "section") {
    if (end > section.span.end - section.span.begin) return std::nullopt;
    return Span{section.span.file, section.span.begin + begin, section.span.begin + end};
  }
  for (int s = 0; s < ws.sources().size(); ++s) {
    const SourceFile& file = ws.sources().file(s);
    if (end <= file.text().size() && ws.real_path(s) == in) return Span{s, begin, end};
  }
  return std::nullopt;
}

std::optional<DiagId> diag_id(const std::string& id) {
  const std::vector<DiagInfo>& all = all_diagnostics();
  for (size_t i = 0; i < all.size(); ++i) {
    if (id == all[i].id) return static_cast<DiagId>(i);
  }
  return std::nullopt;
}

std::optional<Json> diagnostic_record(const Diagnostic& d, const ast::BlockSection& section, const Workspace& ws,
                                      const std::vector<int>& manifests) {
  const std::optional<Json> at = place(d.span, section, ws, manifests);
  if (!at) return std::nullopt;
  Json secondary = Json::array();
  for (const Label& label : d.secondary) {
    const std::optional<Json> label_at = place(label.span, section, ws, manifests);
    if (!label_at) return std::nullopt;
    secondary.push_back(Json{{"span", *label_at}, {"message", label.message}});
  }
  return Json{{"id", info(d.id).id},          {"span", *at},        {"message", d.message},
              {"label", d.primary_label},     {"secondary", secondary}, {"notes", d.notes},
              {"help", d.help}};
}

std::optional<Diagnostic> diagnostic_of(const Json& record, const ast::BlockSection& section, const Workspace& ws) {
  const std::optional<DiagId> id = diag_id(record.at("id").get<std::string>());
  const std::optional<Span> span = found_again(record.at("span"), section, ws);
  if (!id || !span) return std::nullopt;
  Diagnostic d{*id, *span, record.at("message").get<std::string>(), record.at("label").get<std::string>(), {},
               record.at("notes").get<std::vector<std::string>>(), record.at("help").get<std::string>(), {}};
  for (const Json& label : record.at("secondary")) {
    const std::optional<Span> label_span = found_again(label.at("span"), section, ws);
    if (!label_span) return std::nullopt;
    d.secondary.push_back({*label_span, label.at("message").get<std::string>()});
  }
  return d;
}

}  // namespace

std::optional<SectionKeys> SectionKeys::make(const Workspace& ws, const std::vector<int>& manifests,
                                             const std::string& options) {
  const std::optional<std::string>& weldc = own_executable_hash();
  if (!weldc) return std::nullopt;
  Hasher h;
  h.add(fmt::format("weldc cache {}", kCacheFormat));
  h.add(*weldc);
  h.add(options);
  for (int s = 0; s < ws.sources().size(); ++s) {
    const SourceFile& file = ws.sources().file(s);
    h.add(ws.real_path(s));
    const ast::File* parsed = ws.file(s);
    if (!is_manifest(manifests, s) || parsed == nullptr) {
      h.add(file.text());
      continue;
    }
    // A manifest: what it imports and declares besides its blocks. Its blocks' sections go
    // into their own keys, so that an edit of one leaves the others' as they were.
    for (const ast::Import& import : parsed->imports) h.add(text_of(file, import.span));
    for (const ast::Declaration& decl : parsed->declarations) {
      std::visit(
          [&](const auto& d) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(d)>, ast::Block>) h.add(text_of(file, d.span));
          },
          decl);
    }
  }
  SectionKeys keys;
  keys.ws_ = &ws;
  keys.prefix_ = h.digest();
  return keys;
}

std::string dump_nested(const Json& json, int depth) {
  // A line end inside a string is escaped: each one dump() writes ends a line.
  const std::string dumped = json.dump(2);
  const std::string indent(static_cast<size_t>(depth), ' ');
  std::string text;
  text.reserve(dumped.size() + dumped.size() / 8);
  size_t line = 0;
  for (size_t end; (end = dumped.find('\n', line)) != std::string::npos; line = end + 1) {
    text.append(dumped, line, end + 1 - line);
    text += indent;
  }
  text.append(dumped, line);
  return text;
}


std::string SectionKeys::key(const ast::Block& block, const ast::BlockSection& section) const {
  const SourceFile& file = ws_->sources().file(section.span.file);
  Hasher h;
  h.add(prefix_);
  h.add(block.name.text);
  h.add(block.header ? text_of(file, *block.header) : "");
  h.add(text_of(file, section.span));
  return h.digest();
}

std::optional<std::string> section_record(const CachedSection& cached, const ast::BlockSection& section,
                                          const Workspace& ws, const std::vector<int>& manifests) {
  std::vector<std::string> diagnostics;  // rare, and of any shape: each a tree, dumped
  for (const Diagnostic& d : cached.diagnostics) {
    std::optional<Json> record = diagnostic_record(d, section, ws, manifests);
    if (!record) return std::nullopt;
    diagnostics.push_back(record->dump());
  }
  JsonText record = JsonText::compact();
  record.reserve(512);  // a section's record takes some 400 bytes
  record.begin_object();
  record.key("section");
  record.value(section.id.text);
  record.key("key");
  record.value(cached.key);
  record.key("output");
  if (const std::optional<SectionOutput>& out = cached.output) {
    record.begin_object();
    record.key("program");
    record.value(out->program);
    record.key("simulated");
    record.boolean(out->simulated);
    record.key("cycle_s");
    record.value(out->cycle_s);
    record.key("arc_s");
    record.value(out->arc_s);
    record.key("clearance_mm");
    if (out->clearance_mm) record.value(*out->clearance_mm);
    else record.null();
    record.key("targets");
    record.begin_array();
    for (const SectionOutput::Target& t : out->targets) {
      record.begin_object();
      record.key("target");
      record.value(t.target);
      record.key("files");
      record.begin_array();
      for (const OutputFile& f : t.files) {
        record.begin_object();
        record.key("name");
        record.value(f.name);
        write_file_hash(record, f.contents);
        record.end_object();
      }
      record.end_array();
      record.key("entry_xxh3");
      record.value(content_hash(t.entry));
      record.end_object();
    }
    record.end_array();
    record.end_object();
  } else {
    record.null();
  }
  record.key("diagnostics");
  record.begin_array();
  for (const std::string& d : diagnostics) record.dumped(d);
  record.end_array();
  record.end_object();
  return record.text();
}

std::string cache_file(const std::vector<std::string>& records, const std::map<std::string, std::string_view>& block_files,
                       const Seal& seal) {
  JsonText hashes = JsonText::compact();
  hashes.begin_object();
  for (const auto& [name, contents] : block_files) {
    hashes.key(name);
    hashes.begin_object();
    write_file_hash(hashes, contents);
    hashes.end_object();
  }
  hashes.end_object();
  // A section a line, each compact: 94 KB for a block of 248 sections where an indented tree
  // took 133 KB, and still a file a person can look through.
  std::string text = fmt::format("{{\"format\": {},\n\"sections\": [", kCacheFormat);
  for (size_t i = 0; i < records.size(); ++i) {
    text += i == 0 ? "\n" : ",\n";
    text += records[i];
  }
  text += fmt::format("\n],\n\"block_files\": {},\n", hashes.text());
  return seal.sealed(std::move(text));
}

std::optional<OldBuild> read_cache_file(const std::string& text, const Seal& seal) {
  if (!seal.unsealed(text)) return std::nullopt;  // not as this user's weldc wrote it
  std::string ignored;  // a file that is not one is no cache: the block is compiled
  std::optional<Json> read = read_json<Json>(text, kMaxFileDepth, &ignored);
  if (!read) return std::nullopt;
  Json& file = *read;
  if (!file.is_object() || !file.contains("format") || file["format"] != kCacheFormat || !file.contains("sections") ||
      !file["sections"].is_array() || !file.contains("block_files") || !file["block_files"].is_object()) {
    return std::nullopt;
  }
  OldBuild old;
  for (Json& record : file["sections"]) {
    if (!record.is_object() || !record.contains("section") || !record["section"].is_string()) return std::nullopt;
    const std::string section = record["section"].get<std::string>();
    old.order.push_back(section);
    old.records.emplace(section, std::move(record));
  }
  old.block_files = std::move(file["block_files"]);
  return old;
}

bool block_files_intact(const OldBuild& old, const ReadOld& read) {
  for (const auto& [name, hash] : old.block_files.items()) {
    const std::optional<std::string> contents = read(name);
    if (!contents || !as_written(hash, *contents)) return false;
  }
  return true;
}

IndexEntries index_entries(const std::string& index_json) {
  // Read as the text block_files writes, not parsed (a block's index.json is a megabyte): each
  // entry from a line "    {" to the next line "    }", its section and target on lines of
  // their own. An entry read wrongly fails its hash in reuse_entries: its section is compiled.
  IndexEntries entries;
  constexpr std::string_view kOpen = "\n    {\n", kClose = "\n    }";
  for (size_t at = index_json.find(kOpen); at != std::string::npos;) {
    const size_t begin = at + 1, close = index_json.find(kClose, begin);
    if (close == std::string::npos) break;
    const size_t end = close + kClose.size();
    const std::string_view entry = std::string_view(index_json).substr(begin, end - begin);
    auto field = [&](std::string_view name) -> std::optional<std::string> {
      const std::string key = fmt::format("\n      \"{}\": \"", name);
      const size_t found = entry.find(key);
      if (found == std::string::npos) return std::nullopt;
      const size_t value = found + key.size(), quote = entry.find('"', value);
      if (quote == std::string::npos || entry.substr(value, quote - value).find('\\') != std::string::npos) {
        return std::nullopt;  // an escape: not a name weldc writes
      }
      return std::string(entry.substr(value, quote - value));
    };
    const std::optional<std::string> section = field("section"), target = field("target");
    if (section && target) entries.emplace(std::pair{*section, *target}, std::string(entry));
    at = index_json.find(kOpen, end);
  }
  return entries;
}

bool reuse_entries(SectionOutput& output, const std::string& section, const Json& record, const IndexEntries& old_index) {
  try {
    const Json& targets = record.at("output").at("targets");
    if (targets.size() != output.targets.size()) return false;
    for (size_t t = 0; t < targets.size(); ++t) {
      const auto it = old_index.find({section, output.targets[t].target});
      if (it == old_index.end() || content_hash(it->second) != targets[t].at("entry_xxh3").get<std::string>()) {
        return false;
      }
      output.targets[t].entry = it->second;
    }
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

std::optional<CachedSection> reuse_record(const Json& record, const std::string& key, const ast::BlockSection& section,
                                          const Workspace& ws, const std::string& robot_folder, const ReadOld& read) {
  // A damaged record is no record: anything unexpected in it means compiling the section.
  try {
    if (record.at("key") != key) return std::nullopt;
    CachedSection cached;
    cached.key = key;
    for (const Json& d : record.at("diagnostics")) {
      std::optional<Diagnostic> diagnostic = diagnostic_of(d, section, ws);
      if (!diagnostic) return std::nullopt;
      cached.diagnostics.push_back(std::move(*diagnostic));
    }
    const Json& out = record.at("output");
    if (out.is_null()) return cached;
    SectionOutput& output = cached.output.emplace();
    output.program = out.at("program").get<std::string>();
    output.simulated = out.at("simulated").get<bool>();
    output.cycle_s = out.at("cycle_s").get<double>();
    output.arc_s = out.at("arc_s").get<double>();
    if (!out.at("clearance_mm").is_null()) output.clearance_mm = out.at("clearance_mm").get<double>();
    for (const Json& t : out.at("targets")) {
      SectionOutput::Target& target = output.targets.emplace_back();
      target.target = t.at("target").get<std::string>();
      for (const Json& f : t.at("files")) {
        OutputFile& file = target.files.emplace_back();
        file.name = f.at("name").get<std::string>();
        // A job file's name as a back-end makes it: never a path, which a damaged or crafted
        // cache file could otherwise point outside the output folder.
        if (file.name.empty() || file.name.front() == '.' || file.name.find_first_of("/\\") != std::string::npos) {
          return std::nullopt;
        }
        std::optional<std::string> contents = read(robot_folder + "/" + file.name);
        if (!contents || !as_written(f, *contents)) return std::nullopt;  // gone, or not as weldc wrote it
        file.contents = std::move(*contents);
      }
    }
    return cached;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::string content_hash(std::string_view bytes) { return hex(XXH3_128bits(bytes.data(), bytes.size())); }

std::string block_list_file(const BlockList& list, const Seal& seal) {
  // A block a line: a ship's 380 are read back in a few milliseconds.
  std::string text = fmt::format("{{\"format\": {},\n\"run\": \"{}\",\n\"blocks\": [", kCacheFormat, list.run);
  bool first = true;
  for (const auto& [name, block] : list.blocks) {
    text += first ? "\n" : ",\n";
    first = false;
    text += Json{{"block", name}, {"text", block.text}, {"sections", block.sections}, {"folder", block.folder}}.dump();
  }
  text += "\n],\n";
  return seal.sealed(std::move(text));
}

std::optional<BlockList> read_block_list(const std::string& text, const Seal& seal) {
  if (!seal.unsealed(text)) return std::nullopt;
  std::string ignored;
  const std::optional<Json> read = read_json<Json>(text, kMaxFileDepth, &ignored);
  if (!read) return std::nullopt;
  const Json& file = *read;
  if (!file.is_object() || file.value("format", Json()) != kCacheFormat || !file.value("run", Json()).is_string() ||
      !file.value("blocks", Json()).is_array()) {
    return std::nullopt;
  }
  BlockList list;
  list.run = file["run"].get<std::string>();
  for (const Json& b : file["blocks"]) {
    if (!b.is_object() || !b.value("block", Json()).is_string() || !b.value("text", Json()).is_string() ||
        !b.value("sections", Json()).is_number_unsigned() || !b.value("folder", Json()).is_string()) {
      return std::nullopt;
    }
    list.blocks[b["block"].get<std::string>()] = {b["text"].get<std::string>(), b["sections"].get<size_t>(),
                                                  b["folder"].get<std::string>()};
  }
  return list;
}

}  // namespace weldc
