#pragma once
// The lockstep barrier of the DDS node (README, "Time"): the transport underneath the delivery
// core must be lossless and take one tick, and DDS only promises lossless. So a node holds tick k
// back until every chain message its peers sent to it during tick k−1 is here, by the counts the
// world relays with tick k (each actuation carries its sender's counts).
//
// Pure: fed the tick announcements, the chain messages as they come off the wire and the wall
// time as an argument; no DDS, no clock, no threads. What the network then does to the messages
// is the delivery core's business (node/net/delivery.hpp), not this one's.
#include "common/robot_io.hpp"
#include "node/sync/messages.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace swarm::node {

/// How many chain messages `sender` sent to `receiver` during one tick.
struct ChainCount {
    RobotId sender = 0;
    RobotId receiver = 0;
    std::uint32_t count = 0;
    friend bool operator==(const ChainCount&, const ChainCount&) = default;
};

/// The world's swarm/tick, as far as a node's loop needs it.
struct TickAnnouncement {
    Tick tick = 0;
    bool final_tick = false;
    /// What every robot that answered tick − 1 (and is alive) sent in it, for every receiver. A
    /// robot that was declared dead or did not answer has no counts, so nobody waits for it.
    std::vector<ChainCount> chain_counts;
    /// Per robot id: not declared dead. A restarted node reads its own (issue 10).
    std::vector<bool> alive;
    friend bool operator==(const TickAnnouncement&, const TickAnnouncement&) = default;
};

class LockstepBarrier {
public:
    /// `give_up_after_s`: wall seconds a tick waits for missing messages before it goes on
    /// without them (see `check`).
    LockstepBarrier(RobotId self, double give_up_after_s);

    /// A chain message addressed to this robot came off the wire: any sending tick, any order.
    void arrived(sync::ChainMessage message);

    /// The senders whose messages of tick `announced.tick` − 1 to this robot are not all here
    /// yet, in the announcement's order. None at tick 0.
    [[nodiscard]] std::vector<RobotId> missing(const TickAnnouncement& announced) const;

    struct Verdict {
        bool ready = false;
        /// Ready without these senders' missing messages: the tick waited `give_up_after_s`.
        std::vector<RobotId> gave_up_on;
    };
    /// Whether the announced tick may be stepped now (`now_s`: wall seconds, any fixed epoch).
    /// A peer killed right after acknowledging a tick takes its unsent messages with it, and the
    /// barrier would wait for them forever; so a tick that has waited `give_up_after_s` since it
    /// was first checked goes on without them and names the senders, for the log. That happens
    /// only when a process dies (a run is then not reproducible anyway).
    [[nodiscard]] Verdict check(const TickAnnouncement& announced, double now_s);

    /// Hands over, and forgets, every message sent before tick `k` (also late ones of older
    /// ticks): by sending tick, then sender, each sender's in arrival order. The delivery core
    /// orders them its own way; this order is the transport's, kept for byte-identical runs.
    [[nodiscard]] std::vector<sync::ChainMessage> take_sent_before(Tick k);

    /// Messages held, of any tick.
    [[nodiscard]] std::size_t held() const;

private:
    RobotId m_self;
    double m_give_up_after_s;
    /// By (sending tick, sender), each in arrival order.
    std::map<std::pair<Tick, RobotId>, std::vector<sync::ChainMessage>> m_held;
    /// The tick the barrier is waiting on, and since when.
    std::optional<std::pair<Tick, double>> m_waiting_since;
};

} // namespace swarm::node
