// Real servers on localhost for the deploy's tests and benchmark: an FTP server (Debian's
// python3-pyftpdlib, over TLS with python3-openssl) and the ports they listen on.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>

namespace weldc::test_servers {

// A real FTP server on localhost (Debian's python3-pyftpdlib), a user `robot` whose home is
// `root`, on a port the system picks; stopped at the end of the test.
//
// `fault` makes it misbehave as the tests need: "corrupt" changes each file once it is
// received (before it is read back), "full" fails every write as a full disk does, "die" ends
// the server in the middle of receiving a file, "tls" makes it take TLS only (AUTH TLS, on the
// commands and the files both) with the key and certificate of `pem`.
class FtpServer {
 public:
  // On `port`, or (0) one the system picks.
  explicit FtpServer(const std::filesystem::path& root, const std::string& fault = "", int port = 0,
                     const std::filesystem::path& pem = "");
  ~FtpServer();
  FtpServer(const FtpServer&) = delete;
  FtpServer& operator=(const FtpServer&) = delete;
  int port() const { return port_; }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
};

// A free port on localhost, for a server that cannot say which one it took.
int free_port();

// Whether something takes connections on localhost's `port`.
bool accepts(int port);

}  // namespace weldc::test_servers
