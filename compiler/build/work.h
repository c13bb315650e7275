// The plain data a block build passes from stage to stage: a section (Work) and a block
// (BlockWork) as far as they have got, and what an incremental build reuses and remembers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compiler/build/build_cache.h"
#include "compiler/build/disk.h"
#include "compiler/build/folder_swap.h"
#include "compiler/build/view.h"
#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/sema/robots.h"
#include "compiler/front/workspace.h"
#include "compiler/lower/job.h"
#include "compiler/lower/section_job.h"

namespace weldc {

using Json = nlohmann::ordered_json;

// One section of a block, from the manifest to its files.
struct Work {
  const ast::BlockSection* section = nullptr;
  SectionInputs inputs;
  bool resolved = false;     // its type, rules, program and robot are usable
  Diagnostics diags;         // its own, merged in manifest order at the end
  std::optional<job::Job> job;     // until its block is written
  std::optional<SectionOutput> output;  // what it puts in its block's folder
  SectionScene scene;  // --view: what its picture is drawn from
  const std::vector<DrawnMesh>* meshes = nullptr;  // --view: its robot's meshes, found
  const ControllerAddress* controller = nullptr;  // where its robot's controller takes its jobs, if it says
  // Incremental builds: its key, what the old output's cache file said of it, and what the
  // new one will (none: compiled every time).
  std::string key;
  std::optional<Json> old_record;  // a reused section's: its line of the new cache file too
  std::optional<std::string> record;  // a compiled section's line of the new cache file
  bool reused = false;
  std::vector<Diagnostic> replayed;  // a reused section's messages, as its compile gave them
};

// One block, from the manifest (or the old block list, for one passed over unread) to its
// folder and its line of the run's summary.
struct BlockWork {
  const ast::Block* block = nullptr;  // none for a block passed over unread
  const Workspace::SkippedBlock* skipped = nullptr;  // that block
  std::string folder_hash;  // its folder's description's hash, as checked
  // Written, in an incremental build: the hash of its folder's description once put in place,
  // for the block list (taken by the thread that placed it, not at the end of the run).
  std::optional<std::string> placed_folder_hash;
  size_t sections = 0;
  std::vector<Work> work;  // a section each, in manifest order, while the block is compiled
  std::vector<Diagnostic> messages;  // then what its sections said, in manifest order
  int compiled = 0;
  bool written = false;
  std::string error;  // why not written
  ReplaceNotes output_notes;
  int reused = 0;          // sections taken from the old output
  bool unchanged = false;  // every file as the old output has it: nothing written
  std::optional<OldBuild> old;  // what the old output's cache file says
  Json report;        // weldc simulate: the block's jobs as simulated
  std::string view_error;  // --view: why its page was not written

  const std::string& name() const { return block ? block->name.text : skipped->name; }
  // Where it is in its manifest (a table's block has no span of its own; its name has one).
  Span place() const { return block ? block->name.span : skipped->span; }

  // Once the block is written: its sections' messages kept, the rest let go.
  void keep_messages_only() {
    for (Work& w : work) {
      messages.insert(messages.end(), w.diags.all().begin(), w.diags.all().end());
      messages.insert(messages.end(), w.replayed.begin(), w.replayed.end());
    }
    std::vector<Work>().swap(work);
  }
};

// What an incremental build needs to reuse sections and remember them: none (weldc simulate,
// weldc view, or a weldc that cannot identify itself) compiles every section and keeps nothing.
struct Incremental {
  const Workspace& ws;
  const std::vector<int>& manifests;
  SectionKeys keys;
  const Seal& seal;  // the user's key, which vouches for the lists read and seals those written
  bool reuse = true;  // false: --rebuild, the sections compiled anew and remembered
  Disk& disk;
  std::string out_dir;
};

}  // namespace weldc
