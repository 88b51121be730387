#include "node/chain/genesis.hpp"

#include "node/chain/hash.hpp"

#include <algorithm>

namespace swarm::chain {
namespace {

constexpr std::string_view hash_tag = "swarmswitch/genesis";

bool by_address(const Sealer& a, const Sealer& b) { return a.address < b.address; }

} // namespace

std::optional<std::size_t> Genesis::sealer_index(const Address& address) const
{
    // Binary search: sealers are sorted by address (check() rejects a genesis where they are not).
    const auto it = std::lower_bound(sealers.begin(), sealers.end(), address,
                                     [](const Sealer& s, const Address& a) { return s.address < a; });
    if (it == sealers.end() || it->address != address)
        return std::nullopt;
    return static_cast<std::size_t>(it - sealers.begin());
}

std::string_view to_string(GenesisError e)
{
    switch (e) {
    case GenesisError::no_sealers: return "no_sealers";
    case GenesisError::too_many_sealers: return "too_many_sealers";
    case GenesisError::unsorted_sealers: return "unsorted_sealers";
    case GenesisError::address_mismatch: return "address_mismatch";
    case GenesisError::zero_period: return "zero_period";
    case GenesisError::zero_r_est: return "zero_r_est";
    case GenesisError::zero_trigger_blocks: return "zero_trigger_blocks";
    case GenesisError::bad_auto_delay: return "bad_auto_delay";
    }
    return "unknown";
}

Genesis make_genesis(std::uint32_t chain_id, std::uint64_t period_ms, std::vector<PublicKey> keys,
                     const ContractParams& contract)
{
    Genesis g;
    g.chain_id = chain_id;
    g.period_ms = period_ms;
    g.contract = contract;
    g.sealers.reserve(keys.size());
    for (const auto& k : keys)
        g.sealers.push_back(Sealer{address_of(k), k});
    // EIP-225 (geth's Snapshot.signers()): the signer list is ordered by address, which fixes who
    // is in turn. A key given twice is one sealer.
    std::sort(g.sealers.begin(), g.sealers.end(), by_address);
    g.sealers.erase(std::unique(g.sealers.begin(), g.sealers.end()), g.sealers.end());
    return g;
}

std::optional<GenesisError> check(const Genesis& genesis)
{
    if (genesis.sealers.empty())
        return GenesisError::no_sealers;
    if (genesis.sealers.size() > max_sealers)
        return GenesisError::too_many_sealers;
    for (std::size_t i = 0; i < genesis.sealers.size(); ++i) {
        const auto& s = genesis.sealers[i];
        if (s.address != address_of(s.key))
            return GenesisError::address_mismatch;
        if (i > 0 && !(genesis.sealers[i - 1].address < s.address))
            return GenesisError::unsorted_sealers;
    }
    // EIP-225: blocks are at least `period` apart; 0 would let a sealer flood the chain.
    if (genesis.period_ms == 0)
        return GenesisError::zero_period;
    if (genesis.contract.r_est == 0)
        return GenesisError::zero_r_est;
    // k = 0 would shoot on the ready block itself, which reaches R_sync over t_s2 → t_s3: the
    // spread the paper's Δt exists to cover.
    if (genesis.contract.trigger_blocks == 0)
        return GenesisError::zero_trigger_blocks;
    if (const auto& bounds = genesis.contract.auto_delay;
        bounds && (genesis.contract.trigger != Trigger::paper || genesis.contract.ready_on != ReadyOn::state ||
                   bounds->min_ms > bounds->max_ms))
        return GenesisError::bad_auto_delay;
    return std::nullopt;
}

Bytes encode(const Genesis& genesis)
{
    Encoder out;
    const auto& c = genesis.contract;
    const bool automatic = c.auto_delay.has_value();
    const bool on_state = automatic || c.ready_on == ReadyOn::state;
    const bool triggered = on_state || c.trigger != Trigger::paper;
    const bool witnessed = triggered || c.witnesses != 1;
    out.u8(automatic   ? genesis_auto_delay_version
           : on_state  ? genesis_ready_version
           : triggered ? genesis_trigger_version
           : witnessed ? genesis_witnesses_version
                       : genesis_format_version);
    out.u32(genesis.chain_id);
    out.u64(genesis.period_ms);
    out.count(genesis.sealers.size());
    for (const auto& s : genesis.sealers) {
        out.fixed(s.address);
        out.fixed(s.key);
    }
    out.u32(c.r_est);
    out.u32(c.delta_r_sync);
    out.u32(c.delta_r_async);
    out.u64(c.imposed_delay_ms);
    out.u32(c.same_fire_radius_mm);
    if (witnessed)
        out.u32(c.witnesses);
    if (triggered) {
        out.u8(static_cast<std::uint8_t>(c.trigger));
        if (c.trigger == Trigger::chain_paced)
            out.u32(c.trigger_blocks);
    }
    if (on_state)
        out.u8(static_cast<std::uint8_t>(c.ready_on));
    if (automatic) {
        out.u64(c.auto_delay->min_ms);
        out.u64(c.auto_delay->max_ms);
    }
    return out.take();
}

Result<Genesis, DecodeError> decode_genesis(const Bytes& data)
{
    Decoder in(data);
    Genesis g;
    const std::uint8_t version = in.u8();
    if (version != genesis_format_version && version != genesis_witnesses_version &&
        version != genesis_trigger_version && version != genesis_ready_version &&
        version != genesis_auto_delay_version) {
        in.fail(DecodeError::unknown_version);
        return *in.error();
    }
    g.chain_id = in.u32();
    g.period_ms = in.u64();
    const std::size_t n = in.count(max_sealers);
    g.sealers.reserve(n); // bounded by max_sealers
    for (std::size_t i = 0; i < n && in.ok(); ++i) {
        Sealer s;
        s.address = in.fixed<20>();
        s.key = in.fixed<32>();
        g.sealers.push_back(s);
    }
    auto& c = g.contract;
    c.r_est = in.u32();
    c.delta_r_sync = in.u32();
    c.delta_r_async = in.u32();
    c.imposed_delay_ms = in.u64();
    c.same_fire_radius_mm = in.u32();
    const bool automatic = version == genesis_auto_delay_version;
    const bool on_state = automatic || version == genesis_ready_version;
    const bool triggered = on_state || version == genesis_trigger_version;
    const bool witnessed = triggered || version == genesis_witnesses_version;
    c.witnesses = witnessed ? in.u32() : 1;
    std::uint8_t trigger = 0;
    if (triggered) {
        trigger = in.u8();
        c.trigger = static_cast<Trigger>(trigger);
        if (c.trigger == Trigger::chain_paced)
            c.trigger_blocks = in.u32();
    }
    std::uint8_t ready_on = 0;
    if (on_state) {
        ready_on = in.u8();
        c.ready_on = static_cast<ReadyOn>(ready_on);
    }
    if (automatic) {
        DelayBounds bounds;
        bounds.min_ms = in.u64();
        bounds.max_ms = in.u64();
        c.auto_delay = bounds;
    }
    if (const auto e = in.finish())
        return *e;
    // Version 2 with 0 or 1 witnesses, or version 3 with 0 witnesses, the paper's trigger or one
    // this code does not know, is not a genesis encode() makes (nor one read_genesis_file takes).
    if (witnessed && (c.witnesses == 0 || (!triggered && c.witnesses == 1)))
        return DecodeError::invalid_value;
    // Version 4 says ready_on only to say state, and may carry the paper's trigger.
    if (triggered && ((!on_state && trigger == 0) || trigger > static_cast<std::uint8_t>(Trigger::local)))
        return DecodeError::invalid_value;
    if (on_state && ready_on != static_cast<std::uint8_t>(ReadyOn::state))
        return DecodeError::invalid_value;
    // Well-formed bytes of an unusable genesis (unsorted sealers, a wrong address, ...).
    if (check(g))
        return DecodeError::invalid_value;
    return g;
}

Hash genesis_hash(const Genesis& genesis)
{
    // Δt (imposed_delay_ms) is not consensus: it changes no block or state transition, only when
    // robots act on a ready block. Leaving it out of the hash keeps chains identical across Δt up
    // to the trigger, so one run answers every Δt (issue 5).
    Genesis consensus = genesis;
    consensus.contract.imposed_delay_ms = 0;
    consensus.contract.trigger = Trigger::paper; // likewise the trigger (ContractParams::trigger)
    consensus.contract.trigger_blocks = ContractParams::default_trigger_blocks;
    consensus.contract.ready_on = ReadyOn::block; // and what the extinguishers wait on
    consensus.contract.auto_delay.reset();        // and who chooses Δt
    return tagged_hash(hash_tag, encode(consensus));
}

Block genesis_block(const Genesis& genesis, const Hash& initial_state_root)
{
    // geth's genesis header has no signature either; every node builds the same block 0 itself.
    Block b;
    // Block 0 commits to the whole genesis through its parent field, so two genesis configs never
    // share a block 0 (even with equal initial state roots).
    b.header.parent = genesis_hash(genesis);
    b.header.number = 0;
    b.header.timestamp = 0;
    b.header.sealer = Address{};
    b.header.difficulty = 0;
    b.header.tx_root = tx_root({});
    b.header.state_root = initial_state_root;
    b.seal = Signature{};
    return b;
}

} // namespace swarm::chain
