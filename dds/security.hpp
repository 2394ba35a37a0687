// DDS-Security of a participant (opt-in, `--secure DIR`): the participant
// properties that turn on Fast DDS's built-in plugins PKI-DH (authentication
// by an identity certificate), Access-Permissions (signed governance and
// permissions documents) and AES-GCM-GMAC (encryption), with the files of a
// directory made by scripts/make-security.sh:
//   DIR/identity_ca.pem  DIR/permissions_ca.pem  DIR/governance.p7s
//   DIR/<identity>/cert.pem  key.pem  permissions.p7s
// Bad input (an identity that is not a plain name, a missing file) throws
// ProfileError naming it, before any participant exists (exit code 2).
#pragma once

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "dds/node_options.hpp"

namespace uavsim::dds {

struct SecurityFiles {
  std::string identity;     // e.g. "world", "agent-3"
  std::string identity_ca;  // absolute paths
  std::string identity_certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
};

// The files of `identity` in `dir`; every one must exist.
SecurityFiles ResolveSecurityFiles(const std::string& dir, const std::string& identity);

// The identity a process uses when none is given: its role, the participant
// name up to the first '-' ("agent-p123" -> "agent", "world" -> "world").
std::string DefaultIdentity(const std::string& participant_name);

// When options.secure_dir is set, adds the security properties to `qos` and
// returns the files used; otherwise leaves `qos` alone and returns an empty
// identity.
SecurityFiles ApplySecurity(const NodeOptions& options, const std::string& participant_name,
                            eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace uavsim::dds
