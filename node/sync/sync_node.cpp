#include "node/sync/sync_node.hpp"

#include "node/chain/fork_choice.hpp"
#include "node/chain/transaction.hpp"

#include <algorithm>
#include <tuple>
#include <type_traits>

namespace swarm::sync {

namespace {

// A payload's canonical bytes, to order messages that agree on everything else. Two payloads
// have the same bytes only when they are equal.
chain::Bytes content(const Payload& payload)
{
    chain::Encoder out;
    std::visit(
        [&](const auto& p) {
            using P = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<P, Status>) {
                out.fixed(p.head);
                out.u64(p.height);
                out.u64(p.total_difficulty);
            } else if constexpr (std::is_same_v<P, NewBlock>) {
                out.bytes(chain::encode(p.block));
            } else if constexpr (std::is_same_v<P, NewTransaction>) {
                out.bytes(chain::encode(p.tx));
            } else if constexpr (std::is_same_v<P, GetBlocks>) {
                out.count(p.locator.size());
                for (const Hash& h : p.locator)
                    out.fixed(h);
                out.u32(p.max_blocks);
            } else if constexpr (std::is_same_v<P, Blocks>) {
                out.count(p.blocks.size());
                for (const Block& b : p.blocks)
                    out.bytes(chain::encode(b));
            } else if constexpr (std::is_same_v<P, AttestationRequest>) {
                out.u32(p.fire);
                out.fixed(p.subject);
            } else if constexpr (std::is_same_v<P, AttestationAnswer>) {
                out.bytes(chain::attestation_payload(0, p.attestation));
                out.fixed(p.attestation.signature);
            } else {
                static_assert(std::is_same_v<P, Countdown>);
                out.bytes(countdown_payload(0, p)); // every field but the signatures
                out.fixed(p.signature);
                for (const auto& h : p.holders)
                    out.fixed(h.signature);
            }
        },
        payload);
    return out.take();
}

} // namespace

std::string_view to_string(DropReason r)
{
    switch (r) {
    case DropReason::not_linked: return "not_linked";
    case DropReason::misaddressed: return "misaddressed";
    case DropReason::unknown_sender: return "unknown_sender";
    case DropReason::flood: return "flood";
    case DropReason::invalid_block: return "invalid_block";
    case DropReason::invalid_transaction: return "invalid_transaction";
    case DropReason::unsolicited: return "unsolicited";
    case DropReason::invalid_attestation: return "invalid_attestation";
    case DropReason::invalid_countdown: return "invalid_countdown";
    }
    return "unknown";
}

std::string to_string(const RestoreFailure& f)
{
    std::string out = "stored block " + std::to_string(f.index + 1) + " was " + std::string(chain::to_string(f.status));
    if (f.rejection)
        out += " (" + chain::to_string(*f.rejection) + ")";
    return out;
}

SyncNode::SyncNode(const chain::Genesis& genesis, RobotId self, std::size_t robots, chain::KeyPair key, Rng rng,
                   SyncParams params)
    : m_genesis(genesis), m_self(self), m_robots(robots), m_key(std::move(key)), m_params(params), m_tree(genesis),
      m_schedule(genesis, m_key.address(), rng),
      m_peers(robots, Peer{std::nullopt, std::nullopt, KnownSet(params.known_per_peer)})
{
    m_schedule.on_head(m_tree.head().header, m_tree.recent_sealers(m_tree.head_hash()));
}

