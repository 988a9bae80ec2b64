#include "protocol/dds/security.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <ctime>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include <fastdds/dds/log/Log.hpp>
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

namespace jointd::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string mode_text(mode_t m) {
  char b[8];
  std::snprintf(b, sizeof b, "%04o", static_cast<unsigned>(m & 07777));
  return b;
}

// Present, a regular file, readable by this process.
void check_readable(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw SecurityError(path + ": " + std::strerror(errno) +
                        " (scripts/security-init.sh makes a security directory)");
  if (!S_ISREG(st.st_mode)) throw SecurityError(path + ": not a regular file");
  if (access(path.c_str(), R_OK) != 0)
    throw SecurityError(path + ": cannot be read by this user: " + std::strerror(errno));
}

void check_pem(const std::string& path, const std::string& what, const std::string& marker) {
  check_readable(path);
  if (read_all(path).find("-----BEGIN " + marker) == std::string::npos)
    throw SecurityError(path + ": not a PEM " + what + " (no '-----BEGIN " + marker + "' line)");
}

void check_signed(const std::string& path, const std::string& what) {
  check_readable(path);
  const std::string text = read_all(path);
  const bool smime = text.find("MIME-Version:") != std::string::npos &&
                     (text.find("multipart/signed") != std::string::npos ||
                      text.find("pkcs7-mime") != std::string::npos);
  if (!smime)
    throw SecurityError(path + ": the " + what +
                        " is not signed (an S/MIME document signed by the permissions CA is "
                        "expected: openssl smime -sign -text -in FILE.xml -signer "
                        "permissions_ca.cert.pem -inkey CA-KEY -out " +
                        path + ")");
}

