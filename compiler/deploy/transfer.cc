#include "compiler/deploy/transfer.h"

#include <pwd.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include <curl/curl.h>
#include <fmt/format.h>

#include "compiler/build/disk.h"
#include "compiler/front/file_reader.h"

namespace weldc {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxJobBytes = 256u << 20;

// ftp://, ftps://, sftp://: one libcurl handle a folder, so that its connection is kept from
// one file to the next.
class CurlFolder : public ControllerFolder {
 public:
  CurlFolder(std::string url, const FolderOptions& options, std::string known_hosts)
      : url_(std::move(url)), options_(options), known_hosts_(std::move(known_hosts)) {
    curl_ = curl_easy_init();
    multi_ = curl_multi_init();
    sftp_ = url_.starts_with("sftp://");
    // ftps:// is FTP with AUTH TLS on its own port (RFC 4217, as controllers' and most servers'
    // FTPS is), which libcurl asks for as ftp:// with TLS required; its ftps:// is the older
    // implicit TLS of port 990.
    if (url_.starts_with("ftps://")) {
      url_ = "ftp://" + url_.substr(7);
      tls_ = true;
    }
    // The folder's path on the server, for SFTP's commands (which take paths, not names).
    const size_t host_end = url_.find('/', url_.find("://") + 3);
    path_ = host_end == std::string::npos ? "/" : url_.substr(host_end);
    if (sftp_) {
      if (const char* home = std::getenv("HOME")) {
        for (const char* key : {"id_ed25519", "id_ecdsa", "id_rsa"}) {
          const fs::path candidate = fs::path(home) / ".ssh" / key;
          std::error_code ec;
          if (fs::is_regular_file(candidate, ec)) {
            ssh_key_ = candidate.string();
            break;
          }
        }
      }
      if (const passwd* pw = getpwuid(geteuid())) user_ = pw->pw_name;
    }
  }
  ~CurlFolder() override {
    curl_easy_cleanup(curl_);
    curl_multi_cleanup(multi_);
  }

  std::optional<std::string> read(const std::string& name, std::string* error) override {
    std::string body;
    prepare(url_ + escaped(name));
    curl_easy_setopt(curl_, CURLOPT_WRITEFUNCTION, &CurlFolder::append);
    curl_easy_setopt(curl_, CURLOPT_WRITEDATA, &body);
    const CURLcode code = perform();
    if (code == CURLE_REMOTE_FILE_NOT_FOUND || (code == CURLE_FTP_COULDNT_RETR_FILE && response() == 550)) return std::nullopt;
    if (code != CURLE_OK) {
      *error = describe(code, "reading " + name);
      return std::nullopt;
    }
    return body;
  }

  bool write(const std::string& name, const std::string& bytes, std::string* error) override {
    const std::string part = name + kPartSuffix;
    Source source{bytes, 0};
    prepare(url_ + escaped(part));
    curl_easy_setopt(curl_, CURLOPT_UPLOAD, 1L);
    curl_easy_setopt(curl_, CURLOPT_READFUNCTION, &CurlFolder::take);
    curl_easy_setopt(curl_, CURLOPT_READDATA, &source);
    curl_easy_setopt(curl_, CURLOPT_INFILESIZE_LARGE, static_cast<curl_off_t>(bytes.size()));
    // The rename once the whole file is there: FTP's RNFR/RNTO; SFTP's rename does not replace a
    // file, so the old one is removed first (`*`: if there is one).
    curl_slist* after = nullptr;
    if (sftp_) {
      after = curl_slist_append(after, fmt::format("*rm \"{}{}\"", path_, name).c_str());
      after = curl_slist_append(after, fmt::format("rename \"{}{}\" \"{}{}\"", path_, part, path_, name).c_str());
    } else {
      after = curl_slist_append(after, ("RNFR " + part).c_str());
      after = curl_slist_append(after, ("RNTO " + name).c_str());
    }
    return perform_with(CURLOPT_POSTQUOTE, after, "writing " + name, error);
  }

  bool remove(const std::string& name, std::string* error) override {
    prepare(url_);
    curl_easy_setopt(curl_, CURLOPT_NOBODY, 1L);
    curl_slist* commands = curl_slist_append(nullptr, sftp_ ? fmt::format("rm \"{}{}\"", path_, name).c_str() : ("DELE " + name).c_str());
    return perform_with(CURLOPT_QUOTE, commands, "removing " + name, error);
  }

