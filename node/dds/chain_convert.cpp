#include "node/dds/chain_convert.hpp"

#include "node/chain/genesis.hpp"

#include <algorithm>

namespace swarm::node {

namespace {

using namespace swarm::chain;

constexpr std::size_t max_locator = 64;
constexpr std::size_t max_answer_blocks = 256;
constexpr std::size_t max_countdown_holders = chain::max_sealers; // every robot of the largest swarm

template <std::size_t N> void put(std::array<std::uint8_t, N>& out, const std::array<std::uint8_t, N>& in) { out = in; }

swarm_msgs::AttestationMsg to_msg(const Attestation& a)
{
    swarm_msgs::AttestationMsg m;
    m.fire(a.fire);
    m.subject(a.subject);
    m.attester(a.attester);
    m.time_ms(a.time_ms);
    m.x_mm(a.subject_at.x_mm);
    m.y_mm(a.subject_at.y_mm);
    m.signature(a.signature);
    return m;
}

Attestation from_msg(const swarm_msgs::AttestationMsg& m)
{
    return Attestation{m.fire(), m.subject(), m.attester(), m.time_ms(), Location{m.x_mm(), m.y_mm()}, m.signature()};
}

swarm_msgs::TransactionMsg to_msg(const Transaction& tx)
{
    swarm_msgs::TransactionMsg m;
    m.at_ms(-1);
    m.delay_ms(-1);
    put(m.from(), tx.from);
    m.nonce(tx.nonce);
    std::visit(
        [&](const auto& call) {
            using C = std::decay_t<decltype(call)>;
            if constexpr (std::is_same_v<C, ReportFire>) {
                m.call(0);
                m.x_mm(call.location.x_mm);
                m.y_mm(call.location.y_mm);
            } else if constexpr (std::is_same_v<C, ConfirmFire>) {
                m.call(1);
                m.fire(call.fire);
            } else {
                m.call(2);
                m.fire(call.fire);
                for (const auto& a : call.attestations)
                    m.attestations().push_back(to_msg(a));
                if (call.at_ms)
                    m.at_ms(static_cast<std::int64_t>(*call.at_ms));
                if (call.delay_ms)
                    m.delay_ms(static_cast<std::int64_t>(*call.delay_ms));
            }
        },
        tx.call);
    put(m.signature(), tx.signature);
    return m;
}

Result<Call, WireError> call_of(const swarm_msgs::TransactionMsg& m)
{
    // Only an arrival carries attestations: others would be dropped here, unsigned, unseen.
    if (m.call() != 2 && !m.attestations().empty())
        return WireError::wrong_count;
    // Only an arrival carries a time, and none is -1.
    if ((m.call() != 2 && m.at_ms() != -1) || m.at_ms() < -1)
        return WireError::bad_time;
    // A proposed Δt rides only on a timed arrival (a chain transaction has no encoding for another).
    if ((m.at_ms() == -1 && m.delay_ms() != -1) || m.delay_ms() < -1)
        return WireError::bad_time;
    switch (m.call()) {
    case 0: return Call{ReportFire{Location{m.x_mm(), m.y_mm()}}};
    case 1: return Call{ConfirmFire{m.fire()}};
    case 2: {
        if (m.attestations().size() > max_attestations)
            return WireError::oversized;
        ConfirmArrival a{m.fire(), {}};
        for (const auto& am : m.attestations())
            a.attestations.push_back(from_msg(am));
        if (m.at_ms() >= 0)
            a.at_ms = static_cast<chain::TimestampMs>(m.at_ms());
        if (m.delay_ms() >= 0)
            a.delay_ms = static_cast<chain::TimestampMs>(m.delay_ms());
        return Call{std::move(a)};
    }
    default: return WireError::unknown_call;
    }
}

Result<Transaction, WireError> from_msg(const swarm_msgs::TransactionMsg& m)
{
    auto call = call_of(m);
    if (!call)
        return call.error();
    return Transaction{m.from(), m.nonce(), std::move(call).value(), m.signature()};
}

swarm_msgs::BlockMsg to_msg(const Block& b)
{
    swarm_msgs::BlockMsg m;
    auto& h = m.header();
    h.parent(b.header.parent);
    h.number(b.header.number);
    h.timestamp_ms(b.header.timestamp);
    h.sealer(b.header.sealer);
    h.difficulty(b.header.difficulty);
    h.tx_root(b.header.tx_root);
    h.state_root(b.header.state_root);
    for (const auto& tx : b.transactions)
        m.transactions().push_back(to_msg(tx));
    m.seal(b.seal);
    return m;
}

Result<Block, WireError> from_msg(const swarm_msgs::BlockMsg& m)
{
    if (m.transactions().size() > max_block_transactions)
        return WireError::oversized;
    Block b;
    const auto& h = m.header();
    b.header.parent = h.parent();
    b.header.number = h.number();
    b.header.timestamp = h.timestamp_ms();
    b.header.sealer = h.sealer();
    b.header.difficulty = h.difficulty();
    b.header.tx_root = h.tx_root();
    b.header.state_root = h.state_root();
    for (const auto& t : m.transactions()) {
        auto tx = from_msg(t);
        if (!tx)
            return tx.error();
        b.transactions.push_back(std::move(tx).value());
    }
    b.seal = m.seal();
    return b;
}

} // namespace

std::string_view to_string(WireError e)
{
    switch (e) {
    case WireError::unknown_kind: return "unknown_kind";
    case WireError::wrong_count: return "wrong_count";
    case WireError::unknown_call: return "unknown_call";
    case WireError::oversized: return "oversized";
    case WireError::bad_steps: return "bad_steps";
    case WireError::bad_time: return "bad_time";
    }
    return "unknown";
}

swarm_msgs::ChainMessage to_msg(const sync::ChainMessage& m)
{
    swarm_msgs::ChainMessage msg;
    msg.sender(m.sender);
    msg.receiver(m.receiver);
    msg.tick(m.tick);
    msg.seq(m.seq);
    std::visit(
        [&](const auto& p) {
            using P = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<P, sync::Status>) {
                msg.kind(0);
                msg.status().head(p.head);
                msg.status().height(p.height);
                msg.status().total_difficulty(p.total_difficulty);
            } else if constexpr (std::is_same_v<P, sync::NewBlock>) {
                msg.kind(1);
                msg.blocks().push_back(to_msg(p.block));
            } else if constexpr (std::is_same_v<P, sync::NewTransaction>) {
                msg.kind(2);
                msg.transactions().push_back(to_msg(p.tx));
            } else if constexpr (std::is_same_v<P, sync::GetBlocks>) {
                msg.kind(3);
                for (const auto& h : p.locator) {
                    swarm_msgs::HashMsg hm;
                    hm.value(h);
                    msg.locator().push_back(hm);
                }
                msg.max_blocks(p.max_blocks);
            } else if constexpr (std::is_same_v<P, sync::Blocks>) {
                msg.kind(4);
                for (const auto& b : p.blocks)
                    msg.blocks().push_back(to_msg(b));
            } else if constexpr (std::is_same_v<P, sync::AttestationRequest>) {
                msg.kind(5);
                swarm_msgs::AttestationRequestMsg r;
                r.fire(p.fire);
                r.subject(p.subject);
                msg.attestation_requests().push_back(r);
            } else if constexpr (std::is_same_v<P, sync::AttestationAnswer>) {
                msg.kind(6);
                msg.attestations().push_back(to_msg(p.attestation));
            } else {
                static_assert(std::is_same_v<P, sync::Countdown>);
                msg.kind(7);
                swarm_msgs::CountdownMsg c;
                c.fire(p.fire);
                c.ready_block(p.ready_block);
                for (const auto& h : p.holders) {
                    swarm_msgs::HoldingMsg hm;
                    hm.holder(h.holder);
                    hm.signature(h.signature);
                    c.holders().push_back(hm);
                }
                c.steps(p.steps ? static_cast<std::int32_t>(*p.steps) : -1);
                c.signer(p.signer);
                c.signature(p.signature);
                msg.countdowns().push_back(std::move(c));
            }
        },
        m.payload);
    return msg;
}

