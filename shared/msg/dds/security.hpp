// Optional DDS Security (Cyclone's built-in plugins) for a Participant.
//
// Fill SecurityOptions (or fromKeystoreEnclave for an sros2-style keystore)
// and set ParticipantOptions::security. The participant then carries the 15
// `dds.sec.*` properties rmw_cyclonedds also sets; with any of them present
// Cyclone ignores the XML <Security> section (ROS2-DDS §5). Plugin rules: RSA
// 2048 or P-256 keys, governance/permissions S/MIME-signed with -text,
// permissions topics in DDS form ("rt/robot1/*", "ros_discovery_info").
// What is tested here: the properties and that a participant with bad files
// fails to be created. Secure exchange tests belong to the PKI work.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "shared/core/result.hpp"

namespace pecman::dds {

using core::Result;

struct SecurityOptions {
  // URIs: "file:/abs/path.pem" (or file:///abs) or "data:,<PEM text>".
  std::string identity_ca;           ///< CA that signed the identity certificates
  std::string identity_certificate;  ///< this participant's certificate
  std::string private_key;           ///< its private key
  std::string permissions_ca;        ///< CA that signed governance and permissions
  std::string governance;            ///< signed governance document (.p7s)
  std::string permissions;           ///< signed permissions document (.p7s)
  std::string crl;                   ///< optional certificate revocation list ("" = none)
  std::string private_key_password;  ///< optional ("" = none)
  // Plugin libraries; Debian's libddsc finds these names without LD_LIBRARY_PATH.
  std::string auth_library = "dds_security_auth";
  std::string access_library = "dds_security_ac";
  std::string crypto_library = "dds_security_crypto";

  /// sros2 enclave directory layout: identity_ca.cert.pem, cert.pem, key.pem,
  /// permissions_ca.cert.pem, governance.p7s, permissions.p7s (crl.pem is not
  /// added; set `crl` yourself). `dir` must be absolute.
  static SecurityOptions fromKeystoreEnclave(const std::string& dir);
};

using Property = std::pair<std::string, std::string>;

/// The dds.sec.* properties (15 required + optional CRL/password). Error if a
/// document is empty or not a "file:" / "data:," URI, naming the field.
Result<std::vector<Property>> securityProperties(const SecurityOptions& options);

}  // namespace pecman::dds
