// A run's chain identity from its config (node/robot/run_chain.hpp): deterministic in the config,
// every robot's key a sealer of the genesis, the contract parameters taken from config.glbs.
#include "node/robot/run_chain.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace swarm::robot {
namespace {

ScenarioConfig config_of(int robots, std::uint64_t seed)
{
    ScenarioConfig config;
    config.swarm.robots = robots;
    config.seed = seed;
    return config;
}

std::vector<chain::Address> addresses(const RunChain& run)
{
    std::vector<chain::Address> out;
    for (const auto& key : run.keys)
        out.push_back(key.address());
    return out;
}

TEST(RunChain, TheSameConfigGivesTheSameKeysAndGenesis)
{
    const auto a = run_chain(config_of(9, 5));
    const auto b = run_chain(config_of(9, 5));
    EXPECT_EQ(addresses(a), addresses(b));
    EXPECT_EQ(a.genesis, b.genesis);
    EXPECT_EQ(chain::genesis_hash(a.genesis), chain::genesis_hash(b.genesis));
}

TEST(RunChain, AnotherSeedGivesOtherKeys)
{
    const auto a = run_chain(config_of(9, 5));
    const auto b = run_chain(config_of(9, 6));
    for (std::size_t k = 0; k < a.keys.size(); ++k)
        EXPECT_NE(a.keys[k].address(), b.keys[k].address()) << k;
    EXPECT_NE(chain::genesis_hash(a.genesis), chain::genesis_hash(b.genesis));
}

TEST(RunChain, EveryRobotsKeyIsASealerAndThereAreNoOthers)
{
    const auto run = run_chain(config_of(9, 5));
    ASSERT_EQ(run.keys.size(), 9u);
    EXPECT_EQ(run.genesis.sealers.size(), 9u);
    for (std::size_t k = 0; k < run.keys.size(); ++k) {
        const auto index = run.genesis.sealer_index(run.keys[k].address());
        ASSERT_TRUE(index) << "robot " << k;
        EXPECT_EQ(run.genesis.sealers[*index].key, run.keys[k].public_key());
        EXPECT_EQ(run.keys[k].address(), chain::derive_robot_key(5, static_cast<std::uint32_t>(k))->address());
    }
    EXPECT_FALSE(chain::check(run.genesis));
}

TEST(RunChain, TheGenesisTakesThePeriodAndTheContractFromTheConfig)
{
    auto config = config_of(9, 5);
    config.chain.period = 1.5;
    config.glbs.r_est = 3;
    config.glbs.imposed_delay = 2.5;
    const auto run = run_chain(config);
    EXPECT_EQ(run.genesis.chain_id, chain_id);
    EXPECT_EQ(run.genesis.period_ms, 1500u);
    EXPECT_EQ(run.genesis.contract.r_est, 3u);
    EXPECT_EQ(run.genesis.contract.delta_r_sync, 2u);
    EXPECT_EQ(run.genesis.contract.delta_r_async, 1u);
    EXPECT_EQ(run.genesis.contract.imposed_delay_ms, 2500u);
    EXPECT_EQ(run.genesis.contract.same_fire_radius_mm, 600u) << "the fire patch's diameter";
}

} // namespace
} // namespace swarm::robot
