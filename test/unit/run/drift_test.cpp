// The triggers without a shared clock (issue 14). The paper's: each extinguisher waits for the
// ready block's timestamp + Δt on its own clock (clock.drift), so their shots spread over as
// many ticks as their clocks' offsets differ, and the world puts the fire out only when R_est
// robots start in the same tick. The clock-free ones (glbs.trigger chain_paced and local) read
// no clock at all: the same drifted clocks leave them the fire out.
#include "node/robot/local_clock.hpp"
#include "node/robot/run_chain.hpp"
#include "run/sim/in_process_swarm.hpp"
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

namespace {

using namespace swarm;
using swarm::run::test::scenario;

struct Shots {
    bool fire_out = false;
    std::map<RobotId, Tick> first; ///< each shooter's first tick of water
};

Shots run(const std::vector<std::string>& sets)
{
    const auto config = scenario(sets);
    const run::test::ScratchDir scratch; // one run at a time
    sim::InProcessSwarm swarm(config, scratch.run_dir(), run::test::test_run_id);
    Shots out;
    while (swarm.step()) {
        if (const auto& water = swarm.world().last_water()) {
            out.fire_out = out.fire_out || water->put_out;
            for (const RobotId id : water->started)
                out.first.emplace(id, water->tick);
        }
    }
    return out;
}

Tick spread(const Shots& s)
{
    const auto [lo, hi] = std::minmax_element(s.first.begin(), s.first.end(),
                                              [](const auto& a, const auto& b) { return a.second < b.second; });
    return s.first.empty() ? 0 : hi->second - lo->second;
}

TEST(Drift, ThePapersTriggerFailsWhenTheExtinguishersClocksDisagreeByMoreThanATick)
{
    const std::vector<std::string> base = {"clock.duration=200"};
    const auto shared = run(base);
    ASSERT_TRUE(shared.fire_out) << "the paper's switch works with the shared clock";
    EXPECT_EQ(spread(shared), 0u) << "every extinguisher starts in the same tick";

    // Offsets of up to ±0.2 s: the extinguishers read the trigger time at different ticks.
    auto offsets = base;
    offsets.insert(offsets.end(), {"clock.drift=true", "clock.max_offset=0.2", "clock.max_rate_error=100"});
    const auto drifted = run(offsets);
    EXPECT_FALSE(drifted.fire_out) << "the shots were not synchronous";
    ASSERT_GE(drifted.first.size(), 2u) << "robots did shoot";
    EXPECT_GE(spread(drifted), 1u);
    // Why: each waited for the same trigger on its own clock. Two shooters' first ticks differ
    // by their clocks' offset difference, to a tick.
    const auto config = scenario(offsets);
    for (const auto& [a, ta] : drifted.first)
        for (const auto& [b, tb] : drifted.first) {
            const double da = robot::LocalClock::of(config.clock, config.seed, a)->offset();
            const double db = robot::LocalClock::of(config.clock, config.seed, b)->offset();
            const double ticks = (static_cast<double>(tb) - static_cast<double>(ta)) * config.clock.tick;
            EXPECT_NEAR(ticks, da - db, config.clock.tick + 0.01) << "robots " << a << " and " << b;
        }
}

/// Clocks ±0.5 s apart and 100 ppm off: every robot reads a time of its own.
const std::vector<std::string> drifted_clocks = {"clock.duration=200", "clock.drift=true", "clock.max_offset=0.5",
                                                 "clock.max_rate_error=100"};

std::vector<std::string> with(std::vector<std::string> sets, std::initializer_list<std::string> more)
{
    sets.insert(sets.end(), more);
    return sets;
}

TEST(Drift, TheLocalTriggerPutsTheFireOutWithClocksHalfASecondApartAndNoDelayChosen)
{
    // The default scenario over the paper's geth network, where the paper's trigger fails.
    ASSERT_FALSE(run(drifted_clocks).fire_out);
    const auto local = run(with(drifted_clocks, {"glbs.trigger=local"}));
    EXPECT_TRUE(local.fire_out);
    EXPECT_EQ(spread(local), 0u) << "every shooter in one tick";
    EXPECT_GE(local.first.size(), 4u);
}

TEST(Drift, TheChainPacedTriggerPutsTheFireOutWithinOneBlocksSpreadAcrossTheRobotsAtTheFire)
{
    // Its shots spread as the k-th block reaches R_sync: none, or a hop or two on the ideal network.
    const auto paced = with(drifted_clocks, {"glbs.trigger=chain_paced", "comm.profile=ideal"});
    const auto one_hop = run(with(paced, {"seed=3"}));
    EXPECT_TRUE(one_hop.fire_out);
    EXPECT_EQ(spread(one_hop), 0u) << "the block reached every extinguisher in one tick";
    EXPECT_GE(one_hop.first.size(), 4u);

    const auto two_hops = run(paced);
    EXPECT_FALSE(two_hops.fire_out);
    EXPECT_EQ(spread(two_hops), 1u) << "some extinguishers held it a hop after the first";
    const auto within = run(with(paced, {"fire.shot_window=0.1"}));
    EXPECT_TRUE(within.fire_out) << "within the world's window of a tick";
}

} // namespace
