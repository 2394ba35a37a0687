#include "dds/security.hpp"

#include <filesystem>

#include "dds/dds_error.hpp"

namespace uavsim::dds {

namespace fs = std::filesystem;

namespace {

// An identity names a sub-directory: no separators or dot-dot tricks.
bool IsPlainName(const std::string& s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (char c : s) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
    if (!ok) return false;
  }
  return true;
}

std::string Existing(const fs::path& p, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    throw ProfileError("DDS-Security: " + what + " not found: " + p.string() +
                       " (make the directory with scripts/make-security.sh)");
  }
  return fs::absolute(p).lexically_normal().string();
}

}  // namespace

SecurityFiles ResolveSecurityFiles(const std::string& dir, const std::string& identity) {
  if (!IsPlainName(identity)) {
    throw ProfileError("DDS-Security: identity must be a plain name such as 'agent-3' (got '" + identity + "')");
  }
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ProfileError("DDS-Security: directory not found: " + dir);
  const fs::path root(dir);
  if (!fs::is_directory(root / identity, ec)) {
    throw ProfileError("DDS-Security: no identity '" + identity + "' in " + dir + " (no sub-directory " +
                       (root / identity).string() + ")");
  }
  SecurityFiles f;
  f.identity = identity;
  f.identity_ca = Existing(root / "identity_ca.pem", "identity CA certificate");
  f.permissions_ca = Existing(root / "permissions_ca.pem", "permissions CA certificate");
  f.governance = Existing(root / "governance.p7s", "signed governance document");
  f.identity_certificate = Existing(root / identity / "cert.pem", "identity certificate of '" + identity + "'");
  f.private_key = Existing(root / identity / "key.pem", "private key of '" + identity + "'");
  f.permissions = Existing(root / identity / "permissions.p7s", "signed permissions of '" + identity + "'");
  return f;
}

std::string DefaultIdentity(const std::string& participant_name) {
  return participant_name.substr(0, participant_name.find('-'));
}

SecurityFiles ApplySecurity(const NodeOptions& options, const std::string& participant_name,
                            eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (options.secure_dir.empty()) return {};
  const std::string identity = options.identity.empty() ? DefaultIdentity(participant_name) : options.identity;
  SecurityFiles f = ResolveSecurityFiles(options.secure_dir, identity);
  auto& props = qos.properties().properties();
  const auto set = [&props](const std::string& name, const std::string& value) { props.emplace_back(name, value); };
  // Property names of the DDS-Security specification, as Fast DDS 2.9 reads them.
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + f.identity_ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + f.identity_certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + f.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + f.permissions_ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", "file://" + f.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + f.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return f;
}

}  // namespace uavsim::dds