std::vector<ChainMessage> SyncNode::step(Tick tick, chain::TimestampMs now, const std::vector<RobotId>& neighbours,
                                         std::vector<ChainMessage> inbox, StepReport& report)
{
    report = StepReport{};
    report.messages_in = inbox.size();
    m_countdowns.clear();
    m_tick = tick;
    m_now = now;

    // The caller promises sorted ids of robots other than this one; a wrong list must not make
    // the node address itself or a robot that does not exist.
    m_neighbours.clear();
    for (const RobotId n : neighbours)
        if (n != m_self && n < m_robots)
            m_neighbours.push_back(n);
    std::sort(m_neighbours.begin(), m_neighbours.end());
    m_neighbours.erase(std::unique(m_neighbours.begin(), m_neighbours.end()), m_neighbours.end());

    // This tick's set joins the history first: in realtime mode a message may be stamped with
    // the receiver's current tick, and is then checked against the latest link mask.
    m_history.emplace_back(tick, m_neighbours);
    while (m_history.size() > 1 && tick - m_history.front().first > m_params.link_history)
        m_history.pop_front();

    receive(inbox, report);
    advance_time(report);

    // After the inbox, not before: an answer sent while the link still stood is still an answer.
    // Requests only ever go to neighbours, so only last step's can be outstanding.
    for (const RobotId p : m_previous_neighbours)
        if (!is_neighbour(p))
            m_peers[p].requested_at.reset();

    for (auto& tx : m_submitted) {
        relay_transaction(chain::tx_hash(tx), tx);
        report.sent.push_back(std::move(tx));
    }
    m_submitted.clear();
    if (m_attestations_wanted) {
        for (const RobotId n : m_neighbours)
            send(n, AttestationRequest{*m_attestations_wanted, m_key.address()});
        m_attestations_asked.insert(*m_attestations_wanted);
        m_attestations_wanted.reset();
    }

    seal_if_due(report);
    // Last, so that a greeting or beacon names the head this step ended on.
    greet_and_beacon(tick);
    m_previous_neighbours = m_neighbours;

    std::vector<ChainMessage> out;
    for (auto& [to, payloads] : m_outbox)
        for (auto& payload : payloads)
            out.push_back(ChainMessage{m_self, to, tick, m_seq++, std::move(payload)});
    m_outbox.clear();
    report.messages_out = out.size();
    return out;
}

void SyncNode::receive(const std::vector<ChainMessage>& inbox, StepReport& report)
{
    // Messages are processed in (sender id, sender sequence) order. The rest of
    // the key only orders duplicated (sender, seq) pairs, which an honest sender never produces,
    // independently of the delivery order: down to the payload's content, since two such
    // messages may differ in nothing else (found by test/fuzz/sync_node). Pointers are sorted,
    // not the messages.
    std::vector<const ChainMessage*> order;
    order.reserve(inbox.size());
    for (const ChainMessage& msg : inbox)
        order.push_back(&msg);
    std::sort(order.begin(), order.end(), [](const ChainMessage* a, const ChainMessage* b) {
        const auto ka = std::tuple(a->sender, a->seq, a->receiver, a->tick, a->payload.index());
        const auto kb = std::tuple(b->sender, b->seq, b->receiver, b->tick, b->payload.index());
        if (ka != kb)
            return ka < kb;
        return content(a->payload) < content(b->payload);
    });
    std::map<RobotId, std::size_t> per_sender;
    for (const ChainMessage* msg : order) {
        if (const auto reason = admit(*msg, per_sender)) {
            std::string detail;
            switch (*reason) {
            case DropReason::misaddressed: detail = "receiver " + std::to_string(msg->receiver); break;
            case DropReason::not_linked: detail = "tick " + std::to_string(msg->tick); break;
            case DropReason::flood: detail = "over " + std::to_string(m_params.max_inbox_per_peer); break;
            default: break;
            }
            report.dropped.push_back({msg->sender, *reason, std::move(detail)});
            continue;
        }
        const RobotId from = msg->sender;
        std::visit(
            [&](const auto& p) {
                using P = std::decay_t<decltype(p)>;
                if constexpr (std::is_same_v<P, Status>)
                    on_status(from, p);
                else if constexpr (std::is_same_v<P, NewBlock>)
                    on_new_block(from, p.block, report);
                else if constexpr (std::is_same_v<P, NewTransaction>)
                    on_new_transaction(from, p.tx, report);
                else if constexpr (std::is_same_v<P, GetBlocks>)
                    on_get_blocks(from, p);
                else if constexpr (std::is_same_v<P, Blocks>)
                    on_blocks(from, p, report);
                else if constexpr (std::is_same_v<P, AttestationRequest>)
                    on_attestation_request(from, p);
                else if constexpr (std::is_same_v<P, AttestationAnswer>)
                    on_attestation(from, p.attestation, report);
                else if (!verify(p, m_genesis))
                    report.dropped.push_back({from, DropReason::invalid_countdown, {}});
                else
                    m_countdowns.emplace_back(from, p); // the trigger's to judge (RobotNode)
            },
            msg->payload);
    }
}

