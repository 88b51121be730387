// Fuzz target: the sync protocol's pure core (node/sync/sync_node). Robot 0 of a swarm of four
// runs up to 64 ticks; the input says, tick by tick, who is linked to it, what arrives (any
// sender, receiver, sending tick, sequence and payload: status beacons, blocks and block batches
// taken from real honest runs (two chains that fork at genesis), mutated or not, transactions,
// block requests) and whether its controller submits a call. Invariants:
// - the outbox contract: every message from robot 0, stamped with the tick, to a robot linked in
//   that tick (never itself, never an id outside the swarm), ordered by receiver, seq strictly
//   increasing over the run; the report counts what came in and went out;
// - the head is the top of the canonical chain, never stamped beyond now + future tolerance, and
//   the report's last head change names it;
// - every canonical block passes check() and validate_clique() on its parent, their difficulties
//   sum to the total difficulty, and every pooled executable transaction passes check() (the
//   node never accepts what its validators refuse);
// - the same inputs with every inbox in reverse order give the same messages and the same head
//   (messages are processed in (sender, seq) order, whatever the delivery order).
#include "fuzz_check.hpp"

#include "common/rng.hpp"
#include "node/chain/block.hpp"
#include "node/chain/clique.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/chain/transaction.hpp"
#include "node/sync/sync_node.hpp"
#include "node/trigger/trigger.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace swarm::fuzz {
namespace {

using namespace swarm::sync;
namespace ch = swarm::chain;

constexpr std::size_t robots = 4;
constexpr ch::TimestampMs tick_ms = 100;
constexpr std::size_t max_ticks = 64;

const std::vector<ch::KeyPair>& keys()
{
    static const std::vector<ch::KeyPair> k = [] {
        std::vector<ch::KeyPair> out;
        for (RobotId i = 0; i < robots; ++i)
            out.push_back(ch::derive_robot_key(42, i).value());
        out.push_back(ch::derive_robot_key(43, 0).value()); // an outsider
        return out;
    }();
    return k;
}

const ch::Genesis& genesis()
{
    static const ch::Genesis g = [] {
        std::vector<ch::PublicKey> pub;
        for (RobotId i = 0; i < robots; ++i)
            pub.push_back(keys()[i].public_key());
        return ch::make_genesis(1, 2000, pub, ch::ContractParams{});
    }();
    return g;
}

// What the honest runs produced, for the input to pick from.
struct Material {
    std::vector<ch::Block> blocks; // in the order they were first sent
    std::vector<ch::Transaction> txs;
    std::vector<ch::Hash> hashes; // of the blocks, and genesis
};

// Four honest nodes for `ticks` ticks, linked as `linked` says; the robots' controllers report a
// fire, confirm it and arrive at fixed ticks. Collects every block and transaction sent.
void honest_run(Material& m, bool (*linked)(RobotId, RobotId), Tick ticks)
{
    std::vector<SyncNode> nodes;
    for (RobotId i = 0; i < robots; ++i)
        nodes.emplace_back(genesis(), i, robots, keys()[i], Rng(7, rng_stream::sealer_base + i));
    std::vector<std::vector<ChainMessage>> inbox(robots);
    std::set<ch::Hash> seen;
    for (Tick k = 0; k < ticks; ++k) {
        if (k == 5)
            (void)nodes[1].submit(ch::ReportFire{ch::Location{100, -200}});
        if (k == 30 || k == 40)
            (void)nodes[k == 30 ? 2 : 3].submit(ch::ConfirmFire{0});
        if (k == 60)
            (void)nodes[1].submit(ch::ConfirmArrival{0});
        std::vector<std::vector<ChainMessage>> next(robots);
        for (RobotId i = 0; i < robots; ++i) {
            std::vector<RobotId> nbrs;
            for (RobotId j = 0; j < robots; ++j)
                if (j != i && linked(i, j))
                    nbrs.push_back(j);
            StepReport report;
            for (auto& msg : nodes[i].step(k, k * tick_ms, nbrs, std::move(inbox[i]), report)) {
                const auto add = [&](const ch::Block& b) {
                    if (seen.insert(ch::block_hash(b)).second)
                        m.blocks.push_back(b);
                };
                if (const auto* nb = std::get_if<NewBlock>(&msg.payload))
                    add(nb->block);
                else if (const auto* bs = std::get_if<Blocks>(&msg.payload))
                    std::for_each(bs->blocks.begin(), bs->blocks.end(), add);
                else if (const auto* nt = std::get_if<NewTransaction>(&msg.payload))
                    if (std::find(m.txs.begin(), m.txs.end(), nt->tx) == m.txs.end())
                        m.txs.push_back(nt->tx);
                next[msg.receiver].push_back(std::move(msg));
            }
        }
        inbox = std::move(next);
    }
}

const Material& material()
{
    static const Material m = [] {
        Material out;
        honest_run(
            out, [](RobotId, RobotId) { return true; }, 300);
        // Robots 2 and 3 alone: a chain of their own from genesis, a fork of the first.
        honest_run(
            out, [](RobotId a, RobotId b) { return (a >= 2) == (b >= 2); }, 200);
        for (const auto& b : out.blocks)
            out.hashes.push_back(ch::block_hash(b));
        out.hashes.push_back(ch::BlockTree(genesis()).head_hash());
        return out;
    }();
    return m;
}

template <std::size_t N> void flip_one_bit(FuzzedDataProvider& in, std::array<std::uint8_t, N>& a)
{
    const auto bit = in.ConsumeIntegralInRange<std::size_t>(0, 8 * N - 1);
    a[bit / 8] = static_cast<std::uint8_t>(a[bit / 8] ^ (1u << (bit % 8)));
}

ch::Hash some_hash(FuzzedDataProvider& in)
{
    const auto& h = material().hashes;
    if (in.ConsumeBool())
        return h[in.ConsumeIntegralInRange<std::size_t>(0, h.size() - 1)];
    ch::Hash out{};
    const auto b = in.ConsumeBytes<std::uint8_t>(out.size());
    std::copy(b.begin(), b.end(), out.begin());
    return out;
}

ch::Block some_block(FuzzedDataProvider& in)
{
    const auto& bs = material().blocks;
    ch::Block b = bs[in.ConsumeIntegralInRange<std::size_t>(0, bs.size() - 1)];
    switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 1: flip_one_bit(in, b.seal); break;
    case 2: b.header.timestamp = in.ConsumeIntegral<ch::TimestampMs>(); break;
    case 3: b.header.difficulty = in.ConsumeIntegralInRange<std::uint32_t>(0, 3); break;
    case 4:
        // Re-sealed by a genesis key after a change: a well-signed block that may break a rule.
        b.header.timestamp = in.ConsumeIntegralInRange<ch::TimestampMs>(0, max_ticks * tick_ms + 5000);
        b.header.difficulty = in.ConsumeIntegralInRange<std::uint32_t>(1, 2);
        ch::seal(b, keys()[in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1)]);
        break;
    case 5:
        if (!b.transactions.empty())
            b.transactions.pop_back();
        break;
    default: break;
    }
    return b;
}

