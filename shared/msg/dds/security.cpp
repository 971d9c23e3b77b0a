#include "shared/msg/dds/security.hpp"

namespace pecman::dds {

SecurityOptions SecurityOptions::fromKeystoreEnclave(const std::string& dir) {
  std::string base = dir;
  if (!base.empty() && base.back() == '/') base.pop_back();
  const std::string p = "file:" + base + "/";
  SecurityOptions s;
  s.identity_ca = p + "identity_ca.cert.pem";
  s.identity_certificate = p + "cert.pem";
  s.private_key = p + "key.pem";
  s.permissions_ca = p + "permissions_ca.cert.pem";
  s.governance = p + "governance.p7s";
  s.permissions = p + "permissions.p7s";
  return s;
}

namespace {
bool isUri(const std::string& v) { return v.rfind("file:", 0) == 0 || v.rfind("data:,", 0) == 0; }
}  // namespace

Result<std::vector<Property>> securityProperties(const SecurityOptions& o) {
  const std::pair<const char*, const std::string*> docs[6] = {
      {"identity_ca", &o.identity_ca},       {"identity_certificate", &o.identity_certificate},
      {"private_key", &o.private_key},       {"permissions_ca", &o.permissions_ca},
      {"governance", &o.governance},         {"permissions", &o.permissions}};
  for (const auto& [name, value] : docs) {
    if (value->empty()) return core::makeError(std::string("security: ") + name + " is empty");
    if (!isUri(*value)) {
      return core::makeError(std::string("security: ") + name + " '" + *value +
                             "' is not a file: or data:, URI");
    }
  }
  if (!o.crl.empty() && !isUri(o.crl)) return core::makeError("security: crl '" + o.crl + "' is not a URI");
  const std::pair<const char*, const std::string*> libs[3] = {
      {"auth", &o.auth_library}, {"access", &o.access_library}, {"crypto", &o.crypto_library}};
  for (const auto& [name, value] : libs) {
    if (value->empty()) return core::makeError(std::string("security: ") + name + " library name is empty");
  }
  std::vector<Property> p = {
      {"dds.sec.auth.identity_ca", o.identity_ca},
      {"dds.sec.auth.identity_certificate", o.identity_certificate},
      {"dds.sec.auth.private_key", o.private_key},
      {"dds.sec.access.permissions_ca", o.permissions_ca},
      {"dds.sec.access.governance", o.governance},
      {"dds.sec.access.permissions", o.permissions},
      {"dds.sec.auth.library.path", o.auth_library},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.access.library.path", o.access_library},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.crypto.library.path", o.crypto_library},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
  };
  if (!o.crl.empty()) p.emplace_back("org.eclipse.cyclonedds.sec.auth.crl", o.crl);
  if (!o.private_key_password.empty()) p.emplace_back("dds.sec.auth.password", o.private_key_password);
  return p;
}

}  // namespace pecman::dds
