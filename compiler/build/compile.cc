#include "compiler/build/compile.h"

#include <filesystem>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "compiler/build/emit.h"
#include "compiler/build/names.h"
#include "compiler/build/readback.h"

namespace weldc {
namespace {

// The old output's files of a section, if its record is of the section's key and they read
// back as written.
bool reuse(Work& w, const Incremental& incremental, const std::string& block_folder) {
  const std::filesystem::path folder = std::filesystem::path(incremental.out_dir) / block_folder;
  const ReadOld read = [&](const std::string& relative) { return incremental.disk.read_file(folder / relative); };
  std::optional<CachedSection> cached =
      reuse_record(*w.old_record, w.key, *w.section, incremental.ws, file_stem(w.section->robot.text), read);
  if (!cached) return false;
  w.replayed = std::move(cached->diagnostics);
  w.output = std::move(cached->output);
  w.reused = true;
  return true;
}

// The section's job, and its files for every target with the joints as written read back.
void compile_and_emit(Work& w, const std::vector<const Backend*>& targets) {
  w.job = compile_section(w.inputs, w.diags);
  if (w.job) w.job->file_stem = file_stem(w.section->id.text);
  std::vector<std::pair<const Backend*, std::vector<OutputFile>>> files;  // per target
  std::vector<double> written_deviation_mm;  // per target: the worst tip error of the joints as written
  for (const Backend* target : targets) {
    if (!w.job) break;
    auto emitted = target->emit(*w.job, w.diags, w.section->id.span);
    const std::optional<double> deviation =
        emitted ? written_deviation(*w.job, *target, *emitted, *w.inputs.robot, w.diags, w.section->id.span)
                : std::nullopt;
    if (!deviation) {
      w.job.reset();
      break;
    }
    files.emplace_back(target, std::move(*emitted));
    written_deviation_mm.push_back(*deviation);
  }
  if (w.job) w.output = section_output(*w.job, std::move(files), written_deviation_mm);
}

}  // namespace

void compile_or_reuse(Work& w, const std::vector<const Backend*>& targets, const Incremental* incremental,
                      const std::string& block_folder) {
  if (!w.resolved) return;
  const size_t resolved_messages = w.diags.all().size();
  if (incremental != nullptr && incremental->reuse && w.old_record && reuse(w, *incremental, block_folder)) return;
  try {
    compile_and_emit(w, targets);
  } catch (const std::exception& e) {
    w.job.reset();
    w.output.reset();
    w.diags.error(DiagId::E0711, w.section->id.span,
                  fmt::format("section '{}': internal error in weldc: {}", w.section->id.text, e.what()))
        .help = "please report it with this section; the other sections are compiled";
    return;  // not remembered: the next run tries again
  }
  if (incremental == nullptr) return;
  CachedSection cached{w.key, w.output, {}};
  cached.diagnostics.assign(w.diags.all().begin() + static_cast<std::ptrdiff_t>(resolved_messages), w.diags.all().end());
  w.record = section_record(cached, *w.section, incremental->ws, incremental->manifests);
}

void compile_stale_reuses(BlockWork& bw, const std::vector<const Backend*>& targets, const Incremental& incremental,
                          const std::string& block_folder, const ReadOld& read, bool keep_jobs) {
  if (bw.reused == 0) return;
  const IndexEntries old_index = index_entries(read("index.json").value_or(""));
  for (Work& w : bw.work) {
    if (!w.reused || reuse_entries(*w.output, w.section->id.text, *w.old_record, old_index)) continue;
    w.output.reset();
    w.record.reset();
    w.old_record.reset();  // compiled, not reused again
    w.replayed.clear();
    w.reused = false;
    --bw.reused;
    compile_or_reuse(w, targets, &incremental, block_folder);
    if (!keep_jobs) w.job.reset();
  }
}

}  // namespace weldc