std::vector<ChainMessage> SyncNode::tell_neighbours(const Payload& payload)
{
    std::vector<ChainMessage> out;
    for (const RobotId n : m_neighbours)
        out.push_back(ChainMessage{m_self, n, m_tick, m_seq++, payload});
    return out;
}

std::vector<ChainMessage> SyncNode::tell_neighbours(Countdown countdown)
{
    sign(countdown, m_genesis.chain_id, m_key);
    return tell_neighbours(Payload{std::move(countdown)});
}

chain::Transaction SyncNode::submit(const chain::Call& call)
{
    // The next nonce after the head's and after our own still pending in the pool (several
    // calls may wait for one block).
    std::uint64_t nonce = m_tree.head_state().nonce(m_key.address());
    while (m_pool.contains(m_key.address(), nonce))
        ++nonce;
    for (const auto& tx : m_submitted)
        nonce = std::max(nonce, tx.nonce + 1);
    chain::Transaction tx;
    tx.nonce = nonce;
    tx.call = call;
    chain::sign(tx, m_genesis.chain_id, m_key);
    // The nonce is at least the head's and not one of ours waiting, so the pool can refuse it
    // only when full (sender_full, pool_full). It is reported and relayed all the same: a
    // neighbour with room pools it and can seal it.
    (void)m_pool.add(tx, m_tree.head_state());
    m_submitted.push_back(tx);
    return tx;
}

std::optional<RestoreFailure> SyncNode::restore(const std::vector<Block>& blocks)
{
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        // At its own timestamp: the tree took it when its clock had reached that, so it is not
        // held as a future block now. Parents come first, so none is an orphan either.
        const auto result = m_tree.add(blocks[i], blocks[i].header.timestamp);
        if (result.status != chain::AddStatus::accepted)
            return RestoreFailure{i, result.status, result.rejection};
    }
    m_schedule.on_head(m_tree.head().header, m_tree.recent_sealers(m_tree.head_hash()));
    m_resyncing = true;
    return std::nullopt;
}

std::optional<DropReason> SyncNode::admit(const ChainMessage& msg, std::map<RobotId, std::size_t>& per_sender) const
{
    if (msg.receiver != m_self || msg.sender == m_self)
        return DropReason::misaddressed;
    if (msg.sender >= m_robots)
        return DropReason::unknown_sender;
    // The delivery rule (docs/network.md): only a robot linked to us during the tick it sent in may talk to
    // us; anything else is a stale, replayed or forged message.
    if (!linked_at(msg.sender, msg.tick))
        return DropReason::not_linked;
    if (++per_sender[msg.sender] > m_params.max_inbox_per_peer)
        return DropReason::flood;
    return std::nullopt;
}

bool SyncNode::linked_at(RobotId peer, Tick tick) const
{
    for (auto it = m_history.rbegin(); it != m_history.rend(); ++it)
        if (it->first == tick)
            return std::binary_search(it->second.begin(), it->second.end(), peer);
    return false;
}

bool SyncNode::is_neighbour(RobotId peer) const
{
    return std::binary_search(m_neighbours.begin(), m_neighbours.end(), peer);
}

void SyncNode::send(RobotId to, Payload payload)
{
    if (is_neighbour(to))
        m_outbox[to].push_back(std::move(payload));
}

