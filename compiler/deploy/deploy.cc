#include "compiler/deploy/deploy.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "compiler/build/build_cache.h"
#include "compiler/build/disk.h"
#include "compiler/deploy/netrc.h"
#include "compiler/deploy/transfer.h"
#include "compiler/front/file_reader.h"
#include "compiler/front/json_read.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr std::uintmax_t kMaxIndexBytes = 256u << 20;
constexpr int kMaxIndexDepth = 16;

// One job file, as the block's folder has it.
struct JobFile {
  std::string name;   // on the controller: the file's own name
  std::string local;  // in the block's folder: cart01/S45FG.job
  std::string bytes;
  std::string hash;
};

// What became of one file on one controller.
struct Sent {
  std::string name;
  uint64_t bytes = 0;
  std::string hash;
  std::string action;  // "sent", "unchanged", "pruned", "would send" (dry run)
};

// One robot system's deploy.
struct SystemDeploy {
  std::string system, url, target;
  std::vector<JobFile> files;
  std::vector<std::string> prune;  // the names an earlier deploy sent that the block no longer has
  std::vector<Sent> done;
  std::vector<std::string> removed;  // taken off the controller: not the file sent when read back
  std::string error;  // why its controller does not have all its jobs
};

int usage(std::ostream& err, const std::string& message) {
  fmt::print(err, "weldc deploy: error: {}\n", message);
  return 2;
}

// Each try of an operation, then a wait twice the last: a controller busy for a moment is tried
// again, one that is down is given up after `tries`.
template <typename Op>
bool with_retries(int tries, std::string* error, Op op) {
  std::chrono::milliseconds wait(200);
  for (int t = 1;; ++t) {
    error->clear();
    if (op()) return true;
    if (t >= tries) return false;
    std::this_thread::sleep_for(wait);
    wait *= 2;
  }
}

void deploy_system(SystemDeploy& d, const DeployOptions& options, const std::optional<fs::path>& netrc) {
  if (options.dry_run) {
    for (const JobFile& f : d.files) d.done.push_back({f.name, f.bytes.size(), f.hash, "would send"});
    for (const std::string& name : d.prune) d.done.push_back({name, 0, "", "would prune"});
    return;
  }
  std::string error;
  const std::unique_ptr<ControllerFolder> folder = open_controller_folder(d.url, FolderOptions{netrc, options.cacert, options.timeout_s}, &error);
  if (!folder) {
    d.error = error;
    return;
  }
  for (const JobFile& f : d.files) {
    // Not sent again when the controller has the same bytes.
    std::string action;
    const bool ok = with_retries(options.retries, &error, [&] {
      std::optional<std::string> there = folder->read(f.name, &error);
      if (!error.empty()) return false;
      if (there && *there == f.bytes) {
        action = "unchanged";
        return true;
      }
      if (!folder->write(f.name, f.bytes, &error)) return false;
      // Read back and compared: what the controller holds is the file, or the deploy fails.
      there = folder->read(f.name, &error);
      if (!error.empty()) return false;
      if (!there || *there != f.bytes) {
        // Not left under its own name: a robot must never run a job that is not the one compiled.
        std::string ignored;
        if (folder->remove(f.name, &ignored)) d.removed.push_back(f.name);
        error = fmt::format("{} read back from the controller is not the file sent ({} bytes, {} sent): removed", f.name,
                            there ? there->size() : 0, f.bytes.size());
        return false;
      }
      action = "sent";
      return true;
    });
    if (!ok) {
      d.error = error;
      return;
    }
    d.done.push_back({f.name, f.bytes.size(), f.hash, action});
  }
  for (const std::string& name : d.prune) {
    if (!with_retries(options.retries, &error, [&] { return folder->remove(name, &error); })) {
      d.error = error;
      return;
    }
    d.done.push_back({name, 0, "", "pruned"});
  }
}

// Where the log of a block's deploys is kept: beside its folder, not in it (its folder is the
// compile's, which keeps no file it did not write).
fs::path log_path(const fs::path& block_folder) {
  const fs::path folder = block_folder.lexically_normal();
  const fs::path name = folder.has_filename() ? folder.filename() : folder.parent_path().filename();
  return (folder.has_filename() ? folder.parent_path() : folder.parent_path().parent_path()) / (name.string() + ".deploy.json");
}

