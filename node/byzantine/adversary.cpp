#include "node/byzantine/adversary.hpp"

#include "node/chain/block.hpp"
#include "node/chain/clique.hpp"
#include "node/robot/event_fields.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace swarm::byzantine {

namespace {

/// Transactions the spammer adds per tick, while its own pool has room (TxPoolLimits).
constexpr std::size_t spam_per_tick = 16;
constexpr std::size_t own_pool_room = 64;
/// How often a false arrival is claimed again while it does not count (its ticks, and its
/// attestations' age: those of the last round of asking).
constexpr Tick claim_every = 20;
constexpr chain::TimestampMs claim_every_ms = 2'000;

bool sealed_by(const chain::Block& block, const chain::Address& who) { return block.header.sealer == who; }

} // namespace

Adversary::Adversary(ByzantineKind kind, chain::Genesis genesis, chain::KeyPair key)
    : m_kind(kind), m_genesis(std::move(genesis)), m_key(std::move(key))
{
}

std::vector<chain::Call> Adversary::before_step(sync::SyncNode& node, const SensorReadings& sensors,
                                                chain::TimestampMs now, Deeds& deeds)
{
    if (m_kind == ByzantineKind::false_fire && !m_lied) {
        const Vec2 here = sensors.pose.position();
        const chain::Call lie =
            chain::ReportFire{chain::Location{static_cast<std::int32_t>(std::llround(here.x() * 1000.0)),
                                              static_cast<std::int32_t>(std::llround(here.y() * 1000.0))}};
        (void)node.submit(lie);
        m_lied = true;
        deeds.emplace_back(robot::deeds::false_fire, 1); // the metrics tell made-up reports by it
        return {lie};
    }
    if (m_kind == ByzantineKind::false_arrival)
        return claim_arrival(node, sensors.tick, now, deeds);
    if (m_kind != ByzantineKind::spam)
        return {};
    // Valid, signed, each with the next nonce: only the pools' limits stop them. A fire that does
    // not exist makes every one revert, but each takes a place in a block.
    std::uint64_t sent = 0;
    while (sent < spam_per_tick && node.pool().pending(m_key.address()).size() < own_pool_room) {
        (void)node.submit(chain::ConfirmFire{static_cast<chain::FireId>(1'000'000 + sent)});
        ++sent;
    }
    if (sent > 0)
        deeds.emplace_back("spammed", sent);
    return {};
}

std::vector<chain::Call> Adversary::claim_arrival(sync::SyncNode& node, Tick tick, chain::TimestampMs now, Deeds& deeds)
{
    const auto& contract = node.tree().head_state().contract();
    const auto fire = contract.counted_fire();
    if (!fire || !fire->async_switched() || fire->sync_ready() || !contract.in_r_async(fire->id, m_key.address()) ||
        contract.has_arrived(fire->id, m_key.address()) || (m_claimed && tick < *m_claimed + claim_every))
        return {};
    chain::ConfirmArrival lie{fire->id, node.attestations(fire->id, now > claim_every_ms ? now - claim_every_ms : 0)};
    if (m_genesis.contract.ready_on == chain::ReadyOn::state)
        lie.at_ms = now; // its own clock, as an honest arrival says
    (void)node.submit(lie);
    node.request_attestations(fire->id);
    m_claimed = tick;
    deeds.emplace_back("false_arrival", 1);
    return {lie};
}

void Adversary::mislead(controller::GlbsView& view) const
{
    if (m_kind == ByzantineKind::false_arrival)
        view.in_r_async = false;
}

sync::ChainMessage Adversary::extra(const sync::SyncNode& node, RobotId to, Tick tick, sync::Payload payload)
{
    return sync::ChainMessage{node.id(), to, tick, m_seq++, std::move(payload)};
}

chain::Block Adversary::forged(const chain::Block& own) const
{
    chain::Block block = own;
    // The in-turn sealer's name, or the next sealer's when that is this robot.
    const auto& sealers = m_genesis.sealers;
    std::size_t victim = static_cast<std::size_t>(own.header.number % sealers.size());
    if (sealers[victim].address == m_key.address())
        victim = (victim + 1) % sealers.size();
    block.header.difficulty = chain::difficulty_in_turn;
    chain::seal(block, m_key); // a valid signature, by the wrong key for the name it will carry
    block.header.sealer = sealers[victim].address;
    return block;
}

