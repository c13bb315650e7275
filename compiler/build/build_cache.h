// Incremental builds: a block's output folder remembers, in a hidden file beside its jobs,
// what each section was compiled from (a content hash of its inputs) and what it gave (its
// files' and its index.json entries' hashes, its line of the summaries, its messages), so that
// the next compile reuses every section whose inputs have not changed, and writes nothing for
// a block none of whose sections did (docs/compile.md, "Incremental builds").
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "compiler/backends/backend.h"
#include "compiler/build/seal.h"
#include "compiler/front/ast.h"
#include "compiler/front/diagnostics.h"
#include "compiler/front/workspace.h"

namespace weldc {

// The hidden file, in the block's folder.
inline constexpr const char* kBuildCacheFile = ".weldc-cache.json";

// What one compiled section puts in its block's folder: its job files per target, their
// entries of index.json, and its line of its robot system's summary.
struct SectionOutput {
  std::string program;  // its standard program
  bool simulated = false;
  double cycle_s = 0;
  double arc_s = 0;
  std::optional<double> clearance_mm;  // simulated, and some clearance measured
  struct Target {
    std::string target;              // the back-end's name
    std::vector<OutputFile> files;   // in its robot system's folder
    std::string entry;               // its entry of index.json, as the file has it (JsonText at depth 2)
  };
  std::vector<Target> targets;
};

// `json` as dump(2) writes it, its lines after the first moved in by `depth` spaces: the text
// of a value that deep in a file dump(2) writes.
std::string dump_nested(const nlohmann::ordered_json& json, int depth);

// The content hash of a section's inputs: the section as written (and, for a table, its
// header line), its block's name, every file of the run but the blocks of the manifests
// (so its section type, rules, program and robot system, after imports), the options that
// change a job, the back-ends, and weldc itself (the running executable's bytes: a weldc
// built from other code never reuses another's output).
class SectionKeys {
 public:
  // None when weldc cannot read its own executable: then nothing is reused.
  // `options` spells every option that changes what a section compiles to.
  static std::optional<SectionKeys> make(const Workspace& ws, const std::vector<int>& manifests,
                                         const std::string& options);
  std::string key(const ast::Block& block, const ast::BlockSection& section) const;
  // The digest every key starts from: weldc, the options and every input but the blocks.
  const std::string& run() const { return prefix_; }

 private:
  const Workspace* ws_ = nullptr;
  std::string prefix_;  // the run's digest, which every key starts from
};

// A section as the cache file remembers it: its key, its output (none: it was refused) and
// the messages its compile gave, in a form that survives the manifest's lines moving.
struct CachedSection {
  std::string key;
  std::optional<SectionOutput> output;
  std::vector<Diagnostic> diagnostics;
};

// The cache file's record of `section`, as the line the file holds (JSON as dump() writes it,
// so that a record read back and dumped again is the same text), or none when a message of its
// compile points where a later run could not find it again (outside the section in a
// manifest): such a section is compiled every time.
std::optional<std::string> section_record(const CachedSection& cached, const ast::BlockSection& section,
                                          const Workspace& ws, const std::vector<int>& manifests);

// What a block's old output folder says of its last build: a record per section, in the
// file's order, and the hashes of the block's own files (index.json, the summaries).
struct OldBuild {
  std::map<std::string, nlohmann::ordered_json> records;  // by section
  std::vector<std::string> order;
  nlohmann::ordered_json block_files;  // name -> {bytes, xxh3}
};

// The cache file of a block: a record per section (section_record's lines), in manifest
// order, and the hashes of `block_files` (the folder's files that are no section's), sealed.
std::string cache_file(const std::vector<std::string>& records, const std::map<std::string, std::string_view>& block_files,
                       const Seal& seal);

// A block's cache file read back; none for a file that is not one (an older weldc's, damaged,
// edited, or sealed with another key): nothing is reused then.
std::optional<OldBuild> read_cache_file(const std::string& text, const Seal& seal);

// A file of the old output (a path relative to the block's folder), none if it cannot be read.
using ReadOld = std::function<std::optional<std::string>(const std::string& relative)>;

// Whether the block's own files are on disk as the old build wrote them.
bool block_files_intact(const OldBuild& old, const ReadOld& read);

// A record back as a section of this run, if it is of the section's `key`: the messages'
// places found again, the job files read and checked against their hashes (a file missing or
// not as written fails the reuse). Its index.json entries are left empty: `reuse_entries` fills
// them when the block is written.
std::optional<CachedSection> reuse_record(const nlohmann::ordered_json& record, const std::string& key,
                                          const ast::BlockSection& section, const Workspace& ws,
                                          const std::string& robot_folder, const ReadOld& read);

// The entries of an old index.json by section and target, each as the file has it.
using IndexEntries = std::map<std::pair<std::string, std::string>, std::string>;
IndexEntries index_entries(const std::string& index_json);

// Fills a reused section's entries from the old index.json; false if one is missing or not
// as its record says (the section is then compiled again).
bool reuse_entries(SectionOutput& output, const std::string& section, const nlohmann::ordered_json& record,
                   const IndexEntries& old_index);

// The output folder's list of the blocks that can be passed over unread: a block whose text
// is the same, in a run whose every other input is (`run`), and whose folder is as the file
// system described it when it was written, is not parsed, resolved or looked into again.
// Only blocks that compiled every section without a message are listed, in a run that gave
// none outside its blocks: nothing is then lost by not compiling them.
inline constexpr const char* kBlockListFile = ".weldc-blocks.json";

struct ListedBlock {
  std::string text;     // the hash of the block's declaration as written
  size_t sections = 0;  // all compiled
  std::string folder;   // the hash of describe_folder() of its output folder
};
struct BlockList {
  std::string run;
  std::map<std::string, ListedBlock> blocks;  // by name
};

// The hash a block's text is listed by, and a folder's description by.
std::string content_hash(std::string_view bytes);

std::string block_list_file(const BlockList& list, const Seal& seal);
// None for a file that is not one (an older weldc's, damaged, edited, or sealed with another
// key): nothing is passed over.
std::optional<BlockList> read_block_list(const std::string& text, const Seal& seal);

}  // namespace weldc