/// An attestation of one genesis robot by another (or by itself), often well signed, about one
/// of the fires a report may create.
ch::Attestation some_attestation(FuzzedDataProvider& in)
{
    const auto& ks = keys();
    ch::Attestation a;
    a.fire = in.ConsumeIntegralInRange<ch::FireId>(0, 1);
    a.subject = ks[in.ConsumeIntegralInRange<std::size_t>(0, ks.size() - 1)].address();
    a.time_ms = in.ConsumeIntegralInRange<ch::TimestampMs>(0, max_ticks * tick_ms);
    a.subject_at = ch::Location{in.ConsumeIntegral<std::int32_t>(), in.ConsumeIntegral<std::int32_t>()};
    ch::sign(a, genesis().chain_id, ks[in.ConsumeIntegralInRange<std::size_t>(0, ks.size() - 1)]);
    if (in.ConsumeBool())
        flip_one_bit(in, a.signature);
    return a;
}

ch::Transaction some_tx(FuzzedDataProvider& in)
{
    const auto& txs = material().txs;
    if (!txs.empty() && in.ConsumeBool()) {
        ch::Transaction tx = txs[in.ConsumeIntegralInRange<std::size_t>(0, txs.size() - 1)];
        if (in.ConsumeBool())
            flip_one_bit(in, tx.signature);
        return tx;
    }
    ch::Transaction tx;
    tx.nonce = in.ConsumeIntegralInRange<std::uint64_t>(0, 3);
    switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: tx.call = ch::ReportFire{ch::Location{in.ConsumeIntegral<std::int32_t>(), 0}}; break;
    case 1: tx.call = ch::ConfirmFire{in.ConsumeIntegralInRange<ch::FireId>(0, 1)}; break;
    default: {
        ch::ConfirmArrival a{in.ConsumeIntegralInRange<ch::FireId>(0, 1)};
        const auto n = in.ConsumeIntegralInRange<std::size_t>(0, 2);
        for (std::size_t i = 0; i < n; ++i)
            a.attestations.push_back(some_attestation(in));
        tx.call = std::move(a);
        break;
    }
    }
    ch::sign(tx, genesis().chain_id, keys()[in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1)]);
    return tx;
}