 private:
  struct Source {
    const std::string& bytes;
    size_t at;
  };
  // The transfer prepared, with `commands` sent as `option` says (before or after it), which
  // it frees.
  bool perform_with(CURLoption option, curl_slist* commands, const std::string& doing, std::string* error) {
    curl_easy_setopt(curl_, option, commands);
    const CURLcode code = perform();
    curl_easy_setopt(curl_, option, nullptr);
    curl_slist_free_all(commands);
    if (code == CURLE_OK) return true;
    *error = describe(code, doing);
    return false;
  }
  // The transfer prepared, done. Not curl_easy_perform: libcurl 7.88 (Debian 12's) at times
  // sets no timer once an FTP server's passive reply is read, and its easy loop then waits out
  // a whole second of poll before it connects the file's data connection (one transfer in
  // three, two servers at once on this machine). Polled here at most 10 ms at a time instead,
  // on the one multi handle of the folder, which keeps the connection from one file to the next.
  CURLcode perform() {
    curl_multi_add_handle(multi_, curl_);
    int running = 1;
    CURLMcode polled = CURLM_OK;
    while (polled == CURLM_OK) {
      polled = curl_multi_perform(multi_, &running);
      if (polled != CURLM_OK || running == 0) break;
      long wanted = -1;
      curl_multi_timeout(multi_, &wanted);
      const int wait_ms = wanted < 0 || wanted > 10 ? 10 : static_cast<int>(wanted);
      polled = curl_multi_poll(multi_, nullptr, 0, wait_ms, nullptr);
    }
    CURLcode code = polled == CURLM_OK ? CURLE_OK : CURLE_OUT_OF_MEMORY;
    int left = 0;
    while (const CURLMsg* message = curl_multi_info_read(multi_, &left)) {
      if (message->msg == CURLMSG_DONE && message->easy_handle == curl_) code = message->data.result;
    }
    curl_multi_remove_handle(multi_, curl_);
    return code;
  }
  static size_t append(char* data, size_t size, size_t count, void* body) {
    auto* out = static_cast<std::string*>(body);
    if (out->size() + size * count > kMaxJobBytes) return 0;  // no job is this large: stop reading
    out->append(data, size * count);
    return size * count;
  }
  static size_t take(char* buffer, size_t size, size_t count, void* source) {
    auto* s = static_cast<Source*>(source);
    const size_t n = std::min(size * count, s->bytes.size() - s->at);
    std::memcpy(buffer, s->bytes.data() + s->at, n);
    s->at += n;
    return n;
  }
  // The handle set for one transfer: the options every one has, the last one's undone.
  void prepare(const std::string& url) {
    curl_easy_reset(curl_);
    curl_easy_setopt(curl_, CURLOPT_URL, url.c_str());
    curl_easy_setopt(curl_, CURLOPT_ERRORBUFFER, error_buffer_);
    error_buffer_[0] = '\0';
    curl_easy_setopt(curl_, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(curl_, CURLOPT_CONNECTTIMEOUT, options_.timeout_s);
    curl_easy_setopt(curl_, CURLOPT_LOW_SPEED_LIMIT, 1L);
    curl_easy_setopt(curl_, CURLOPT_LOW_SPEED_TIME, options_.timeout_s);
    curl_easy_setopt(curl_, CURLOPT_FTP_RESPONSE_TIMEOUT, options_.timeout_s);
    // TLS on the commands and the files both, or no transfer; the certificate checked (the
    // system's certificates, or --cacert's) and its name the controller's host.
    if (tls_) {
      curl_easy_setopt(curl_, CURLOPT_USE_SSL, static_cast<long>(CURLUSESSL_ALL));
      if (options_.cacert) curl_easy_setopt(curl_, CURLOPT_CAINFO, options_.cacert->c_str());
    }
    if (options_.netrc) {
      curl_easy_setopt(curl_, CURLOPT_NETRC, static_cast<long>(CURL_NETRC_OPTIONAL));
      curl_easy_setopt(curl_, CURLOPT_NETRC_FILE, options_.netrc->c_str());
    }
    // SSH: the controller's host key checked against the user's known hosts (libcurl refuses
    // one it does not find there); the user's own key (~/.ssh/id_rsa) logs in where no
    // password is given.
    if (sftp_) {
      curl_easy_setopt(curl_, CURLOPT_SSH_KNOWNHOSTS, known_hosts_.c_str());
      if (!ssh_key_.empty()) {
        curl_easy_setopt(curl_, CURLOPT_SSH_PRIVATE_KEYFILE, ssh_key_.c_str());
        const std::string pub = ssh_key_ + ".pub";
        std::error_code ec;
        if (fs::is_regular_file(pub, ec)) curl_easy_setopt(curl_, CURLOPT_SSH_PUBLIC_KEYFILE, pub.c_str());
      }
      // Without a credentials file the login is the user's own, as ssh's.
      if (!options_.netrc && !user_.empty()) curl_easy_setopt(curl_, CURLOPT_USERNAME, user_.c_str());
    }
  }
  long response() {
    long code = 0;
    curl_easy_getinfo(curl_, CURLINFO_RESPONSE_CODE, &code);
    return code;
  }
  std::string describe(CURLcode code, const std::string& doing) {
    const std::string detail = error_buffer_[0] != '\0' ? error_buffer_ : curl_easy_strerror(code);
    return fmt::format("{}: {}", doing, detail);
  }
  std::string escaped(const std::string& name) {
    char* e = curl_easy_escape(curl_, name.c_str(), static_cast<int>(name.size()));
    std::string out = e ? e : name;
    curl_free(e);
    return out;
  }

  std::string url_;
  FolderOptions options_;
  std::string known_hosts_;
  std::string ssh_key_;  // the user's first of ~/.ssh/id_ed25519, id_ecdsa, id_rsa
  std::string user_;
  CURL* curl_ = nullptr;
  CURLM* multi_ = nullptr;
  bool sftp_ = false;
  bool tls_ = false;
  std::string path_;
  char error_buffer_[CURL_ERROR_SIZE] = {};
};

// file:///PATH: a folder of this machine, written as every weldc output file is (atomically).
class LocalFolder : public ControllerFolder {
 public:
  explicit LocalFolder(fs::path folder) : folder_(std::move(folder)) {}