void SyncNode::request_attestations(chain::FireId fire) { m_attestations_wanted = fire; }

std::vector<chain::Attestation> SyncNode::attestations(chain::FireId fire, chain::TimestampMs since) const
{
    std::vector<chain::Attestation> out;
    for (auto it = m_attestations.lower_bound({fire, chain::Address{}});
         it != m_attestations.end() && it->first.first == fire; ++it)
        if (it->second.time_ms >= since)
            out.push_back(it->second);
    return out;
}

void SyncNode::on_attestation_request(RobotId from, const AttestationRequest& request)
{
    // Only what this robot's own sensor shows: a neighbour it does not see gets no answer.
    const auto seen = m_sightings.find(from);
    if (seen == m_sightings.end())
        return;
    chain::Attestation a;
    a.fire = request.fire;
    a.subject = request.subject;
    a.time_ms = m_now;
    a.subject_at = seen->second;
    chain::sign(a, m_genesis.chain_id, m_key);
    send(from, AttestationAnswer{a});
}

void SyncNode::on_attestation(RobotId from, const chain::Attestation& attestation, StepReport& report)
{
    if (attestation.subject != m_key.address() || !m_attestations_asked.contains(attestation.fire)) {
        report.dropped.push_back({from, DropReason::unsolicited, {}});
        return;
    }
    if (attestation.attester == m_key.address() || !chain::verify(attestation, m_genesis)) {
        report.dropped.push_back({from, DropReason::invalid_attestation, {}});
        return;
    }
    auto& kept = m_attestations[{attestation.fire, attestation.attester}];
    if (attestation.time_ms >= kept.time_ms)
        kept = attestation;
}

void SyncNode::on_status(RobotId from, const Status& status)
{
    Peer& peer = m_peers[from];
    peer.status = status;
    peer.known.insert(status.head);
    if (ahead_of_us(status) && !m_tree.contains(status.head))
        request_blocks(from, std::nullopt);
    else
        m_resyncing = false; // a restarted node is not behind this neighbour: it may seal again
}

void SyncNode::on_new_block(RobotId from, const Block& block, StepReport& report)
{
    const chain::HashedBlock hashed(block);
    m_peers[from].known.insert(hashed.hash());
    on_add(m_tree.add(hashed, m_now, from), hashed.hash(), block, from, Origin::relay, report);
}

void SyncNode::on_new_transaction(RobotId from, const Transaction& tx, StepReport& report)
{
    if (const auto error = chain::check(tx, m_genesis)) {
        report.dropped.push_back({from, DropReason::invalid_transaction, std::string(chain::to_string(*error))});
        return;
    }
    const Hash hash = chain::tx_hash(tx);
    m_peers[from].known.insert(hash);
    // Duplicate and stale are normal in a relaying mesh, a full pool is our limit: none of them
    // is the peer's fault, and none is relayed (geth's txpool drops them the same way).
    if (const auto refused = m_pool.add(tx, m_tree.head_state())) {
        if (*refused == chain::PoolError::sender_full || *refused == chain::PoolError::pool_full)
            ++report.pool_refused[*refused]; // a sender or the swarm over the pool's limits: spam shows here
        return;
    }
    relay_transaction(hash, tx);
}

void SyncNode::on_get_blocks(RobotId from, const GetBlocks& request)
{
    // geth's locator answer: the first hash we hold on our canonical chain is the fork point
    // (genesis always is, for a peer of this swarm).
    std::optional<chain::BlockNumber> fork_point;
    for (const Hash& hash : request.locator) {
        const Block* block = m_tree.find(hash);
        if (block && m_tree.canonical(block->header.number) == hash) {
            fork_point = block->header.number;
            break;
        }
    }
    Blocks answer;
    if (fork_point) {
        const std::size_t limit = std::min<std::size_t>(request.max_blocks, m_params.batch_blocks);
        Peer& peer = m_peers[from];
        for (chain::BlockNumber n = *fork_point + 1; n <= m_tree.height() && answer.blocks.size() < limit; ++n) {
            const Hash hash = *m_tree.canonical(n);
            answer.blocks.push_back(*m_tree.find(hash));
            peer.known.insert(hash);
        }
    }
    // Answered also when empty, so that the requester's outstanding request ends now.
    send(from, std::move(answer));
}

