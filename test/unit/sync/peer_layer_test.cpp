// The peer layer under the chain node's protocols (node/sync/peer_layer.hpp), on its own: what it
// admits and why it refuses, in an order that does not depend on the delivery order; the outbox
// numbered by receiver; neighbours met and known hashes.
#include "node/sync/peer_layer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace swarm::sync {
namespace {

ChainMessage from(RobotId sender, Tick tick, std::uint32_t seq, RobotId receiver = 0)
{
    return ChainMessage{sender, receiver, tick, seq, Status{}};
}

std::vector<std::pair<RobotId, std::uint32_t>> keys(const std::vector<const ChainMessage*>& admitted)
{
    std::vector<std::pair<RobotId, std::uint32_t>> out;
    for (const auto* m : admitted)
        out.emplace_back(m->sender, m->seq);
    return out;
}

TEST(PeerLayer, AdmitsOnlyMessagesFromRobotsLinkedAtTheirSendingTickAndSaysWhyNot)
{
    PeerLayer peers(0, 4, PeerParams{});
    peers.begin(5, {1, 2});
    peers.begin(6, {2, 3});
    const std::vector<ChainMessage> inbox{
        from(1, 5, 0),    // linked at 5
        from(3, 5, 0),    // not linked at 5
        from(2, 6, 0),    // linked at 6
        from(1, 4, 1),    // before the history
        from(9, 6, 0),    // no robot of the swarm
        from(2, 6, 1, 3), // addressed to robot 3
        from(0, 6, 0),    // from itself
    };
    std::vector<StepReport::Rejected> dropped;
    const auto admitted = peers.admit(inbox, dropped);
    EXPECT_EQ(keys(admitted), (std::vector<std::pair<RobotId, std::uint32_t>>{{1, 0}, {2, 0}}));
    std::vector<std::pair<RobotId, DropReason>> why;
    for (const auto& d : dropped)
        why.emplace_back(d.sender, d.reason);
    EXPECT_EQ(why, (std::vector<std::pair<RobotId, DropReason>>{{0, DropReason::misaddressed},
                                                                {1, DropReason::not_linked},
                                                                {2, DropReason::misaddressed},
                                                                {3, DropReason::not_linked},
                                                                {9, DropReason::unknown_sender}}));
}

TEST(PeerLayer, TheOrderIsBySenderAndSeqWhateverTheDeliveryOrder)
{
    PeerLayer peers(0, 4, PeerParams{});
    peers.begin(1, {1, 2, 3});
    std::vector<ChainMessage> inbox{from(3, 1, 2), from(1, 1, 7), from(2, 1, 0), from(1, 1, 3), from(3, 1, 1)};
    std::vector<StepReport::Rejected> dropped;
    const auto expected = keys(peers.admit(inbox, dropped));
    EXPECT_EQ(expected, (std::vector<std::pair<RobotId, std::uint32_t>>{{1, 3}, {1, 7}, {2, 0}, {3, 1}, {3, 2}}));
    std::reverse(inbox.begin(), inbox.end());
    EXPECT_EQ(keys(peers.admit(inbox, dropped)), expected);
    EXPECT_TRUE(dropped.empty());
}

TEST(PeerLayer, APeerOverItsShareOfATickIsAFlood)
{
    PeerLayer peers(0, 3, PeerParams{1024, 2, 64});
    peers.begin(1, {1, 2});
    const std::vector<ChainMessage> inbox{from(1, 1, 0), from(1, 1, 1), from(1, 1, 2), from(2, 1, 0)};
    std::vector<StepReport::Rejected> dropped;
    EXPECT_EQ(keys(peers.admit(inbox, dropped)),
              (std::vector<std::pair<RobotId, std::uint32_t>>{{1, 0}, {1, 1}, {2, 0}}));
    ASSERT_EQ(dropped.size(), 1u);
    EXPECT_EQ(dropped[0].reason, DropReason::flood);
    EXPECT_EQ(dropped[0].detail, "over 2");
}

TEST(PeerLayer, TheOutboxGoesToNeighboursOnlyByReceiverWithOneSeqCountAcrossTicks)
{
    PeerLayer peers(1, 4, PeerParams{});
    peers.begin(7, {3, 0, 3, 1}); // unsorted, a duplicate and itself: left out
    EXPECT_EQ(peers.neighbours(), (std::vector<RobotId>{0, 3}));
    peers.send(3, Status{});
    peers.send(2, Status{}); // no neighbour: nothing
    peers.send(0, Status{});
    peers.send(3, Blocks{});
    const auto out = peers.end();
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(std::tuple(out[0].receiver, out[0].seq, out[0].payload.index()), std::tuple(0u, 0u, 0u));
    EXPECT_EQ(std::tuple(out[1].receiver, out[1].seq, out[1].payload.index()), std::tuple(3u, 1u, 0u));
    EXPECT_EQ(std::tuple(out[2].receiver, out[2].seq, out[2].payload.index()), std::tuple(3u, 2u, 4u));
    for (const auto& m : out)
        EXPECT_EQ(std::tuple(m.sender, m.tick), std::tuple(1u, Tick{7}));
    const auto told = peers.tell_neighbours(Status{});
    ASSERT_EQ(told.size(), 2u);
    EXPECT_EQ(told[0].seq, 3u) << "after the step's own";
    EXPECT_EQ(told[1].seq, 4u);
}

TEST(PeerLayer, ANeighbourIsMetInTheFirstTickItIsLinkedAndKnownHashesStayWithThePeer)
{
    PeerLayer peers(0, 3, PeerParams{});
    peers.begin(1, {1});
    EXPECT_TRUE(peers.met(1));
    EXPECT_FALSE(peers.met(2)) << "no neighbour";
    peers.end();
    peers.begin(2, {1, 2});
    EXPECT_FALSE(peers.met(1)) << "linked in the previous step";
    EXPECT_TRUE(peers.met(2));
    const chain::Hash h{1};
    peers.known(1).insert(h);
    EXPECT_TRUE(peers.known(1).contains(h));
    EXPECT_FALSE(peers.known(2).contains(h));
}

} // namespace
} // namespace swarm::sync
