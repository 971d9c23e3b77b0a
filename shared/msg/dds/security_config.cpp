#include "shared/msg/dds/security_config.hpp"

#include <unistd.h>

namespace pecman::dds {
namespace {

bool isUri(const std::string& v) { return v.rfind("file:", 0) == 0 || v.rfind("data:,", 0) == 0; }

std::string joinPath(const std::string& dir, const std::string& p) {
  if (p.empty() || p.front() == '/' || dir.empty()) return p;
  return dir.back() == '/' ? dir + p : dir + "/" + p;
}

// A path or URI as a URI; plain paths (and file: URIs) must be readable.
Result<std::string> toUri(const std::string& key, const std::string& value, const std::string& base_dir) {
  const std::string where = "dds.security." + key;
  if (value.rfind("data:,", 0) == 0) return value;
  std::string path = value;
  if (value.rfind("file://", 0) == 0) {
    path = value.substr(7);
  } else if (value.rfind("file:", 0) == 0) {
    path = value.substr(5);
  }
  if (isUri(value) && (path.empty() || path.front() != '/')) {
    return core::makeError(where + ": '" + value + "': a file: URI needs an absolute path");
  }
  path = joinPath(base_dir, path);
  if (path.empty() || path.front() != '/') {
    char cwd[4096];
    if (::getcwd(cwd, sizeof cwd) == nullptr) return core::makeError(where + ": cannot resolve '" + value + "'");
    path = joinPath(cwd, path);
  }
  if (::access(path.c_str(), R_OK) != 0) return core::makeError(where + ": " + path + ": cannot be read");
  return "file:" + path;
}

}  // namespace

Result<SecurityOptions> securityOptionsFromFiles(const SecurityFiles& files) {
  // sros2 file names, in kSecurityConfigKeys order after "enclave".
  static constexpr const char* kEnclaveNames[6] = {"identity_ca.cert.pem",    "cert.pem",       "key.pem",
                                                   "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"};
  SecurityFiles f = files;
  std::string enclave = f.enclave.empty() ? "" : joinPath(f.base_dir, f.enclave);
  std::string uris[6];
  for (std::size_t i = 1; i < kSecurityConfigKeys.size(); ++i) {
    std::string value = securityField(f, i);
    if (value.empty()) {
      if (enclave.empty()) {
        return core::makeError(std::string("dds.security: ") + kSecurityConfigKeys[i] +
                               " missing (give enclave: DIR or all six files)");
      }
      value = joinPath(enclave, kEnclaveNames[i - 1]);
    }
    auto uri = toUri(kSecurityConfigKeys[i], value, f.base_dir);
    if (!uri) return uri.error();
    uris[i - 1] = std::move(*uri);
  }
  SecurityOptions o;
  o.identity_ca = uris[0];
  o.identity_certificate = uris[1];
  o.private_key = uris[2];
  o.permissions_ca = uris[3];
  o.governance = uris[4];
  o.permissions = uris[5];
  if (auto p = securityProperties(o); !p) return p.error();  // same checks Participant::create runs
  return o;
}

Result<std::optional<SecurityOptions>> securityOptionsFrom(const std::optional<SecurityFiles>& files) {
  if (!files) return std::optional<SecurityOptions>();
  auto o = securityOptionsFromFiles(*files);
  if (!o) return o.error();
  return std::optional<SecurityOptions>(std::move(*o));
}

}  // namespace pecman::dds