// OpenSSL, the library Fast DDS's plugins use themselves: the checks they make, done first so
// that a refusal can say which file and why (the plugins do not say).
template <class T, void (*Free)(T*)>
struct Owned {
  T* p = nullptr;
  explicit Owned(T* q) : p(q) {}
  ~Owned() {
    if (p != nullptr) Free(p);
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  T* get() const { return p; }
};
using Bio = Owned<BIO, BIO_free_all>;
using Cert = Owned<X509, X509_free>;
using Store = Owned<X509_STORE, X509_STORE_free>;
using StoreCtx = Owned<X509_STORE_CTX, X509_STORE_CTX_free>;
using Pkcs7 = Owned<PKCS7, PKCS7_free>;
using Key = Owned<EVP_PKEY, EVP_PKEY_free>;

X509* read_cert(const std::string& path) {
  Bio b(BIO_new_file(path.c_str(), "r"));
  X509* c = b.get() ? PEM_read_bio_X509(b.get(), nullptr, nullptr, nullptr) : nullptr;
  if (c == nullptr) throw SecurityError(path + ": not a readable PEM certificate");
  return c;
}

// A store trusting only `ca_path`'s certificate.
X509_STORE* store_of(const std::string& ca_path) {
  Cert ca(read_cert(ca_path));
  X509_STORE* st = X509_STORE_new();
  X509_STORE_add_cert(st, ca.get());
  return st;
}

std::string rfc2253(X509_NAME* name) {
  Bio b(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(b.get(), name, 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(b.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string without_blanks(std::string s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](char c) { return c == ' '; }), s.end());
  return s;
}

// The certificate chains to the CA and is valid now; the key is its key. Returns its subject.
std::string verify_identity(const SecurityFiles& f) {
  Cert cert(read_cert(f.certificate));
  Store store(store_of(f.identity_ca));
  StoreCtx ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
  if (X509_verify_cert(ctx.get()) != 1) {
    const int e = X509_STORE_CTX_get_error(ctx.get());
    throw SecurityError(f.certificate + ": not accepted by the identity CA " + f.identity_ca +
                        ": " + X509_verify_cert_error_string(e));
  }
  Bio kb(BIO_new_file(f.private_key.c_str(), "r"));
  Key key(kb.get() ? PEM_read_bio_PrivateKey(kb.get(), nullptr, nullptr, nullptr) : nullptr);
  if (key.get() == nullptr)
    throw SecurityError(f.private_key + ": not a readable PEM private key (none with a passphrase)");
  if (X509_check_private_key(cert.get(), key.get()) != 1)
    throw SecurityError(f.private_key + ": not the key of the certificate " + f.certificate);
  return rfc2253(X509_get_subject_name(cert.get()));
}

// Signed by the permissions CA, unchanged since. Returns the signed text.
std::string verify_signed(const std::string& path, const std::string& ca_path,
                          const std::string& what) {
  const auto open = [&](int flags, Store* store, std::string* text) {
    Bio in(BIO_new_file(path.c_str(), "r"));
    BIO* content = nullptr;
    Pkcs7 p7(in.get() ? SMIME_read_PKCS7(in.get(), &content) : nullptr);
    Bio content_owner(content);
    if (p7.get() == nullptr)
      throw SecurityError(path + ": the " + what + " is not a readable S/MIME document");
    Bio out(BIO_new(BIO_s_mem()));
    const bool ok = PKCS7_verify(p7.get(), nullptr, store ? store->get() : nullptr, content,
                                 out.get(), flags) == 1;
    ERR_clear_error();
    if (ok && text != nullptr) {
      char* data = nullptr;
      const long n = BIO_get_mem_data(out.get(), &data);
      text->assign(data, static_cast<std::size_t>(n));
    }
    return ok;
  };
  if (!open(PKCS7_TEXT | PKCS7_NOVERIFY, nullptr, nullptr))
    throw SecurityError(path + ": the " + what +
                        " does not match its signature: it was changed after it was signed");
  Store store(store_of(ca_path));
  std::string text;
  if (!open(PKCS7_TEXT, &store, &text))
    throw SecurityError(path + ": the " + what + " is not signed by the permissions CA " +
                        ca_path);
  return text;
}

std::string between(const std::string& text, const std::string& tag) {
  const auto a = text.find("<" + tag + ">");
  const auto b = text.find("</" + tag + ">");
  if (a == std::string::npos || b == std::string::npos || b < a) return "";
  const auto from = a + tag.size() + 2;
  return text.substr(from, b - from);
}

// "2026-12-17T11:01:15" (UTC) -> seconds since the epoch; -1 if unreadable.
long long utc_seconds(const std::string& t) {
  std::tm tm{};
  if (strptime(t.c_str(), "%Y-%m-%dT%H:%M:%S", &tm) == nullptr) return -1;
  return static_cast<long long>(timegm(&tm));
}

std::string absolute(const std::string& dir) {
  char buf[PATH_MAX];
  if (realpath(dir.c_str(), buf) == nullptr)
    throw SecurityError("security directory " + dir + ": " + std::strerror(errno));
  return buf;
}

// Fast DDS's log, captured for the FastDdsErrorLog alive (if any).
struct Capture {
  std::mutex mutex;
  bool active = false;
  std::vector<std::string> lines;
};
Capture& capture() {
  static Capture c;
  return c;
}

// Fast DDS's errors: captured while a FastDdsErrorLog lives (the refusal then says them once, as
// one sentence), else on stderr (Fast DDS's own consumer writes them to stdout, in colour, into
// jointctl's JSON).
class CaptureConsumer : public fdds::LogConsumer {
 public:
  void Consume(const fdds::Log::Entry& e) override {
    if (e.kind != fdds::Log::Kind::Error) return;
    const std::string line =
        std::string(e.context.category ? e.context.category : "") + ": " + e.message;
    Capture& c = capture();
    std::lock_guard<std::mutex> l(c.mutex);
    if (c.active)
      c.lines.push_back(line);
    else
      std::fprintf(stderr, "Fast DDS: %s\n", line.c_str());
  }
};

}  // namespace

SecurityFiles load_security_dir(const std::string& dir) {
  if (dir.empty()) throw SecurityError("security directory: empty name");
  struct stat st {};
  if (stat(dir.c_str(), &st) != 0)
    throw SecurityError("security directory " + dir + ": " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode)) throw SecurityError("security directory " + dir + ": not a directory");
  SecurityFiles f;
  f.dir = absolute(dir);
  f.identity_ca = f.dir + "/identity_ca.cert.pem";
  f.certificate = f.dir + "/cert.pem";
  f.private_key = f.dir + "/key.pem";
  f.permissions_ca = f.dir + "/permissions_ca.cert.pem";
  f.governance = f.dir + "/governance.p7s";
  f.permissions = f.dir + "/permissions.p7s";
  check_pem(f.identity_ca, "CA certificate", "CERTIFICATE");
  check_pem(f.certificate, "certificate", "CERTIFICATE");
  check_readable(f.private_key);
  if (stat(f.private_key.c_str(), &st) == 0 && (st.st_mode & 077) != 0)
    throw SecurityError(f.private_key + ": the private key is readable or writable by others "
                        "than its owner (mode " + mode_text(st.st_mode) + "): chmod 600 " +
                        f.private_key);
  check_pem(f.private_key, "private key", "");
  check_pem(f.permissions_ca, "CA certificate", "CERTIFICATE");
  check_signed(f.governance, "governance");
  check_signed(f.permissions, "permissions document");
  const std::string certified = verify_identity(f);
  verify_signed(f.governance, f.permissions_ca, "governance");
  const std::string p = verify_signed(f.permissions, f.permissions_ca, "permissions document");
  f.subject = between(p, "subject_name");
  if (f.subject.empty())
    throw SecurityError(f.permissions + ": no <subject_name> in the permissions document");
  if (without_blanks(f.subject) != without_blanks(certified))
    throw SecurityError(f.permissions + ": grants " + f.subject + ", but the certificate " +
                        f.certificate + " is " + certified);
  const long long from = utc_seconds(between(p, "not_before"));
  const long long to = utc_seconds(between(p, "not_after"));
  const long long now = static_cast<long long>(std::time(nullptr));
  if (from < 0 || to < 0)
    throw SecurityError(f.permissions + ": no readable <validity> (not_before, not_after)");
  if (now < from || now > to)
    throw SecurityError(f.permissions + ": valid from " + between(p, "not_before") + " to " +
                        between(p, "not_after") + " (UTC), not now");
  return f;
}

