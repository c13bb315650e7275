#include "compiler/deploy/deploy.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compiler/deploy/test_servers.h"
#include "tests/test_files.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using test_servers::accepts;
using test_servers::free_port;
using test_servers::FtpServer;

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int run(const std::string& command) { return std::system(command.c_str()); }

// A real SSH server on localhost (OpenSSH's sshd, Debian's openssh-server) with a throw-away
// host key, letting in the user running the test with a throw-away key of theirs; `home` is
// made the user's HOME, with that key and the server's host key in its .ssh/known_hosts.
class SshServer {
 public:
  explicit SshServer(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir / "home/.ssh");
    // ECDSA keys: libssh2 1.10 (libcurl's, in Debian 12) signs RSA keys only with SHA-1, which
    // OpenSSH 9 refuses.
    if (run("ssh-keygen -q -t ecdsa -b 256 -N '' -f " + (dir / "host_key").string()) != 0 ||
        run("ssh-keygen -q -t ecdsa -b 256 -m PEM -N '' -f " + (dir / "home/.ssh/id_ecdsa").string()) != 0) {
      return;
    }
    fs::copy_file(dir / "home/.ssh/id_ecdsa.pub", dir / "authorized_keys");
    port_ = free_port();
    std::ofstream(dir / "sshd_config") << "Port " << port_ << "\nListenAddress 127.0.0.1\nHostKey " << (dir / "host_key").string()
                                       << "\nPidFile " << (dir / "sshd.pid").string() << "\nAuthorizedKeysFile "
                                       << (dir / "authorized_keys").string()
                                       << "\nPasswordAuthentication no\nKbdInteractiveAuthentication no\n"
                                          "PermitRootLogin prohibit-password\nStrictModes no\nUsePAM no\n"
                                          "Subsystem sftp internal-sftp\n";
    std::ofstream(dir / "home/.ssh/known_hosts") << "[127.0.0.1]:" << port_ << " " << host_key() << "\n";
    std::error_code ignored;
    fs::create_directories("/run/sshd", ignored);  // its privilege separation folder, as its service makes it
    pid_ = fork();
    if (pid_ == 0) {
      const std::string config = (dir / "sshd_config").string();
      const std::string log = (dir / "sshd.log").string();
      freopen(log.c_str(), "w", stderr);
      execl("/usr/sbin/sshd", "/usr/sbin/sshd", "-D", "-e", "-f", config.c_str(), nullptr);
      _exit(127);
    }
    for (int i = 0; i < 100 && !accepts(port_); ++i) usleep(50000);
    if (!accepts(port_)) port_ = 0;
    setenv("HOME", (dir / "home").c_str(), 1);
  }
  ~SshServer() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  int port() const { return port_; }
  std::string host_key() const {
    std::istringstream line(text_of(dir_ / "host_key.pub"));
    std::string type, key;
    line >> type >> key;
    return type + " " + key;
  }

 private:
  fs::path dir_;
  pid_t pid_ = -1;
  int port_ = 0;
};

// A compiled block's folder as weldc compile writes it: index.json with the controllers and the
// jobs, and the job files under each robot system's folder.
void write_block(const fs::path& block, const Json& controllers, const std::map<std::string, std::string>& jobs) {
  fs::create_directories(block);
  Json index{{"block", block.filename().string()}, {"controllers", controllers}, {"jobs", Json::array()}, {"failed", Json::array()}};
  for (const auto& [file, bytes] : jobs) {
    fs::create_directories((block / file).parent_path());
    std::ofstream(block / file) << bytes;
    const std::string robot = fs::path(file).parent_path().string();
    index["jobs"].push_back({{"section", fs::path(file).stem().string()}, {"robot", robot}, {"target", "ref"}, {"files", {file}}});
  }
  std::ofstream(block / "index.json") << index.dump(2) << "\n";
}

struct Deployed {
  int code;
  std::string out, err;
};
Deployed deploy(const fs::path& block, DeployOptions options) {
  std::ostringstream out, err;
  const int code = run_deploy(block, options, out, err);
  return {code, out.str(), err.str()};
}

