#pragma once
// N sync nodes on a toy in-memory bus: what j sends during tick k is in i's hands at the start
// of tick k+1, and i's delivery core (node/net, the same one the robots use) plays the network:
// with the ideal model, delivered iff i and j are linked in the link mask of tick k (docs/network.md).
// Link masks are a function of the tick. The bus checks the node's side of the contract on every
// message (sender, a peer as receiver, increasing seq).
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/net/delivery.hpp"
#include "node/sync/sync_node.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <vector>

namespace swarm::sync::test {

inline constexpr chain::TimestampMs tick_ms = 100;

/// Robot `i`'s key in every test (derive_robot_key is deterministic).
inline chain::KeyPair robot_key(RobotId i) { return chain::derive_robot_key(42, i).value(); }
/// A key that is not in the genesis.
inline chain::KeyPair outsider_key() { return chain::derive_robot_key(43, 0).value(); }

inline chain::Genesis swarm_genesis(std::size_t n)
{
    std::vector<chain::PublicKey> keys;
    for (RobotId i = 0; i < n; ++i)
        keys.push_back(robot_key(i).public_key());
    return chain::make_genesis(1, 2000, keys, chain::ContractParams{});
}

/// The original delivery rule: one tick, nothing lost (config/comm/ideal.yaml).
inline CommConfig ideal_network()
{
    CommConfig c;
    c.setup_delay = c.latency = c.jitter = c.bandwidth = c.loss = 0.0;
    return c;
}

/// Whether robots a and b (a != b) are linked during tick k.
using Links = std::function<bool(RobotId a, RobotId b, Tick k)>;

inline Links line()
{
    return [](RobotId a, RobotId b, Tick) { return a + 1 == b || b + 1 == a; };
}
inline Links full()
{
    return [](RobotId, RobotId, Tick) { return true; };
}
/// Everyone linked before `split` and from `merge` on; in between only within a group.
inline Links partitions(std::set<RobotId> group, Tick split, Tick merge)
{
    return [group = std::move(group), split, merge](RobotId a, RobotId b, Tick k) {
        return k < split || k >= merge || group.count(a) == group.count(b);
    };
}

class Swarm {
public:
    /// `shuffle_seed` only changes the order in which each inbox is handed over.
    explicit Swarm(std::size_t n, std::uint64_t seed = 1, SyncParams params = {}, Links l = full(),
                   std::uint64_t shuffle_seed = 0, CommConfig network = ideal_network())
        : links(std::move(l)), genesis(swarm_genesis(n)), m_shuffle(shuffle_seed, 99)
    {
        params.link_history = std::max(params.link_history, net::Delivery::max_transit_ticks(network, 0.1) + 2);
        for (RobotId i = 0; i < n; ++i) {
            nodes.emplace_back(genesis, i, n, robot_key(i), Rng(seed, rng_stream::sealer_base + i), params);
            m_network.emplace_back(network, 0.1, seed, i, n);
        }
        reports.resize(n);
        network_reports.resize(n);
    }

    std::vector<RobotId> neighbours(RobotId i, Tick k) const
    {
        std::vector<RobotId> out;
        for (RobotId j = 0; j < nodes.size(); ++j)
            if (j != i && links(std::min(i, j), std::max(i, j), k))
                out.push_back(j);
        return out;
    }

    /// Runs tick `tick` on every node, then advances `tick`.
    void step()
    {
        const Tick k = tick;
        std::vector<ChainMessage> next;
        for (RobotId i = 0; i < nodes.size(); ++i) {
            std::vector<ChainMessage> arrived;
            for (const auto& m : m_in_flight)
                if (m.receiver == i)
                    arrived.push_back(m);
            auto delivery = m_network[i].step(k, neighbours(i, k), std::move(arrived));
            network_reports[i].push_back(delivery.report);
            auto inbox = std::move(delivery.delivered);
            // "Any order": the node must sort; a seeded shuffle proves it does.
            for (std::size_t j = inbox.size(); j > 1; --j)
                std::swap(inbox[j - 1], inbox[m_shuffle.below(j)]);
            if (tamper)
                tamper(k, i, inbox);
            const auto nbrs = delivery.peers;
            StepReport report;
            auto out = nodes[i].step(k, k * tick_ms, nbrs, std::move(inbox), report);
            for (const auto& m : out) {
                if (m.sender != i || m.tick != k || !std::binary_search(nbrs.begin(), nbrs.end(), m.receiver) ||
                    (m_last_seq.count(i) && m.seq <= m_last_seq[i]))
                    ADD_FAILURE() << "node " << i << " broke the outbox contract at tick " << k;
                m_last_seq[i] = m.seq;
            }
            if (report.messages_out != out.size())
                ADD_FAILURE() << "messages_out of node " << i << " at tick " << k;
            reports[i].push_back(std::move(report));
            sent.insert(sent.end(), out.begin(), out.end());
            next.insert(next.end(), std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
        }
        m_in_flight = std::move(next);
        ++tick;
    }

    void run_until(Tick end)
    {
        while (tick < end)
            step();
    }

    /// Steps until every node of `who` has the same head, at most `max_ticks`; true if they do.
    bool settle(const std::vector<RobotId>& who, Tick max_ticks)
    {
        for (Tick t = 0; t <= max_ticks; ++t) {
            if (heads_equal(who))
                return true;
            step();
        }
        return heads_equal(who);
    }

    bool heads_equal(const std::vector<RobotId>& who) const
    {
        for (auto i : who)
            if (nodes[i].tree().head_hash() != nodes[who.front()].tree().head_hash())
                return false;
        return true;
    }

    std::vector<RobotId> all() const
    {
        std::vector<RobotId> v(nodes.size());
        for (RobotId i = 0; i < v.size(); ++i)
            v[i] = i;
        return v;
    }

    Links links;
    chain::Genesis genesis;
    std::vector<SyncNode> nodes;
    /// Called on each inbox just before it is handed over: tests add forged messages here.
    std::function<void(Tick, RobotId, std::vector<ChainMessage>&)> tamper;
    std::vector<ChainMessage> sent;                                ///< every message, in sending order
    std::vector<std::vector<StepReport>> reports;                  ///< [robot][tick]
    std::vector<std::vector<net::DeliveryReport>> network_reports; ///< [robot][tick]
    Tick tick = 0;

private:
    std::vector<net::Delivery> m_network;  // one per receiver
    std::vector<ChainMessage> m_in_flight; // sent during tick − 1
    std::map<RobotId, std::uint32_t> m_last_seq;
    Rng m_shuffle;
};

} // namespace swarm::sync::test
