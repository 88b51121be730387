// The lockstep barrier: when a tick may be stepped, and what it hands to the delivery core.
#include "node/dds/lockstep_barrier.hpp"

#include <gtest/gtest.h>

#include <tuple>

namespace swarm::node {
namespace {

constexpr RobotId self = 0;
constexpr double give_up_s = 0.5;

sync::ChainMessage from(RobotId sender, Tick sent, std::uint32_t seq)
{
    return sync::ChainMessage{sender, self, sent, seq, sync::Status{}};
}

TickAnnouncement tick(Tick k, std::vector<ChainCount> counts)
{
    return TickAnnouncement{k, false, std::move(counts), {}};
}

/// (sender, sending tick, seq) of each message, in order.
using Ids = std::vector<std::tuple<RobotId, Tick, std::uint32_t>>;
Ids ids(const std::vector<sync::ChainMessage>& messages)
{
    Ids out;
    for (const auto& m : messages)
        out.emplace_back(m.sender, m.tick, m.seq);
    return out;
}

TEST(LockstepBarrier, TickZeroWaitsForNothing)
{
    LockstepBarrier barrier(self, give_up_s);
    const auto verdict = barrier.check(tick(0, {{1, self, 3}}), 0.0);
    EXPECT_TRUE(verdict.ready);
    EXPECT_TRUE(verdict.gave_up_on.empty());
}

TEST(LockstepBarrier, ATickIsReadyWhenEveryMessageItsPeersSentInThePreviousTickIsHere)
{
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(1, 4, 0));
    barrier.arrived(from(1, 4, 1));
    barrier.arrived(from(2, 4, 0));
    const auto verdict = barrier.check(tick(5, {{1, self, 2}, {2, self, 1}}), 0.0);
    EXPECT_TRUE(verdict.ready);
    EXPECT_TRUE(verdict.gave_up_on.empty());
    EXPECT_TRUE(barrier.missing(tick(5, {{1, self, 2}, {2, self, 1}})).empty());
}

TEST(LockstepBarrier, ATickWaitsWhileALinkedPeersMessagesAreMissing)
{
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(1, 4, 0));
    const auto announced = tick(5, {{1, self, 1}, {2, self, 1}});
    EXPECT_FALSE(barrier.check(announced, 0.0).ready);
    EXPECT_EQ(barrier.missing(announced), std::vector<RobotId>{2});

    barrier.arrived(from(2, 4, 0));
    EXPECT_TRUE(barrier.check(announced, 0.1).ready);
}

TEST(LockstepBarrier, PartOfAPeersMessagesIsNotEnough)
{
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(1, 4, 0));
    barrier.arrived(from(1, 4, 1));
    EXPECT_FALSE(barrier.check(tick(5, {{1, self, 3}}), 0.0).ready);
}

TEST(LockstepBarrier, MessagesOfAnotherTickDoNotCountForThePreviousOne)
{
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(1, 3, 0)); // late from tick 3
    barrier.arrived(from(1, 5, 1)); // early from tick 5
    EXPECT_EQ(barrier.missing(tick(5, {{1, self, 1}})), std::vector<RobotId>{1});
}

TEST(LockstepBarrier, PeersThatSentNothingToThisRobotDoNotHoldItBack)
{
    // Unlinked peers send us nothing, so the world relays no count of theirs for us; counts
    // addressed to other robots are theirs to wait for.
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(1, 4, 0));
    const auto announced = tick(5, {{1, self, 1}, {2, 3, 4}, {3, 1, 2}, {self, 1, 1}});
    EXPECT_TRUE(barrier.missing(announced).empty());
    EXPECT_TRUE(barrier.check(announced, 0.0).ready);
}

TEST(LockstepBarrier, APeerTheWorldDeclaredDeadOrThatDidNotAnswerIsNotAwaited)
{
    // The world relays counts only of robots that are alive and answered the previous tick: a
    // dead robot's messages that do arrive are still handed over, and none are awaited.
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(2, 4, 0));
    const auto verdict = barrier.check(tick(5, {}), 0.0);
    EXPECT_TRUE(verdict.ready);
    EXPECT_TRUE(verdict.gave_up_on.empty());
    EXPECT_EQ(ids(barrier.take_sent_before(5)), (Ids{{2, 4, 0}}));
}

TEST(LockstepBarrier, MissingSendersAreNamedInTheAnnouncementsOrder)
{
    LockstepBarrier barrier(self, give_up_s);
    EXPECT_EQ(barrier.missing(tick(5, {{3, self, 1}, {1, self, 1}, {2, self, 1}})), (std::vector<RobotId>{3, 1, 2}));
}