// Jobs to an FTP server and to a folder: sent, read back, not sent again when the same, sent
// again when changed; pruned when the block no longer has them (and nothing else); the log says
// what went where with each file's hash.
TEST(Deploy, SendsVerifiesSkipsWhatIsThereAndPrunesOnlyItsOwnJobs) {
  const fs::path dir = testing_files::scratch("weldc-deploy");
  fs::create_directories(dir / "ftp/md");
  fs::create_directories(dir / "share");
  const FtpServer server(dir / "ftp");
  ASSERT_GT(server.port(), 0) << "the FTP server did not start";
  const fs::path netrc = dir / "netrc";
  std::ofstream(netrc) << "machine 127.0.0.1 login robot password secret\n";
  fs::permissions(netrc, fs::perms::owner_read | fs::perms::owner_write);
  std::ofstream(dir / "ftp/md/OTHER.job") << "a job of another block\n";
  const std::string ftp = "ftp://127.0.0.1:" + std::to_string(server.port()) + "/md/";
  const std::string share = "file://" + (dir / "share").string() + "/";
  const Json controllers{{"cart01", {{"url", ftp}, {"target", "ref"}}}, {"cart02", {{"url", share}, {"target", "ref"}}}};
  const fs::path block = dir / "out/B1";
  write_block(block, controllers, {{"cart01/S1.job", "job one\n"}, {"cart01/S2.job", "job two\n"}, {"cart02/S3.job", "job three\n"}});
  DeployOptions options;
  options.netrc = netrc;

  const Deployed first = deploy(block, options);
  EXPECT_EQ(first.code, 0) << first.err;
  EXPECT_EQ(first.out, "cart01 -> " + ftp + ": 2 sent\ncart02 -> " + share + ": 1 sent\n");
  EXPECT_EQ(text_of(dir / "ftp/md/S1.job"), "job one\n");
  EXPECT_EQ(text_of(dir / "ftp/md/S2.job"), "job two\n");
  EXPECT_EQ(text_of(dir / "share/S3.job"), "job three\n");
  EXPECT_FALSE(fs::exists(dir / "ftp/md/S1.job.weldc-part")) << "no part left under any name";

  // Again: nothing sent. S2 changed: only it.
  EXPECT_EQ(deploy(block, options).out, "cart01 -> " + ftp + ": 2 unchanged\ncart02 -> " + share + ": 1 unchanged\n");
  std::ofstream(block / "cart01/S2.job") << "job two, recompiled\n";
  EXPECT_EQ(deploy(block, options).out, "cart01 -> " + ftp + ": 1 sent, 1 unchanged\ncart02 -> " + share + ": 1 unchanged\n");
  EXPECT_EQ(text_of(dir / "ftp/md/S2.job"), "job two, recompiled\n");

  // The block no longer has S1: --prune removes it, and never OTHER.job.
  fs::remove_all(block);
  write_block(block, controllers, {{"cart01/S2.job", "job two, recompiled\n"}, {"cart02/S3.job", "job three\n"}});
  options.prune = true;
  const Deployed pruned = deploy(block, options);
  EXPECT_EQ(pruned.out, "cart01 -> " + ftp + ": 1 pruned, 1 unchanged\ncart02 -> " + share + ": 1 unchanged\n") << pruned.err;
  EXPECT_FALSE(fs::exists(dir / "ftp/md/S1.job"));
  EXPECT_TRUE(fs::exists(dir / "ftp/md/OTHER.job"));

  const Json log = Json::parse(text_of(dir / "out/B1.deploy.json"));
  EXPECT_EQ(log["block"], "B1");
  EXPECT_EQ(log["systems"][0]["files"][0], Json::parse(R"({"name": "S2.job", "action": "unchanged", "bytes": 20,
                                                           "xxh3": ")" + log["systems"][0]["files"][0]["xxh3"].get<std::string>() + R"("})"));
  EXPECT_EQ(log["systems"][0]["files"][0]["xxh3"].get<std::string>().size(), 32u);
  EXPECT_EQ(log["systems"][0]["files"][1], Json::parse(R"({"name": "S1.job", "action": "pruned"})"));
}

