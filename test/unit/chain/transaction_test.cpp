// Transactions (node/chain/transaction.hpp): encoding round trip and refusal of every malformed
// class, the signing payload, and each TxError of the context-free check.
#include "node/chain/transaction.hpp"

#include "fixture.hpp"

#include <gtest/gtest.h>

namespace swarm::chain::test {
namespace {

class TransactionTest : public ChainFixture {
protected:
    Transaction tx = signed_tx(robot_key(0), 5, ReportFire{Location{-1, 2}});
};

// Byte offsets in the encoding: version, from (20), nonce (8), then the call tag.
constexpr std::size_t tag_offset = 1 + 20 + 8;

TEST_F(TransactionTest, RoundTripsEveryCall)
{
    for (const auto& call : every_call()) {
        const Transaction t = signed_tx(robot_key(1), 9, call);
        const auto back = decode_transaction(encode(t));
        ASSERT_TRUE(back) << to_string(back.error());
        EXPECT_EQ(*back, t);
    }
}

TEST_F(TransactionTest, EncodingStartsWithTheVersionAndTagsTheCall)
{
    const auto calls = every_call();
    for (std::size_t i = 0; i < calls.size(); ++i) {
        const Bytes b = encode(signed_tx(robot_key(1), 0, calls[i]));
        EXPECT_EQ(b[0], transaction_format_version);
        EXPECT_EQ(b[0], 1);
        EXPECT_EQ(b[tag_offset], i) << "call " << i; // 0 ReportFire, 1 ConfirmFire, 2 ConfirmArrival
    }
    // version + from + nonce + tag + two i32 + signature
    EXPECT_EQ(encode(tx).size(), 1u + 20 + 8 + 1 + 8 + 64);
}

TEST_F(TransactionTest, EveryPrefixIsTruncated)
{
    for (const auto& call : every_call()) {
        const Bytes b = encode(signed_tx(robot_key(1), 3, call));
        for (std::size_t n = 0; n < b.size(); ++n) {
            const auto r = decode_transaction(prefix(b, n));
            ASSERT_FALSE(r) << "prefix of " << n << " bytes";
            EXPECT_EQ(r.error(), DecodeError::truncated) << "prefix of " << n << " bytes";
        }
    }
}

TEST_F(TransactionTest, TrailingBytesAreRefused)
{
    Bytes b = encode(tx);
    b.push_back(0);
    EXPECT_EQ(decode_transaction(b).error(), DecodeError::trailing_bytes);
}

TEST_F(TransactionTest, UnknownVersionIsRefused)
{
    for (const std::uint8_t v : {std::uint8_t{0}, std::uint8_t{2}, std::uint8_t{0xFF}}) {
        Bytes b = encode(tx);
        b[0] = v;
        EXPECT_EQ(decode_transaction(b).error(), DecodeError::unknown_version) << int(v);
    }
}

TEST_F(TransactionTest, UnknownCallTagIsRefused)
{
    for (const std::uint8_t tag : {std::uint8_t{6}, std::uint8_t{0xFF}}) {
        Bytes b = encode(tx);
        b[tag_offset] = tag;
        EXPECT_EQ(decode_transaction(b).error(), DecodeError::unknown_tag) << int(tag);
    }
}

// The decoder on random bytes (test/fuzz/chain_codec goes much further): with a valid version
// and call tag every field is fixed-size, so only the length can be wrong.
TEST_F(TransactionTest, RandomBytesDecodeToTheirOwnEncodingOrFailWithANamedReason)
{
    const std::size_t call_size[] = {8, 4, 4}; // report_fire: two i32; the confirmations: a u32
    for (auto b : random_inputs(3000, 120)) {
        const auto r = decode_transaction(b);
        if (r) {
            EXPECT_EQ(encode(*r), b);
        } else {
            EXPECT_NE(to_string(r.error()), "unknown");
        }
        if (b.size() <= tag_offset)
            continue;
        b[0] = transaction_format_version;
        // The calls of fixed size (an attested arrival's count decides its size).
        b[tag_offset] = static_cast<std::uint8_t>(b[tag_offset] % 3);
        const auto walked = decode_transaction(b);
        const std::size_t size = tag_offset + 1 + call_size[b[tag_offset]] + 64;
        if (b.size() == size) {
            ASSERT_TRUE(walked) << to_string(walked.error());
            EXPECT_EQ(encode(*walked), b);
        } else {
            EXPECT_EQ(walked.error(), b.size() < size ? DecodeError::truncated : DecodeError::trailing_bytes);
        }
    }
}

// An arrival with attestations (issue 13): its own tag, so that one without keeps the paper's bytes.
class AttestedArrivalTest : public TransactionTest {
protected:
    ConfirmArrival arrival{2,
                           {attestation(robot_key(1), robot_key(0), 2, Location{10, -20}),
                            attestation(robot_key(3), robot_key(0), 2, Location{-5, 7}, 23'500)}};
    Transaction attested = signed_tx(robot_key(0), 4, arrival);
};

TEST_F(AttestedArrivalTest, RoundTripsUnderItsOwnTagAndEveryPrefixIsTruncated)
{
    const Bytes b = encode(attested);
    EXPECT_EQ(b[tag_offset], static_cast<std::uint8_t>(CallTag::attested_arrival));
    const auto back = decode_transaction(b);
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(*back, attested);
    for (std::size_t n = 0; n < b.size(); ++n)
        EXPECT_EQ(decode_transaction(prefix(b, n)).error(), DecodeError::truncated) << n;
}

TEST_F(AttestedArrivalTest, ATimedArrivalRoundTripsUnderItsOwnTagWithOrWithoutAttestations)
{
    // glbs.ready_on: state (issue 23): the arrival says when the robot arrived.
    for (auto timed : {ConfirmArrival{2, {}, 41'300}, ConfirmArrival{2, arrival.attestations, 41'300}}) {
        const Transaction timed_tx = signed_tx(robot_key(0), 4, timed);
        const Bytes b = encode(timed_tx);
        EXPECT_EQ(b[tag_offset], static_cast<std::uint8_t>(CallTag::timed_arrival));
        const auto back = decode_transaction(b);
        ASSERT_TRUE(back) << to_string(back.error());
        EXPECT_EQ(*back, timed_tx);
        EXPECT_NE(tx_hash(timed_tx), tx_hash(signed_tx(robot_key(0), 4, ConfirmArrival{2, timed.attestations})));
        for (std::size_t n = 0; n < b.size(); ++n)
            EXPECT_EQ(decode_transaction(prefix(b, n)).error(), DecodeError::truncated) << n;
    }
}

TEST_F(AttestedArrivalTest, AProposingArrivalRoundTripsUnderItsOwnTagAndATimedOneKeepsItsBytes)
{
    // glbs.imposed_delay: auto (issue 27): the timed arrival also proposes a Δt.
    for (const auto& attestations : {std::vector<Attestation>{}, arrival.attestations}) {
        const ConfirmArrival timed{2, attestations, 41'300};
        ConfirmArrival proposing = timed;
        proposing.delay_ms = 17'500;
        const Transaction proposing_tx = signed_tx(robot_key(0), 4, proposing);
        const Bytes b = encode(proposing_tx);
        EXPECT_EQ(b[tag_offset], static_cast<std::uint8_t>(CallTag::proposing_arrival));
        EXPECT_EQ(b.size(), encode(signed_tx(robot_key(0), 4, timed)).size() + 8)
            << "the timed arrival's bytes, and Δt";
        const auto back = decode_transaction(b);
        ASSERT_TRUE(back) << to_string(back.error());
        EXPECT_EQ(*back, proposing_tx);
        EXPECT_NE(tx_hash(proposing_tx), tx_hash(signed_tx(robot_key(0), 4, timed)));
        for (std::size_t n = 0; n < b.size(); ++n)
            EXPECT_EQ(decode_transaction(prefix(b, n)).error(), DecodeError::truncated) << n;
    }
}

TEST_F(AttestedArrivalTest, AnArrivalWithoutAttestationsKeepsThePapersTagAndSize)
{
    const Bytes b = encode(signed_tx(robot_key(0), 4, ConfirmArrival{2}));
    EXPECT_EQ(b[tag_offset], static_cast<std::uint8_t>(CallTag::confirm_arrival));
    EXPECT_EQ(b.size(), 1u + 20 + 8 + 1 + 4 + 64);
}

TEST_F(AttestedArrivalTest, TheAttestedTagWithNoAttestationOrTooManyIsRefused)
{
    // A second encoding of the paper's arrival would give one call two hashes.
    Bytes none = encode(attested);
    none[tag_offset + 1 + 4 + 3] = 0; // the count (u32, big-endian) becomes 0
    none.resize(tag_offset + 1 + 4 + 4 + 64);
    EXPECT_EQ(decode_transaction(none).error(), DecodeError::invalid_value);
    Bytes many = encode(attested);
    many[tag_offset + 1 + 4 + 3] = static_cast<std::uint8_t>(max_attestations + 1);
    EXPECT_EQ(decode_transaction(many).error(), DecodeError::oversized);
}

TEST_F(AttestedArrivalTest, CheckAcceptsAttestationsOfOtherSealersAboutTheSenderAndThisFire)
{
    EXPECT_EQ(check(attested, genesis), std::nullopt);
}

TEST_F(AttestedArrivalTest, CheckRefusesEveryAttestationThatDoesNotVouchForThisSenderAtThisFire)
{
    const auto with = [&](Attestation a) {
        ConfirmArrival c = arrival;
        c.attestations[0] = a;
        return check(signed_tx(robot_key(0), 4, c), genesis);
    };
    const Location at{10, -20};
    EXPECT_EQ(with(attestation(robot_key(1), robot_key(2), 2, at)), TxError::bad_attestation) << "another subject";
    EXPECT_EQ(with(attestation(robot_key(1), robot_key(0), 3, at)), TxError::bad_attestation) << "another fire";
    EXPECT_EQ(with(attestation(robot_key(0), robot_key(0), 2, at)), TxError::bad_attestation) << "its own";
    EXPECT_EQ(with(attestation(robot_key(3), robot_key(0), 2, at)), TxError::bad_attestation) << "an attester twice";
    EXPECT_EQ(with(attestation(outsider_key(), robot_key(0), 2, at)), TxError::bad_attestation) << "not a sealer";
    EXPECT_EQ(with(attestation(robot_key(1), robot_key(0), 2, at, 24'000, fixture_chain_id + 1)),
              TxError::bad_attestation)
        << "another chain's";
    Attestation moved = arrival.attestations[0];
    moved.subject_at.x_mm += 1; // what the attester did not say
    EXPECT_EQ(with(moved), TxError::bad_attestation);
}

TEST_F(TransactionTest, SigningPayloadExcludesTheSignature)
{
    Transaction other = tx;
    other.signature = Signature{};
    EXPECT_EQ(signing_payload(fixture_chain_id, other), signing_payload(fixture_chain_id, tx));
}

TEST_F(TransactionTest, SigningPayloadCoversChainIdFromNonceAndCall)
{
    const Bytes base = signing_payload(fixture_chain_id, tx);
    EXPECT_NE(signing_payload(fixture_chain_id + 1, tx), base);
    Transaction t = tx;
    t.from = robot_key(1).address();
    EXPECT_NE(signing_payload(fixture_chain_id, t), base);
    t = tx;
    t.nonce += 1;
    EXPECT_NE(signing_payload(fixture_chain_id, t), base);
    t = tx;
    t.call = ReportFire{Location{-1, 3}};
    EXPECT_NE(signing_payload(fixture_chain_id, t), base);
    t = tx;
    t.call = ConfirmFire{0};
    EXPECT_NE(signing_payload(fixture_chain_id, t), base);
}

TEST_F(TransactionTest, SigningPayloadIsDomainTagged)
{
    const std::string tag = "swarmswitch/tx/sign";
    const Bytes p = signing_payload(fixture_chain_id, tx);
    ASSERT_GT(p.size(), tag.size());
    EXPECT_TRUE(std::equal(tag.begin(), tag.end(), p.begin()));
    EXPECT_EQ(p[tag.size()], 0);
}

TEST_F(TransactionTest, SignSetsFromAndSignature)
{
    const auto k = robot_key(2);
    Transaction t;
    t.nonce = 1;
    t.call = ConfirmFire{0};
    sign(t, fixture_chain_id, k);
    EXPECT_EQ(t.from, k.address());
    EXPECT_TRUE(verify(k.public_key(), signing_payload(fixture_chain_id, t), t.signature));
}

TEST_F(TransactionTest, TxHashIsDeterministicAndCoversEveryField)
{
    EXPECT_EQ(tx_hash(tx), tx_hash(signed_tx(robot_key(0), 5, ReportFire{Location{-1, 2}})));
    Transaction t = tx;
    t.signature[0] ^= 1;
    EXPECT_NE(tx_hash(t), tx_hash(tx));
    t = tx;
    t.nonce = 6;
    EXPECT_NE(tx_hash(t), tx_hash(tx));
    EXPECT_EQ(tx_hash(tx), tagged_hash("swarmswitch/tx", encode(tx)));
}

// ---- check: one accepted case and one violating case per reason ---------------------------------

TEST_F(TransactionTest, CheckAcceptsEveryCallSignedByAnySealer)
{
    for (std::uint32_t r = 0; r < fixture_robots; ++r)
        for (const auto& call : every_call())
            EXPECT_EQ(check(signed_tx(robot_key(r), 0, call), genesis), std::nullopt) << "robot " << r;
}

TEST_F(TransactionTest, CheckRefusesUnknownSender)
{
    EXPECT_EQ(check(signed_tx(outsider_key(), 0, ConfirmFire{0}), genesis), TxError::unknown_sender);
}

TEST_F(TransactionTest, CheckRefusesBadSignature)
{
    for (std::size_t bit = 0; bit < 8 * tx.signature.size(); bit += 37) {
        Transaction t = tx;
        t.signature = flip_bit(t.signature, bit);
        EXPECT_EQ(check(t, genesis), TxError::bad_signature) << "bit " << bit;
    }
}

TEST_F(TransactionTest, CheckRefusesAChangedFieldAfterSigning)
{
    Transaction t = tx;
    t.nonce += 1;
    EXPECT_EQ(check(t, genesis), TxError::bad_signature);
    t = tx;
    t.call = ReportFire{Location{0, 2}};
    EXPECT_EQ(check(t, genesis), TxError::bad_signature);
    // Another sealer's address on robot 0's signature: the sender is known, the signature is not its.
    t = tx;
    t.from = robot_key(1).address();
    EXPECT_EQ(check(t, genesis), TxError::bad_signature);
}

TEST_F(TransactionTest, CheckRefusesAnotherChainsTransaction)
{
    // Same keys, another chain id: a replay from another swarm.
    EXPECT_EQ(check(signed_tx(robot_key(0), 0, ConfirmFire{0}, fixture_chain_id + 1), genesis), TxError::bad_signature);
}

TEST_F(TransactionTest, DecodeAndCheck)
{
    const auto ok = decode_and_check_transaction(encode(tx), genesis);
    ASSERT_TRUE(ok);
    EXPECT_EQ(*ok, tx);
    EXPECT_EQ(decode_and_check_transaction(prefix(encode(tx), 10), genesis).error(), TxError::malformed);
    Bytes tampered = encode(tx);
    tampered.back() ^= 1;
    EXPECT_EQ(decode_and_check_transaction(tampered, genesis).error(), TxError::bad_signature);
    EXPECT_EQ(decode_and_check_transaction(encode(signed_tx(outsider_key(), 0, ConfirmFire{0})), genesis).error(),
              TxError::unknown_sender);
}

TEST(TxError, EveryReasonHasAName)
{
    EXPECT_EQ(to_string(TxError::malformed), "malformed");
    EXPECT_EQ(to_string(TxError::unknown_sender), "unknown_sender");
    EXPECT_EQ(to_string(TxError::bad_signature), "bad_signature");
}

} // namespace
} // namespace swarm::chain::test
