#include "compiler/plan/feasibility.h"

#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compiler/build/build_cache.h"
#include "compiler/build/disk.h"
#include "compiler/build/plan.h"
#include "compiler/build/seal.h"
#include "compiler/build/work.h"
#include "compiler/front/file_reader.h"
#include "compiler/front/json_read.h"
#include "compiler/front/parallel.h"
#include "compiler/lower/section_job.h"

namespace weldc::plan {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int kFormat = 1;
constexpr std::uintmax_t kMaxBytes = 64u << 20;
constexpr int kMaxDepth = 8;

std::string text_at(const Workspace& ws, Span span) {
  const std::string& text = ws.sources().file(span.file).text();
  return text.substr(span.begin, span.end - span.begin);
}

// What `s` on `system` is compiled from in this run, but for its id: sections with the same key
// (the same type, values and program, on the same system) are compiled once.
std::string twin_key(const Workspace& ws, const ast::Block& block, const ast::BlockSection& s, const std::string& system) {
  return fmt::format("{}\n{}\n{}\n{}\n{}", block.header ? text_at(ws, *block.header) : "", s.type.text,
                     text_at(ws, s.values.span), s.program ? s.program->text : "", system);
}

// A twin's reason as its own: the compile's messages start with the section they are about.
std::string reason_of(const std::string& twin_reason, const std::string& twin, const std::string& id) {
  const std::string twin_says = "section '" + twin + "'";
  if (!twin_reason.starts_with(twin_says)) return twin_reason;
  return "section '" + id + "'" + twin_reason.substr(twin_says.size());
}

// What the last plan of a block remembers: a candidate by the key of its section and system.
class Remembered {
 public:
  Remembered(const Workspace& ws, const std::vector<int>& manifests, const CompileOptions& options, const ast::Block& block)
      : ws_(ws), block_(block) {
    const std::optional<fs::path> folder = user_cache_folder();
    keys_ = SectionKeys::make(ws, manifests, "plan; " + options_key(options, {}));
    if (!folder || !keys_ || !Seal::mine()) return;
    file_ = *folder / "plan" / (content_hash(ws.real_path(block.name.span.file) + "\n" + block.name.text) + ".json");
    const FileReader::Result read = read_regular_file(file_, kMaxBytes, false);
    if (read.status != FileReader::Status::kRead || !Seal::mine()->unsealed(read.text)) return;
    std::string ignored;  // a file that is not one remembers nothing: every pair is compiled
    const std::optional<Json> json = read_json<Json>(read.text, kMaxDepth, &ignored);
    if (!json || !json->is_object() || json->value("format", 0) != kFormat || !(*json)["candidates"].is_object()) return;
    for (const auto& [key, c] : (*json)["candidates"].items()) {
      if (!c.is_object()) continue;
      if (c.contains("weld_s") && c["weld_s"].is_number()) last_[key] = Candidate{c["weld_s"].get<double>(), ""};
      else if (c.contains("reason") && c["reason"].is_string()) last_[key] = Candidate{std::nullopt, c["reason"].get<std::string>()};
    }
  }
  bool usable() const { return !file_.empty(); }
  // The key of `s` on `system`: every input of its compile, none of what the plan sets (its
  // robot, cell, order).
  std::string key(const ast::BlockSection& s, const std::string& system) const {
    return content_hash(keys_->run() + "\n" + twin_key(ws_, block_, s, system) + "\n" + s.id.text);
  }
  const Candidate* find(const std::string& key) const {
    const auto it = last_.find(key);
    return it == last_.end() ? nullptr : &it->second;
  }
  // This plan's candidates, remembered for the next (those of this run only).
  void keep(const std::map<std::string, const Candidate*>& now) const {
    Json candidates = Json::object();
    for (const auto& [key, c] : now) candidates[key] = c->weld_s ? Json{{"weld_s", *c->weld_s}} : Json{{"reason", c->reason}};
    std::string body = Json{{"format", kFormat}, {"candidates", candidates}}.dump(1);
    body.pop_back();  // the closing brace: the seal closes the object
    body += ",\n";
    RealDisk disk;
    std::string ignored;  // not remembered: the next plan compiles every pair, as without a key
    if (disk.make_dirs(file_.parent_path(), &ignored)) write_file_atomically(disk, file_, Seal::mine()->sealed(body), &ignored);
  }

 private:
  const Workspace& ws_;
  const ast::Block& block_;
  std::optional<SectionKeys> keys_;
  fs::path file_;
  std::map<std::string, Candidate> last_;
};

}  // namespace

Feasibility feasibility(Resources& resources, const Workspace& ws, const std::vector<int>& manifests,
                        const CompileOptions& options, const ast::Block& block, const std::vector<std::string>& systems,
                        int threads) {
  const Remembered remembered(ws, manifests, options, block);
  Feasibility out;
  out.of.assign(block.sections.size(), std::vector<Candidate>(systems.size()));
  std::vector<std::string> keys(block.sections.size() * systems.size());
  std::vector<size_t> to_compile;
  std::map<std::string, size_t> compiled_twin;  // by twin key: the pair compiled for it
  std::vector<std::pair<size_t, size_t>> twins;  // a pair, and the pair whose compile it takes
  for (size_t i = 0; i < block.sections.size(); ++i) {
    for (size_t k = 0; k < systems.size(); ++k) {
      const size_t n = i * systems.size() + k;
      if (remembered.usable()) {
        keys[n] = remembered.key(block.sections[i], systems[k]);
        if (const Candidate* c = remembered.find(keys[n])) {
          out.of[i][k] = *c;
          ++out.remembered;
          continue;
        }
      }
      const auto [twin, first] = compiled_twin.emplace(twin_key(ws, block, block.sections[i], systems[k]), n);
      if (first) to_compile.push_back(n);
      else twins.emplace_back(n, twin->second);
    }
  }
  std::vector<Work> work(to_compile.size());
  for (size_t j = 0; j < to_compile.size(); ++j) {
    const ast::BlockSection& s = block.sections[to_compile[j] / systems.size()];
    Work& w = work[j];
    w.section = &s;
    w.inputs.block = block.name.text;
    const ast::Name system{systems[to_compile[j] % systems.size()], s.robot.span};
    resources.resolve(w, &system);
  }
  parallel_for(to_compile.size(), threads, [&](size_t j) {
    Work& w = work[j];
    Candidate& c = out.of[to_compile[j] / systems.size()][to_compile[j] % systems.size()];
    if (w.resolved) {
      if (const std::optional<job::Job> job = compile_section(w.inputs, w.diags)) {
        c.weld_s = job->simulation ? job->simulation->cycle_s : job->estimated_cycle_s;
        return;
      }
    }
    for (const Diagnostic& d : w.diags.all()) {
      if (d.severity() == Severity::Error) {
        c.reason = d.message;
        break;
      }
    }
    if (c.reason.empty()) c.reason = "it cannot be compiled";
  });
  for (const auto& [n, twin] : twins) {
    const ast::BlockSection& s = block.sections[n / systems.size()];
    const Candidate& c = out.of[twin / systems.size()][twin % systems.size()];
    out.of[n / systems.size()][n % systems.size()] =
        Candidate{c.weld_s, reason_of(c.reason, block.sections[twin / systems.size()].id.text, s.id.text)};
  }
  out.compiled = to_compile.size();
  out.twins = twins.size();
  if (remembered.usable()) {
    std::map<std::string, const Candidate*> now;
    for (size_t n = 0; n < keys.size(); ++n) now[keys[n]] = &out.of[n / systems.size()][n % systems.size()];
    remembered.keep(now);
  }
  return out;
}

}  // namespace weldc::plan
