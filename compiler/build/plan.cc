#include "compiler/build/plan.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "compiler/build/folder_swap.h"
#include "compiler/front/parallel.h"
#include "compiler/sema/cells.h"
#include "compiler/sema/check.h"

namespace weldc {
namespace {

// Two blocks whose output folders would be one (`B21P` twice, `a b.csv` and `a_b.csv`, `G1`
// and `g1` on a file system that ignores case): the second would overwrite the first, so
// neither is written, each said at its name.
void drop_blocks_sharing_a_folder(Diagnostics& diags, std::vector<const ast::Block*>& blocks) {
  std::map<std::string, std::vector<const ast::Block*>> by_folder;
  for (const ast::Block* b : blocks) by_folder[section_id_key(file_stem(b->name.text))].push_back(b);
  std::set<const ast::Block*> dropped;
  for (const auto& entry : by_folder) {
    const std::vector<const ast::Block*>& same = entry.second;
    if (same.size() < 2) continue;
    for (size_t i = 1; i < same.size(); ++i) {
      if (same[i]->name.text == same[0]->name.text) continue;  // declared twice: E0201 says so
      Diagnostic& d = diags.error(DiagId::E0713, same[i]->name.span,
                                  fmt::format("block '{}' would write the output folder '{}' that block '{}' writes",
                                              same[i]->name.text, file_stem(same[i]->name.text), same[0]->name.text));
      d.secondary.push_back({same[0]->name.span, "the other block"});
      d.notes.push_back("neither is written: one would overwrite the other (folders are told apart without case, "
                        "and characters a file name cannot hold become '_')");
      d.help = "give the blocks names that differ in more than case or punctuation";
    }
    dropped.insert(same.begin(), same.end());
  }
  std::erase_if(blocks, [&](const ast::Block* b) { return dropped.count(b) > 0; });
}

}  // namespace

std::optional<std::vector<const Backend*>> targets_named(const std::vector<std::string>& names, std::ostream& err) {
  std::vector<const Backend*> targets;
  for (const std::string& name : names) {
    const Backend* b = backend_named(name);
    if (b == nullptr) {
      std::string known;
      for (const std::string& k : backend_names()) known += (known.empty() ? "" : ", ") + k;
      fmt::print(err, "weldc compile: error: unknown target '{}' (this weldc has: {})\nRun with --help for more information.\n",
                 name, known);
      return std::nullopt;
    }
    if (std::find(targets.begin(), targets.end(), b) != targets.end()) continue;
    // Two variants of one format (tp and tp:r30ib) would write the same files.
    auto format = [](std::string_view target) { return target.substr(0, target.find(':')); };
    for (const Backend* other : targets) {
      if (format(other->name()) != format(b->name())) continue;
      fmt::print(err, "weldc compile: error: targets '{}' and '{}' write the same files: give one of them\n"
                      "Run with --help for more information.\n", other->name(), b->name());
      return std::nullopt;
    }
    targets.push_back(b);
  }
  return targets;
}

std::string options_key(const CompileOptions& options, const std::vector<const Backend*>& targets) {
  std::string key = "targets";
  for (const Backend* t : targets) key += fmt::format(" {}", t->name());
  key += fmt::format("; simulate {}; clearance {:.17g}; strict {}", options.simulate, options.clearance_mm,
                     options.common.strict);
  if (options.placement) key += fmt::format("; placement {:.17g} {:.17g}", options.placement->offset_mm, options.placement->turn_rad);
  if (options.accuracy_tolerance_mm) key += fmt::format("; accuracy {:.17g}", *options.accuracy_tolerance_mm);
  return key;
}

Manifests check_manifests(Workspace& ws, Diagnostics& diags, const std::vector<int>& given, Resources& resources,
                          bool strict) {
  // A table that lacks a parameter's column: a warning, or (--strict) no output for it.
  ws.set_strict_tables(strict);
  Manifests manifests;
  for (const int source : given) manifests.passed_over = manifests.passed_over || !ws.skipped_blocks(source).empty();
  manifests.any = !resources.blocks.empty() || manifests.passed_over;
  std::erase_if(resources.blocks, [&](const ast::Block* b) {
    const bool columns = check_table_columns(ws, *b);
    // The block's layout (its cells, their moves, each robot's order): a mistake there would
    // write the jobs in an order, or plan them at times, the manifest does not mean.
    const int errors = diags.error_count();
    block_cells(diags, *b);
    block_moves(diags, *b);
    check_orders(diags, *b);
    check_precedences(diags, *b, ws.section_names());
    return !check_table_units(ws, *b) || !columns || diags.error_count() > errors;
  });
  drop_blocks_sharing_a_folder(diags, resources.blocks);
  if (!manifests.any) {
    diags.error(DiagId::E0401, {}, "no block manifest among the files given").help =
        "weldc compile MANIFEST: a .weld file with a 'block', or a .csv table";
  }
  return manifests;
}

void drop_blocks_too_long_to_stage(Diagnostics& diags, std::vector<const ast::Block*>& blocks, const NameLimits& limits) {
  std::erase_if(blocks, [&](const ast::Block* b) {
    const size_t hidden = first_staged_folder_name(file_stem(b->name.text)).size();
    if (hidden <= limits.name) return false;
    diags.error(DiagId::E0714, b->name.span,
                fmt::format("block '{}' cannot be written: its folder's name is {} bytes long, and the hidden name "
                            "it is written under first would be {}, more than the {} a file name can be here",
                            shortened(b->name.text), file_stem(b->name.text).size(), hidden, limits.name))
        .help = "give the block a shorter name";
    return true;
  });
}

std::vector<BlockWork> blocks_in_order(const Workspace& ws, const std::vector<int>& given,
                                       const std::vector<const ast::Block*>& parsed) {
  std::vector<BlockWork> blocks;
  for (const ast::Block* b : parsed) blocks.emplace_back().block = b;
  for (const int source : given) {
    for (const Workspace::SkippedBlock& b : ws.skipped_blocks(source)) blocks.emplace_back().skipped = &b;
  }
  auto order = [&](const BlockWork& bw) {
    const Span s = bw.place();
    return std::pair(std::find(given.begin(), given.end(), s.file) - given.begin(), s.begin);
  };
  std::stable_sort(blocks.begin(), blocks.end(), [&](const BlockWork& a, const BlockWork& b) { return order(a) < order(b); });
  return blocks;
}

bool passed_over_rightly(const Workspace& ws, const std::vector<int>& given, const BlockList& listed,
                         const std::string& run, std::vector<BlockWork>& blocks, Disk& disk, const std::string& out_dir,
                         int threads) {
  if (run != listed.run) return false;
  std::set<std::string> folders;
  for (const int source : given) {
    for (const ast::Declaration& decl : ws.file(source)->declarations) {
      const ast::Block* b = std::get_if<ast::Block>(&decl);
      if (b != nullptr && !folders.insert(section_id_key(file_stem(b->name.text))).second) return false;
    }
    for (const Workspace::SkippedBlock& b : ws.skipped_blocks(source)) {
      if (!folders.insert(section_id_key(file_stem(b.name))).second) return false;
    }
  }
  std::atomic<bool> intact{true};
  parallel_for(blocks.size(), threads, [&](size_t i) {
    BlockWork& bw = blocks[i];
    if (!bw.skipped || !intact) return;
    const std::optional<std::string> hash = folder_description_hash(disk, std::filesystem::path(out_dir) / file_stem(bw.name()));
    bw.folder_hash = hash.value_or("");
    if (!hash || bw.folder_hash != listed.blocks.at(bw.name()).folder) intact = false;
  });
  return intact;
}

std::vector<Work> resolve_block(const ast::Block& block, Resources& resources, const std::string& only) {
  std::vector<Work> work;
  std::map<std::string, const ast::Name*> ids;  // by section_id_key
  // The robot systems' folders, as a file system that tells names apart without case would
  // have them: two systems of one folder would write into each other's.
  std::map<std::string, const ast::Name*> folders;
  for (const ast::BlockSection& s : block.sections) {
    if (!only.empty() && s.id.text != only) continue;
    Work& w = work.emplace_back();
    w.section = &s;
    w.inputs.block = block.name.text;
    if (const auto [it, inserted] = ids.emplace(section_id_key(s.id.text), &s.id); !inserted) {
      report_id_collision(w.diags, s.id, *it->second);
      continue;
    }
    if (const auto [it, inserted] = folders.emplace(section_id_key(file_stem(s.robot.text)), &s.robot);
        !inserted && it->second->text != s.robot.text) {
      Diagnostic& d = w.diags.error(DiagId::E0713, s.robot.span,
                                    fmt::format("section '{}' cannot be written: its robot system '{}' would write the "
                                                "folder that '{}' writes",
                                                s.id.text, s.robot.text, it->second->text));
      d.secondary.push_back({it->second->span, "the other robot system"});
      d.notes.push_back("folders are told apart without case (and characters a file name cannot hold become '_')");
      d.help = "give the robot systems names that differ in more than case or punctuation";
      continue;
    }
    resources.resolve(w);
  }
  return work;
}

size_t count_sections(std::vector<BlockWork>& blocks, Resources& resources, const BlockList* listed,
                      const std::string& only, size_t* passed_over) {
  size_t total = 0;
  *passed_over = 0;
  for (BlockWork& bw : blocks) {
    if (bw.skipped) {
      // Its sections all compiled, as they were: the folder is what this run would write.
      bw.sections = listed->blocks.at(bw.name()).sections;
      bw.compiled = bw.reused = static_cast<int>(bw.sections);
      bw.written = bw.unchanged = true;
      *passed_over += bw.sections;
    } else {
      bw.sections = resolve_block(*bw.block, resources, only).size();
    }
    total += bw.sections;
  }
  return total;
}

void prepare_block(BlockWork& bw, Resources& resources, std::mutex& resolving, const CompileOptions& options,
                   const Incremental* incremental, Disk& disk) {
  {
    const std::lock_guard<std::mutex> lock(resolving);
    bw.work = resolve_block(*bw.block, resources, options.section);
  }
  if (!options.view_dir.empty()) {
    for (Work& w : bw.work) w.inputs.scene = &w.scene;  // the vector is final: the addresses hold
  }
  if (!incremental) return;
  for (Work& w : bw.work) {
    if (w.resolved) w.key = incremental->keys.key(*bw.block, *w.section);
  }
  if (!incremental->reuse) return;
  const std::optional<std::string> text =
      disk.read_file(std::filesystem::path(options.out_dir) / file_stem(bw.block->name.text) / kBuildCacheFile);
  if (text) bw.old = read_cache_file(*text, incremental->seal);
  if (!bw.old) return;
  for (Work& w : bw.work) {
    const auto it = bw.old->records.find(w.section->id.text);
    if (it != bw.old->records.end() && w.resolved) w.old_record = std::move(it->second);
  }
}

}  // namespace weldc