Payload some_payload(FuzzedDataProvider& in)
{
    switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 7: {
        // A countdown for a block of the material or any block, naming any of the keys.
        const auto& all = material().blocks;
        Countdown c{in.ConsumeIntegralInRange<ch::FireId>(0, 1),
                    in.ConsumeBool() ? ch::block_hash(all[in.ConsumeIntegralInRange<std::size_t>(0, all.size() - 1)])
                                     : some_hash(in),
                    {},
                    std::nullopt};
        const auto n = in.ConsumeIntegralInRange<std::size_t>(0, 5);
        const auto any_key = [&]() -> const ch::KeyPair& {
            return keys()[in.ConsumeIntegralInRange<std::size_t>(0, keys().size() - 1)];
        };
        for (std::size_t i = 0; i < n; ++i) {
            const auto& k = any_key();
            c.holders.push_back(
                {k.address(), k.sign(holding_payload(genesis().chain_id, c.fire, c.ready_block, k.address()))});
        }
        if (in.ConsumeBool())
            c.steps = in.ConsumeIntegral<std::uint32_t>();
        // Signed by any robot of the swarm (its own holding again), or forged after signing.
        sign(c, genesis().chain_id, any_key());
        if (in.ConsumeBool())
            c.signature[in.ConsumeIntegralInRange<std::size_t>(0, c.signature.size() - 1)] ^= 1;
        return c;
    }
    case 5: return AttestationRequest{in.ConsumeIntegralInRange<ch::FireId>(0, 1), keys()[0].address()};
    case 6: return AttestationAnswer{some_attestation(in)};
    case 0:
        return Status{some_hash(in), in.ConsumeIntegralInRange<ch::BlockNumber>(0, 100),
                      in.ConsumeIntegralInRange<std::uint64_t>(0, 200)};
    case 1: return NewBlock{some_block(in)};
    case 2: return NewTransaction{some_tx(in)};
    case 3: {
        GetBlocks g;
        const auto n = in.ConsumeIntegralInRange<std::size_t>(0, 5);
        for (std::size_t i = 0; i < n; ++i)
            g.locator.push_back(some_hash(in));
        g.max_blocks = in.ConsumeIntegralInRange<std::uint32_t>(0, 40);
        return g;
    }
    default: {
        // A batch: consecutive blocks of the material (one chain, oldest first) or any picks.
        Blocks bs;
        const auto& all = material().blocks;
        const auto n = in.ConsumeIntegralInRange<std::size_t>(0, 6);
        auto at = in.ConsumeIntegralInRange<std::size_t>(0, all.size() - 1);
        const bool consecutive = in.ConsumeBool();
        for (std::size_t i = 0; i < n; ++i)
            bs.blocks.push_back(consecutive ? all[(at + i) % all.size()] : some_block(in));
        return bs;
    }
    }
}

struct TickInput {
    std::vector<RobotId> neighbours;
    std::vector<ChainMessage> inbox;
    std::optional<ch::Call> submit;
    std::map<RobotId, ch::Location> sightings; ///< what the node's sensor sees (it attests these)
    bool ask_attestations = false;
};

