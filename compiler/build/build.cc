#include "compiler/build/build.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/build/commit.h"
#include "compiler/build/compile.h"
#include "compiler/build/emit.h"
#include "compiler/build/names.h"
#include "compiler/build/plan.h"
#include "compiler/build/remember.h"
#include "compiler/build/resources.h"
#include "compiler/build/view.h"
#include "compiler/build/work.h"
#include "compiler/front/parallel.h"

namespace weldc {
namespace {

// What every stage of one run shares.
struct Run {
  const CompileOptions& options;
  const std::vector<const Backend*>& targets;
  int threads;
  Disk& disk;
  Workspace& ws;
  Diagnostics& diags;
  std::optional<Incremental> incremental;  // weldc simulate writes nothing to remember
  bool keep_jobs = false;  // weldc simulate and --view need every job; compile lets each go once written
  NameLimits limits;
};

// Everything the run said, as the options ask: text on `err`, or JSON on `out`.
void report(const Run& run, std::ostream& out, std::ostream& err) {
  if (run.options.common.format == OutputFormat::kJson) {
    out << render_json(run.diags, run.ws.sources());
  } else {
    err << render_text(run.diags, run.ws.sources());
  }
}

// The output folder made and held for this run alone (two runs writing into one folder would
// write the same hidden folders: the second waits), and the blocks whose hidden names would not
// fit it dropped. None, with the reason said, if it cannot be.
std::unique_ptr<Disk::Hold> hold_output_folder(Run& run, std::vector<const ast::Block*>& blocks, std::ostream& err) {
  const std::string& out_dir = run.options.out_dir;
  std::string error;
  if (!run.disk.make_dirs(out_dir, &error)) {
    run.diags.error(DiagId::E0709, {}, error);
    return nullptr;
  }
  run.limits = name_limits(out_dir);
  drop_blocks_too_long_to_stage(run.diags, blocks, run.limits);
  std::unique_ptr<Disk::Hold> hold = run.disk.hold_folder(out_dir, [&] {
    fmt::print(err, "weldc: waiting for another weldc that is writing into '{}'\n", out_dir);
    err.flush();
  }, &error);
  if (!hold) run.diags.error(DiagId::E0709, {}, error);
  return hold;
}

// The block's view (--view), and its simulation report (weldc simulate) or its folder: its
// files emitted and committed, or left as they are where the old output already is this run's.
void finish_block(Run& run, BlockWork& bw, FolderCommitter* committer) {
  const CompileOptions& options = run.options;
  if (!options.view_dir.empty()) {
    if (!write_view(run.disk, options.view_dir, file_stem(bw.block->name.text), block_view(*bw.block, bw.work),
                    &bw.view_error)) {
      bw.view_error = fmt::format("the view of block '{}' not written: {}", bw.block->name.text, bw.view_error);
    }
    for (Work& w : bw.work) w.scene = {};
  }
  if (options.report_only) {
    bw.report = simulation_report(*bw.block, bw.work);
    for (Work& w : bw.work) bw.compiled += w.job ? 1 : 0;
    bw.keep_messages_only();
    return;
  }
  const std::string folder = file_stem(bw.block->name.text);
  const std::filesystem::path block_dir = std::filesystem::path(options.out_dir) / folder;
  const ReadOld read = [&](const std::string& relative) { return run.disk.read_file(block_dir / relative); };
  if (run.incremental) bw.unchanged = folder_unchanged(bw, read, run.disk, block_dir);
  if (!bw.unchanged) {
    if (run.incremental) compile_stale_reuses(bw, run.targets, *run.incremental, folder, read, run.keep_jobs);
    for (Work& w : bw.work) refuse_names_too_long(w, run.limits, options.out_dir, bw.block->name.text);
    BlockFolder files = block_files(*bw.block, bw.work, run.limits);
    if (run.incremental) add_cache_file(files, bw.work, run.incremental->seal);
    commit_block(bw, std::move(files), run.disk, options.out_dir, *committer, run.incremental.has_value());
  }
  bw.old.reset();
  if (bw.unchanged) {
    bw.written = true;
    clear_leftovers(run.disk, options.out_dir, folder, &bw.output_notes);
  }
  for (Work& w : bw.work) {
    if (w.output) ++bw.compiled;
  }
  bw.keep_messages_only();  // the files are written
}

// Every block not passed over: planned, its sections compiled, finished. A ship is built a
// block per thread at a time, so that only that many are in memory; fewer blocks than threads,
// each block's sections in parallel.
void build_blocks(Run& run, std::vector<BlockWork>& blocks, Resources& resources, size_t total, size_t passed_over,
                  std::ostream& err) {
  std::mutex resolving;
  std::atomic<size_t> done{passed_over};
  // The blocks' folders are put in place from a thread of its own, several to a sync, while
  // the next blocks compile; the summary waits for all of them.
  std::optional<FolderCommitter> committer;
  if (!run.options.report_only) committer.emplace(run.disk);
  const Incremental* incremental = run.incremental ? &*run.incremental : nullptr;
  auto compile = [&](BlockWork& bw, Work& w) {
    compile_or_reuse(w, run.targets, incremental, file_stem(bw.block->name.text));
    if (!run.keep_jobs) w.job.reset();
    ++done;
  };
  std::function<void()> progress;
  if (run.options.progress) {
    progress = [&] {
      fmt::print(err, "\rweldc: compiling: {}/{} sections", done.load(), total);
      err.flush();
    };
  }
  // A block passed over is as it was, but for what a killed run left beside it.
  auto pass_over = [&](BlockWork& bw) {
    clear_leftovers(run.disk, run.options.out_dir, file_stem(bw.name()), &bw.output_notes);
  };
  auto prepare = [&](BlockWork& bw) { prepare_block(bw, resources, resolving, run.options, incremental, run.disk); };
  const auto to_compile = static_cast<size_t>(std::count_if(blocks.begin(), blocks.end(), [](const BlockWork& bw) { return !bw.skipped; }));
  if (to_compile >= static_cast<size_t>(run.threads)) {
    parallel_for(blocks.size(), run.threads, [&](size_t b) {
      if (blocks[b].skipped) return pass_over(blocks[b]);
      prepare(blocks[b]);
      for (Work& w : blocks[b].work) compile(blocks[b], w);
      finish_block(run, blocks[b], committer ? &*committer : nullptr);
    }, progress);
  } else {
    for (BlockWork& bw : blocks) {
      if (bw.skipped) {
        pass_over(bw);
        continue;
      }
      prepare(bw);
      parallel_for(bw.work.size(), run.threads, [&](size_t i) { compile(bw, bw.work[i]); }, progress);
      finish_block(run, bw, committer ? &*committer : nullptr);
    }
  }
  if (committer) committer->wait();
  if (run.options.progress) fmt::print(err, "\r\x1b[K");
}

// The run's end: every block's messages in manifest order, a line a block (or weldc
// simulate's report), and the exit code.
int summarise(Run& run, const std::vector<BlockWork>& blocks, std::ostream& out, std::ostream& err) {
  const CompileOptions& options = run.options;
  std::string summary;
  bool refused = false;
  Json reports = Json::array();
  for (const BlockWork& bw : blocks) {
    for (const Diagnostic& d : bw.messages) run.diags.report(d);
    const std::string& name = bw.name();
    if (!bw.view_error.empty()) run.diags.error(DiagId::E0709, bw.block->name.span, bw.view_error);
    if (options.report_only) {
      if (bw.compiled < static_cast<int>(bw.sections)) refused = true;
      reports.push_back(bw.report);
      summary += simulation_text(bw.report);
      continue;
    }
    for (const std::string& w : bw.output_notes.warnings) run.diags.warning(DiagId::W0709, bw.place(), w);
    if (!bw.written) {
      run.diags.error(DiagId::E0709, bw.block->name.span, fmt::format("block '{}' not written: {}", name, bw.error))
          .notes.push_back("its output folder is as it was before this run");
      continue;
    }
    const size_t count = bw.sections;
    if (bw.compiled < static_cast<int>(count)) refused = true;
    summary += fmt::format("block {}: {} of {} sections compiled{}{}{} -> {}\n", name, bw.compiled, count,
                           bw.compiled < static_cast<int>(count) ? fmt::format(", {} refused", count - bw.compiled) : "",
                           bw.reused > 0 ? fmt::format(", {} reused", bw.reused) : "",
                           bw.unchanged ? ", its folder unchanged" : "",
                           (std::filesystem::path(options.out_dir) / file_stem(name)).string());
  }
  if (options.report_only && options.common.format == OutputFormat::kJson) {
    out << Json{{"blocks", reports}, {"diagnostics", Json::parse(render_json(run.diags, run.ws.sources()))}}.dump(2) << "\n";
  } else {
    report(run, out, err);
    if (options.common.format == OutputFormat::kText) out << printable(summary);
  }
  return run.diags.has_errors() || refused ? 1 : 0;
}

// One compile: plan, compile, emit, commit, remember. With `pass_over`, the blocks the old
// block list names are passed over unread where their text is as listed; none (nothing
// written, nothing said) when that turns out not to hold, for the caller to compile again
// reading every block.
std::optional<int> compile_blocks(const std::vector<std::string>& paths, const CompileOptions& options, Disk& disk,
                                  const OldBlockList* old_list, bool pass_over, std::ostream& out, std::ostream& err) {
  const std::optional<std::vector<const Backend*>> targets = targets_named(options.targets, err);
  if (!targets) return 2;
  Diagnostics diags;
  Workspace ws(diags, stdlib_of(options.common));
  Run run{options, *targets, threads_or_all(options.threads), disk, ws, diags, std::nullopt, false, {}};
  ws.set_parse_threads(run.threads);
  if (pass_over) {
    ws.set_block_filter([&](std::string_view name, std::string_view text) {
      const auto it = old_list->list.blocks.find(std::string(name));
      return it != old_list->list.blocks.end() && it->second.text == content_hash(text);
    });
  }
  std::vector<int> given;
  for (const std::string& path : paths) {
    // A file named twice (`B21P.weld *.weld`, or two spellings of one path) is one manifest:
    // the workspace knows a file by its real path.
    const int source = ws.load(path);
    if (source < 0 || std::find(given.begin(), given.end(), source) == given.end()) given.push_back(source);
  }
  if (std::find(given.begin(), given.end(), -1) != given.end()) return report(run, out, err), 1;
  Resources resources(ws, given, options);
  const Manifests manifests = check_manifests(ws, diags, given, resources, options.common.strict);
  const bool any_blocks = !resources.blocks.empty() || manifests.passed_over;
  std::unique_ptr<Disk::Hold> hold;
  if (any_blocks && !options.report_only && !(hold = hold_output_folder(run, resources.blocks, err))) {
    return report(run, out, err), 1;
  }
  if (!options.report_only && Seal::mine()) {
    if (std::optional<SectionKeys> keys = SectionKeys::make(ws, given, options_key(options, *targets))) {
      run.incremental.emplace(Incremental{ws, given, std::move(*keys), *Seal::mine(),
                                          !options.rebuild && options.view_dir.empty(), disk, options.out_dir});
    }
  }
  run.keep_jobs = options.report_only || !options.view_dir.empty();
  std::vector<BlockWork> blocks = blocks_in_order(ws, given, resources.blocks);
  if (manifests.passed_over && (!run.incremental || !run.incremental->reuse ||
                                !passed_over_rightly(ws, given, old_list->list, run.incremental->keys.run(), blocks, disk,
                                                     options.out_dir, run.threads))) {
    return std::nullopt;
  }
  size_t passed_over = 0;
  const size_t total = count_sections(blocks, resources, old_list ? &old_list->list : nullptr, options.section, &passed_over);
  if (options.simulate) resources.warn_of_systems_without_link_volumes(diags);
  if (!options.view_dir.empty()) resources.find_meshes(diags);
  if (!options.section.empty() && total == 0 && !resources.blocks.empty()) {
    diags.error(DiagId::E0200, {}, fmt::format("no section '{}' in the manifest", options.section));
  }
  build_blocks(run, blocks, resources, total, passed_over, err);
  if (run.incremental && any_blocks && options.view_dir.empty() && options.section.empty()) {
    remember_blocks(ws, run.incremental->keys.run(), blocks, old_list, !diags.all().empty(), disk, options.out_dir,
                    run.threads, run.incremental->seal);
  }
  return summarise(run, blocks, out, err);
}

}  // namespace

WeldingPostures welding_postures(Workspace& ws, const std::vector<int>& manifests, const RobotModel& robot) {
  CompileOptions options;
  options.simulate = false;
  Resources resources(ws, manifests, options, &robot);
  WeldingPostures out;
  for (const ast::Block* block : resources.blocks) {
    for (Work& w : resolve_block(*block, resources, "")) {
      ++out.sections;
      std::optional<job::Job> job;
      if (w.resolved) job = compile_section(w.inputs, w.diags);
      if (!job) {
        out.refused.push_back(w.section->id.text);
        continue;
      }
      for (const job::Point& p : job->points) {
        if (p.retargeted) out.joints.push_back(p.joints);
      }
    }
  }
  return out;
}

int run_compile(const std::vector<std::string>& paths, const CompileOptions& options, std::ostream& out,
                std::ostream& err) {
  RealDisk real_disk;
  Disk& disk = options.disk != nullptr ? *options.disk : real_disk;
  std::optional<OldBlockList> old_list;
  if (!options.report_only && Seal::mine()) old_list = read_old_block_list(disk, options.out_dir, *Seal::mine());
  // Blocks are passed over unread only where every one of them would be reused in any case.
  if (old_list && !old_list->list.blocks.empty() && !options.rebuild && options.view_dir.empty() &&
      options.section.empty()) {
    if (const std::optional<int> code = compile_blocks(paths, options, disk, &*old_list, true, out, err)) return *code;
  }
  return *compile_blocks(paths, options, disk, old_list ? &*old_list : nullptr, false, out, err);
}

int run_simulate(const std::vector<std::string>& files, CompileOptions options, std::ostream& out, std::ostream& err) {
  options.simulate = true;
  options.report_only = true;
  options.targets.clear();
  return run_compile(files, options, out, err);
}

int run_view(const std::vector<std::string>& files, CompileOptions options, std::ostream& out, std::ostream& err) {
  if (options.view_dir.empty()) options.view_dir = "view";
  return run_simulate(files, std::move(options), out, err);
}

}  // namespace weldc
