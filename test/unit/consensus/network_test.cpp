// N chain nodes in one test, no DDS: random delivery orders and delays, partitions and merges.
// Holds Clique's behaviour that shapes the paper's timings: connected nodes converge; a group
// of at most floor(N/2) sealers seals at most one block per member, then stalls, and on merge
// is reorganised into the majority chain, its transactions included again.
#include "chain_fixture.hpp"
#include "node/chain/tx_pool.hpp"

#include <functional>
#include <map>
#include <set>
#include <variant>

namespace swarm::chain::test {
namespace {

constexpr TimestampMs tick_ms = 100;

struct SimNode {
    SimNode(const Genesis& g, const KeyPair& k, std::uint64_t seed, std::size_t index)
        : key(k), tree(g), schedule(g, k.address(), Rng(seed, rng_stream::sealer_base + index))
    {
        follow_head();
    }
    void follow_head() { schedule.on_head(tree.head().header, tree.recent_sealers(tree.head_hash())); }
    void on_result(const AddResult& r)
    {
        if (r.head_change) {
            pool.on_head_change(r.head_change->abandoned, tree.head_state());
            follow_head();
        }
    }

    KeyPair key;
    BlockTree tree;
    TxPool pool;
    SealingSchedule schedule;
    std::vector<Hash> sealed; ///< blocks this node sealed
};

using Payload = std::variant<Block, Transaction>;

/// A message bus with random delays (1..max_delay ticks) and random delivery order among
/// messages due in the same tick. A message is delivered only if the link still exists.
class Network : public ChainFixture {
public:
    Network(std::size_t n, std::uint64_t seed, TimestampMs max_delay_ticks)
        : ChainFixture(n), m_rng(seed, 7), m_max_delay(max_delay_ticks)
    {
        for (std::size_t i = 0; i < n; ++i)
            nodes.emplace_back(genesis, sealer(i), seed, i);
        linked = [](std::size_t, std::size_t, TimestampMs) { return true; };
    }

    void send(std::size_t from, const Payload& p, TimestampMs now)
    {
        for (std::size_t to = 0; to < nodes.size(); ++to)
            if (to != from && linked(from, to, now))
                m_queue.emplace(std::make_pair(now + tick_ms * (1 + m_rng.below(m_max_delay)), m_rng.next_u64()),
                                std::make_pair(to, p));
    }

    void deliver(std::size_t to, const Payload& p, TimestampMs now)
    {
        auto& node = nodes[to];
        if (const auto* b = std::get_if<Block>(&p)) {
            node.on_result(node.tree.add(*b, now));
        } else {
            // A relaying mesh delivers duplicates and stale transactions; the pool refusing
            // them is the behaviour under test, not a failure of the network.
            const auto& tx = std::get<Transaction>(p);
            (void)node.pool.add(tx, node.tree.head_state());
        }
    }

    /// A link that appears makes both ends exchange everything (a stand-in for the sync
    /// protocol, which is not part of the chain library).
    void exchange_on_new_links(TimestampMs now)
    {
        for (std::size_t i = 0; i < nodes.size(); ++i)
            for (std::size_t j = i + 1; j < nodes.size(); ++j) {
                const bool up = linked(i, j, now);
                if (up && !m_was_linked[{i, j}]) {
                    for (auto [a, b] : {std::pair{i, j}, std::pair{j, i}}) {
                        for (BlockNumber k = 1; k <= nodes[a].tree.height(); ++k)
                            deliver(b, *nodes[a].tree.find(*nodes[a].tree.canonical(k)), now);
                        for (const auto& tx : nodes[a].pool.executable(nodes[a].tree.head_state(), 1000))
                            deliver(b, tx, now);
                    }
                }
                m_was_linked[{i, j}] = up;
            }
    }

    void step(TimestampMs now)
    {
        exchange_on_new_links(now);
        while (!m_queue.empty() && m_queue.begin()->first.first <= now) {
            auto [to, p] = m_queue.begin()->second;
            m_queue.erase(m_queue.begin());
            deliver(to, p, now);
        }
        for (auto& node : nodes)
            for (const auto& r : node.tree.on_time(now))
                node.on_result(r.result);
        if (!sealing)
            return;
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            auto& node = nodes[i];
            const auto at = node.schedule.seal_time();
            if (!at || *at > now)
                continue;
            const auto& head = node.tree.head();
            const auto block = build_block(genesis, head.header, node.tree.head_hash(), node.tree.head_state(),
                                           node.pool.executable(node.tree.head_state(), 100), now, node.key);
            node.sealed.push_back(block_hash(block));
            node.on_result(node.tree.add(block, now));
            send(i, block, now);
        }
    }

    void run(TimestampMs from, TimestampMs to)
    {
        for (TimestampMs t = from; t < to; t += tick_ms)
            step(t);
    }