// What --prune removes is every job this block's deploys put on a controller, as the log's
// "held" keeps them: not forgotten by a deploy of other systems only (--system), nor by one that
// failed before it reached the job.
TEST(Deploy, PruneKnowsTheJobsSentBeforeAFailedDeployOrOneOfOtherSystems) {
  const fs::path dir = testing_files::scratch("weldc-deploy-held");
  fs::create_directories(dir / "one");
  fs::create_directories(dir / "two");
  const std::string one = "file://" + (dir / "one").string() + "/";
  const std::string two = "file://" + (dir / "two").string() + "/";
  const Json controllers{{"cart01", {{"url", one}, {"target", "ref"}}}, {"cart02", {{"url", two}, {"target", "ref"}}}};
  const fs::path block = dir / "out/B6";
  write_block(block, controllers, {{"cart01/S1.job", "one\n"}, {"cart01/S2.job", "two\n"}, {"cart02/S3.job", "three\n"}});
  EXPECT_EQ(deploy(block, {}).code, 0);

  // S1 compiled no more; a deploy of cart02 alone, then one whose cart01 cannot be written.
  fs::remove_all(block);
  write_block(block, controllers, {{"cart01/S2.job", "two, recompiled\n"}, {"cart02/S3.job", "three\n"}});
  DeployOptions only_two;
  only_two.systems = {"cart02"};
  EXPECT_EQ(deploy(block, only_two).out, "cart02 -> " + two + ": 1 unchanged\n");
  fs::rename(dir / "one", dir / "one.away");
  DeployOptions once;
  once.retries = 1;
  EXPECT_EQ(deploy(block, once).out, "cart01 -> " + one + ": failed: writing S2.job: the folder " + (dir / "one").string() +
                                         "/ is not there\ncart02 -> " + two + ": 1 unchanged\n");
  const Json held = Json::parse(text_of(dir / "out/B6.deploy.json"))["held"];
  EXPECT_EQ(held, Json::parse(R"({"cart01": {"url": ")" + one + R"(", "files": ["S1.job", "S2.job"]},
                                  "cart02": {"url": ")" + two + R"(", "files": ["S3.job"]}})"));

  fs::rename(dir / "one.away", dir / "one");
  DeployOptions prune;
  prune.prune = true;
  EXPECT_EQ(deploy(block, prune).out, "cart01 -> " + one + ": 1 pruned, 1 sent\ncart02 -> " + two + ": 1 unchanged\n");
  EXPECT_FALSE(fs::exists(dir / "one/S1.job"));
  EXPECT_EQ(text_of(dir / "one/S2.job"), "two, recompiled\n");
  EXPECT_EQ(Json::parse(text_of(dir / "out/B6.deploy.json"))["held"]["cart01"]["files"], Json::parse(R"(["S2.job"])"));
}

