// A run's DDS domain (run/identity.hpp): an automatic domain and an explicit one both leave every
// participant's ports inside 16 bits, however many robots the run has; and where a host of a
// spread run finds its peers or its discovery server.
#include "run/identity.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

namespace swarm::run {
namespace {

/// Fast DDS's highest port of a participant: its user unicast one (default port parameters).
int highest_port(int domain, int participant_id) { return 7400 + 250 * domain + 11 + 2 * participant_id; }

TEST(Domain, TheHighestDomainLeavesTheHighestParticipantIdsPortsInSixteenBits)
{
    EXPECT_EQ(max_domain(21), 232);
    EXPECT_EQ(max_domain(168), 229); // a 168-robot run on domain 230 failed: "port number is too high"
    EXPECT_EQ(max_domain(336), 227);
    for (const int robots : {1, 21, 84, 168, 336, 1000}) {
        SCOPED_TRACE(robots);
        const int last_id = 2 * robots + 8; // a restarted node of the last robot
        EXPECT_LE(highest_port(max_domain(robots), last_id), 65535);
        EXPECT_GT(highest_port(max_domain(robots) + 1, last_id), 65535);
    }
}

TEST(Domain, AnAutomaticDomainFitsTheRun)
{
    for (const int robots : {21, 168, 336}) {
        int highest = 0;
        for (std::uint64_t k = 0; k < 2000; ++k) {
            char id[17];
            std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(k * 0x9e3779b97f4a7c15ull));
            const int d = domain_of(id, robots);
            EXPECT_GE(d, 1);
            highest = std::max(highest, d);
        }
        EXPECT_EQ(highest, max_domain(robots)) << robots << " robots";
    }
}

TEST(Domain, AnExplicitDomainTooHighForTheRunIsRefusedNamingTheKey)
{
    const auto dir = std::filesystem::temp_directory_path() / ("swarm_identity_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    write_run_id(RunDir(dir), "00000000000000e6");
    ScenarioConfig config;
    config.swarm.robots = 168;
    config.dds.domain = 230;
    try {
        (void)run_scope(config, RunDir(dir));
        ADD_FAILURE() << "domain 230 accepted for 168 robots";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("dds.domain: 230 is too high for 168 robots", 0), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find("the highest that fits is 229"), std::string::npos) << e.what();
    }
    config.dds.domain = 229;
    EXPECT_EQ(run_scope(config, RunDir(dir)).domain, 229);
    std::filesystem::remove_all(dir);
}

/// A run directory with an id, for run_scope(); removed with the fixture.
class Scope : public ::testing::Test {
protected:
    Scope() : m_dir(std::filesystem::temp_directory_path() / ("swarm_scope_test_" + std::to_string(::getpid())))
    {
        std::filesystem::create_directories(m_dir);
        write_run_id(RunDir(m_dir), "00000000000000e6");
        config.dds.domain = 12;
    }
    ~Scope() override { std::filesystem::remove_all(m_dir); }
    dds::RunScope scope(std::map<std::string, std::string, std::less<>> options) const
    {
        CommandLine args;
        args.options = std::move(options);
        return run_scope(config, RunDir(m_dir), args);
    }
    /// The UsageError's message for `options`, or "" when they are accepted.
    std::string refusal(std::map<std::string, std::string, std::less<>> options) const
    {
        try {
            (void)scope(std::move(options));
        } catch (const UsageError& e) {
            return e.what();
        }
        return "";
    }
    ScenarioConfig config;

private:
    std::filesystem::path m_dir;
};

TEST_F(Scope, AHostOfAServerRunNeedsOnlyItsAddressAndTheServers)
{
    config.dds.discovery_server = true;
    const auto world = scope({{"--interface", "10.77.0.1"}});
    EXPECT_EQ(world.interface, "10.77.0.1");
    EXPECT_EQ(world.server_host(), "10.77.0.1"); // the world's host: the server is here
    EXPECT_EQ(world.server_port(), 7400 + 250 * 12 + 10);

    const auto node = scope({{"--interface", "10.77.0.2"}, {"--discovery-server", "10.77.0.1:10410"}});
    EXPECT_EQ(node.interface, "10.77.0.2");
    EXPECT_EQ(node.server_host(), "10.77.0.1");
    EXPECT_EQ(node.server_port(), 10410);
    EXPECT_TRUE(node.peers.empty());
    EXPECT_EQ(scope({{"--interface", "10.77.0.2"}, {"--discovery-server", "10.77.0.1"}}).server_port(), 10410);
    EXPECT_EQ(scope({}).server_host(), dds::RunScope::loopback);
}

TEST_F(Scope, AServerAddressThatCannotBeUsedIsRefusedSayingWhy)
{
    config.dds.discovery_server = true;
    EXPECT_NE(refusal({{"--interface", "10.77.0.2"}, {"--peers", "10.77.0.1,10.77.0.2"}})
                  .find("--peers is for dds.discovery: simple"),
              std::string::npos);
    EXPECT_NE(refusal({{"--discovery-server", "10.77.0.1"}}).find("--discovery-server needs --interface"),
              std::string::npos);
    EXPECT_EQ(refusal({{"--interface", "10.77.0.2"}, {"--discovery-server", "world:10410"}}),
              "--discovery-server: 'world' is not an IPv4 address");
    for (const char* port : {"0", "65536", "x", "", "10410x"})
        EXPECT_EQ(refusal({{"--interface", "10.77.0.2"}, {"--discovery-server", std::string("10.77.0.1:") + port}}),
                  std::string("--discovery-server: '") + port + "' is not a port in [1, 65535]")
            << port;
    config.dds.discovery_server = false;
    EXPECT_NE(refusal({{"--interface", "10.77.0.2"}, {"--discovery-server", "10.77.0.1"}})
                  .find("--discovery-server needs dds.discovery: server"),
              std::string::npos);
}

} // namespace
} // namespace swarm::run
