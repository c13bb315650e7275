// weldc deploy of the example block B21P (248 jobs, 6 robot systems) to six real FTP servers on
// localhost (Debian's python3-pyftpdlib), one a robot system, as whole `weldc deploy` runs. The
// anchor, in the same run and to the same servers: `curl -T` of the same files, six curl
// processes at once, one a server. curl only sends; a deploy also asks whether each file is
// there, sends it under a part name, renames it and reads it back to compare (docs/deploy.md).
//
// The block is compiled once by `weldc compile`; its index.json's controllers are then set to
// the six servers (the example's robot systems name no controller), which is all a deploy reads.
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compiler/deploy/test_servers.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct Cell {
  fs::path dir, block, netrc;
  std::vector<std::unique_ptr<weldc::test_servers::FtpServer>> servers;
  std::map<std::string, fs::path> roots;              // each robot system's server's folder
  std::map<std::string, std::vector<fs::path>> jobs;  // each robot system's job files
  std::map<std::string, std::string> urls;
  uint64_t bytes = 0;
  size_t files = 0;
  std::string error;  // why the cell could not be set up

  Cell() {
    dir = fs::temp_directory_path() / fmt::format("weldc-deploy-bench-{}", getpid());
    fs::remove_all(dir);
    fs::create_directories(dir);
    block = dir / "out/B21P";
    if (std::system(fmt::format("{} compile {}/examples/blocks/B21P.weld -o {} -j 2 > /dev/null", WELDC_BINARY, WELDC_SOURCE_DIR,
                                (dir / "out").string()).c_str()) != 0) {
      error = "the example block did not compile";
      return;
    }
    netrc = dir / "netrc";
    std::ofstream(netrc) << "machine 127.0.0.1 login robot password secret\n";
    fs::permissions(netrc, fs::perms::owner_read | fs::perms::owner_write);
    std::ifstream in(block / "index.json");
    Json index = Json::parse(in);
    Json controllers = Json::object();
    for (const Json& job : index["jobs"]) {
      const std::string robot = job["robot"];
      if (!controllers.contains(robot)) {
        roots[robot] = dir / robot;
        fs::create_directories(roots[robot]);
        servers.push_back(std::make_unique<weldc::test_servers::FtpServer>(roots[robot]));
        if (servers.back()->port() == 0) {
          error = "an FTP server did not start";
          return;
        }
        urls[robot] = fmt::format("ftp://127.0.0.1:{}/", servers.back()->port());
        controllers[robot] = {{"url", urls[robot]}, {"target", job["target"]}};
      }
      for (const Json& file : job["files"]) {
        jobs[robot].push_back(block / file.get<std::string>());
        bytes += fs::file_size(jobs[robot].back());
        ++files;
      }
    }
    index["controllers"] = controllers;
    std::ofstream(block / "index.json") << index.dump(2) << "\n";
  }
  ~Cell() {
    servers.clear();
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  // The controllers emptied of the block's jobs (and of the deploys' log).
  void clear() {
    for (const auto& [robot, root] : roots) {
      for (const fs::directory_entry& e : fs::directory_iterator(root)) fs::remove(e.path());
    }
    fs::remove(dir / "out/B21P.deploy.json");
  }
  // Whether every server holds its robot system's jobs, whole.
  bool holds_every_job() const {
    for (const auto& [robot, files] : jobs) {
      for (const fs::path& f : files) {
        const fs::path there = roots.at(robot) / f.filename();
        std::error_code ec;
        if (!fs::exists(there, ec) || fs::file_size(there, ec) != fs::file_size(f, ec)) return false;
      }
    }
    return true;
  }
  void count(benchmark::State& state) const {
    state.counters["files"] = static_cast<double>(files);
    state.counters["bytes"] = static_cast<double>(bytes);
    state.counters["bytes/s"] = benchmark::Counter(static_cast<double>(bytes), benchmark::Counter::kIsIterationInvariantRate);
  }
};

Cell& cell() {
  static Cell c;
  return c;
}

int deploy(const Cell& c) {
  return std::system(fmt::format("{} deploy {} --netrc {} > /dev/null", WELDC_BINARY, c.block.string(), c.netrc.string()).c_str());
}

// Each iteration `send` to controllers emptied first; then every job checked there.
template <typename Send>
void sent_to_empty_controllers(benchmark::State& state, Cell& c, const char* who, Send send) {
  for (auto _ : state) {
    state.PauseTiming();
    c.clear();
    state.ResumeTiming();
    if (!send()) return state.SkipWithError(fmt::format("{} failed", who).c_str());
  }
  if (!c.holds_every_job()) state.SkipWithError(fmt::format("{} did not send every job", who).c_str());
  c.count(state);
}

// The anchor: `curl -T "{a,b,...}" URL` a server (one connection for its files), all six at once.
void BM_DeployAnchorCurlUpload(benchmark::State& state) {
  Cell& c = cell();
  if (!c.error.empty()) return state.SkipWithError(c.error.c_str());
  std::string command;
  for (const auto& [robot, files] : c.jobs) {
    std::string list;
    for (const fs::path& f : files) {
      if (!list.empty()) list += ',';
      list += f.string();
    }
    command += fmt::format("curl -sS --netrc-file {} -T '{{{}}}' {} > /dev/null & ", c.netrc.string(), list, c.urls.at(robot));
  }
  command += "wait";
  sent_to_empty_controllers(state, c, "curl", [&] { return std::system(command.c_str()) == 0; });
}
BENCHMARK(BM_DeployAnchorCurlUpload)->Unit(benchmark::kMillisecond)->UseRealTime();

// To controllers that hold none of the jobs: each sent, renamed, read back.
void BM_DeployExampleBlock(benchmark::State& state) {
  Cell& c = cell();
  if (!c.error.empty()) return state.SkipWithError(c.error.c_str());
  sent_to_empty_controllers(state, c, "weldc deploy", [&] { return deploy(c) == 0; });
}
BENCHMARK(BM_DeployExampleBlock)->Unit(benchmark::kMillisecond)->UseRealTime();

// Again, to controllers that hold every job already: each read and found the same, none sent.
void BM_DeployExampleBlockUnchanged(benchmark::State& state) {
  Cell& c = cell();
  if (!c.error.empty()) return state.SkipWithError(c.error.c_str());
  c.clear();
  if (deploy(c) != 0) return state.SkipWithError("weldc deploy failed");
  for (auto _ : state) {
    if (deploy(c) != 0) return state.SkipWithError("weldc deploy failed");
  }
  c.count(state);
}
BENCHMARK(BM_DeployExampleBlockUnchanged)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
