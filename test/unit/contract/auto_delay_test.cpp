// glbs.imposed_delay: auto (issue 27): R_sync's arrivals propose Δt and the contract takes the
// upper median of their proposals, clamped to the genesis's bounds (chain::chosen_delay_ms()).
#include "fixture.hpp"

#include <gtest/gtest.h>

namespace swarm::chain::test {
namespace {

constexpr TimestampMs s = 1000; // ms

TEST(ChosenDelay, IsTheUpperMedianOfTheProposals)
{
    const DelayBounds bounds{2 * s, 120 * s};
    EXPECT_EQ(chosen_delay_ms({9 * s, 4 * s, 8 * s, 5 * s, 7 * s, 6 * s}, bounds), 7 * s);
    EXPECT_EQ(chosen_delay_ms({9 * s, 4 * s, 8 * s, 5 * s, 7 * s}, bounds), 7 * s);
    EXPECT_EQ(chosen_delay_ms({5 * s}, bounds), 5 * s);
}

TEST(ChosenDelay, TwoLiarsOfSixMoveItOnlyWithinTheHonestProposals)
{
    const DelayBounds bounds{2 * s, 120 * s};
    const std::vector<TimestampMs> honest{6 * s, 7 * s, 8 * s, 9 * s};
    for (const TimestampMs lie : {TimestampMs{0}, TimestampMs{1}, 3'600 * s, ~TimestampMs{0}})
        for (const TimestampMs other : {TimestampMs{0}, 3'600 * s}) {
            auto all = honest;
            all.push_back(lie);
            all.push_back(other);
            const auto chosen = chosen_delay_ms(all, bounds);
            EXPECT_GE(chosen, honest.front()) << lie << ", " << other;
            EXPECT_LE(chosen, honest.back()) << lie << ", " << other;
        }
}

TEST(ChosenDelay, TheBoundsHoldAgainstAMajority)
{
    const DelayBounds bounds{2 * s, 120 * s};
    EXPECT_EQ(chosen_delay_ms({6 * s, 7 * s, 8 * s, 3'600 * s, 3'600 * s, 3'600 * s}, bounds), 120 * s);
    EXPECT_EQ(chosen_delay_ms({0, 0, 0, 0, 7 * s, 8 * s}, bounds), 2 * s);
    EXPECT_EQ(chosen_delay_ms({}, bounds), 2 * s) << "none proposed: the least";
}

class AutoDelay : public ContractFixture {
protected:
    AutoDelay()
    {
        params.ready_on = ReadyOn::state;
        params.auto_delay = DelayBounds{2 * s, 120 * s};
        contract = GlbsContract{params};
    }
    Outcome arrive_proposing(std::uint8_t robot_id, std::optional<TimestampMs> delay)
    {
        ConfirmArrival a{0, {}, 3 * s};
        a.delay_ms = delay;
        return contract.apply(robot(robot_id), a, block);
    }
};

TEST_F(AutoDelay, AnArrivalWithoutAProposalReverts)
{
    switch_fire();
    block = block_at(2);
    const auto out = arrive_proposing(1, std::nullopt);
    ASSERT_FALSE(out);
    EXPECT_EQ(out.error(), CallError::no_delay_proposal);
    EXPECT_FALSE(contract.has_arrived(0, robot(1)));
    EXPECT_EQ(to_string(CallError::no_delay_proposal), "no_delay_proposal");
}

TEST_F(AutoDelay, TheReadyFireCarriesTheChosenDelayAndTheTriggerTimeUsesIt)
{
    switch_fire();
    block = block_at(2);
    const std::vector<TimestampMs> proposals{9 * s, 4 * s, 8 * s, 5 * s, 7 * s, 6 * s};
    for (std::uint8_t i = 0; i < proposals.size(); ++i)
        ASSERT_TRUE(arrive_proposing(static_cast<std::uint8_t>(i + 1), proposals[i]));
    const auto fire = contract.fire(0);
    ASSERT_TRUE(fire && fire->sync_ready());
    EXPECT_EQ(fire->proposed_ms, proposals);
    EXPECT_EQ(fire->delay_ms, 7 * s);
    EXPECT_EQ(fire->trigger_time_ms, block.timestamp_ms + 7 * s) << "not the genesis's imposed_delay_ms";
    EXPECT_EQ(contract.trigger_time_ms(0), block.timestamp_ms + 7 * s);
}

TEST_F(AutoDelay, TheProposalsArePartOfTheStateSoTwoChainsThatDifferInThemDoNotShareARoot)
{
    switch_fire();
    block = block_at(2);
    GlbsContract other = contract;
    ASSERT_TRUE(arrive_proposing(1, 5 * s));
    ConfirmArrival a{0, {}, 3 * s};
    a.delay_ms = 6 * s;
    ASSERT_TRUE(other.apply(robot(1), a, block));
    Encoder one, two;
    contract.encode(one);
    other.encode(two);
    EXPECT_NE(one.data(), two.data());
}

} // namespace
} // namespace swarm::chain::test
