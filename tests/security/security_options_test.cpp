// dds/security and the --secure / --identity node options, without a network:
// which files an identity resolves to, the participant properties, the
// errors on bad input, and what `uavsim run` forwards to its children.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "dds/dds_error.hpp"
#include "dds/node_options.hpp"
#include "dds/node_support.hpp"
#include "dds/security.hpp"

namespace uavsim::dds {
namespace {

namespace fs = std::filesystem;

// A directory laid out like scripts/make-security.sh's output (empty files:
// only the layout is checked here; the integration tests use real ones).
class SecurityDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("uavsim_security_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    for (const char* f : {"identity_ca.pem", "permissions_ca.pem", "governance.p7s"}) Touch(dir_ / f);
    for (const char* id : {"world", "agent", "agent-3"}) {
      for (const char* f : {"cert.pem", "key.pem", "permissions.p7s"}) Touch(dir_ / id / f);
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  static void Touch(const fs::path& p) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x";
  }
  std::string Property(const eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& name) {
    for (const auto& p : qos.properties().properties()) {
      if (p.name() == name) return p.value();
    }
    return "<missing>";
  }
  fs::path dir_;
};

TEST(SecurityIdentity, DefaultIsTheRole) {
  EXPECT_EQ(DefaultIdentity("world"), "world");
  EXPECT_EQ(DefaultIdentity("monitor"), "monitor");
  EXPECT_EQ(DefaultIdentity("agent-p1234"), "agent");
  EXPECT_EQ(DefaultIdentity("agent-3"), "agent");
}

TEST_F(SecurityDir, OffWithoutDirectory) {
  NodeOptions o;
  eprosima::fastdds::dds::DomainParticipantQos qos;
  const auto before = qos.properties().properties().size();
  EXPECT_TRUE(ApplySecurity(o, "world", qos).identity.empty());
  EXPECT_EQ(qos.properties().properties().size(), before);
}

TEST_F(SecurityDir, PropertiesOfTheRoleIdentity) {
  NodeOptions o;
  o.secure_dir = dir_.string();
  eprosima::fastdds::dds::DomainParticipantQos qos;
  const SecurityFiles f = ApplySecurity(o, "agent-p77", qos);
  EXPECT_EQ(f.identity, "agent");
  EXPECT_EQ(Property(qos, "dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(Property(qos, "dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(Property(qos, "dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(Property(qos, "dds.sec.auth.builtin.PKI-DH.identity_certificate"),
            "file://" + (dir_ / "agent" / "cert.pem").lexically_normal().string());
  EXPECT_EQ(Property(qos, "dds.sec.auth.builtin.PKI-DH.private_key"),
            "file://" + (dir_ / "agent" / "key.pem").lexically_normal().string());
  EXPECT_EQ(Property(qos, "dds.sec.access.builtin.Access-Permissions.permissions"),
            "file://" + (dir_ / "agent" / "permissions.p7s").lexically_normal().string());
  EXPECT_EQ(Property(qos, "dds.sec.access.builtin.Access-Permissions.governance"),
            "file://" + (dir_ / "governance.p7s").lexically_normal().string());
  EXPECT_EQ(Property(qos, "dds.sec.auth.builtin.PKI-DH.identity_ca"),
            "file://" + (dir_ / "identity_ca.pem").lexically_normal().string());
  EXPECT_EQ(Property(qos, "dds.sec.access.builtin.Access-Permissions.permissions_ca"),
            "file://" + (dir_ / "permissions_ca.pem").lexically_normal().string());
}

TEST_F(SecurityDir, ExplicitIdentity) {
  NodeOptions o;
  o.secure_dir = dir_.string();
  o.identity = "agent-3";
  eprosima::fastdds::dds::DomainParticipantQos qos;
  EXPECT_EQ(ApplySecurity(o, "agent-p77", qos).identity, "agent-3");
  EXPECT_NE(Property(qos, "dds.sec.auth.builtin.PKI-DH.identity_certificate").find("/agent-3/cert.pem"),
            std::string::npos);
}

TEST_F(SecurityDir, BadInputNamesTheProblem) {
  const auto message = [&](const std::string& identity) -> std::string {
    try {
      ResolveSecurityFiles(dir_.string(), identity);
    } catch (const ProfileError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message("monitor").find("no identity 'monitor'"), std::string::npos);
  EXPECT_NE(message("../agent").find("plain name"), std::string::npos);
  EXPECT_NE(message("a/b").find("plain name"), std::string::npos);
  EXPECT_NE(message("").find("plain name"), std::string::npos);
  fs::remove(dir_ / "agent" / "key.pem");
  EXPECT_NE(message("agent").find("private key of 'agent' not found"), std::string::npos);
  fs::remove(dir_ / "governance.p7s");
  EXPECT_NE(message("world").find("governance"), std::string::npos);
  try {
    ResolveSecurityFiles((dir_ / "nowhere").string(), "world");
    ADD_FAILURE() << "no error for a missing directory";
  } catch (const ProfileError& e) {
    EXPECT_NE(std::string(e.what()).find("directory not found"), std::string::npos);
  }
}

TEST_F(SecurityDir, SecureIsForwardedAbsoluteIdentityIsNot) {
  NodeOptions o;
  CLI::App app;
  AddNodeOptions(app, o);
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_.parent_path());
  const std::string rel = dir_.filename().string();
  EXPECT_NO_THROW(app.parse({"agent-3", "--identity", rel, "--secure", "5", "--domain"}));  // reversed order
  EXPECT_EQ(o.secure_dir, rel);
  EXPECT_EQ(o.identity, "agent-3");
  const auto args = ForwardedNodeArgs(o);
  fs::current_path(cwd);
  ASSERT_EQ(args.size(), 2u);
  EXPECT_EQ(args[0], "--secure");
  EXPECT_EQ(args[1], dir_.string());
}

TEST_F(SecurityDir, IdentityNeedsSecure) {
  {
    NodeOptions o;
    CLI::App app;
    AddNodeOptions(app, o);
    EXPECT_THROW(app.parse({"agent", "--identity", "5", "--domain"}), CLI::ParseError);
  }
  {
    NodeOptions o;
    CLI::App app;
    AddNodeOptions(app, o);
    EXPECT_NO_THROW(app.parse({dir_.string(), "--secure", "agent", "--identity", "5", "--domain"}));
    EXPECT_EQ(o.identity, "agent");
  }
}

TEST_F(SecurityDir, SecureMustBeADirectory) {
  NodeOptions o;
  CLI::App app;
  AddNodeOptions(app, o);
  const std::string missing = (dir_ / "nowhere").string();
  EXPECT_THROW(app.parse({missing, "--secure", "5", "--domain"}), CLI::ParseError);
}

}  // namespace
}  // namespace uavsim::dds