TEST(LockstepBarrier, AKilledPeersMissingMessagesAreGivenUpOnAfterTheTimeoutAndTheSenderIsNamed)
{
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(2, 4, 0));
    const auto announced = tick(5, {{1, self, 2}, {2, self, 1}, {3, self, 1}});
    EXPECT_FALSE(barrier.check(announced, 10.0).ready);
    EXPECT_FALSE(barrier.check(announced, 10.49).ready);
    const auto verdict = barrier.check(announced, 10.5);
    EXPECT_TRUE(verdict.ready);
    EXPECT_EQ(verdict.gave_up_on, (std::vector<RobotId>{1, 3}));
}

TEST(LockstepBarrier, TheGiveUpTimeCountsFromTheFirstCheckOfATick)
{
    // Long past give_up_s from time 0, but the tick's first check is at 100 s: the barrier waits
    // until 100 s + give_up_s, then gives up on the missing sender.
    LockstepBarrier barrier(self, give_up_s);
    EXPECT_FALSE(barrier.check(tick(5, {{1, self, 1}}), 100.0).ready);
    EXPECT_FALSE(barrier.check(tick(5, {{1, self, 1}}), 100.4).ready);
    const auto verdict = barrier.check(tick(5, {{1, self, 1}}), 100.0 + give_up_s);
    EXPECT_TRUE(verdict.ready);
    EXPECT_EQ(verdict.gave_up_on, std::vector<RobotId>{1});
}

TEST(LockstepBarrier, EachTickWaitsTheWholeGiveUpTimeAgain)
{
    LockstepBarrier barrier(self, give_up_s);
    EXPECT_FALSE(barrier.check(tick(5, {{1, self, 1}}), 0.0).ready);
    EXPECT_TRUE(barrier.check(tick(5, {{1, self, 1}}), 1.0).ready);
    EXPECT_FALSE(barrier.check(tick(6, {{1, self, 1}}), 1.0).ready);
    EXPECT_FALSE(barrier.check(tick(6, {{1, self, 1}}), 1.4).ready);
    EXPECT_TRUE(barrier.check(tick(6, {{1, self, 1}}), 1.5).ready);
}

TEST(LockstepBarrier, MessagesAreHandedOverBySendingTickThenSenderThenArrival)
{
    // The transport's order, which today's runs are byte-identical with; the delivery core
    // then orders by (sender, seq) itself.
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(3, 4, 1));
    barrier.arrived(from(1, 4, 9));
    barrier.arrived(from(2, 3, 5));
    barrier.arrived(from(1, 4, 2));
    barrier.arrived(from(0, 4, 7));
    EXPECT_EQ(ids(barrier.take_sent_before(5)), (Ids{{2, 3, 5}, {0, 4, 7}, {1, 4, 9}, {1, 4, 2}, {3, 4, 1}}));
}

TEST(LockstepBarrier, MessagesOfTheSteppedTickOrLaterWaitForTheirOwnTick)
{
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(1, 4, 0));
    barrier.arrived(from(1, 5, 1));
    barrier.arrived(from(2, 6, 0));
    EXPECT_EQ(ids(barrier.take_sent_before(5)), (Ids{{1, 4, 0}}));
    EXPECT_EQ(barrier.held(), 2u);
    EXPECT_EQ(ids(barrier.take_sent_before(6)), (Ids{{1, 5, 1}}));
    EXPECT_EQ(barrier.held(), 1u);
}

TEST(LockstepBarrier, HandedOverMessagesAreForgotten)
{
    LockstepBarrier barrier(self, give_up_s);
    barrier.arrived(from(1, 4, 0));
    EXPECT_EQ(barrier.take_sent_before(5).size(), 1u);
    EXPECT_TRUE(barrier.take_sent_before(5).empty());
    EXPECT_EQ(barrier.held(), 0u);
}

TEST(LockstepBarrier, MessagesThatArriveAfterTheBarrierGaveUpGoWithTheNextTick)
{
    LockstepBarrier barrier(self, give_up_s);
    const auto announced = tick(5, {{1, self, 1}});
    EXPECT_FALSE(barrier.check(announced, 0.0).ready);
    EXPECT_TRUE(barrier.check(announced, give_up_s).ready);
    EXPECT_TRUE(barrier.take_sent_before(5).empty());

    barrier.arrived(from(1, 4, 0)); // late
    barrier.arrived(from(1, 5, 1));
    EXPECT_TRUE(barrier.check(tick(6, {{1, self, 1}}), 1.0).ready);
    EXPECT_EQ(ids(barrier.take_sent_before(6)), (Ids{{1, 4, 0}, {1, 5, 1}}));
}

} // namespace
} // namespace swarm::node