// A wrong login, a controller that is not there, and a credentials file others can read: each
// said, the other controllers served, the exit status 1 (or 2 for the refused file).
TEST(Deploy, EachControllersFailureIsSaidAndTheOthersGoOn) {
  const fs::path dir = testing_files::scratch("weldc-deploy");
  fs::create_directories(dir / "ftp");
  fs::create_directories(dir / "share");
  const FtpServer server(dir / "ftp");
  ASSERT_GT(server.port(), 0);
  const fs::path netrc = dir / "netrc";
  std::ofstream(netrc) << "machine 127.0.0.1 login robot password wrong\n";
  fs::permissions(netrc, fs::perms::owner_read | fs::perms::owner_write);
  const std::string ftp = "ftp://127.0.0.1:" + std::to_string(server.port()) + "/";
  const std::string share = "file://" + (dir / "share").string() + "/";
  const fs::path block = dir / "out/B2";
  write_block(block, {{"cart01", {{"url", ftp}, {"target", "ref"}}}, {"cart02", {{"url", share}, {"target", "ref"}}},
                      {"cart03", {{"url", "ftp://127.0.0.1:1/"}, {"target", "ref"}}}},
              {{"cart01/S1.job", "one\n"}, {"cart02/S2.job", "two\n"}, {"cart03/S3.job", "three\n"}});
  DeployOptions options;
  options.netrc = netrc;
  options.retries = 1;
  const Deployed run = deploy(block, options);
  EXPECT_EQ(run.code, 1);
  std::istringstream lines(run.out);
  std::string login, sent, unreachable;
  std::getline(lines, login);
  std::getline(lines, sent);
  std::getline(lines, unreachable);
  EXPECT_EQ(login, "cart01 -> " + ftp + ": failed: reading S1.job: Access denied: 530");
  EXPECT_EQ(sent, "cart02 -> " + share + ": 1 sent");
  // libcurl says how long it tried (`after 0 ms`): the words around it are what is asserted.
  EXPECT_TRUE(unreachable.starts_with("cart03 -> ftp://127.0.0.1:1/: failed: reading S3.job: Failed to connect to 127.0.0.1 port 1"))
      << unreachable;
  EXPECT_TRUE(unreachable.ends_with("Couldn't connect to server")) << unreachable;
  EXPECT_EQ(text_of(dir / "share/S2.job"), "two\n");
  EXPECT_FALSE(fs::exists(dir / "ftp/S1.job"));

  fs::permissions(netrc, fs::perms::group_read, fs::perm_options::add);
  const Deployed refused = deploy(block, options);
  EXPECT_EQ(refused.code, 2);
  EXPECT_EQ(refused.err, "weldc deploy: error: the credentials file '" + netrc.string() +
                             "' can be read by others than its owner (mode 640): chmod 600 it, as curl and ftp want\n");
}

// SFTP to a real sshd: sent, read back, replaced when changed (SFTP's rename does not replace:
// the old job is removed first), left alone when the same; a controller whose host key is not
// the one known is refused, and so is one with no known hosts to check it against.
TEST(Deploy, SftpToARealSshServerChecksTheHostKey) {
  const fs::path dir = testing_files::scratch("weldc-deploy-sftp");
  const SshServer server(dir);
  ASSERT_GT(server.port(), 0) << text_of(dir / "sshd.log");
  fs::create_directories(dir / "controller/jobs");
  const std::string url = "sftp://127.0.0.1:" + std::to_string(server.port()) + (dir / "controller/jobs").string() + "/";
  const fs::path block = dir / "out/B3";
  write_block(block, {{"cart01", {{"url", url}, {"target", "ref"}}}}, {{"cart01/S1.job", "one\n"}, {"cart01/S2.job", "two\n"}});
  const Deployed first = deploy(block, {});
  EXPECT_EQ(first.code, 0) << first.err;
  EXPECT_EQ(first.out, "cart01 -> " + url + ": 2 sent\n");
  EXPECT_EQ(text_of(dir / "controller/jobs/S1.job"), "one\n");
  std::ofstream(block / "cart01/S1.job") << "one, recompiled\n";
  EXPECT_EQ(deploy(block, {}).out, "cart01 -> " + url + ": 1 sent, 1 unchanged\n");
  EXPECT_EQ(text_of(dir / "controller/jobs/S1.job"), "one, recompiled\n");
  EXPECT_FALSE(fs::exists(dir / "controller/jobs/S1.job.weldc-part"));

  // Another host key under the controller's address: refused, nothing sent.
  std::ofstream(block / "cart01/S2.job") << "two, recompiled\n";
  run("ssh-keygen -q -t ecdsa -b 256 -N '' -f " + (dir / "other_key").string());
  std::istringstream other(text_of(dir / "other_key.pub"));
  std::string type, key;
  other >> type >> key;
  std::ofstream(dir / "home/.ssh/known_hosts") << "[127.0.0.1]:" << server.port() << " " << type << " " << key << "\n";
  DeployOptions once;
  once.retries = 1;
  const Deployed stranger = deploy(block, once);
  EXPECT_EQ(stranger.code, 1);
  EXPECT_NE(stranger.out.find("cart01 -> " + url + ": failed: reading S1.job: "), std::string::npos) << stranger.out;
  EXPECT_EQ(text_of(dir / "controller/jobs/S2.job"), "two\n");
  fs::remove(dir / "home/.ssh/known_hosts");
  EXPECT_EQ(deploy(block, once).out, "cart01 -> " + url + ": failed: no ~/.ssh/known_hosts to check the controller's host key "
                                                          "against: add it (ssh-keyscan HOST >> ~/.ssh/known_hosts), having checked the key\n");
}

