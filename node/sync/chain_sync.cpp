#include "node/sync/chain_sync.hpp"

#include "node/chain/fork_choice.hpp"
#include "node/chain/transaction.hpp"

#include <algorithm>

namespace swarm::sync {

std::string to_string(const RestoreFailure& f)
{
    std::string out = "stored block " + std::to_string(f.index + 1) + " was " + std::string(chain::to_string(f.status));
    if (f.rejection)
        out += " (" + chain::to_string(*f.rejection) + ")";
    return out;
}

ChainSync::ChainSync(const chain::Genesis& genesis, const chain::Address& self, std::size_t robots, Rng rng,
                     ChainSyncParams params)
    : m_params(params), m_self(self), m_tree(genesis), m_schedule(genesis, self, rng), m_peers(robots)
{
    m_schedule.on_head(m_tree.head().header, m_tree.recent_sealers(m_tree.head_hash()));
}

void ChainSync::after_inbox(StepContext& c, StepReport& report)
{
    for (const auto& released : m_tree.on_time(c.now))
        on_add(c, released.result, released.hash, released.block, released.from, Origin::timed, report);

    // After the inbox, not before: an answer sent while the link still stood is still an answer.
    // Requests only ever go to neighbours, so only last step's can be outstanding.
    for (const RobotId p : c.peers.previous_neighbours())
        if (!c.peers.is_neighbour(p))
            m_peers[p].requested_at.reset();

    for (auto& tx : m_submitted) {
        relay(c, chain::tx_hash(tx), [&] { return Payload{NewTransaction{tx}}; });
        report.sent.push_back(std::move(tx));
    }
    m_submitted.clear();
}

chain::Transaction ChainSync::submit(const chain::Genesis& genesis, const chain::KeyPair& key, const chain::Call& call)
{
    // The next nonce after the head's and after our own still pending in the pool (several
    // calls may wait for one block).
    std::uint64_t nonce = m_tree.head_state().nonce(key.address());
    while (m_pool.contains(key.address(), nonce))
        ++nonce;
    for (const auto& tx : m_submitted)
        nonce = std::max(nonce, tx.nonce + 1);
    chain::Transaction tx;
    tx.nonce = nonce;
    tx.call = call;
    chain::sign(tx, genesis.chain_id, key);
    // The nonce is at least the head's and not one of ours waiting, so the pool can refuse it
    // only when full (sender_full, pool_full). It is reported and relayed all the same: a
    // neighbour with room pools it and can seal it.
    (void)m_pool.add(tx, m_tree.head_state());
    m_submitted.push_back(tx);
    return tx;
}

std::optional<RestoreFailure> ChainSync::restore(const std::vector<Block>& blocks)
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

void ChainSync::on(StepContext& c, RobotId from, const Status& status, StepReport&)
{
    Peer& peer = m_peers[from];
    peer.status = status;
    c.peers.known(from).insert(status.head);
    if (ahead_of_us(status) && !m_tree.contains(status.head))
        request_blocks(c, from, std::nullopt);
    else
        m_resyncing = false; // a restarted node is not behind this neighbour: it may seal again
}

void ChainSync::on(StepContext& c, RobotId from, const NewBlock& m, StepReport& report)
{
    const chain::HashedBlock hashed(m.block);
    c.peers.known(from).insert(hashed.hash());
    on_add(c, m_tree.add(hashed, c.now, from), hashed.hash(), m.block, from, Origin::relay, report);
}

void ChainSync::on(StepContext& c, RobotId from, const NewTransaction& m, StepReport& report)
{
    const Transaction& tx = m.tx;
    if (const auto error = chain::check(tx, c.genesis)) {
        report.dropped.push_back({from, DropReason::invalid_transaction, std::string(chain::to_string(*error))});
        return;
    }
    const Hash hash = chain::tx_hash(tx);
    c.peers.known(from).insert(hash);
    // Duplicate and stale are normal in a relaying mesh, a full pool is our limit: none of them
    // is the peer's fault, and none is relayed (geth's txpool drops them the same way).
    if (const auto refused = m_pool.add(tx, m_tree.head_state())) {
        if (*refused == chain::PoolError::sender_full || *refused == chain::PoolError::pool_full)
            ++report.pool_refused[*refused]; // a sender or the swarm over the pool's limits: spam shows here
        return;
    }
    relay(c, hash, [&] { return Payload{NewTransaction{tx}}; });
}

void ChainSync::on(StepContext& c, RobotId from, const GetBlocks& request, StepReport&)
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
        auto& known = c.peers.known(from);
        for (chain::BlockNumber n = *fork_point + 1; n <= m_tree.height() && answer.blocks.size() < limit; ++n) {
            const Hash hash = *m_tree.canonical(n);
            answer.blocks.push_back(*m_tree.find(hash));
            known.insert(hash);
        }
    }
    // Answered also when empty, so that the requester's outstanding request ends now.
    c.peers.send(from, std::move(answer));
}

void ChainSync::on(StepContext& c, RobotId from, const Blocks& answer, StepReport& report)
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
        c.peers.known(from).insert(hashed.hash());
        on_add(c, m_tree.add(hashed, c.now, from), hashed.hash(), block, from, Origin::catch_up, report);
        last = hashed.hash();
    }
    // An empty answer means the peer has nothing after our locator: wait for its next beacon.
    if (answer.blocks.empty() || !peer.status || !ahead_of_us(*peer.status) || m_tree.contains(peer.status->head))
        return;
    // Resume after the last block of this batch: on a fork our own canonical locator would name
    // the same fork point again and bring back the same batch.
    request_blocks(c, from, m_tree.contains(*last) ? last : std::nullopt);
}

