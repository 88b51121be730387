// The genesis (node/chain/genesis.hpp): sealers sorted and unique, encoding round trip and refusal
// of every malformed class, the genesis hash, block 0.
#include "node/chain/genesis.hpp"

#include "fixture.hpp"

#include <gtest/gtest.h>

namespace swarm::chain::test {
namespace {

class GenesisTest : public ChainFixture {};

// Byte offsets in the encoding: version, chain id, period, sealer count.
constexpr std::size_t count_offset = 1 + 4 + 8;
constexpr std::size_t sealers_offset = count_offset + 4;
constexpr std::size_t sealer_size = 20 + 32;

TEST_F(GenesisTest, MakeGenesisSortsByAddressAndDropsDuplicates)
{
    std::vector<PublicKey> keys;
    for (std::uint32_t i = 0; i < fixture_robots; ++i)
        keys.push_back(robot_key(fixture_robots - 1 - i).public_key());
    keys.push_back(robot_key(2).public_key()); // twice
    const Genesis g = make_genesis(3, 1500, keys, ContractParams{});
    ASSERT_EQ(g.sealers.size(), fixture_robots);
    for (std::size_t i = 0; i < g.sealers.size(); ++i) {
        EXPECT_EQ(g.sealers[i].address, address_of(g.sealers[i].key));
        if (i > 0) {
            EXPECT_LT(g.sealers[i - 1].address, g.sealers[i].address);
        }
    }
    EXPECT_EQ(g.chain_id, 3u);
    EXPECT_EQ(g.period_ms, 1500u);
    // Order of the input does not matter.
    EXPECT_EQ(make_genesis(3, 1500, {keys.rbegin(), keys.rend()}, ContractParams{}), g);
}

TEST_F(GenesisTest, SealerIndexFindsEverySealerAndOnlySealers)
{
    for (std::size_t i = 0; i < genesis.sealers.size(); ++i)
        EXPECT_EQ(genesis.sealer_index(genesis.sealers[i].address), i);
    EXPECT_EQ(genesis.sealer_index(outsider_key().address()), std::nullopt);
    EXPECT_EQ(genesis.sealer_index(Address{}), std::nullopt);
    Address high{};
    high.fill(0xFF);
    EXPECT_EQ(genesis.sealer_index(high), std::nullopt);
    EXPECT_EQ(Genesis{}.sealer_index(Address{}), std::nullopt);
}

TEST_F(GenesisTest, RoundTrips)
{
    genesis.contract = ContractParams{5, 3, 2, 12'300, 450};
    const auto back = decode_genesis(encode(genesis));
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(*back, genesis);
    EXPECT_EQ(encode(genesis)[0], genesis_format_version);
}

TEST_F(GenesisTest, WitnessesRoundTripAndOneKeepsTheGenesisBytes)
{
    const Bytes paper = encode(genesis);
    genesis.contract.witnesses = 2;
    const Bytes defended = encode(genesis);
    EXPECT_EQ(defended.size(), paper.size() + 4);
    EXPECT_EQ(paper[0], genesis_format_version);
    EXPECT_EQ(defended[0], genesis_witnesses_version);
    for (std::size_t n = 0; n < defended.size(); ++n)
        EXPECT_EQ(decode_genesis(prefix(defended, n)).error(), DecodeError::truncated) << n << " bytes";
    const auto back = decode_genesis(defended);
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(back->contract.witnesses, 2u);
    Bytes explicit_one = defended;
    explicit_one.back() = 1;
    EXPECT_EQ(decode_genesis(explicit_one).error(), DecodeError::invalid_value) << "not canonical";
    Bytes paper_with_witnesses = paper;
    paper_with_witnesses.insert(paper_with_witnesses.end(), {0, 0, 0, 2});
    EXPECT_EQ(decode_genesis(paper_with_witnesses).error(), DecodeError::trailing_bytes);
}

TEST_F(GenesisTest, ATriggerOtherThanThePapersRoundTripsInVersionThreeAndOnlyChainPacedCarriesK)
{
    const Bytes paper = encode(genesis);
    genesis.contract.trigger = Trigger::local;
    const Bytes local = encode(genesis);
    EXPECT_EQ(local[0], genesis_trigger_version);
    EXPECT_EQ(local.size(), paper.size() + 4 + 1) << "the witnesses, then the trigger";
    genesis.contract.trigger = Trigger::chain_paced;
    genesis.contract.trigger_blocks = 3;
    const Bytes paced = encode(genesis);
    EXPECT_EQ(paced.size(), local.size() + 4);
    for (std::size_t n = 0; n < paced.size(); ++n)
        EXPECT_EQ(decode_genesis(prefix(paced, n)).error(), DecodeError::truncated) << n << " bytes";
    const auto back = decode_genesis(paced);
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(*back, genesis);
    // Version 3 naming the paper's trigger, or one this code does not know, is not canonical.
    Bytes named_paper = local;
    named_paper.back() = 0;
    EXPECT_EQ(decode_genesis(named_paper).error(), DecodeError::invalid_value);
    Bytes unknown = local;
    unknown.back() = 3;
    EXPECT_EQ(decode_genesis(unknown).error(), DecodeError::invalid_value);
    Bytes no_witnesses = local;
    no_witnesses[no_witnesses.size() - 2] = 0; // the witnesses' last byte, before the trigger
    ASSERT_EQ(no_witnesses[no_witnesses.size() - 3], 0);
    EXPECT_EQ(decode_genesis(no_witnesses).error(), DecodeError::invalid_value) << "0 witnesses: nobody to report";
}

TEST_F(GenesisTest, TheTriggerIsNotConsensusEither)
{
    // One chain serves every trigger up to the first shot, as it serves every Δt.
    Genesis other = genesis;
    other.contract.trigger = Trigger::chain_paced;
    other.contract.trigger_blocks = 4;
    EXPECT_EQ(genesis_hash(other), genesis_hash(genesis));
    other.contract.trigger = Trigger::local;
    EXPECT_EQ(genesis_hash(other), genesis_hash(genesis));
}

TEST_F(GenesisTest, ReadyOnStateRoundTripsInVersionFourWithThePapersTriggerAndIsNotConsensus)
{
    const Bytes paper = encode(genesis);
    genesis.contract.ready_on = ReadyOn::state;
    const Bytes on_state = encode(genesis);
    EXPECT_EQ(on_state[0], genesis_ready_version);
    EXPECT_EQ(on_state.size(), paper.size() + 4 + 1 + 1) << "the witnesses, the trigger, then ready_on";
    for (std::size_t n = 0; n < on_state.size(); ++n)
        EXPECT_EQ(decode_genesis(prefix(on_state, n)).error(), DecodeError::truncated) << n << " bytes";
    const auto back = decode_genesis(on_state);
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(*back, genesis);
    // Version 4 exists to say state: naming block, or a value this code does not know, is refused.
    for (const int other : {0, 2}) {
        Bytes b = on_state;
        b.back() = static_cast<std::uint8_t>(other);
        EXPECT_EQ(decode_genesis(b).error(), DecodeError::invalid_value) << other;
    }
    genesis.contract.trigger = Trigger::local;
    const auto local = decode_genesis(encode(genesis));
    ASSERT_TRUE(local);
    EXPECT_EQ(*local, genesis);
    // What the robots wait on changes no block: one chain serves both up to the first shot.
    Genesis block = genesis;
    block.contract.ready_on = ReadyOn::block;
    EXPECT_EQ(genesis_hash(block), genesis_hash(genesis));
}

TEST_F(GenesisTest, AnAutoDelayRoundTripsInVersionFiveWithItsBoundsAndIsNotConsensus)
{
    genesis.contract.ready_on = ReadyOn::state;
    const Bytes on_state = encode(genesis);
    const Genesis fixed = genesis;
    genesis.contract.auto_delay = DelayBounds{3'000, 90'000};
    const Bytes automatic = encode(genesis);
    EXPECT_EQ(automatic[0], genesis_auto_delay_version);
    EXPECT_EQ(automatic.size(), on_state.size() + 8 + 8) << "version 4's fields, then the bounds";
    for (std::size_t n = 0; n < automatic.size(); ++n)
        EXPECT_EQ(decode_genesis(prefix(automatic, n)).error(), DecodeError::truncated) << n << " bytes";
    const auto back = decode_genesis(automatic);
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(*back, genesis);
    // Who chooses Δt changes no block before the first arrival: one chain up to there.
    EXPECT_EQ(genesis_hash(fixed), genesis_hash(genesis));
    // Bounds the wrong way round decode to no genesis.
    Bytes reversed = automatic;
    std::swap_ranges(reversed.end() - 16, reversed.end() - 8, reversed.end() - 8);
    EXPECT_EQ(decode_genesis(reversed).error(), DecodeError::invalid_value);
}

TEST_F(GenesisTest, CheckRefusesAnAutoDelayWithoutTheReadyStateThePapersTriggerOrOrderedBounds)
{
    genesis.contract.ready_on = ReadyOn::state;
    genesis.contract.auto_delay = DelayBounds{};
    EXPECT_EQ(check(genesis), std::nullopt);
    Genesis on_block = genesis;
    on_block.contract.ready_on = ReadyOn::block;
    EXPECT_EQ(check(on_block), GenesisError::bad_auto_delay);
    Genesis local = genesis;
    local.contract.trigger = Trigger::local;
    EXPECT_EQ(check(local), GenesisError::bad_auto_delay);
    Genesis reversed = genesis;
    reversed.contract.auto_delay = DelayBounds{5'000, 4'999};
    EXPECT_EQ(check(reversed), GenesisError::bad_auto_delay);
}

TEST_F(GenesisTest, CheckRefusesAChainPacedTriggerOfZeroBlocks)
{
    genesis.contract.trigger = Trigger::chain_paced;
    genesis.contract.trigger_blocks = 0;
    EXPECT_EQ(check(genesis), GenesisError::zero_trigger_blocks);
}

TEST_F(GenesisTest, EveryPrefixIsTruncated)
{
    const Bytes b = encode(genesis);
    for (std::size_t n = 0; n < b.size(); ++n) {
        const auto r = decode_genesis(prefix(b, n));
        ASSERT_FALSE(r) << "prefix of " << n << " bytes";
        EXPECT_EQ(r.error(), DecodeError::truncated) << "prefix of " << n << " bytes";
    }
}

TEST_F(GenesisTest, TrailingBytesAreRefused)
{
    Bytes b = encode(genesis);
    b.push_back(0);
    EXPECT_EQ(decode_genesis(b).error(), DecodeError::trailing_bytes);
}

TEST_F(GenesisTest, UnknownVersionIsRefused)
{
    Bytes b = encode(genesis);
    b[0] = 6; // 1, 2 (witnesses), 3 (trigger), 4 (ready_on) and 5 (auto Δt) are known
    EXPECT_EQ(decode_genesis(b).error(), DecodeError::unknown_version);
}

TEST_F(GenesisTest, SealerCountAboveTheBoundIsOversized)
{
    Bytes b = encode(genesis);
    put_u32(b, count_offset, max_sealers + 1);
    EXPECT_EQ(decode_genesis(b).error(), DecodeError::oversized);
}

TEST_F(GenesisTest, DecodedGenesisMustBeUsable)
{
    // Unsorted: swap the first two sealers in the bytes.
    Bytes b = encode(genesis);
    std::swap_ranges(b.begin() + sealers_offset, b.begin() + sealers_offset + sealer_size,
                     b.begin() + sealers_offset + sealer_size);
    EXPECT_EQ(decode_genesis(b).error(), DecodeError::invalid_value);
    // An address that is not its key's.
    Bytes m = encode(genesis);
    m[sealers_offset + 20] ^= 1; // first byte of the first key
    EXPECT_EQ(decode_genesis(m).error(), DecodeError::invalid_value);
}

// The decoder on random bytes (test/fuzz/chain_codec and chain_rules go much further): with a
// valid version and a small sealer count only the length can be wrong, and random sealers never
// have their key's address.
TEST_F(GenesisTest, RandomBytesDecodeToAUsableGenesisOrFailWithANamedReason)
{
    constexpr std::size_t contract_size = 4 + 4 + 4 + 8 + 4;
    for (auto b : random_inputs(2000, 300)) {
        const auto r = decode_genesis(b);
        if (r) {
            EXPECT_EQ(check(*r), std::nullopt);
            EXPECT_EQ(encode(*r), b);
        } else {
            EXPECT_NE(to_string(r.error()), "unknown");
        }
        if (b.size() < sealers_offset)
            continue;
        b[0] = genesis_format_version;
        const std::uint32_t n = b[5] % 8;
        put_u32(b, count_offset, n);
        const std::size_t size = sealers_offset + n * sealer_size + contract_size;
        const auto walked = decode_genesis(b);
        ASSERT_FALSE(walked);
        if (b.size() == size) {
            EXPECT_EQ(walked.error(), DecodeError::invalid_value) << "no sealers, or an address not its key's";
        } else {
            EXPECT_EQ(walked.error(), b.size() < size ? DecodeError::truncated : DecodeError::trailing_bytes);
        }
    }
}

// ---- check: one accepted case and one violating case per reason ---------------------------------

TEST_F(GenesisTest, CheckAcceptsTheDefault) { EXPECT_EQ(check(genesis), std::nullopt); }

TEST_F(GenesisTest, CheckRefusesNoSealers)
{
    genesis.sealers.clear();
    EXPECT_EQ(check(genesis), GenesisError::no_sealers);
}

TEST_F(GenesisTest, CheckRefusesTooManySealers)
{
    std::vector<PublicKey> keys;
    for (std::uint32_t i = 0; i <= max_sealers; ++i)
        keys.push_back(derive_robot_key(fixture_seed, i).value().public_key());
    const Genesis at_bound = make_genesis(1, 2000, std::vector<PublicKey>(keys.begin(), keys.end() - 1), {});
    EXPECT_EQ(check(at_bound), std::nullopt);
    EXPECT_EQ(check(make_genesis(1, 2000, keys, {})), GenesisError::too_many_sealers);
}

TEST_F(GenesisTest, CheckRefusesUnsortedOrDuplicateSealers)
{
    Genesis g = genesis;
    std::swap(g.sealers[0], g.sealers[1]);
    EXPECT_EQ(check(g), GenesisError::unsorted_sealers);
    g = genesis;
    g.sealers.push_back(g.sealers.back());
    EXPECT_EQ(check(g), GenesisError::unsorted_sealers);
}

TEST_F(GenesisTest, CheckRefusesAddressMismatch)
{
    genesis.sealers[2].key = outsider_key().public_key();
    EXPECT_EQ(check(genesis), GenesisError::address_mismatch);
}

TEST_F(GenesisTest, CheckRefusesZeroPeriodAndZeroREst)
{
    Genesis g = genesis;
    g.period_ms = 0;
    EXPECT_EQ(check(g), GenesisError::zero_period);
    g = genesis;
    g.contract.r_est = 0;
    EXPECT_EQ(check(g), GenesisError::zero_r_est);
}

// ---- hashes and block 0 -------------------------------------------------------------------------

TEST_F(GenesisTest, HashIsDeterministicAndCoversEveryConsensusField)
{
    EXPECT_EQ(genesis_hash(default_genesis()), genesis_hash(genesis));
    std::vector<Genesis> changed(7, genesis);
    changed[0].chain_id += 1;
    changed[1].period_ms += 1;
    changed[2].sealers.pop_back();
    changed[3].contract.r_est += 1;
    changed[4].contract.delta_r_sync += 1;
    changed[5].contract.delta_r_async += 1;
    changed[6].contract.same_fire_radius_mm += 1;
    for (std::size_t i = 0; i < changed.size(); ++i)
        EXPECT_NE(genesis_hash(changed[i]), genesis_hash(genesis)) << "field " << i;
}

TEST_F(GenesisTest, TheImposedDelayIsNotConsensus)
{
    // Chains that differ only in Δt are identical up to the trigger (one run answers every Δt).
    Genesis other = genesis;
    other.contract.imposed_delay_ms += 7'000;
    EXPECT_EQ(genesis_hash(other), genesis_hash(genesis));
    EXPECT_NE(encode(other), encode(genesis)) << "the genesis file still carries it";
}

// Pinned: the genesis hash covers the consensus fields only (not Δt).
TEST_F(GenesisTest, GenesisHashIsPinned)
{
    EXPECT_EQ(to_hex(genesis_hash(genesis)), "04d83f83be5c6c90b1255a8eaa5134ae36d292ef81700173e3788b7ea6512f4d");
}

TEST_F(GenesisTest, GenesisBlockIsBlockZero)
{
    const Hash state_root = sha256(Bytes{'s'});
    const Block b = genesis_block(genesis, state_root);
    EXPECT_EQ(b.header.number, 0u);
    EXPECT_EQ(b.header.parent, genesis_hash(genesis)); // block 0 commits to the genesis
    EXPECT_EQ(b.header.timestamp, 0u);
    EXPECT_EQ(b.header.sealer, Address{});
    EXPECT_EQ(b.header.difficulty, 0u);
    EXPECT_EQ(b.header.tx_root, tx_root({}));
    EXPECT_EQ(b.header.state_root, state_root);
    EXPECT_TRUE(b.transactions.empty());
    EXPECT_EQ(b.seal, Signature{});
    EXPECT_EQ(block_hash(genesis_block(genesis, state_root)), block_hash(b));
    EXPECT_NE(block_hash(genesis_block(genesis, sha256(Bytes{'t'}))), block_hash(b));
    // Nobody seals block 0, so the context-free block check does not apply to it.
    EXPECT_EQ(check(b, genesis), BlockError::bad_difficulty);
    const auto back = decode_block(encode(b));
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, b);
}

TEST(GenesisError, EveryReasonHasAName)
{
    EXPECT_EQ(to_string(GenesisError::no_sealers), "no_sealers");
    EXPECT_EQ(to_string(GenesisError::too_many_sealers), "too_many_sealers");
    EXPECT_EQ(to_string(GenesisError::unsorted_sealers), "unsorted_sealers");
    EXPECT_EQ(to_string(GenesisError::address_mismatch), "address_mismatch");
    EXPECT_EQ(to_string(GenesisError::zero_period), "zero_period");
    EXPECT_EQ(to_string(GenesisError::zero_r_est), "zero_r_est");
    EXPECT_EQ(to_string(GenesisError::zero_trigger_blocks), "zero_trigger_blocks");
    EXPECT_EQ(to_string(GenesisError::bad_auto_delay), "bad_auto_delay");
}

} // namespace
} // namespace swarm::chain::test
