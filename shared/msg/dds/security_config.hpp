// `dds.security` as the YAML configs of pecman-central, pecman-onboard and
// pecman-world give it, turned into SecurityOptions (security.hpp).
//
//   dds:
//     security:
//       enclave: /etc/pecman/pki/enclaves/robot1   # sros2 layout (./tools/pecman pki)
//       # or / and any of (each overrides the enclave's file):
//       identity_ca: ...   identity_cert: ...   private_key: ...
//       permissions_ca: ... governance: ...     permissions: ...
//
// Values are file paths (absolute, or relative to `base_dir`, the config
// file's directory) or "file:" / "data:," URIs. SecurityFiles is a plain
// header-only struct so config readers can hold it without linking DDS;
// securityOptionsFromFiles (pecman::dds) resolves and checks it. Off by
// default: a config without `dds.security` holds std::nullopt.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "shared/core/result.hpp"
#include "shared/msg/dds/security.hpp"

namespace pecman::dds {

struct SecurityFiles {
  std::string enclave;         ///< directory with the six sros2 file names ("" = none)
  std::string identity_ca;     ///< each "" = the enclave's file
  std::string identity_cert;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
  std::string base_dir;        ///< relative paths are resolved against this ("" = cwd)
};

/// The keys of `dds.security`, in SecurityFiles order (for strict readers).
inline constexpr std::array<const char*, 7> kSecurityConfigKeys = {
    "enclave", "identity_ca", "identity_cert", "private_key", "permissions_ca", "governance", "permissions"};

/// Field `i` of `f` in kSecurityConfigKeys order (i < 7).
inline std::string& securityField(SecurityFiles& f, std::size_t i) {
  std::string* fields[] = {&f.enclave,        &f.identity_ca, &f.identity_cert, &f.private_key,
                           &f.permissions_ca, &f.governance,  &f.permissions};
  return *fields[i];
}

/// Resolves paths, fills missing files from `enclave` and checks that every
/// plain file exists and is readable. Errors name the key, e.g.
/// "dds.security.private_key: /pki/robot1/key.pem: cannot be read", or
/// "dds.security: permissions missing (give enclave or all six files)".
Result<SecurityOptions> securityOptionsFromFiles(const SecurityFiles& files);

/// nullopt in, nullopt out (security off); else securityOptionsFromFiles.
/// Use: `po.security = *sec` after checking the Result.
Result<std::optional<SecurityOptions>> securityOptionsFrom(const std::optional<SecurityFiles>& files);

}  // namespace pecman::dds