    bool all_heads_equal(const std::vector<std::size_t>& who) const
    {
        for (auto i : who)
            if (nodes[i].tree.head_hash() != nodes[who[0]].tree.head_hash())
                return false;
        return true;
    }

    std::vector<SimNode> nodes;
    std::function<bool(std::size_t, std::size_t, TimestampMs)> linked;
    bool sealing = true;

private:
    Rng m_rng;
    TimestampMs m_max_delay;
    std::multimap<std::pair<TimestampMs, std::uint64_t>, std::pair<std::size_t, Payload>> m_queue;
    std::map<std::pair<std::size_t, std::size_t>, bool> m_was_linked;
};

std::vector<std::size_t> all(std::size_t n)
{
    std::vector<std::size_t> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = i;
    return v;
}

TEST(Network, ConnectedNodesConvergeOnOneHeadWhateverTheDeliveryOrder)
{
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        Network net(7, seed, 8);
        net.run(0, 120'000);
        net.sealing = false;
        net.run(120'000, 125'000);
        EXPECT_TRUE(net.all_heads_equal(all(7))) << "seed " << seed;
        const auto& tree = net.nodes[0].tree;
        EXPECT_GE(tree.height(), 40u) << "about one block per 2 s period";
        std::set<Address> sealers;
        for (BlockNumber k = 1; k <= tree.height(); ++k)
            sealers.insert(tree.find(*tree.canonical(k))->header.sealer);
        EXPECT_GE(sealers.size(), 4u) << "blocks come from several sealers";
    }
}

TEST(Network, AMinorityPartitionSealsAtMostOneBlockPerMemberStallsAndIsReorganisedOnMerge)
{
    constexpr TimestampMs split = 10'000, merge = 60'000;
    const std::set<std::size_t> minority = {0, 1}; // floor(5/2) = 2 sealers
    Network net(5, 11, 3);
    net.linked = [&](std::size_t a, std::size_t b, TimestampMs now) {
        return now < split || now >= merge || minority.count(a) == minority.count(b);
    };
    net.run(0, split);
    ASSERT_TRUE(net.all_heads_equal(all(5)));
    const auto split_height = net.nodes[0].tree.height();
    // A transaction sent inside the minority right after the split.
    const auto t = net.tx(0, 0);
    ASSERT_EQ(net.nodes[0].pool.add(t, net.nodes[0].tree.head_state()), std::nullopt);
    net.send(0, t, split);

    net.run(split, merge);
    for (auto i : minority) {
        EXPECT_LE(net.nodes[i].tree.height(), split_height + minority.size()) << "node " << i;
        std::size_t sealed_in_partition = 0;
        for (const auto& h : net.nodes[i].sealed)
            if (net.nodes[i].tree.find(h)->header.timestamp >= split)
                ++sealed_in_partition;
        EXPECT_LE(sealed_in_partition, 1u) << "node " << i << " sealed more than one block in the minority";
    }
    const auto& minority_tree = net.nodes[0].tree;
    bool included_in_minority = false;
    for (BlockNumber k = split_height + 1; k <= minority_tree.height(); ++k)
        for (const auto& tx : minority_tree.find(*minority_tree.canonical(k))->transactions)
            included_in_minority |= tx == t;
    ASSERT_TRUE(included_in_minority) << "precondition: the minority included the transaction";
    EXPECT_GE(net.nodes[2].tree.height(), split_height + 15) << "the majority keeps sealing";
    EXPECT_FALSE(net.nodes[2].tree.head_state().nonce(net.sealer(0).address()) > 0);

    const auto majority_head = net.nodes[2].tree.head_hash();
    net.run(merge, merge + 200); // one exchange
    EXPECT_TRUE(net.nodes[0].tree.contains(majority_head));
    net.run(merge + 200, merge + 60'000);
    net.sealing = false;
    net.run(merge + 60'000, merge + 65'000);
    EXPECT_TRUE(net.all_heads_equal(all(5)));
    EXPECT_EQ(net.nodes[0].tree.head_state().nonce(net.sealer(0).address()), 1u)
        << "the abandoned transaction was included again in the majority chain";
    EXPECT_EQ(net.nodes[3].tree.head_state().contract().fire_count(), 1u);
}

TEST(Network, TheSameInputsGiveTheSameBlockHashes)
{
    // Sealer 0 is cut off, so every fifth block is out of turn and the wiggles (drawn from the
    // seed) decide who seals it.
    auto run = [](std::uint64_t seed) {
        Network net(5, seed, 5);
        net.linked = [](std::size_t a, std::size_t b, TimestampMs) { return a != 0 && b != 0; };
        net.run(0, 40'000);
        return net.nodes[1].tree.head_hash();
    };
    EXPECT_EQ(run(4), run(4));
    EXPECT_NE(run(4), run(5)) << "another seed, other wiggles, other blocks";
}

} // namespace
} // namespace swarm::chain::test