void ChainSync::on_add(StepContext& c, const chain::AddResult& result, const Hash& hash, const Block& block,
                       RobotId sender, Origin origin, StepReport& report)
{
    switch (result.status) {
    case chain::AddStatus::accepted: {
        const auto [first, fresh] = m_sealed_at.try_emplace(std::pair(block.header.parent, block.header.sealer), hash);
        if (!fresh && first->second != hash)
            report.equivocations.push_back({block.header.sealer, block.header.number});
        if (result.head_change)
            on_head_change(c, *result.head_change, report);
        // Catch-up batches are not relayed block by block: the neighbours learn the new head
        // from our beacons and fetch what they miss in batches of their own.
        if (origin != Origin::catch_up)
            relay(c, hash, [&] { return Payload{NewBlock{block}}; });
        break;
    }
    case chain::AddStatus::orphan:
        if (origin != Origin::catch_up)
            request_blocks(c, sender, std::nullopt);
        break;
    case chain::AddStatus::invalid:
        report.dropped.push_back({sender, DropReason::invalid_block,
                                  result.rejection ? chain::to_string(*result.rejection) : std::string("invalid")});
        break;
    case chain::AddStatus::future: // the tree holds it, and its sender, until its time
    case chain::AddStatus::duplicate: break;
    }
}

void ChainSync::on_head_change(StepContext& c, const chain::HeadChange& change, StepReport& report)
{
    m_pool.on_head_change(change.abandoned, m_tree.head_state());
    m_schedule.on_head(m_tree.head().header, m_tree.recent_sealers(m_tree.head_hash()));
    report.head_changes.push_back({change.new_head, change.new_height, change.reorg()});
    for (const Hash& hash : change.added) {
        const Block* block = m_tree.find(hash);
        const auto* receipts = m_tree.receipts_of(hash);
        for (std::size_t i = 0; block && receipts && i < receipts->size(); ++i) {
            const auto& r = (*receipts)[i];
            if (r.from == m_self && r.error)
                report.reverted.push_back({r.nonce, block->transactions[i].call, *r.error});
        }
    }
    // A reorg must not lose a confirmation: the abandoned transactions go back to the pool and
    // out again, to the neighbours that never had them (a merging partition's other side).
    for (const Transaction& tx : change.abandoned)
        if (m_pool.contains(tx.from, tx.nonce))
            relay(c, chain::tx_hash(tx), [&] { return Payload{NewTransaction{tx}}; });
}

void ChainSync::seal_and_beacon(StepContext& c, StepReport& report)
{
    const auto at = m_schedule.seal_time();
    if (at && *at <= c.now && c.now < m_params.seal_until && !m_resyncing) {
        const Block& head = m_tree.head();
        const Block block =
            chain::build_block(c.genesis, head.header, m_tree.head_hash(), m_tree.head_state(),
                               m_pool.executable(m_tree.head_state(), chain::max_block_transactions), c.now, c.key);
        const chain::HashedBlock hashed(block);
        const auto result = m_tree.add(hashed, c.now, c.peers.self());
        if (result.status == chain::AddStatus::accepted) {
            report.sealed.push_back(hashed.hash());
            if (result.head_change)
                on_head_change(c, *result.head_change, report);
            relay(c, hashed.hash(), [&] { return Payload{NewBlock{block}}; });
        }
    }

    // Staggered by id, so that the swarm's beacons spread over the interval.
    const Tick tick = c.peers.tick();
    const bool beacon = m_params.status_interval != 0 && (tick + c.peers.self()) % m_params.status_interval == 0;
    for (const RobotId n : c.peers.neighbours()) {
        const bool met = c.peers.met(n);
        if (met || beacon)
            c.peers.send(n, own_status());
        if (!met)
            continue;
        // A robot we just met may have missed our pending transactions while it was away.
        auto& known = c.peers.known(n);
        std::size_t handed = 0;
        for (const Transaction& tx : m_pool.executable(m_tree.head_state(), chain::max_block_transactions)) {
            if (handed >= m_params.max_pool_on_meet)
                break;
            const Hash hash = chain::tx_hash(tx);
            if (known.contains(hash))
                continue;
            c.peers.send(n, NewTransaction{tx});
            known.insert(hash);
            ++handed;
        }
    }
}

bool ChainSync::ahead_of_us(const Status& status) const
{
    return chain::better_head(chain::HeadRank<Hash>{status.total_difficulty, status.height, status.head},
                              chain::HeadRank<Hash>{m_tree.total_difficulty(), m_tree.height(), m_tree.head_hash()});
}

std::vector<Hash> ChainSync::locator(const std::optional<Hash>& resume) const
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

void ChainSync::request_blocks(StepContext& c, RobotId peer_id, const std::optional<Hash>& resume)
{
    if (!c.peers.is_neighbour(peer_id))
        return;
    Peer& peer = m_peers[peer_id];
    if (peer.requested_at && c.peers.tick() < *peer.requested_at + m_params.request_timeout)
        return;
    peer.requested_at = c.peers.tick();
    c.peers.send(peer_id, GetBlocks{locator(resume), m_params.batch_blocks});
}

template <class MakePayload> void ChainSync::relay(StepContext& c, const Hash& hash, const MakePayload& make)
{
    std::optional<Payload> payload; // a block is copied only for a neighbour that lacks it
    for (const RobotId n : c.peers.neighbours()) {
        auto& known = c.peers.known(n);
        if (known.contains(hash))
            continue;
        if (!payload)
            payload = make();
        c.peers.send(n, *payload);
        known.insert(hash);
    }
}

Status ChainSync::own_status() const { return Status{m_tree.head_hash(), m_tree.height(), m_tree.total_difficulty()}; }

} // namespace swarm::sync