// FTPS (FTP with AUTH TLS) to a real server that takes nothing in the clear: the controller's
// certificate checked (a self-signed one refused unless --cacert gives it), the jobs sent and
// read back over TLS; an ftps:// address never falls back to the clear on a server without TLS.
TEST(Deploy, FtpsToARealServerChecksItsCertificateAndNeverSendsInTheClear) {
  const fs::path dir = testing_files::scratch("weldc-deploy-ftps");
  fs::create_directories(dir / "tls");
  fs::create_directories(dir / "plain");
  ASSERT_EQ(run("openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 -subj /CN=127.0.0.1 "
                "-addext subjectAltName=IP:127.0.0.1 -keyout " + (dir / "key.pem").string() + " -out " + (dir / "cert.pem").string() +
                " 2>/dev/null"),
            0);
  std::ofstream(dir / "server.pem") << text_of(dir / "key.pem") << text_of(dir / "cert.pem");
  const FtpServer server(dir / "tls", "tls", 0, dir / "server.pem");
  const FtpServer plain(dir / "plain");
  ASSERT_GT(server.port(), 0);
  ASSERT_GT(plain.port(), 0);
  const fs::path netrc = dir / "netrc";
  std::ofstream(netrc) << "machine 127.0.0.1 login robot password secret\n";
  fs::permissions(netrc, fs::perms::owner_read | fs::perms::owner_write);
  const std::string url = "ftps://127.0.0.1:" + std::to_string(server.port()) + "/";
  const std::string clear = "ftps://127.0.0.1:" + std::to_string(plain.port()) + "/";
  const fs::path block = dir / "out/B7";
  write_block(block, {{"cart01", {{"url", url}, {"target", "ref"}}}, {"cart02", {{"url", clear}, {"target", "ref"}}}},
              {{"cart01/S1.job", "one\n"}, {"cart02/S2.job", "two\n"}});
  DeployOptions options;
  options.netrc = netrc;
  options.retries = 1;
  const Deployed unknown = deploy(block, options);
  EXPECT_EQ(unknown.code, 1);
  EXPECT_TRUE(unknown.out.starts_with("cart01 -> " + url + ": failed: reading S1.job: SSL certificate problem: self-signed certificate"))
      << unknown.out;
  options.cacert = dir / "cert.pem";
  options.systems = {"cart01"};
  const Deployed known = deploy(block, options);
  EXPECT_EQ(known.code, 0) << known.err;
  EXPECT_EQ(known.out, "cart01 -> " + url + ": 1 sent\n");
  EXPECT_EQ(text_of(dir / "tls/S1.job"), "one\n");
  EXPECT_EQ(deploy(block, options).out, "cart01 -> " + url + ": 1 unchanged\n");

  // The server without TLS: no login, no file.
  options.systems = {"cart02"};
  const Deployed refused = deploy(block, options);
  EXPECT_EQ(refused.code, 1);
  EXPECT_TRUE(refused.out.starts_with("cart02 -> " + clear + ": failed: reading S2.job: ")) << refused.out;
  EXPECT_FALSE(fs::exists(dir / "plain/S2.job"));
  options.cacert = dir / "none.pem";
  EXPECT_EQ(deploy(block, options).err, "weldc deploy: error: --cacert '" + (dir / "none.pem").string() + "': there is no such file\n");
}