std::vector<TickInput> program(FuzzedDataProvider& in)
{
    std::vector<TickInput> out;
    std::map<RobotId, std::uint32_t> seq;
    for (Tick k = 0; k < max_ticks && in.remaining_bytes() > 0; ++k) {
        TickInput t;
        const auto mask = in.ConsumeIntegral<std::uint8_t>();
        for (RobotId r = 0; r < 8; ++r)
            if (mask & (1u << r))
                t.neighbours.push_back(r); // 0 (itself) and ids >= 4 must be ignored
        const auto n = in.ConsumeIntegralInRange<std::size_t>(0, 6);
        for (std::size_t i = 0; i < n; ++i) {
            ChainMessage m;
            m.sender = in.ConsumeIntegralInRange<RobotId>(0, robots + 1);
            m.receiver = in.ConsumeProbability<float>() < 0.9f ? 0 : in.ConsumeIntegralInRange<RobotId>(0, 9);
            const auto back = in.ConsumeIntegralInRange<Tick>(0, 4);
            m.tick = back == 4 ? in.ConsumeIntegral<Tick>() : (k >= back + 1 ? k - back - 1 : 0);
            m.seq = in.ConsumeBool() ? seq[m.sender]++ : in.ConsumeIntegral<std::uint32_t>();
            m.payload = some_payload(in);
            t.inbox.push_back(std::move(m));
        }
        for (const RobotId r : t.neighbours)
            if (in.ConsumeBool())
                t.sightings[r] = ch::Location{in.ConsumeIntegral<std::int32_t>(), 0};
        t.ask_attestations = in.ConsumeIntegralInRange<int>(0, 15) == 0;
        if (in.ConsumeIntegralInRange<int>(0, 15) == 0) {
            switch (in.ConsumeIntegralInRange<int>(0, 2)) {
            case 0: t.submit = ch::ReportFire{ch::Location{in.ConsumeIntegral<std::int32_t>(), 0}}; break;
            case 1: t.submit = ch::ConfirmFire{in.ConsumeIntegralInRange<ch::FireId>(0, 1)}; break;
            default: t.submit = ch::ConfirmArrival{in.ConsumeIntegralInRange<ch::FireId>(0, 1)}; break;
            }
        }
        out.push_back(std::move(t));
    }
    return out;
}

struct Outcome {
    std::vector<std::vector<ChainMessage>> sent;
    ch::Hash head{};
};

void check_chain(const SyncNode& node)
{
    const ch::BlockTree& tree = node.tree();
    std::uint64_t td = 0;
    for (ch::BlockNumber n = 1; n <= tree.height(); ++n) {
        const auto hash = tree.canonical(n);
        const auto parent_hash = tree.canonical(n - 1);
        require(hash && parent_hash, "the canonical chain has every number up to the height");
        const ch::Block* b = tree.find(*hash);
        const ch::Block* parent = tree.find(*parent_hash);
        require(b && parent && b->header.number == n && b->header.parent == *parent_hash,
                "canonical block n is numbered n and links to block n-1");
        require(ch::block_hash(*b) == *hash, "a block is stored under its own hash");
        require(!ch::check(*b, genesis()), "every canonical block passes check()");
        require(!ch::validate_clique(genesis(), b->header, parent->header, tree.recent_sealers(*parent_hash)),
                "every canonical block passes validate_clique() on its parent");
        td += b->header.difficulty;
    }
    require(tree.total_difficulty() == td, "the total difficulty is the sum of the canonical difficulties");
    for (const ch::Transaction& tx : node.pool().executable(tree.head_state(), ch::max_block_transactions)) {
        require(!ch::check(tx, genesis()), "every pooled transaction passes check()");
        require(tx.nonce >= tree.head_state().nonce(tx.from), "no pooled transaction is already on the chain");
    }
}