void Adversary::after_step(const sync::SyncNode& node, Tick tick, chain::TimestampMs now,
                           const std::vector<RobotId>& neighbours, const sync::StepReport& report,
                           std::vector<sync::ChainMessage>& outbox, Deeds& deeds)
{
    const chain::Address& self = m_key.address();
    switch (m_kind) {
    case ByzantineKind::forged_seal: {
        std::uint64_t forged_count = 0;
        for (auto& message : outbox) {
            if (auto* nb = std::get_if<sync::NewBlock>(&message.payload); nb && sealed_by(nb->block, self)) {
                nb->block = forged(nb->block);
                ++forged_count;
            } else if (auto* answer = std::get_if<sync::Blocks>(&message.payload)) {
                for (auto& b : answer->blocks)
                    if (sealed_by(b, self)) {
                        b = forged(b);
                        ++forged_count;
                    }
            }
        }
        if (forged_count > 0)
            deeds.emplace_back("forged", forged_count);
        break;
    }
    case ByzantineKind::out_of_turn: {
        if (neighbours.empty())
            break;
        const auto& tree = node.tree();
        const chain::Block block =
            chain::build_block(m_genesis, tree.head().header, tree.head_hash(), tree.head_state(), {}, now, m_key);
        for (const RobotId n : neighbours)
            outbox.push_back(extra(node, n, tick, sync::NewBlock{block}));
        deeds.emplace_back("sealed_out_of_turn", 1);
        break;
    }
    case ByzantineKind::withhold: {
        const auto before = outbox.size();
        std::erase_if(outbox, [](const sync::ChainMessage& m) {
            return std::holds_alternative<sync::NewBlock>(m.payload) || std::holds_alternative<sync::Blocks>(m.payload);
        });
        if (outbox.size() < before)
            deeds.emplace_back("withheld", before - outbox.size());
        break;
    }
    case ByzantineKind::equivocate: {
        if (report.sealed.empty())
            break;
        // A twin of each block it sealed: the same parent and transactions, one millisecond later.
        std::uint64_t twins = 0;
        for (auto& message : outbox) {
            auto* nb = std::get_if<sync::NewBlock>(&message.payload);
            if (!nb || !sealed_by(nb->block, self))
                continue;
            const auto it = std::lower_bound(neighbours.begin(), neighbours.end(), message.receiver);
            if ((it - neighbours.begin()) % 2 == 0)
                continue; // the even half gets the block the node sealed
            const auto& tree = node.tree();
            const chain::Block* parent = tree.find(nb->block.header.parent);
            const chain::ChainState* state = tree.state_of(nb->block.header.parent);
            if (parent == nullptr || state == nullptr)
                continue;
            nb->block = chain::build_block(m_genesis, parent->header, nb->block.header.parent, *state,
                                           nb->block.transactions, nb->block.header.timestamp + 1, m_key);
            ++twins;
        }
        if (twins > 0)
            deeds.emplace_back("equivocated", twins);
        break;
    }
    case ByzantineKind::spam:
    case ByzantineKind::false_fire:
    case ByzantineKind::false_arrival:
    case ByzantineKind::false_countdown:
    case ByzantineKind::false_delay: break;
    }
}

void Adversary::countdown(sync::Countdown& say, Deeds& deeds) const
{
    if (m_kind != ByzantineKind::false_countdown)
        return;
    say.steps = 0;
    deeds.emplace_back("false_countdown", 1);
}

void Adversary::arrival(chain::ConfirmArrival& arrival, Deeds& deeds) const
{
    if (m_kind != ByzantineKind::false_delay || !arrival.delay_ms)
        return;
    arrival.delay_ms = 0;
    deeds.emplace_back("false_delay", 1);
}

robot::FaultyMinds faulty_minds(const ScenarioConfig& config, const chain::Genesis& genesis, RobotId id,
                                const chain::KeyPair& key)
{
    robot::FaultyMinds minds;
    for (const auto& b : config.byzantine)
        if (b.robot == static_cast<int>(id))
            minds.push_back(std::make_unique<Adversary>(b.kind, genesis, key));
    return minds;
}

} // namespace swarm::byzantine
