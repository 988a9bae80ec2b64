// DDS Security for jointd and its clients (docs/dds.md, "Secured"): the builtin PKI-DH
// authentication, Access-Permissions access control and AES-GCM-GMAC cryptography of Fast DDS,
// fed from one directory per identity (what scripts/security-init.sh makes, SROS2's layout):
//   identity_ca.cert.pem  cert.pem  key.pem  permissions_ca.cert.pem  governance.p7s  permissions.p7s
// Every file is checked before Fast DDS sees it, so a refusal names the file and what is wrong;
// what only the plugins can check (signatures, chains, validity) is named from their refusal.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace jointd::dds {

// A refused security directory or file: the sentence names the file and what is wrong.
struct SecurityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SecurityFiles {
  std::string dir;  // absolute
  std::string identity_ca, certificate, private_key, permissions_ca, governance, permissions;
  std::string subject;  // the permissions' subject_name, e.g. "CN=operator"
};

// Reads DIR: every file present and readable, the key readable by its owner only (0600 or
// stricter), the certificates and key PEM, governance and permissions S/MIME-signed (not plain
// XML). Throws SecurityError.
SecurityFiles load_security_dir(const std::string& dir);

// Adds the three plugins and the files to the participant's properties. Throws SecurityError
// if the QoS has dds.sec.* properties already (a profile file that configures security itself).
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files);

// What Fast DDS said while it refused a secured participant (its error log, captured), as one
// sentence naming the file it is about where that can be told.
std::string describe_refusal(const SecurityFiles& files, const std::vector<std::string>& log);

// Collects Fast DDS's error log lines while it lives (one at a time per process).
class FastDdsErrorLog {
 public:
  FastDdsErrorLog();
  ~FastDdsErrorLog();
  FastDdsErrorLog(const FastDdsErrorLog&) = delete;
  FastDdsErrorLog& operator=(const FastDdsErrorLog&) = delete;
  std::vector<std::string> lines() const;  // flushes Fast DDS's log first
};

}  // namespace jointd::dds
