#pragma once
// The delivery core: when, and whether, a chain message sent over a link reaches its receiver
// (docs/network.md). One instance per receiving robot, pure and seeded, so
// that every bus that feeds it — the DDS node, the in-process runner, the unit tests' toy bus —
// delivers the same messages at the same ticks, byte for byte.
//
// The transports underneath are lossless and take one tick: a message sent during tick s is in
// the receiver's hands at the start of tick s+1 (DDS reliable + the lockstep barrier; the
// in-process bus by construction). This core then plays the network between the two robots:
//
//   link set-up   a link carries chain messages only after `setup_delay` of unbroken contact
//                 (a peer handshake); only then are the two robots each other's peers;
//   bandwidth     per directed link, a FIFO of the messages' encoded bytes drained at
//                 `bandwidth` bytes per sim second, at most `queue` bytes waiting;
//   latency       + a uniform jitter in [0, jitter] per message, in order (one stream per link);
//   loss          each message independently with probability `loss`;
//   link breaks   whatever is still in flight when the contact breaks is lost, the queue empties.
//
// The `ideal` profile (all zero, unlimited bandwidth) is exactly the original rule: delivered at
// the start of tick s+1 iff the two robots were linked in the link mask of tick s.
#include "common/rng.hpp"
#include "config/scenario.hpp"
#include "node/sync/messages.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace swarm::net {

/// The bytes a message occupies on a link: the chain's canonical encoding of its payload plus a
/// fixed header (sender, receiver, tick, sequence, kind).
[[nodiscard]] std::size_t encoded_size(const sync::ChainMessage& message);

/// What the network did to this robot's incoming messages during one step, for the event log.
struct DeliveryReport {
    std::size_t lost = 0;     ///< dropped by the loss draw
    std::size_t cut = 0;      ///< in flight when the link broke, or sent over a link that was not up
    std::size_t overflow = 0; ///< the link's queue was full
    bool empty() const { return lost == 0 && cut == 0 && overflow == 0; }
};

class Delivery {
public:
    Delivery(const CommConfig& model, double tick_s, std::uint64_t seed, RobotId self, std::size_t robots);

    struct Step {
        std::vector<sync::ChainMessage> delivered; ///< in (sender, seq) order
        std::vector<RobotId> peers;                ///< established links of this tick, sorted
        DeliveryReport report;
    };

    /// Tick `k` begins. `links`: this robot's links in the link mask of tick k. `arrived`: the
    /// messages addressed to this robot that the transport brought since the last step (sent
    /// during tick k−1; any order). Returns what the network delivers at the start of tick k and
    /// the robots this one may talk to during tick k.
    [[nodiscard]] Step step(Tick k, const std::vector<RobotId>& links, std::vector<sync::ChainMessage> arrived);

    /// Ticks a message can spend between its sending and its delivery (at most): how far back a
    /// receiver must remember its links to judge a sender.
    [[nodiscard]] static Tick max_transit_ticks(const CommConfig& model, double tick_s);
    /// The least and the most ticks a message, direct (direct()) or not, spends in transit: without
    /// jitter or queueing (at least 1), and with the most of both.
    [[nodiscard]] static std::pair<Tick, Tick> transit_ticks(const CommConfig& model, double tick_s, bool direct);
    /// A message a node writes straight to its peer (the local trigger's countdown): it takes the
    /// model's direct latency and jitter, and arrives in order with the link's other direct ones.
    [[nodiscard]] static bool direct(const sync::ChainMessage& message);

private:
    struct InFlight {
        Tick due = 0;
        sync::ChainMessage message;
    };
    /// The directed link from one sender to this robot.
    // Times in integer microseconds of sim time: exact, so every bus computes the same ticks.
    struct Link {
        explicit Link(Rng r) : rng(r) {}
        std::optional<Tick> up_since;            ///< first tick of the current contact
        std::int64_t busy_until_us = 0;          ///< when the link has sent everything queued
        std::int64_t last_arrival_us = 0;        ///< messages arrive in order
        std::int64_t last_direct_arrival_us = 0; ///< and direct ones in their own order
        std::vector<InFlight> in_flight;         ///< in sending order
        Rng rng;
    };

    Link& link(RobotId sender);
    bool established(const Link& link, Tick k) const;
    void schedule(Link& link, sync::ChainMessage message, DeliveryReport& report);
    void break_link(Link& link, DeliveryReport& report);

    CommConfig m_model;
    std::int64_t m_tick_us;
    Tick m_setup_ticks;
    std::uint64_t m_seed;
    RobotId m_self;
    std::size_t m_robots;
    std::map<RobotId, Link> m_links; ///< every sender ever in contact; ordered, so steps are deterministic
};

} // namespace swarm::net
