// DDS Security end to end (docs/RELIABILITY.md "DDS Security"): certificates
// from `./tools/pecman pki` (into the build tree, once per build, under a
// lock), publishers in separate processes (pecman-security-peer), the
// robot-side reader in this process. Each "blocked" case runs a legitimate
// publisher next to the attacker and requires the legitimate samples to
// arrive while not one of the attacker's does (samples carry a tag).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "shared/msg/dds/endpoint.hpp"
#include "shared/msg/dds/qos.hpp"
#include "shared/msg/dds/security_config.hpp"
#include "shared/msg/dds/testing/test_domain.hpp"
#include "shared/msg/types.hpp"
#include "tests/integration/support/process.hpp"

namespace pecman {
namespace {

using pecman::test_support::waitExit;
using pecman::test_support::slurp;
using pecman::test_support::spawnLogged;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kLegitTag = 1.0;
constexpr double kRogueTag = 66.0;

// ./tools/pecman pki into dir, under a lock (ctest runs cases in parallel);
// skipped when an earlier case already ran it with this version of the tool,
// unless `always`.
void makePki(const fs::path& dir, bool always = false) {
  const std::string tool = std::string(PECMAN_SOURCE_DIR) + "/tools/pecman";
  const std::string stamp = dir.string() + ".stamp";
  const std::string run = "'" + tool + "' pki --out '" + dir.string() +
                          "' --robots robot1,robot2 --domains 20-101 --tester probe > '" + dir.string() +
                          ".log' 2>&1 && touch '" + stamp + "'";
  const std::string skip = always ? "false" : "[ '" + stamp + "' -nt '" + PECMAN_SOURCE_DIR + "/tools/lib/cmd-pki.sh' ]";
  const std::string cmd = "flock '" + dir.string() + ".lock' sh -c \"" + skip + " || { " + run + "; }\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << slurp(dir.string() + ".log");
}

fs::path pkiDir() { return fs::path(PECMAN_FAULTS_BINARY_DIR) / "pki"; }
fs::path roguePkiDir() { return fs::path(PECMAN_FAULTS_BINARY_DIR) / "pki-rogue"; }
std::string enclave(const std::string& name) { return (pkiDir() / "enclaves" / name).string(); }

double tagOf(const msg::idl::Path& m) { return m.poses._length > 0 ? m.poses._buffer[0].pose.position.x : -1.0; }
double tagOf(const msg::idl::CoordCommand& m) { return m.target.x; }
double tagOf(const msg::idl::Twist& m) { return m.linear.x; }

struct Tally {
  int legit = 0;
  int rogue = 0;
  int other = 0;
};

class DdsSecurity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    makePki(pkiDir());
    makePki(roguePkiDir());  // same names, its own CAs: a look-alike fleet
  }
  void SetUp() override {
    auto id = dds::testing::testDomainId();
    ASSERT_TRUE(id.ok()) << id.error().message;
    domain_ = *id;
    ::setenv("CYCLONEDDS_URI", dds::testing::loopbackConfigUri().c_str(), 0);  // children too
    dir_ = fs::path(PECMAN_FAULTS_BINARY_DIR) / ("security-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    for (auto& p : peers_) {
      if (p.pid > 0) waitExit(p.pid, 0.0);
      if (HasFailure()) std::printf("--- %s\n%s", p.log.c_str(), slurp(p.log).c_str());
    }
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // A participant in this process: `enclave_dir` "" = unsecured.
  dds::Participant participant(const std::string& enclave_dir) {
    dds::ParticipantOptions po;
    po.domain_id = domain_;
    if (!enclave_dir.empty()) {
      dds::SecurityFiles f;
      f.enclave = enclave_dir;
      auto sec = dds::securityOptionsFromFiles(f);
      EXPECT_TRUE(sec.ok()) << sec.error().message;
      if (sec) po.security = *sec;
    }
    auto pp = dds::Participant::create(po);
    EXPECT_TRUE(pp.ok()) << pp.error().message;
    return std::move(*pp);
  }

  struct Peer {
    pid_t pid = -1;
    std::string log;
    int rc = -2;
  };
  // Starts pecman-security-peer; enclave "" = unsecured.
  std::size_t startPeer(const std::string& type, const std::string& topic, double tag, const std::string& enclave_dir,
                        double duration = 6.0, bool listen = false) {
    Peer p;
    p.log = (dir_ / ("peer-" + std::to_string(peers_.size()) + ".log")).string();
    std::vector<std::string> args = {PECMAN_SECURITY_PEER_BIN, "--domain", std::to_string(domain_), "--type", type,
                                     "--topic", topic, "--tag", std::to_string(tag), "--duration",
                                     std::to_string(duration)};
    if (!enclave_dir.empty()) args.insert(args.end(), {"--enclave", enclave_dir});
    if (listen) args.push_back("--listen");
    p.pid = spawnLogged(args, p.log);
    EXPECT_GT(p.pid, 0);
    peers_.push_back(p);
    return peers_.size() - 1;
  }
  int peerExit(std::size_t i) {
    Peer& p = peers_[i];
    if (p.pid > 0) {
      p.rc = waitExit(p.pid, 30.0);
      p.pid = -1;
    }
    return p.rc;
  }

  // Takes from `reader` until every peer has exited (at most `limit` s).
  template <class T>
  Tally collect(const dds::Reader<T>& reader, double limit = 20.0) {
    Tally t;
    const auto t0 = Clock::now();
    double first = -1.0;  // [s] first legitimate sample after the publishers started
    const auto running = [&] {
      for (auto& p : peers_) {
        int st = 0;
        if (p.pid > 0 && ::waitpid(p.pid, &st, WNOHANG) == p.pid) {
          p.rc = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
          p.pid = -1;
        }
        if (p.pid > 0) return true;
      }
      return false;
    };
    while (running() && Clock::now() - t0 < std::chrono::duration<double>(limit)) {
      (void)reader.waitForData(std::chrono::milliseconds(100));
      auto n = reader.take([&](const T& m, const dds::SampleInfo&) {
        const double tag = tagOf(m);
        (tag == kLegitTag ? t.legit : tag == kRogueTag ? t.rogue : t.other)++;
        if (tag == kLegitTag && first < 0.0) first = std::chrono::duration<double>(Clock::now() - t0).count();
      });
      EXPECT_TRUE(n.ok());
    }
    std::printf("received: %d legitimate (first %.2f s after the publishers started), %d from the attacker, %d other\n",
                t.legit, first, t.rogue, t.other);
    return t;
  }

  // The robot-side reader next to a legitimate and an attacking publisher.
  template <class T>
  void expectBlocked(const std::string& type, const std::string& topic, const std::string& reader_enclave,
                     const std::string& legit_enclave, const std::string& attacker_enclave, int attacker_rc) {
    dds::Participant pp = participant(reader_enclave);
    auto rd = dds::Reader<T>::create(pp, topic, dds::qos::defaults());
    ASSERT_TRUE(rd.ok()) << rd.error().message;
    const std::size_t legit = startPeer(type, topic, kLegitTag, legit_enclave);
    const std::size_t rogue = startPeer(type, topic, kRogueTag, attacker_enclave);
    const Tally t = collect(*rd);
    EXPECT_EQ(peerExit(legit), 0);
    EXPECT_EQ(peerExit(rogue), attacker_rc);
    EXPECT_GE(t.legit, 5) << "the legitimate publisher's samples must arrive (control)";
    EXPECT_EQ(t.rogue, 0) << "a sample from the attacker reached " << topic;
    EXPECT_EQ(t.other, 0);
  }

  std::uint32_t domain_ = 0;
  fs::path dir_;
  std::vector<Peer> peers_;
};

TEST_F(DdsSecurity, PkiCreatesEveryParticipantsEnclave) {
  for (const char* n : {"central", "world", "robot1", "robot2", "probe"}) {
    for (const char* f : {"identity_ca.cert.pem", "cert.pem", "key.pem", "permissions_ca.cert.pem", "governance.p7s",
                          "permissions.p7s"}) {
      EXPECT_TRUE(fs::exists(pkiDir() / "enclaves" / n / f)) << n << "/" << f;
    }
  }
  const std::string perms = slurp(pkiDir() / "enclaves/central/permissions.xml");
  EXPECT_NE(perms.find("<topic>rt/robot1/plan</topic>"), std::string::npos);
  EXPECT_EQ(slurp(pkiDir() / "enclaves/world/permissions.xml").find("rt/robot1/plan"), std::string::npos);
  const std::string gov = slurp(pkiDir() / "governance.xml");
  EXPECT_NE(gov.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(gov.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  // A second run changes nothing.
  const auto mtime = fs::last_write_time(pkiDir() / "enclaves/robot1/cert.pem");
  makePki(pkiDir(), true);
  EXPECT_EQ(fs::last_write_time(pkiDir() / "enclaves/robot1/cert.pem"), mtime);
  EXPECT_NE(slurp(pkiDir().string() + ".log").find("kept    enclaves/robot1 identity"), std::string::npos);
}

TEST_F(DdsSecurity, SecuredPlansArriveAtTheSecuredRobot) {
  dds::Participant pp = participant(enclave("robot1"));
  auto rd = dds::Reader<msg::idl::Path>::create(pp, "/robot1/plan", dds::qos::plan());
  ASSERT_TRUE(rd.ok()) << rd.error().message;
  const std::size_t p = startPeer("path", "/robot1/plan", kLegitTag, enclave("central"), 4.0);
  const Tally t = collect(*rd);
  EXPECT_EQ(peerExit(p), 0);
  EXPECT_GE(t.legit, 5);
}

TEST_F(DdsSecurity, UnsecuredBaselinePlansArrive) {
  // Security is opt-in: without dds.security both sides talk as before
  // (and this case gives the unsecured time to the first sample).
  dds::Participant pp = participant("");
  auto rd = dds::Reader<msg::idl::Path>::create(pp, "/robot1/plan", dds::qos::plan());
  ASSERT_TRUE(rd.ok()) << rd.error().message;
  const std::size_t p = startPeer("path", "/robot1/plan", kLegitTag, "", 4.0);
  const Tally t = collect(*rd);
  EXPECT_EQ(peerExit(p), 0);
  EXPECT_GE(t.legit, 5);
}

TEST_F(DdsSecurity, PlanFromUnauthenticatedParticipantIsNotDelivered) {
  expectBlocked<msg::idl::Path>("path", "/robot1/plan", enclave("robot1"), enclave("central"), "", 0);
}

TEST_F(DdsSecurity, PlanFromIdentityOfAnotherCaIsNotDelivered) {
  // CN=central,O=PECMAN, but signed by a different identity CA.
  expectBlocked<msg::idl::Path>("path", "/robot1/plan", enclave("robot1"), enclave("central"),
                                (roguePkiDir() / "enclaves/central").string(), 0);
}

TEST_F(DdsSecurity, PlanFromAuthenticatedParticipantWithoutGrantIsRefused) {
  // world is a valid fleet member, but only central may publish plans.
  expectBlocked<msg::idl::Path>("path", "/robot1/plan", enclave("robot1"), enclave("central"), enclave("world"), 3);
}

TEST_F(DdsSecurity, CoordFromAnotherRobotIsRefused) {
  expectBlocked<msg::idl::CoordCommand>("coord", "/robot1/coord", enclave("robot1"), enclave("central"),
                                        enclave("robot2"), 3);
}

TEST_F(DdsSecurity, CmdVelOnlyFromTheRobotsOwnOnboard) {
  // The world (the robot's body in the demo) reads /robot1/cmd_vel.
  expectBlocked<msg::idl::Twist>("twist", "/robot1/cmd_vel", enclave("world"), enclave("robot1"), enclave("central"),
                                 3);
  expectBlocked<msg::idl::Twist>("twist", "/robot1/cmd_vel", enclave("world"), enclave("robot1"), "", 0);
}

TEST_F(DdsSecurity, UnauthenticatedReaderSeesNoPlans) {
  dds::Participant pp = participant(enclave("robot1"));
  auto good = dds::Reader<msg::idl::Path>::create(pp, "/robot1/plan", dds::qos::defaults());
  ASSERT_TRUE(good.ok()) << good.error().message;
  startPeer("path", "/robot1/plan", kLegitTag, enclave("central"), 5.0);
  const std::size_t eavesdropper = startPeer("path", "/robot1/plan", 0.0, "", 6.0, true);
  const Tally t = collect(*good);
  EXPECT_EQ(peerExit(eavesdropper), 0);
  EXPECT_GE(t.legit, 5);
  const std::string log = slurp(peers_[eavesdropper].log);
  EXPECT_NE(log.find("peer: received 0 samples"), std::string::npos) << "an unauthenticated reader got plans: " << log;
}

TEST_F(DdsSecurity, ReaderWithoutSubscribeGrantIsRefused) {
  dds::Participant robot2 = participant(enclave("robot2"));
  auto rd = dds::Reader<msg::idl::Path>::create(robot2, "/robot1/plan", dds::qos::plan());
  ASSERT_FALSE(rd.ok()) << "robot2 may not read robot1's plan";
  std::printf("refused: %s\n", rd.error().message.c_str());
  auto own = dds::Reader<msg::idl::Path>::create(robot2, "/robot2/plan", dds::qos::plan());
  EXPECT_TRUE(own.ok()) << own.error().message;
}

TEST_F(DdsSecurity, ConfigErrorsNameTheKey) {
  dds::SecurityFiles f;
  f.enclave = enclave("robot1");
  f.private_key = "/nonexistent/key.pem";
  auto r = dds::securityOptionsFromFiles(f);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("dds.security.private_key: /nonexistent/key.pem"), std::string::npos)
      << r.error().message;
  dds::SecurityFiles g;
  g.identity_ca = enclave("robot1") + "/identity_ca.cert.pem";
  auto m = dds::securityOptionsFromFiles(g);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("identity_cert missing"), std::string::npos) << m.error().message;
  dds::SecurityFiles rel;
  rel.enclave = "enclaves/robot1";
  rel.base_dir = pkiDir().string();
  auto ok = dds::securityOptionsFromFiles(rel);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->private_key, "file:" + enclave("robot1") + "/key.pem");
}

}  // namespace
}  // namespace pecman