// The jobs of this block that its deploys have put on `system`'s controller at `url` and not
// taken off since, as the last log says: what --prune may remove, whatever became of the deploys
// in between (one that failed half-way, one of other systems only).
std::set<std::string> held_before(const Json& previous, const std::string& system, const std::string& url) {
  std::set<std::string> names;
  const Json held = previous.value("held", Json::object());
  if (!held.is_object() || !held.contains(system) || !held[system].is_object() || held[system].value("url", "") != url) return names;
  for (const Json& name : held[system].value("files", Json::array())) {
    if (name.is_string()) names.insert(name.get<std::string>());
  }
  return names;
}

// The log's "held" after this deploy: every system's as it was, those deployed now with what
// they were sent or found holding, less what was pruned or removed.
Json held_after(const Json& previous, const std::vector<SystemDeploy>& deploys) {
  Json held = previous.value("held", Json::object());
  if (!held.is_object()) held = Json::object();
  for (const SystemDeploy& d : deploys) {
    std::set<std::string> names = held_before(previous, d.system, d.url);
    for (const Sent& s : d.done) {
      if (s.action == "sent" || s.action == "unchanged") names.insert(s.name);
      if (s.action == "pruned") names.erase(s.name);
    }
    for (const std::string& name : d.removed) names.erase(name);
    held[d.system] = {{"url", d.url}, {"files", names}};
  }
  return held;
}

}  // namespace

