// The canonical encoding (node/chain/encoding.hpp): the byte layout is fixed (big-endian, no
// padding), every read is bounds-checked, the first error wins.
#include "node/chain/encoding.hpp"

#include "fixture.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace swarm::chain::test {
namespace {

Bytes every_kind()
{
    Encoder e;
    e.u8(0xAB);
    e.u32(0x01020304);
    e.u64(0x0102030405060708ULL);
    e.i32(-2);
    e.boolean(true);
    e.boolean(false);
    e.fixed(std::array<std::uint8_t, 3>{7, 8, 9});
    e.bytes(Bytes{0xCA, 0xFE});
    e.count(2);
    return e.take();
}

TEST(Encoder, WritesBigEndianWithoutPadding)
{
    const Bytes expected = {0xAB,                                           // u8
                            0x01, 0x02, 0x03, 0x04,                         // u32
                            0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, // u64
                            0xFF, 0xFF, 0xFF, 0xFE,                         // i32 -2, two's complement
                            0x01, 0x00,                                     // true, false
                            0x07, 0x08, 0x09,                               // fixed, no length
                            0x00, 0x00, 0x00, 0x02, 0xCA, 0xFE,             // bytes: u32 length, bytes
                            0x00, 0x00, 0x00, 0x02};                        // count
    EXPECT_EQ(every_kind(), expected);
}

TEST(Decoder, ReadsBackWhatEncoderWrote)
{
    const Bytes b = every_kind();
    Decoder d(b);
    EXPECT_EQ(d.u8(), 0xAB);
    EXPECT_EQ(d.u32(), 0x01020304u);
    EXPECT_EQ(d.u64(), 0x0102030405060708ULL);
    EXPECT_EQ(d.i32(), -2);
    EXPECT_TRUE(d.boolean());
    EXPECT_FALSE(d.boolean());
    EXPECT_EQ((d.fixed<3>()), (std::array<std::uint8_t, 3>{7, 8, 9}));
    EXPECT_EQ(d.bytes(2), (Bytes{0xCA, 0xFE}));
    EXPECT_EQ(d.count(2), 2u);
    EXPECT_EQ(d.remaining(), 0u);
    EXPECT_EQ(d.finish(), std::nullopt);
}

TEST(Decoder, ExtremeIntegersRoundTrip)
{
    Encoder e;
    e.u32(std::numeric_limits<std::uint32_t>::max());
    e.u64(std::numeric_limits<std::uint64_t>::max());
    e.i32(std::numeric_limits<std::int32_t>::min());
    e.i32(std::numeric_limits<std::int32_t>::max());
    Decoder d(e.data());
    EXPECT_EQ(d.u32(), std::numeric_limits<std::uint32_t>::max());
    EXPECT_EQ(d.u64(), std::numeric_limits<std::uint64_t>::max());
    EXPECT_EQ(d.i32(), std::numeric_limits<std::int32_t>::min());
    EXPECT_EQ(d.i32(), std::numeric_limits<std::int32_t>::max());
    EXPECT_EQ(d.finish(), std::nullopt);
}

/// Reads every_kind()'s layout from `b`; returns the first error.
std::optional<DecodeError> read_every_kind(const Bytes& b)
{
    Decoder d(b);
    d.u8();
    d.u32();
    d.u64();
    d.i32();
    d.boolean();
    d.boolean();
    d.fixed<3>();
    d.bytes(2);
    d.count(2);
    return d.finish();
}

TEST(Decoder, EveryPrefixIsTruncated)
{
    const Bytes b = every_kind();
    for (std::size_t n = 0; n < b.size(); ++n)
        EXPECT_EQ(read_every_kind(prefix(b, n)), DecodeError::truncated) << "prefix of " << n << " bytes";
}

TEST(Decoder, TrailingBytesAreRefused)
{
    Bytes b = every_kind();
    b.push_back(0);
    EXPECT_EQ(read_every_kind(b), DecodeError::trailing_bytes);
}

TEST(Decoder, BoolOtherThanZeroOrOneIsInvalid)
{
    for (const std::uint8_t v : {std::uint8_t{2}, std::uint8_t{0x80}, std::uint8_t{0xFF}}) {
        const Bytes b{v};
        Decoder d(b); // the decoder reads `b` in place: keep it alive
        d.boolean();
        EXPECT_EQ(d.finish(), DecodeError::invalid_value) << int(v);
    }
}

TEST(Decoder, CountAboveItsBoundIsOversized)
{
    Encoder e;
    e.count(11);
    Decoder d(e.data());
    EXPECT_EQ(d.count(10), 0u); // nothing for a caller to loop over
    EXPECT_EQ(d.finish(), DecodeError::oversized);

    Decoder at_bound(e.data());
    EXPECT_EQ(at_bound.count(11), 11u);
    EXPECT_EQ(at_bound.finish(), std::nullopt);
}

TEST(Decoder, ByteStringAboveItsBoundIsOversizedWithoutReadingIt)
{
    Encoder e;
    e.u32(0xFFFFFFFF); // a length claiming 4 GiB follows
    Decoder d(e.data());
    EXPECT_TRUE(d.bytes(1024).empty());
    EXPECT_EQ(d.finish(), DecodeError::oversized);
}

TEST(Decoder, ByteStringLongerThanTheInputIsTruncated)
{
    Encoder e;
    e.u32(5);
    e.u8(1);
    Decoder d(e.data());
    EXPECT_TRUE(d.bytes(1024).empty());
    EXPECT_EQ(d.finish(), DecodeError::truncated);
}

TEST(Decoder, FirstErrorWinsAndLaterReadsFail)
{
    const Bytes b{2, 0, 0, 0, 0};
    Decoder d(b);
    d.boolean(); // invalid_value
    EXPECT_FALSE(d.ok());
    EXPECT_EQ(d.u32(), 0u); // the bytes are there, but the decoder has failed
    d.u64();                // would be truncated
    d.fail(DecodeError::unknown_tag);
    EXPECT_EQ(d.error(), DecodeError::invalid_value);
    EXPECT_EQ(d.finish(), DecodeError::invalid_value);
}

TEST(Decoder, FailMarksASemanticError)
{
    const Bytes b{9};
    Decoder d(b);
    d.u8();
    d.fail(DecodeError::unknown_tag);
    EXPECT_EQ(d.finish(), DecodeError::unknown_tag);
}

TEST(Decoder, EmptyInputIsTruncatedAndFixedReadsGiveZeros)
{
    Decoder d(nullptr, 0);
    EXPECT_EQ((d.fixed<4>()), (std::array<std::uint8_t, 4>{}));
    EXPECT_EQ(d.finish(), DecodeError::truncated);
}

// Reads on random inputs (test/fuzz/chain_codec checks every read against a reference reader):
// each read consumes exactly its size or fails, a failed read gives zeros, and after the first
// failure nothing moves.
TEST(Decoder, RandomInputsAreReadExactlyAsFarAsTheyGo)
{
    for (const auto& b : random_inputs(2000, 64)) {
        Decoder d(b);
        while (d.ok() && d.remaining() > 0) {
            const std::size_t before = d.remaining();
            const Bytes got = d.bytes(16);
            if (d.ok()) {
                EXPECT_EQ(before - d.remaining(), 4 + got.size());
            } else {
                EXPECT_TRUE(got.empty());
            }
            const bool was_ok = d.ok();
            const std::size_t mid = d.remaining();
            const std::uint64_t v = d.u64();
            if (d.ok()) {
                EXPECT_EQ(mid - d.remaining(), 8u);
            } else {
                EXPECT_EQ(v, 0u);
            }
            if (was_ok && !d.ok()) {
                EXPECT_EQ(d.remaining(), mid) << "a failed read consumes nothing";
            }
        }
        if (d.ok()) {
            EXPECT_EQ(d.finish(), std::nullopt);
            continue;
        }
        const auto first = d.error();
        const std::size_t at = d.remaining();
        EXPECT_EQ(d.u8(), 0u);
        EXPECT_EQ(d.count(3), 0u);
        EXPECT_EQ(d.remaining(), at);
        EXPECT_EQ(d.finish(), first) << "the first error wins";
    }
}

TEST(DecodeError, EveryReasonHasAName)
{
    EXPECT_EQ(to_string(DecodeError::truncated), "truncated");
    EXPECT_EQ(to_string(DecodeError::oversized), "oversized");
    EXPECT_EQ(to_string(DecodeError::trailing_bytes), "trailing_bytes");
    EXPECT_EQ(to_string(DecodeError::unknown_version), "unknown_version");
    EXPECT_EQ(to_string(DecodeError::unknown_tag), "unknown_tag");
    EXPECT_EQ(to_string(DecodeError::invalid_value), "invalid_value");
}

TEST(Hex, IsLowercaseTwoDigitsPerByte)
{
    EXPECT_EQ(to_hex(std::array<std::uint8_t, 3>{0x00, 0xAB, 0x0F}), "00ab0f");
    EXPECT_EQ(short_hex(std::array<std::uint8_t, 6>{1, 2, 3, 4, 5, 6}), "01020304");
}

TEST(Hash, Sha256MatchesTheFips180Vector)
{
    // FIPS 180-2, appendix B.1: SHA-256("abc").
    EXPECT_EQ(to_hex(sha256(Bytes{'a', 'b', 'c'})), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Hash, TaggedHashSeparatesDomains)
{
    const Bytes data{1, 2, 3};
    EXPECT_NE(tagged_hash("a", data), tagged_hash("b", data));
    EXPECT_NE(tagged_hash("a", data), sha256(data));
    // The zero after the tag: tag "ab" + data "c" differs from tag "a" + data "bc".
    EXPECT_NE(tagged_hash("ab", Bytes{'c'}), tagged_hash("a", Bytes{'b', 'c'}));
}

TEST(Hash, AddressIsTheFirst20BytesOfTheKeysSha256)
{
    const PublicKey key = robot_key(0).public_key();
    const Hash h = sha256(key.data(), key.size());
    const Address a = address_of(key);
    EXPECT_TRUE(std::equal(a.begin(), a.end(), h.begin()));
}

} // namespace
} // namespace swarm::chain::test
