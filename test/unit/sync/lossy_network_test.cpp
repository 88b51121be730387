// The sync protocol over a network that delays, queues and loses (node/net): it must still
// converge, and every transaction must still reach every chain.
#include "swarm_fixture.hpp"

namespace swarm::sync::test {
namespace {

CommConfig lossy(double loss)
{
    CommConfig c = ideal_network();
    c.setup_delay = 0.5;
    c.latency = 0.2;
    c.jitter = 0.4;
    c.bandwidth = 20000.0;
    c.queue = 16384.0;
    c.loss = loss;
    return c;
}

SyncParams sealing_until(chain::TimestampMs t)
{
    SyncParams p;
    p.seal_until = t;
    return p;
}

bool on_chain(const chain::BlockTree& tree, const chain::Transaction& tx)
{
    for (chain::BlockNumber n = 1; n <= tree.height(); ++n)
        for (const auto& t : tree.find(*tree.canonical(n))->transactions)
            if (t == tx)
                return true;
    return false;
}

std::size_t total_lost(const Swarm& swarm)
{
    std::size_t lost = 0;
    for (const auto& per_robot : swarm.network_reports)
        for (const auto& r : per_robot)
            lost += r.lost;
    return lost;
}

TEST(LossyNetwork, EightRobotsOnALineLosingAFifthOfTheirMessagesStillConvergeOnOneChain)
{
    Swarm swarm(8, 1, sealing_until(120'000), line(), 0, lossy(0.2));
    swarm.run_until(1200);
    EXPECT_GT(total_lost(swarm), 300u) << "the network really lost messages";
    // Lost blocks come back through beacons and catch-up requests.
    ASSERT_TRUE(swarm.settle(swarm.all(), 200)) << "heads differ 20 s after sealing stopped";
    EXPECT_GE(swarm.nodes[0].tree().height(), 30u);
}

TEST(LossyNetwork, ATransactionStillReachesEveryChainWhenAThirdOfTheMessagesAreLost)
{
    Swarm swarm(6, 3, sealing_until(200'000), line(), 0, lossy(0.3));
    swarm.run_until(20);
    const auto tx = swarm.nodes[5].submit(chain::ConfirmFire{0});
    swarm.run_until(2000);
    // Each catch-up round trip may lose its request or its answer (half the rounds at 30 %).
    ASSERT_TRUE(swarm.settle(swarm.all(), 600));
    for (const auto& node : swarm.nodes)
        EXPECT_TRUE(on_chain(node.tree(), tx)) << "robot " << node.id();
}

TEST(LossyNetwork, WithoutLossTheDelayedNetworkIsStillExactlyReproducible)
{
    const auto heads = [] {
        Swarm swarm(5, 4, sealing_until(60'000), line(), 3, lossy(0.0));
        swarm.run_until(700);
        std::vector<chain::Hash> out;
        for (const auto& n : swarm.nodes)
            out.push_back(n.tree().head_hash());
        return out;
    };
    EXPECT_EQ(heads(), heads());
}

} // namespace
} // namespace swarm::sync::test