void apply_security(fdds::DomainParticipantQos& qos, const SecurityFiles& f) {
  auto& props = qos.properties().properties();
  for (const auto& p : props)
    if (p.name().rfind("dds.sec.", 0) == 0)
      throw SecurityError("the DDS profile configures security itself (" + p.name() +
                          "): use either it or --security " + f.dir);
  const auto add = [&](const char* key, const std::string& value) {
    props.emplace_back(key, value);
  };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + f.identity_ca);
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + f.certificate);
  add("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + f.private_key);
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + f.permissions_ca);
  add("dds.sec.access.builtin.Access-Permissions.governance", "file://" + f.governance);
  add("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + f.permissions);
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

std::string describe_refusal(const SecurityFiles& f, const std::vector<std::string>& log) {
  std::string all;
  for (const std::string& l : log) all += (all.empty() ? "" : "; ") + l;
  if (all.empty()) all = "no reason given";
  return "DDS Security refused the identity in " + f.dir + ": " + all;
}

FastDdsErrorLog::FastDdsErrorLog() {
  static std::once_flag registered;
  std::call_once(registered, [] {
    fdds::Log::ClearConsumers();
    fdds::Log::RegisterConsumer(std::make_unique<CaptureConsumer>());
  });
  Capture& c = capture();
  std::lock_guard<std::mutex> l(c.mutex);
  c.active = true;
  c.lines.clear();
}

FastDdsErrorLog::~FastDdsErrorLog() {
  Capture& c = capture();
  std::lock_guard<std::mutex> l(c.mutex);
  c.active = false;
  c.lines.clear();
}

std::vector<std::string> FastDdsErrorLog::lines() const {
  fdds::Log::Flush();
  Capture& c = capture();
  std::lock_guard<std::mutex> l(c.mutex);
  return c.lines;
}

}  // namespace jointd::dds