int run_deploy(const fs::path& block_folder, const DeployOptions& options, std::ostream& out, std::ostream& err) {
  // The output folder held as a compile holds it: no compile rewrites the block while it is
  // sent, and two deploys of it take turns.
  RealDisk disk;
  std::string held_error;
  const fs::path output = block_folder.lexically_normal().has_filename() ? block_folder.lexically_normal().parent_path()
                                                                         : block_folder.lexically_normal().parent_path().parent_path();
  const std::unique_ptr<Disk::Hold> hold = disk.hold_folder(output.empty() ? fs::path(".") : output, [&] {
    fmt::print(err, "weldc deploy: waiting for another weldc run on '{}'\n", output.string());
  }, &held_error);
  if (!hold) return usage(err, held_error);
  const FileReader::Result index_file = read_regular_file(block_folder / "index.json", kMaxIndexBytes);
  if (index_file.status != FileReader::Status::kRead) {
    return usage(err, fmt::format("'{}' has no index.json: give a block's folder, as weldc compile wrote it", block_folder.string()));
  }
  std::string why;
  const std::optional<Json> index = read_json<Json>(index_file.text, kMaxIndexDepth, &why);
  if (!index || !index->is_object() || !index->contains("block") || !(*index)["jobs"].is_array()) {
    return usage(err, fmt::format("{}: not a block's index.json{}", (block_folder / "index.json").string(), why.empty() ? "" : ": " + why));
  }
  const std::string block = (*index)["block"].get<std::string>();
  const Json controllers = index->value("controllers", Json::object());
  if (controllers.empty()) {
    return usage(err, fmt::format("block '{}' names no controller: give its robot systems `controller {{ url = ..., target = ... }}` "
                                  "and compile it again", block));
  }
  for (const std::string& s : options.systems) {
    if (!controllers.contains(s)) return usage(err, fmt::format("--system {}: block '{}' has no controller for '{}'", s, block, s));
  }
  const NetrcChoice netrc = choose_netrc(options.netrc);
  if (!netrc.error.empty()) return usage(err, netrc.error);
  if (std::error_code ec; options.cacert && !fs::is_regular_file(*options.cacert, ec)) {
    return usage(err, fmt::format("--cacert '{}': there is no such file", options.cacert->string()));
  }

  // The previous deploy's log: what --prune may remove (this block's jobs, never another file).
  const fs::path log_file = log_path(block_folder);
  Json previous = Json::object();
  if (const FileReader::Result old = read_regular_file(log_file, kMaxIndexBytes); old.status == FileReader::Status::kRead) {
    previous = read_json<Json>(old.text, kMaxIndexDepth, &why).value_or(Json::object());
    if (!previous.is_object()) previous = Json::object();
  }

  std::vector<SystemDeploy> deploys;
  for (const auto& [system, controller] : controllers.items()) {
    if (!options.systems.empty() && std::find(options.systems.begin(), options.systems.end(), system) == options.systems.end()) continue;
    SystemDeploy d{system, controller.value("url", ""), controller.value("target", ""), {}, {}, {}, {}, {}};
    for (const Json& job : (*index)["jobs"]) {
      if (job.value("robot", "") != system || job.value("target", "") != d.target) continue;
      for (const Json& file : job.value("files", Json::array())) {
        const std::string local = file.is_string() ? file.get<std::string>() : "";
        // A job of the block's folder, as the compile names it (ROBOT/NAME), never a path out of it.
        const fs::path as_path(local);
        const bool plain = std::distance(as_path.begin(), as_path.end()) == 2 && as_path.is_relative() &&
                           std::none_of(as_path.begin(), as_path.end(), [](const fs::path& part) {
                             return part == ".." || part == "." || part.empty();
                           });
        if (!plain) return usage(err, fmt::format("{}: '{}' is not a job file of the block's folder", (block_folder / "index.json").string(), local));
        const FileReader::Result r = read_regular_file(block_folder / local, kMaxIndexBytes, false);
        if (r.status != FileReader::Status::kRead) {
          return usage(err, fmt::format("{}: the job file index.json names is not there: compile the block again", (block_folder / local).string()));
        }
        d.files.push_back({fs::path(local).filename().string(), local, r.text, content_hash(r.text)});
      }
    }
    if (options.prune) {
      for (const std::string& name : held_before(previous, system, d.url)) {
        const bool still = std::any_of(d.files.begin(), d.files.end(), [&](const JobFile& j) { return j.name == name; });
        if (!still) d.prune.push_back(name);
      }
    }
    deploys.push_back(std::move(d));
  }

  // One connection a controller, all at once.
  std::vector<std::thread> threads;
  for (SystemDeploy& d : deploys) threads.emplace_back([&d, &options, &netrc] { deploy_system(d, options, netrc.path); });
  for (std::thread& t : threads) t.join();

  Json log{{"block", block}, {"dry_run", options.dry_run}, {"systems", Json::array()}, {"held", held_after(previous, deploys)}};
  bool all = true;
  for (const SystemDeploy& d : deploys) {
    Json files = Json::array();
    for (const Sent& s : d.done) {
      Json f{{"name", s.name}, {"action", s.action}};
      if (!s.hash.empty()) f.update({{"bytes", s.bytes}, {"xxh3", s.hash}});
      files.push_back(std::move(f));
    }
    Json entry{{"system", d.system}, {"url", d.url}, {"target", d.target}, {"ok", d.error.empty()}, {"files", files}};
    if (!d.error.empty()) entry["error"] = d.error;
    log["systems"].push_back(std::move(entry));
    all = all && d.error.empty();
  }
  if (!options.dry_run) {
    std::string error;
    if (!write_file_atomically(disk, log_file, log.dump(2) + "\n", &error)) {
      fmt::print(err, "weldc deploy: error: the log {} cannot be written: {}\n", log_file.string(), error);
      all = false;
    }
  }
  if (options.format == OutputFormat::kJson) {
    out << log.dump(2) << "\n";
  } else {
    for (const SystemDeploy& d : deploys) {
      std::map<std::string, int> count;
      for (const Sent& s : d.done) ++count[s.action];
      std::string counts;
      for (const auto& [action, n] : count) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, action);
      if (d.error.empty()) fmt::print(out, "{} -> {}: {}\n", d.system, d.url, counts.empty() ? "no jobs" : counts);
      else if (counts.empty()) fmt::print(out, "{} -> {}: failed: {}\n", d.system, d.url, d.error);
      else fmt::print(out, "{} -> {}: failed after {}: {}\n", d.system, d.url, counts, d.error);
    }
  }
  return all ? 0 : 1;
}

}  // namespace weldc