Result<sync::ChainMessage, WireError> from_msg(const swarm_msgs::ChainMessage& msg)
{
    sync::ChainMessage m;
    m.sender = msg.sender();
    m.receiver = msg.receiver();
    m.tick = msg.tick();
    m.seq = msg.seq();
    switch (msg.kind()) {
    case 0:
        m.payload = sync::Status{msg.status().head(), msg.status().height(), msg.status().total_difficulty()};
        break;
    case 1: {
        if (msg.blocks().size() != 1)
            return WireError::wrong_count;
        auto b = from_msg(msg.blocks()[0]);
        if (!b)
            return b.error();
        m.payload = sync::NewBlock{std::move(b).value()};
        break;
    }
    case 2: {
        if (msg.transactions().size() != 1)
            return WireError::wrong_count;
        auto tx = from_msg(msg.transactions()[0]);
        if (!tx)
            return tx.error();
        m.payload = sync::NewTransaction{std::move(tx).value()};
        break;
    }
    case 3: {
        if (msg.locator().size() > max_locator)
            return WireError::oversized;
        sync::GetBlocks g;
        for (const auto& h : msg.locator())
            g.locator.push_back(h.value());
        g.max_blocks = msg.max_blocks();
        m.payload = std::move(g);
        break;
    }
    case 4: {
        if (msg.blocks().size() > max_answer_blocks)
            return WireError::oversized;
        sync::Blocks answer;
        for (const auto& bm : msg.blocks()) {
            auto b = from_msg(bm);
            if (!b)
                return b.error();
            answer.blocks.push_back(std::move(b).value());
        }
        m.payload = std::move(answer);
        break;
    }
    case 5:
        if (msg.attestation_requests().size() != 1)
            return WireError::wrong_count;
        m.payload =
            sync::AttestationRequest{msg.attestation_requests()[0].fire(), msg.attestation_requests()[0].subject()};
        break;
    case 6:
        if (msg.attestations().size() != 1)
            return WireError::wrong_count;
        m.payload = sync::AttestationAnswer{from_msg(msg.attestations()[0])};
        break;
    case 7: {
        if (msg.countdowns().size() != 1)
            return WireError::wrong_count;
        const auto& c = msg.countdowns()[0];
        if (c.holders().size() > max_countdown_holders)
            return WireError::oversized;
        if (c.steps() < -1)
            return WireError::bad_steps;
        sync::Countdown countdown{c.fire(), c.ready_block(), {}, std::nullopt, c.signer(), c.signature()};
        for (const auto& h : c.holders())
            countdown.holders.push_back({h.holder(), h.signature()});
        if (c.steps() >= 0)
            countdown.steps = static_cast<std::uint32_t>(c.steps());
        m.payload = std::move(countdown);
        break;
    }
    default: return WireError::unknown_kind;
    }
    return m;
}

TickAnnouncement from_msg(const swarm_msgs::ClockTick& msg)
{
    TickAnnouncement a;
    a.tick = msg.tick();
    a.final_tick = msg.final_tick();
    a.chain_counts.reserve(msg.chain_counts().size());
    for (const auto& c : msg.chain_counts())
        a.chain_counts.push_back(ChainCount{c.sender(), c.receiver(), c.count()});
    a.alive.assign(msg.alive().begin(), msg.alive().end());
    return a;
}

} // namespace swarm::node
