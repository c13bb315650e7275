#include "compiler/deploy/test_servers.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

namespace weldc::test_servers {

namespace fs = std::filesystem;

FtpServer::FtpServer(const fs::path& root, const std::string& fault, int port, const fs::path& pem) : port_(port) {
  const std::string script =
      "import errno, os, sys\n"
      "from pyftpdlib.authorizers import DummyAuthorizer\n"
      "from pyftpdlib.filesystems import AbstractedFS\n"
      "from pyftpdlib.handlers import FTPHandler, DTPHandler, TLS_FTPHandler, TLS_DTPHandler\n"
      "from pyftpdlib.servers import FTPServer\n"
      "import logging; logging.disable(logging.CRITICAL)\n"
      "fault = sys.argv[2]\n"
      "class Handler(TLS_FTPHandler if fault == 'tls' else FTPHandler):\n"
      "    def on_file_received(self, path):\n"
      "        if fault == 'corrupt':\n"
      "            with open(path, 'ab') as f: f.write(b'garbage')\n"
      "class Full:\n"
      "    def __init__(self, f): self.f = f; self.name = f.name; self.closed = False\n"
      "    def write(self, data): raise OSError(errno.ENOSPC, 'No space left on device')\n"
      "    def close(self): self.closed = True; self.f.close()\n"
      "class FullFS(AbstractedFS):\n"
      "    def open(self, filename, mode):\n"
      "        f = super().open(filename, mode)\n"
      "        return Full(f) if 'w' in mode or 'a' in mode else f\n"
      "class Dying(DTPHandler):\n"
      "    def handle_read(self):\n"
      "        super().handle_read()\n"
      "        if self.receive and self.tot_bytes_received > 0: os._exit(1)\n"
      "    handle_read_event = handle_read\n"
      "a = DummyAuthorizer(); a.add_user('robot', 'secret', sys.argv[1], perm='elradfmw')\n"
      "Handler.authorizer = a\n"
      "if fault == 'full': Handler.abstracted_fs = FullFS\n"
      "if fault == 'die': Handler.dtp_handler = Dying\n"
      // pyftpdlib 1.5.7 closes a data connection that is readable before its command comes,
      // which is what libcurl's TLS handshake on it is: kept while the handshake is under way.
      "class TlsData(TLS_DTPHandler):\n"
      "    def readable(self): return self._ssl_accepting or super().readable()\n"
      "if fault == 'tls':\n"
      "    Handler.dtp_handler = TlsData\n"
      "    Handler.certfile = sys.argv[4]\n"
      "    Handler.tls_control_required = Handler.tls_data_required = True\n"
      "s = FTPServer(('127.0.0.1', int(sys.argv[3])), Handler)\n"
      "print(s.address[1], flush=True)\n"
      "s.serve_forever()\n";
  int out[2];
  if (pipe(out) != 0) return;
  pid_ = fork();
  if (pid_ == 0) {
    dup2(out[1], 1);
    close(out[0]);
    const std::string port = std::to_string(port_);
    execl(WELDC_SYSTEM_PYTHON, WELDC_SYSTEM_PYTHON, "-c", script.c_str(), root.c_str(), fault.empty() ? "none" : fault.c_str(),
          port.c_str(), pem.c_str(), nullptr);
    _exit(127);
  }
  close(out[1]);
  FILE* from = fdopen(out[0], "r");
  if (from != nullptr && std::fscanf(from, "%d", &port_) != 1) port_ = 0;
  if (from != nullptr) std::fclose(from);
}

FtpServer::~FtpServer() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
}

int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      getsockname(s, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    close(s);
    return 0;
  }
  close(s);
  return ntohs(address.sin_port);
}

bool accepts(int port) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = connect(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  close(s);
  return ok;
}

}  // namespace weldc::test_servers