// The faults of a real transfer, each leaving nothing under a job's own name that is not the
// whole file, compared: a server that changes a file before it is read back (the file removed),
// a full disk, a server that dies in the middle of a file (a second deploy completes it), a
// controller that does not answer.
TEST(Deploy, NoFaultLeavesAJobUnderItsNameThatIsNotTheFileSent) {
  const fs::path dir = testing_files::scratch("weldc-deploy-faults");
  const fs::path netrc = dir / "netrc";
  fs::create_directories(dir);
  std::ofstream(netrc) << "machine 127.0.0.1 login robot password secret\n";
  fs::permissions(netrc, fs::perms::owner_read | fs::perms::owner_write);
  DeployOptions options;
  options.netrc = netrc;
  options.retries = 1;
  options.timeout_s = 2;
  const std::string big(1 << 20, 'J');  // received in many pieces
  auto block_for = [&](const std::string& name, const std::string& url) {
    const fs::path block = dir / "out" / name;
    write_block(block, {{"cart01", {{"url", url}, {"target", "ref"}}}}, {{"cart01/S1.job", big}});
    return block;
  };
  // A deploy to a server with `fault`, its root `dir/fault`: its url and what the deploy said.
  auto against = [&](const std::string& fault) {
    fs::create_directories(dir / fault);
    const FtpServer server(dir / fault, fault);
    const std::string url = "ftp://127.0.0.1:" + std::to_string(server.port()) + "/";
    return std::pair{url, deploy(block_for("B" + fault, url), options)};
  };
  {
    const auto [url, run] = against("corrupt");
    EXPECT_EQ(run.code, 1);
    EXPECT_EQ(run.out, "cart01 -> " + url + ": failed: S1.job read back from the controller is not the file sent (1048583 bytes, "
                                            "1048576 sent): removed\n");
    EXPECT_FALSE(fs::exists(dir / "corrupt/S1.job"));
  }
  {
    const auto [url, run] = against("full");
    EXPECT_EQ(run.code, 1);
    EXPECT_TRUE(run.out.starts_with("cart01 -> " + url + ": failed: writing S1.job: ")) << run.out;
    EXPECT_FALSE(fs::exists(dir / "full/S1.job"));
  }
  {
    fs::create_directories(dir / "dies");
    int port = 0;
    const fs::path block = [&] {
      const FtpServer server(dir / "dies", "die");
      port = server.port();
      const fs::path b = block_for("BD", "ftp://127.0.0.1:" + std::to_string(port) + "/");
      const Deployed run = deploy(b, options);
      EXPECT_EQ(run.code, 1);
      EXPECT_TRUE(run.out.starts_with("cart01 -> ftp://127.0.0.1:" + std::to_string(port) + "/: failed: writing S1.job: ")) << run.out;
      return b;
    }();
    EXPECT_FALSE(fs::exists(dir / "dies/S1.job")) << "a part of the job is only ever under its part name";
    const FtpServer again(dir / "dies", "", port);
    ASSERT_EQ(again.port(), port);
    const Deployed second = deploy(block, options);
    EXPECT_EQ(second.code, 0) << second.out;
    EXPECT_EQ(text_of(dir / "dies/S1.job"), big);
  }
  {
    // Listening, never answering: the connection is made, the greeting never comes.
    const int silent = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    ASSERT_EQ(bind(silent, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    ASSERT_EQ(listen(silent, 4), 0);
    getsockname(silent, reinterpret_cast<sockaddr*>(&address), &length);
    const std::string url = "ftp://127.0.0.1:" + std::to_string(ntohs(address.sin_port)) + "/";
    const Deployed run = deploy(block_for("BT", url), options);
    close(silent);
    EXPECT_EQ(run.code, 1);
    EXPECT_TRUE(run.out.starts_with("cart01 -> " + url + ": failed: reading S1.job: ")) << run.out;
  }
}

// Two deploys of one block at once take turns (they hold the output folder as a compile does):
// both end with every job on the controller, whole.
TEST(Deploy, TwoDeploysOfOneBlockAtOnceTakeTurns) {
  const fs::path dir = testing_files::scratch("weldc-deploy-twice");
  fs::create_directories(dir / "share");
  const std::string share = "file://" + (dir / "share").string() + "/";
  const fs::path block = dir / "out/B4";
  std::map<std::string, std::string> jobs;
  for (int i = 0; i < 20; ++i) jobs["cart01/S" + std::to_string(i) + ".job"] = std::string(1 << 16, static_cast<char>('a' + i));
  write_block(block, {{"cart01", {{"url", share}, {"target", "ref"}}}}, jobs);
  Deployed a, b;
  std::thread first([&] { a = deploy(block, {}); });
  std::thread second([&] { b = deploy(block, {}); });
  first.join();
  second.join();
  EXPECT_EQ(a.code, 0);
  EXPECT_EQ(b.code, 0);
  EXPECT_EQ(a.out.find("failed"), std::string::npos);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(text_of(dir / "share" / ("S" + std::to_string(i) + ".job")), std::string(1 << 16, static_cast<char>('a' + i)));
  }
  const Json log = Json::parse(text_of(dir / "out/B4.deploy.json"));
  EXPECT_EQ(log["systems"][0]["files"].size(), 20u);
}

// --dry-run sends nothing and writes no log; --format=json prints the log; a folder that is not
// a compiled block, a block that names no controller, an index naming a file out of its folder,
// and a --system the block has no controller for: each refused with the reason (exit 2).
TEST(Deploy, DryRunJsonAndWhatIsRefused) {
  const fs::path dir = testing_files::scratch("weldc-deploy-refused");
  fs::create_directories(dir / "share");
  const std::string share = "file://" + (dir / "share").string() + "/";
  const fs::path block = dir / "out/B5";
  write_block(block, {{"cart01", {{"url", share}, {"target", "ref"}}}}, {{"cart01/S1.job", "one\n"}});
  DeployOptions dry;
  dry.dry_run = true;
  dry.format = OutputFormat::kJson;
  const Deployed run = deploy(block, dry);
  EXPECT_EQ(run.code, 0);
  const Json log = Json::parse(run.out);
  EXPECT_EQ(log["dry_run"], true);
  EXPECT_EQ(log["systems"][0]["files"][0]["action"], "would send");
  EXPECT_FALSE(fs::exists(dir / "share/S1.job"));
  EXPECT_FALSE(fs::exists(dir / "out/B5.deploy.json"));

  EXPECT_EQ(deploy(dir / "share", {}).err,
            "weldc deploy: error: '" + (dir / "share").string() + "' has no index.json: give a block's folder, as weldc compile wrote it\n");
  DeployOptions other;
  other.systems = {"cart09"};
  EXPECT_EQ(deploy(block, other).err, "weldc deploy: error: --system cart09: block 'B5' has no controller for 'cart09'\n");
  Json index = Json::parse(text_of(block / "index.json"));
  index["jobs"][0]["files"] = {"cart01/../../../secret"};
  std::ofstream(block / "index.json") << index.dump(2);
  const Deployed escaped = deploy(block, {});
  EXPECT_EQ(escaped.code, 2);
  EXPECT_EQ(escaped.err, "weldc deploy: error: " + (block / "index.json").string() +
                             ": 'cart01/../../../secret' is not a job file of the block's folder\n");
  index.erase("controllers");
  std::ofstream(block / "index.json") << index.dump(2);
  EXPECT_EQ(deploy(block, {}).err,
            "weldc deploy: error: block 'B5' names no controller: give its robot systems `controller { url = ..., target = ... }` "
            "and compile it again\n");
}

}  // namespace
}  // namespace weldc
