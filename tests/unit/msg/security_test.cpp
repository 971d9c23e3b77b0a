#include "shared/msg/dds/security.hpp"

#include <gtest/gtest.h>

#include <map>

namespace pecman::dds {
namespace {

TEST(Security, KeystoreEnclaveGivesAllFifteenRequiredProperties) {
  const SecurityOptions o = SecurityOptions::fromKeystoreEnclave("/ks/enclaves/robot1/");
  auto props = securityProperties(o);
  ASSERT_TRUE(props.ok()) << props.error().message;
  EXPECT_EQ(props->size(), 15u);
  std::map<std::string, std::string> m(props->begin(), props->end());
  EXPECT_EQ(m.size(), 15u);
  EXPECT_EQ(m["dds.sec.auth.identity_ca"], "file:/ks/enclaves/robot1/identity_ca.cert.pem");
  EXPECT_EQ(m["dds.sec.auth.identity_certificate"], "file:/ks/enclaves/robot1/cert.pem");
  EXPECT_EQ(m["dds.sec.auth.private_key"], "file:/ks/enclaves/robot1/key.pem");
  EXPECT_EQ(m["dds.sec.access.permissions_ca"], "file:/ks/enclaves/robot1/permissions_ca.cert.pem");
  EXPECT_EQ(m["dds.sec.access.governance"], "file:/ks/enclaves/robot1/governance.p7s");
  EXPECT_EQ(m["dds.sec.access.permissions"], "file:/ks/enclaves/robot1/permissions.p7s");
  EXPECT_EQ(m["dds.sec.auth.library.path"], "dds_security_auth");
  EXPECT_EQ(m["dds.sec.auth.library.init"], "init_authentication");
  EXPECT_EQ(m["dds.sec.access.library.finalize"], "finalize_access_control");
  EXPECT_EQ(m["dds.sec.crypto.library.init"], "init_crypto");
}

TEST(Security, OptionalCrlAndPassword) {
  SecurityOptions o = SecurityOptions::fromKeystoreEnclave("/ks");
  o.crl = "file:/ks/crl.pem";
  o.private_key_password = "secret";
  auto props = securityProperties(o);
  ASSERT_TRUE(props.ok());
  std::map<std::string, std::string> m(props->begin(), props->end());
  EXPECT_EQ(m["org.eclipse.cyclonedds.sec.auth.crl"], "file:/ks/crl.pem");
  EXPECT_EQ(m["dds.sec.auth.password"], "secret");
  EXPECT_EQ(props->size(), 17u);
}

TEST(Security, RejectsMissingOrNonUriDocuments) {
  SecurityOptions o = SecurityOptions::fromKeystoreEnclave("/ks");
  o.governance.clear();
  auto r = securityProperties(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "security: governance is empty");
  o = SecurityOptions::fromKeystoreEnclave("/ks");
  o.private_key = "/ks/key.pem";
  r = securityProperties(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "security: private_key '/ks/key.pem' is not a file: or data:, URI");
  o = SecurityOptions::fromKeystoreEnclave("/ks");
  o.identity_ca = "data:,-----BEGIN CERTIFICATE-----";
  EXPECT_TRUE(securityProperties(o).ok());
}

}  // namespace
}  // namespace pecman::dds
