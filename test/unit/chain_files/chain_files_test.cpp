// The chain's files (node/chain_files): key files (PEM, mode 0600) and genesis.yaml round trips,
// and errors that name the file, the line, the key and the reason.
#include "node/chain_files/genesis_file.hpp"
#include "node/chain_files/key_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace swarm::chain_files {
namespace {

namespace fs = std::filesystem;
using chain::Genesis;

Genesis three_robots()
{
    std::vector<chain::PublicKey> keys;
    for (std::uint32_t r = 0; r < 3; ++r)
        keys.push_back(chain::derive_robot_key(1, r).value().public_key());
    return chain::make_genesis(1, 2000, keys, chain::ContractParams{});
}

class ChainFilesTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir = fs::temp_directory_path() / ("swarm_chain_files_test_" + std::to_string(::getpid()));
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    std::string path(const std::string& name) const { return (dir / name).string(); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

    /// The message of the exception genesis_from_yaml throws for `text`.
    static std::string yaml_error(const std::string& text)
    {
        try {
            genesis_from_yaml(text, "g.yaml");
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "(no error)";
    }

    fs::path dir;
};

TEST_F(ChainFilesTest, KeyFileRoundTripsWithOwnerOnlyMode)
{
    const auto key = chain::derive_robot_key(1, 4).value();
    write_key_file(path("k.pem"), key);
    struct stat st {};
    ASSERT_EQ(::stat(path("k.pem").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    EXPECT_EQ(read_key_file(path("k.pem")).public_key(), key.public_key());
}

TEST_F(ChainFilesTest, KeyFileReplacesAnExistingFileAndTightensItsMode)
{
    write("k.pem", std::string(500, 'x'));
    ::chmod(path("k.pem").c_str(), 0644);
    const auto key = chain::derive_robot_key(1, 0).value();
    write_key_file(path("k.pem"), key);
    struct stat st {};
    ASSERT_EQ(::stat(path("k.pem").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    EXPECT_EQ(read_key_file(path("k.pem")).public_key(), key.public_key());
}

TEST_F(ChainFilesTest, KeyFileErrorsNameTheFileAndTheReason)
{
    const auto message = [](const std::string& p) -> std::string {
        try {
            read_key_file(p);
        } catch (const KeyFileError& e) {
            return e.what();
        }
        return "(no error)";
    };
    EXPECT_EQ(message(path("missing.pem")), path("missing.pem") + ": cannot open: No such file or directory");
    EXPECT_EQ(message(dir.string()), dir.string() + ": cannot open: is a directory");
    write("junk.pem", "hello\n");
    EXPECT_NE(message(path("junk.pem")).find(path("junk.pem") + ": not an unencrypted PKCS#8 PEM private key"),
              std::string::npos);
    EXPECT_THROW(write_key_file((dir / "no/such/dir/k.pem").string(), chain::derive_robot_key(1, 0).value()),
                 KeyFileError);
}

TEST_F(ChainFilesTest, GenesisYamlRoundTrips)
{
    Genesis g = three_robots();
    g.contract = chain::ContractParams{5, 3, 2, 12'300, 450};
    g.chain_id = 0xFFFFFFFF;
    EXPECT_EQ(genesis_from_yaml(genesis_to_yaml(g), "g.yaml"), g);
    write_genesis_file(path("genesis.yaml"), g);
    EXPECT_EQ(read_genesis_file(path("genesis.yaml")), g);
    EXPECT_EQ(genesis_to_yaml(g).find("witnesses"), std::string::npos) << "the paper's protocol: no new key";
    g.contract.witnesses = 2;
    EXPECT_NE(genesis_to_yaml(g).find("  witnesses: 2\n"), std::string::npos);
    EXPECT_EQ(genesis_from_yaml(genesis_to_yaml(g), "g.yaml"), g);
    EXPECT_EQ(genesis_to_yaml(g).find("trigger"), std::string::npos) << "the paper's trigger: no new key";
    g.contract.trigger = chain::Trigger::chain_paced;
    g.contract.trigger_blocks = 3;
    EXPECT_NE(genesis_to_yaml(g).find("  trigger: chain_paced\n  trigger_blocks: 3\n"), std::string::npos);
    EXPECT_EQ(genesis_from_yaml(genesis_to_yaml(g), "g.yaml"), g);
    g.contract.trigger = chain::Trigger::local;
    g.contract.trigger_blocks = chain::ContractParams::default_trigger_blocks;
    EXPECT_EQ(genesis_to_yaml(g).find("trigger_blocks"), std::string::npos) << "only chain_paced counts blocks";
    EXPECT_EQ(genesis_from_yaml(genesis_to_yaml(g), "g.yaml"), g);
    // The DDS nodes read the genesis file, not the config: without the key they waited on the
    // paper's block while the config and the metrics said state.
    EXPECT_EQ(genesis_to_yaml(g).find("ready_on"), std::string::npos) << "the paper's ready block: no new key";
    g.contract.ready_on = chain::ReadyOn::state;
    EXPECT_NE(genesis_to_yaml(g).find("  ready_on: state\n"), std::string::npos);
    EXPECT_EQ(genesis_from_yaml(genesis_to_yaml(g), "g.yaml"), g);
    std::string bad = genesis_to_yaml(g);
    bad.replace(bad.find("ready_on: state"), 15, "ready_on: soon");
    EXPECT_NE(yaml_error(bad).find("contract.ready_on: expected block or state"), std::string::npos);
}

TEST_F(ChainFilesTest, AnAutoDelaysBoundsRoundTripAndAreCheckedWithTheirKey)
{
    // Without the key the DDS nodes waited the genesis's fixed Δt while swarm-sim's robots
    // proposed one (system.Fire.OverDdsASwarmThatChoosesItsOwnDelay... caught it).
    Genesis g = three_robots();
    g.contract.ready_on = chain::ReadyOn::state;
    EXPECT_EQ(genesis_to_yaml(g).find("delay_bounds_ms"), std::string::npos) << "a fixed Δt: no new key";
    g.contract.auto_delay = chain::DelayBounds{3000, 90'000};
    EXPECT_NE(genesis_to_yaml(g).find("  delay_bounds_ms: [3000, 90000]\n"), std::string::npos);
    EXPECT_EQ(genesis_from_yaml(genesis_to_yaml(g), "g.yaml"), g);
    const std::string text = genesis_to_yaml(g);
    const auto with = [&](const std::string& bounds) {
        std::string t = text;
        t.replace(t.find("[3000, 90000]"), 13, bounds);
        return yaml_error(t);
    };
    EXPECT_NE(with("[5000, 4000]").find("contract.delay_bounds_ms: the least Δt must not exceed the largest"),
              std::string::npos);
    EXPECT_NE(with("[5000]").find("contract.delay_bounds_ms: expected [least, largest] in ms"), std::string::npos);
    EXPECT_NE(with("[-1, 4000]").find("contract.delay_bounds_ms[0]"), std::string::npos);
    std::string on_block = text;
    on_block.replace(on_block.find("  ready_on: state\n"), 18, "");
    EXPECT_NE(yaml_error(on_block).find("contract.delay_bounds_ms: a Δt that R_sync proposes needs"),
              std::string::npos);
}

TEST_F(ChainFilesTest, AGenesisTriggerIsOneOfTheThreeAndOnlyChainPacedCountsBlocks)
{
    Genesis g = three_robots();
    g.contract.trigger = chain::Trigger::chain_paced;
    const std::string paced = genesis_to_yaml(g);
    const auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = paced;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    EXPECT_NE(yaml_error(replaced("trigger: chain_paced", "trigger: sometimes"))
                  .find("contract.trigger: expected paper, chain_paced or local"),
              std::string::npos);
    EXPECT_NE(
        yaml_error(replaced("trigger_blocks: 1", "trigger_blocks: 0")).find("contract.trigger_blocks: must be >= 1"),
        std::string::npos);
    EXPECT_NE(yaml_error(replaced("trigger: chain_paced", "trigger: local"))
                  .find("contract.trigger_blocks: only a chain_paced trigger counts blocks"),
              std::string::npos);
}

TEST_F(ChainFilesTest, GenesisErrorsNameFileLineKeyAndReason)
{
    const std::string good = genesis_to_yaml(three_robots());
    const auto replaced = [&](const std::string& from, const std::string& to) {
        const auto at = good.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        std::string s = good;
        s.replace(at, from.size(), to);
        return s;
    };
    const auto address0 = chain::to_hex(three_robots().sealers[0].address);
    const auto address1 = chain::to_hex(three_robots().sealers[1].address);

    EXPECT_EQ(yaml_error(replaced("chain_id: 1", "chain_id: -1")),
              "g.yaml:3: chain_id: expected an integer in [0, 4294967295], got \"-1\"");
    EXPECT_EQ(yaml_error(replaced("chain_id: 1", "chain_id: 4294967296")),
              "g.yaml:3: chain_id: must be in [0, 4294967295], got 4294967296");
    EXPECT_EQ(yaml_error(replaced("chain_id: 1", "chain_id: \"1\"")),
              "g.yaml:3: chain_id: expected an integer in [0, 4294967295], got \"1\"");
    EXPECT_EQ(yaml_error(replaced("chain_id: 1", "chain_ids: 1")),
              "g.yaml:3: chain_ids: unknown key (expected chain_id, period_ms, sealers, contract)");
    EXPECT_EQ(yaml_error(replaced("chain_id: 1\n", "")), "g.yaml:3: chain_id: missing (every genesis key is required)");
    EXPECT_EQ(yaml_error(replaced("chain_id: 1\n", "chain_id: 1\nchain_id: 2\n")), "g.yaml:4: chain_id: duplicate key");
    EXPECT_EQ(yaml_error(replaced("period_ms: 2000", "period_ms: 0")),
              "g.yaml:4: period_ms: must be > 0 (EIP-225: blocks are at least one period apart)");
    EXPECT_EQ(yaml_error(replaced("r_est: 4", "r_est: 0")), "g.yaml:13: contract.r_est: must be >= 1");
    EXPECT_EQ(yaml_error(replaced("  same_fire_radius_mm: 600\n", "")),
              "g.yaml:13: contract.same_fire_radius_mm: missing (every genesis key is required)");
    EXPECT_EQ(yaml_error(replaced(address0, address0.substr(2))),
              "g.yaml:6: sealers[0].address: expected 40 hex digits, got 38 characters");
    EXPECT_EQ(yaml_error(replaced(address0, "zz" + address0.substr(2))),
              "g.yaml:6: sealers[0].address: expected 40 hex digits, got \"zz" + address0.substr(2) + "\"");
    // Robot 1's address on robot 0's key.
    EXPECT_NE(
        yaml_error(replaced(address0, address1)).find("g.yaml:6: sealers[0].address: is not the address of public_key"),
        std::string::npos);
    EXPECT_EQ(yaml_error(replaced("sealers:", "sealers: []\nx:")).substr(0, 7), "g.yaml:");
    EXPECT_EQ(yaml_error("chain_id: [1\n"), "g.yaml:2: end of sequence flow not found");
    EXPECT_EQ(yaml_error(""), "g.yaml: (top level): expected a map, got nothing");
}

TEST_F(ChainFilesTest, GenesisSealersMustBeSortedAndNonEmpty)
{
    Genesis g = three_robots();
    std::swap(g.sealers[0], g.sealers[1]);
    EXPECT_EQ(yaml_error(genesis_to_yaml(g)),
              "g.yaml:8: sealers[1].address: sealers must be sorted by address, without duplicates");
    g = three_robots();
    g.sealers.push_back(g.sealers.back());
    EXPECT_EQ(yaml_error(genesis_to_yaml(g)),
              "g.yaml:12: sealers[3].address: sealers must be sorted by address, without duplicates");
    g.sealers.clear();
    const std::string empty = std::regex_replace(genesis_to_yaml(g), std::regex("sealers: "), "sealers: [] ");
    EXPECT_EQ(yaml_error(empty), "g.yaml:5: sealers: empty: nobody could seal a block");
}

TEST_F(ChainFilesTest, GenesisFileErrorsNameTheFileAndTellAnUnreadableFileFromABadGenesis)
{
    EXPECT_THROW(read_genesis_file(path("missing.yaml")), FileError);
    try {
        read_genesis_file(path("missing.yaml"));
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), path("missing.yaml") + ": cannot open: No such file or directory");
    }
    write("bad.yaml", "chain_id: x\n");
    EXPECT_THROW(read_genesis_file(path("bad.yaml")), GenesisFileError);
    try {
        read_genesis_file(path("bad.yaml"));
        ADD_FAILURE() << "no error";
    } catch (const GenesisFileError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path("bad.yaml") + ":1: ", 0), 0u) << e.what();
    }
}

} // namespace
} // namespace swarm::chain_files