void SyncNode::on_blocks(RobotId from, const Blocks& answer, StepReport& report)
{
    Peer& peer = m_peers[from];
    if (!peer.requested_at) {
        report.dropped.push_back({from, DropReason::unsolicited, "no request outstanding"});
        return;
    }
    peer.requested_at.reset();
    std::optional<Hash> last;
    for (const Block& block : answer.blocks) {
        const chain::HashedBlock hashed(block);
        peer.known.insert(hashed.hash());
        on_add(m_tree.add(hashed, m_now, from), hashed.hash(), block, from, Origin::catch_up, report);
        last = hashed.hash();
    }
    // An empty answer means the peer has nothing after our locator: wait for its next beacon.
    if (answer.blocks.empty() || !peer.status || !ahead_of_us(*peer.status) || m_tree.contains(peer.status->head))
        return;
    // Resume after the last block of this batch: on a fork our own canonical locator would name
    // the same fork point again and bring back the same batch.
    request_blocks(from, m_tree.contains(*last) ? last : std::nullopt);
}

void SyncNode::on_add(const chain::AddResult& result, const Hash& hash, const Block& block, RobotId sender,
                      Origin origin, StepReport& report)
{
    switch (result.status) {
    case chain::AddStatus::accepted: {
        const auto [first, fresh] = m_sealed_at.try_emplace(std::pair(block.header.parent, block.header.sealer), hash);
        if (!fresh && first->second != hash)
            report.equivocations.push_back({block.header.sealer, block.header.number});
        if (result.head_change)
            on_head_change(*result.head_change, report);
        // Catch-up batches are not relayed block by block: the neighbours learn the new head
        // from our beacons and fetch what they miss in batches of their own.
        if (origin != Origin::catch_up)
            relay_block(hash, block);
        break;
    }
    case chain::AddStatus::orphan:
        if (origin != Origin::catch_up)
            request_blocks(sender, std::nullopt);
        break;
    case chain::AddStatus::invalid:
        report.dropped.push_back({sender, DropReason::invalid_block,
                                  result.rejection ? chain::to_string(*result.rejection) : std::string("invalid")});
        break;
    case chain::AddStatus::future: // the tree holds it, and its sender, until its time
    case chain::AddStatus::duplicate: break;
    }
}

void SyncNode::on_head_change(const chain::HeadChange& change, StepReport& report)
{
    m_pool.on_head_change(change.abandoned, m_tree.head_state());
    m_schedule.on_head(m_tree.head().header, m_tree.recent_sealers(m_tree.head_hash()));
    report.head_changes.push_back({change.new_head, change.new_height, change.reorg()});
    for (const Hash& hash : change.added) {
        const Block* block = m_tree.find(hash);
        const auto* receipts = m_tree.receipts_of(hash);
        for (std::size_t i = 0; block && receipts && i < receipts->size(); ++i) {
            const auto& r = (*receipts)[i];
            if (r.from == m_key.address() && r.error)
                report.reverted.push_back({r.nonce, block->transactions[i].call, *r.error});
        }
    }
    // A reorg must not lose a confirmation: the abandoned transactions go back to the pool and
    // out again, to the neighbours that never had them (a merging partition's other side).
    for (const Transaction& tx : change.abandoned)
        if (m_pool.contains(tx.from, tx.nonce))
            relay_transaction(chain::tx_hash(tx), tx);
}

void SyncNode::advance_time(StepReport& report)
{
    for (const auto& released : m_tree.on_time(m_now))
        on_add(released.result, released.hash, released.block, released.from, Origin::timed, report);
}