  std::optional<std::string> read(const std::string& name, std::string* error) override {
    const FileReader::Result r = read_regular_file(folder_ / name, kMaxJobBytes, false);
    if (r.status == FileReader::Status::kMissing) return std::nullopt;
    if (r.status != FileReader::Status::kRead) {
      *error = fmt::format("reading {}: not a regular file of at most 256 MB", (folder_ / name).string());
      return std::nullopt;
    }
    return r.text;
  }
  bool write(const std::string& name, const std::string& bytes, std::string* error) override {
    std::error_code ec;
    if (!fs::is_directory(folder_, ec)) {
      *error = fmt::format("writing {}: the folder {} is not there", name, folder_.string());
      return false;
    }
    return write_file_atomically(disk_, folder_ / name, bytes, error);
  }
  bool remove(const std::string& name, std::string* error) override {
    std::error_code ec;
    if (!fs::remove(folder_ / name, ec) && ec) {
      *error = fmt::format("removing {}: {}", name, ec.message());
      return false;
    }
    return true;
  }

 private:
  fs::path folder_;
  RealDisk disk_;
};

}  // namespace

std::unique_ptr<ControllerFolder> open_controller_folder(const std::string& url, const FolderOptions& options,
                                                         std::string* error) {
  static const bool initialized = curl_global_init(CURL_GLOBAL_DEFAULT) == CURLE_OK;
  if (!initialized) {
    *error = "libcurl could not be initialized";
    return nullptr;
  }
  std::string folder = url;
  if (!folder.ends_with('/')) folder += '/';
  if (folder.starts_with("file://")) return std::make_unique<LocalFolder>(fs::path(folder.substr(7)));
  if (folder.starts_with("sftp://")) {
    const char* home = std::getenv("HOME");
    const fs::path known_hosts = home ? fs::path(home) / ".ssh/known_hosts" : fs::path();
    std::error_code ec;
    if (known_hosts.empty() || !fs::is_regular_file(known_hosts, ec)) {
      *error = "no ~/.ssh/known_hosts to check the controller's host key against: add it (ssh-keyscan HOST >> ~/.ssh/known_hosts), "
               "having checked the key";
      return nullptr;
    }
    return std::make_unique<CurlFolder>(folder, options, known_hosts.string());
  }
  if (folder.starts_with("ftp://") || folder.starts_with("ftps://")) return std::make_unique<CurlFolder>(folder, options, "");
  *error = fmt::format("'{}': weldc sends files by ftp://, ftps://, sftp:// or file:// only", url);
  return nullptr;
}

}  // namespace weldc
