#pragma once
// The layer under every protocol of a robot's chain node: which robots are its neighbours now and
// were at each recent tick (the delivery rule's link history), which messages of the inbox are
// admitted and in what order, what each peer is known to have, and the outbox with its sequence
// numbers. The protocols (chain sync, attestation, countdown) speak through it and see only
// admitted messages.
#include "node/sync/known_set.hpp"
#include "node/sync/messages.hpp"
#include "node/sync/step_report.hpp"

#include <cstddef>
#include <deque>
#include <map>
#include <utility>
#include <vector>

namespace swarm::sync {

struct PeerParams {
    std::size_t known_per_peer = 1024;   ///< hashes remembered per peer (sent to or heard from)
    std::size_t max_inbox_per_peer = 64; ///< messages processed per peer per tick; the rest dropped
    Tick link_history = 64;              ///< ticks of own neighbour sets kept to check senders
};

class PeerLayer {
public:
    /// `robots`: the swarm size (valid peer ids are [0, robots), `self` aside).
    PeerLayer(RobotId self, std::size_t robots, PeerParams params);

    /// Tick `tick` begins with `neighbours` (robots linked to this one in its link mask; others'
    /// ids, duplicates and this robot's own are left out), which join the link history.
    void begin(Tick tick, const std::vector<RobotId>& neighbours);
    /// The admitted messages of `inbox`, in processing order: by (sender, seq), then by
    /// everything else down to the payload's content, so that the order never depends on the
    /// delivery order. The refused ones, with their reasons, go to `dropped`.
    std::vector<const ChainMessage*> admit(const std::vector<ChainMessage>& inbox,
                                           std::vector<StepReport::Rejected>& dropped) const;

    /// Queues `payload` for `to` in this tick; nothing when `to` is no neighbour now.
    void send(RobotId to, Payload payload);
    /// The tick's queued messages, by receiver and then in the order they were queued, numbered;
    /// the tick's neighbours become the previous ones.
    std::vector<ChainMessage> end();
    /// `payload` to every neighbour of the tick, after end() (its seqs follow).
    std::vector<ChainMessage> tell_neighbours(const Payload& payload);

    const std::vector<RobotId>& neighbours() const { return m_neighbours; }
    bool is_neighbour(RobotId peer) const;
    /// A neighbour now that was none at the previous step.
    bool met(RobotId peer) const;
    /// The previous step's neighbours (before end(): of the step before this one).
    const std::vector<RobotId>& previous_neighbours() const { return m_previous; }
    /// The hashes `peer` sent this robot or was sent by it.
    KnownSet& known(RobotId peer) { return m_known[peer]; }
    Tick tick() const { return m_tick; }
    RobotId self() const { return m_self; }

private:
    std::optional<DropReason> refuse(const ChainMessage& msg, std::map<RobotId, std::size_t>& per_sender) const;
    bool linked_at(RobotId peer, Tick tick) const;

    RobotId m_self;
    std::size_t m_robots;
    PeerParams m_params;
    std::vector<KnownSet> m_known;                               // by robot id
    std::deque<std::pair<Tick, std::vector<RobotId>>> m_history; // own neighbour sets, oldest first
    std::vector<RobotId> m_neighbours;                           // this tick's, sorted
    std::vector<RobotId> m_previous;                             // the last step's, sorted
    std::map<RobotId, std::vector<Payload>> m_outbox;            // this step's, by receiver
    Tick m_tick = 0;
    std::uint32_t m_seq = 0;
};

} // namespace swarm::sync