void SyncNode::seal_if_due(StepReport& report)
{
    const auto at = m_schedule.seal_time();
    if (!at || *at > m_now || m_now >= m_params.seal_until || m_resyncing)
        return;
    const Block& head = m_tree.head();
    const Block block =
        chain::build_block(m_genesis, head.header, m_tree.head_hash(), m_tree.head_state(),
                           m_pool.executable(m_tree.head_state(), chain::max_block_transactions), m_now, m_key);
    const chain::HashedBlock hashed(block);
    const auto result = m_tree.add(hashed, m_now, m_self);
    if (result.status != chain::AddStatus::accepted)
        return;
    report.sealed.push_back(hashed.hash());
    if (result.head_change)
        on_head_change(*result.head_change, report);
    relay_block(hashed.hash(), block);
}

void SyncNode::greet_and_beacon(Tick tick)
{
    // Staggered by id, so that the swarm's beacons spread over the interval.
    const bool beacon = m_params.status_interval != 0 && (tick + m_self) % m_params.status_interval == 0;
    for (const RobotId n : m_neighbours) {
        const bool met = !std::binary_search(m_previous_neighbours.begin(), m_previous_neighbours.end(), n);
        if (met || beacon)
            send(n, own_status());
        if (!met)
            continue;
        // A robot we just met may have missed our pending transactions while it was away.
        Peer& peer = m_peers[n];
        std::size_t handed = 0;
        for (const Transaction& tx : m_pool.executable(m_tree.head_state(), chain::max_block_transactions)) {
            if (handed >= m_params.max_pool_on_meet)
                break;
            const Hash hash = chain::tx_hash(tx);
            if (peer.known.contains(hash))
                continue;
            send(n, NewTransaction{tx});
            peer.known.insert(hash);
            ++handed;
        }
    }
}

bool SyncNode::ahead_of_us(const Status& status) const
{
    return chain::better_head(chain::HeadRank<Hash>{status.total_difficulty, status.height, status.head},
                              chain::HeadRank<Hash>{m_tree.total_difficulty(), m_tree.height(), m_tree.head_hash()});
}

std::vector<Hash> SyncNode::locator(const std::optional<Hash>& resume) const
{
    // geth's block locator: dense near the head, exponentially sparse below, genesis last, so a
    // peer finds the fork point in O(log height) hashes.
    std::vector<Hash> out;
    if (resume)
        out.push_back(*resume);
    const chain::BlockNumber height = m_tree.height();
    for (chain::BlockNumber back = 0; back < height; back = back == 0 ? 1 : back * 2)
        out.push_back(*m_tree.canonical(height - back));
    out.push_back(*m_tree.canonical(0));
    return out;
}

void SyncNode::request_blocks(RobotId peer_id, const std::optional<Hash>& resume)
{
    if (!is_neighbour(peer_id))
        return;
    Peer& peer = m_peers[peer_id];
    if (peer.requested_at && m_tick < *peer.requested_at + m_params.request_timeout)
        return;
    peer.requested_at = m_tick;
    send(peer_id, GetBlocks{locator(resume), m_params.batch_blocks});
}

void SyncNode::relay_block(const Hash& hash, const Block& block)
{
    for (const RobotId n : m_neighbours) {
        Peer& peer = m_peers[n];
        if (peer.known.contains(hash))
            continue;
        send(n, NewBlock{block});
        peer.known.insert(hash);
    }
}

void SyncNode::relay_transaction(const Hash& hash, const Transaction& tx)
{
    for (const RobotId n : m_neighbours) {
        Peer& peer = m_peers[n];
        if (peer.known.contains(hash))
            continue;
        send(n, NewTransaction{tx});
        peer.known.insert(hash);
    }
}

Status SyncNode::own_status() const { return Status{m_tree.head_hash(), m_tree.height(), m_tree.total_difficulty()}; }

} // namespace swarm::sync