Outcome run(const std::vector<TickInput>& ticks, bool reversed)
{
    SyncNode node(genesis(), 0, robots, keys()[0], Rng(7, rng_stream::sealer_base));
    // The local trigger on the node's head, fed whatever countdowns the inbox brought.
    trigger::Params local;
    local.kind = ch::Trigger::local;
    trigger::Trigger shot(local, keys()[0].address());
    Outcome out;
    std::optional<std::uint32_t> last_seq;
    for (Tick k = 0; k < ticks.size(); ++k) {
        const TickInput& t = ticks[k];
        if (t.submit)
            (void)node.submit(*t.submit);
        node.see(t.sightings);
        if (t.ask_attestations)
            node.request_attestations(0);
        std::vector<ChainMessage> inbox = t.inbox;
        if (reversed)
            std::reverse(inbox.begin(), inbox.end());
        const ch::TimestampMs now = k * tick_ms;
        StepReport report;
        auto sent = node.step(k, now, t.neighbours, std::move(inbox), report);

        require(report.messages_in == t.inbox.size(), "messages_in counts the inbox");
        require(report.messages_out == sent.size(), "messages_out counts the outbox");
        std::optional<RobotId> last_receiver;
        for (const ChainMessage& m : sent) {
            require(m.sender == 0 && m.tick == k, "a message is from the node, stamped with the tick");
            require(m.receiver != 0 && m.receiver < robots &&
                        std::find(t.neighbours.begin(), t.neighbours.end(), m.receiver) != t.neighbours.end(),
                    "a message goes to a robot of the swarm linked in this tick");
            require(!last_receiver || *last_receiver <= m.receiver, "the outbox is ordered by receiver");
            require(!last_seq || *last_seq < m.seq, "seq increases over the run");
            last_receiver = m.receiver;
            last_seq = m.seq;
        }
        const ch::BlockTree& tree = node.tree();
        require(tree.canonical(tree.height()) == tree.head_hash(), "the head tops the canonical chain");
        require(tree.head().header.number == tree.height(), "the head's number is the height");
        require(tree.head().header.timestamp <= now + ch::future_tolerance_ms, "no head from the future");
        if (!report.head_changes.empty())
            require(report.head_changes.back().head == tree.head_hash() &&
                        report.head_changes.back().height == tree.height(),
                    "the last head change names the head");
        for (const ch::Hash& h : report.sealed)
            require(tree.contains(h), "a sealed block is in the tree");
        for (const auto& [from, countdown] : node.countdowns())
            require(from != 0 && from < robots && countdown.holders.size() <= 5, "a countdown came from a peer");
        const auto said = shot.step(node.tree(), static_cast<double>(now) / 1000.0, node.countdowns());
        require(!said.shoot || (said.countdown && *said.countdown == 0), "the local trigger shoots at 0 only");
        if (said.say) {
            require(said.say->holders.size() <= node.tree().head_state().contract().params().r_est,
                    "a countdown names extinguishers only");
            for (auto& m : node.tell_neighbours(*said.say)) {
                require(!last_seq || *last_seq < m.seq, "a countdown's seq follows the step's");
                last_seq = m.seq;
                sent.push_back(std::move(m));
            }
        }
        out.sent.push_back(std::move(sent));
    }
    check_chain(node);
    out.head = node.tree().head_hash();
    return out;
}

} // namespace
} // namespace swarm::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace swarm::fuzz;
    FuzzedDataProvider in(data, size);
    const auto ticks = program(in);
    const Outcome forward = run(ticks, false);
    const Outcome backward = run(ticks, true);
    if (forward.sent != backward.sent || forward.head != backward.head) {
        std::size_t k = 0;
        while (k < forward.sent.size() && forward.sent[k] == backward.sent[k])
            ++k;
        std::string inbox;
        for (const ChainMessage& m : k < ticks.size() ? ticks[k].inbox : std::vector<ChainMessage>{})
            inbox += " (" + std::to_string(m.sender) + "," + std::to_string(m.seq) + "," + std::to_string(m.receiver) +
                     "," + std::to_string(m.tick) + "," + std::to_string(m.payload.index()) + ")";
        require(false, "the messages do not depend on the order of the inbox: they differ from tick " +
                           std::to_string(k) + ", whose inbox (sender,seq,receiver,tick,kind) is" + inbox);
    }
    return 0;
}
