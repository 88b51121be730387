// Ed25519 keys (node/chain/keys.hpp): RFC 8032 vectors, verification rejects every flipped bit,
// PEM round trip and refusal of the wrong kinds of PEM, reproducible robot keys.
#include "node/chain/keys.hpp"

#include "fixture.hpp"

#include <gtest/gtest.h>

#include <string>

namespace swarm::chain::test {
namespace {

template <std::size_t N> std::array<std::uint8_t, N> from_hex(const std::string& s)
{
    std::array<std::uint8_t, N> out{};
    for (std::size_t i = 0; i < N; ++i)
        out[i] = static_cast<std::uint8_t>(std::stoi(s.substr(2 * i, 2), nullptr, 16));
    return out;
}

// RFC 8032 §7.1, TEST 1 (empty message) and TEST 2 (one byte, 0x72).
const auto rfc_seed_1 = from_hex<32>("9d61b19deffd5a60ba844af492ec2cc44449c5697b326919703bac031cae7f60");
const auto rfc_public_1 = from_hex<32>("d75a980182b10ab7d54bfed3c964073a0ee172f3daa62325af021a68f707511a");
const auto rfc_signature_1 = from_hex<64>("e5564300c360ac729086e2cc806e828a84877f1eb8e5d974d873e065224901555fb8821590a3"
                                          "3bacc61e39701cf9b46bd25bf5f0595bbe24655141438e7a100b");
const auto rfc_seed_2 = from_hex<32>("4ccd089b28ff96da9db6c346ec114e0f5b8a319f35aba624da8cf6ed4fb8a6fb");
const auto rfc_public_2 = from_hex<32>("3d4017c3e843895a92b70aa74d1b7ebc9c982ccf2ec4968cc0cd55f12af4660c");
const auto rfc_signature_2 = from_hex<64>("92a009a9f0d4cab8720e820b5f642540a2b27b5416503f8fb3762223ebdb69da085ac1e43e15"
                                          "996e458f3613d0f11d8c387b2eaeb4302aeeb00d291612bb0c00");

// Made with `openssl genpkey -algorithm ed25519` and `openssl pkey -pubout` (OpenSSL 3.0).
const std::string openssl_ed25519_pem = "-----BEGIN PRIVATE KEY-----\n"
                                        "MC4CAQAwBQYDK2VwBCIEIKGg1hrdEJkA9xeElFW+zBGqryxcLvpfKCIJxvVeU8VD\n"
                                        "-----END PRIVATE KEY-----\n";
const auto openssl_ed25519_public = from_hex<32>("8762128543de9e45db1be8f5e1942fd1376635e99616bc7a29cf5cd714f7cddc");
// `openssl genpkey -algorithm x25519`: a valid PKCS#8 key, but for key exchange, not signatures.
const std::string x25519_pem = "-----BEGIN PRIVATE KEY-----\n"
                               "MC4CAQAwBQYDK2VuBCIEIJB04+KODX2Hi4RT+uU+byTuXiNotMoMmU/gePZ7ZmdG\n"
                               "-----END PRIVATE KEY-----\n";
// The Ed25519 key above, `openssl pkey -aes-256-cbc -passout pass:secret`.
const std::string encrypted_pem = "-----BEGIN ENCRYPTED PRIVATE KEY-----\n"
                                  "MIGbMFcGCSqGSIb3DQEFDTBKMCkGCSqGSIb3DQEFDDAcBAiMQkwf7WeStQICCAAw\n"
                                  "DAYIKoZIhvcNAgkFADAdBglghkgBZQMEASoEEPxev0uqac60pmfhyw2S8NYEQBfN\n"
                                  "cMyLRq9f2F9yLnuKoeDCh03B87aqj8QUUdhAwhf/OaFLqLl7h33E4EgpxBRGkCFi\n"
                                  "Q47+V8hpkFxi3S9UwXw=\n"
                                  "-----END ENCRYPTED PRIVATE KEY-----\n";

TEST(KeyPair, MatchesRfc8032Vectors)
{
    const auto k1 = KeyPair::from_seed(rfc_seed_1);
    ASSERT_TRUE(k1);
    EXPECT_EQ(k1->public_key(), rfc_public_1);
    EXPECT_EQ(k1->sign(Bytes{}), rfc_signature_1);
    EXPECT_TRUE(verify(rfc_public_1, Bytes{}, rfc_signature_1));

    const auto k2 = KeyPair::from_seed(rfc_seed_2);
    ASSERT_TRUE(k2);
    EXPECT_EQ(k2->public_key(), rfc_public_2);
    EXPECT_EQ(k2->sign(Bytes{0x72}), rfc_signature_2);
    EXPECT_TRUE(verify(rfc_public_2, Bytes{0x72}, rfc_signature_2));
}

TEST(KeyPair, SameSeedGivesSameKeyAndSameSignatures)
{
    const auto a = KeyPair::from_seed(rfc_seed_2).value();
    const auto b = KeyPair::from_seed(rfc_seed_2).value();
    EXPECT_EQ(a.public_key(), b.public_key());
    EXPECT_EQ(a.address(), b.address());
    const Bytes msg{1, 2, 3};
    EXPECT_EQ(a.sign(msg), b.sign(msg)); // RFC 8032: deterministic
}

TEST(KeyPair, AddressIsAddressOfThePublicKey)
{
    const auto k = robot_key(0);
    EXPECT_EQ(k.address(), address_of(k.public_key()));
}

TEST(KeyPair, CopiesSignAlike)
{
    const auto k = robot_key(1);
    const KeyPair copy = k; // NOLINT: the copy is the point
    const Bytes msg{9, 9};
    EXPECT_EQ(copy.sign(msg), k.sign(msg));
    EXPECT_EQ(copy.public_key(), k.public_key());
}

TEST(Verify, AcceptsTheSignersSignature)
{
    const auto k = robot_key(0);
    const Bytes msg{'f', 'i', 'r', 'e'};
    EXPECT_TRUE(verify(k.public_key(), msg, k.sign(msg)));
}

TEST(Verify, RejectsEveryFlippedBitOfTheSignature)
{
    const auto k = robot_key(0);
    const Bytes msg{'f', 'i', 'r', 'e'};
    const Signature sig = k.sign(msg);
    for (std::size_t bit = 0; bit < 8 * sig.size(); ++bit)
        EXPECT_FALSE(verify(k.public_key(), msg, flip_bit(sig, bit))) << "bit " << bit;
}

TEST(Verify, RejectsEveryFlippedBitOfTheMessage)
{
    const auto k = robot_key(0);
    const Bytes msg{'f', 'i', 'r', 'e'};
    const Signature sig = k.sign(msg);
    for (std::size_t bit = 0; bit < 8 * msg.size(); ++bit)
        EXPECT_FALSE(verify(k.public_key(), flip_bit(msg, bit), sig)) << "bit " << bit;
    EXPECT_FALSE(verify(k.public_key(), Bytes{'f', 'i', 'r'}, sig));
    EXPECT_FALSE(verify(k.public_key(), Bytes{'f', 'i', 'r', 'e', 0}, sig));
}

TEST(Verify, RejectsEveryFlippedBitOfThePublicKey)
{
    const auto k = robot_key(0);
    const Bytes msg{'f', 'i', 'r', 'e'};
    const Signature sig = k.sign(msg);
    for (std::size_t bit = 0; bit < 8 * k.public_key().size(); ++bit)
        EXPECT_FALSE(verify(flip_bit(k.public_key(), bit), msg, sig)) << "bit " << bit;
}

TEST(Verify, RejectsAnotherKeysSignatureAndTheAllZeroSignature)
{
    const Bytes msg{1};
    EXPECT_FALSE(verify(robot_key(0).public_key(), msg, robot_key(1).sign(msg)));
    EXPECT_FALSE(verify(robot_key(0).public_key(), msg, Signature{}));
    EXPECT_FALSE(verify(PublicKey{}, msg, Signature{}));
}

TEST(Verify, RejectsNonCanonicalS)
{
    // RFC 8032 §5.1.7: S must be < L. S + L is the same point equation but a second encoding;
    // accepting it would make signatures (and so tx hashes) malleable.
    const auto k = robot_key(0);
    const Bytes msg{1};
    Signature sig = k.sign(msg);
    // L = 2^252 + 27742317777372353535851937790883648493, little-endian.
    const std::array<std::uint8_t, 32> l = {0xed, 0xd3, 0xf5, 0x5c, 0x1a, 0x63, 0x12, 0x58, 0xd6, 0x9c, 0xf7,
                                            0xa2, 0xde, 0xf9, 0xde, 0x14, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                                            0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x10};
    unsigned carry = 0;
    for (std::size_t i = 0; i < 32; ++i) {
        const unsigned sum = sig[32 + i] + l[i] + carry;
        sig[32 + i] = static_cast<std::uint8_t>(sum);
        carry = sum >> 8;
    }
    ASSERT_EQ(carry, 0u); // S < L < 2^253, so S + L < 2^254 fits
    EXPECT_FALSE(verify(k.public_key(), msg, sig));
}

TEST(Pem, RoundTripKeepsTheKey)
{
    const auto k = robot_key(3);
    const auto pem = k.to_pem();
    ASSERT_TRUE(pem);
    EXPECT_EQ(pem->rfind("-----BEGIN PRIVATE KEY-----\n", 0), 0u) << *pem; // PKCS#8, unencrypted
    const auto back = KeyPair::from_pem(*pem);
    ASSERT_TRUE(back) << to_string(back.error());
    EXPECT_EQ(back->public_key(), k.public_key());
    EXPECT_EQ(back->sign(Bytes{5}), k.sign(Bytes{5}));
    EXPECT_EQ(back->to_pem().value(), *pem);
}

TEST(Pem, ReadsOpensslGeneratedKeys)
{
    const auto k = KeyPair::from_pem(openssl_ed25519_pem);
    ASSERT_TRUE(k) << to_string(k.error());
    EXPECT_EQ(k->public_key(), openssl_ed25519_public);
    EXPECT_EQ(k->to_pem().value(), openssl_ed25519_pem);
}

TEST(Pem, RefusesGarbage)
{
    for (const std::string s : {"", "hello", "-----BEGIN PRIVATE KEY-----\n-----END PRIVATE KEY-----\n",
                                "-----BEGIN PRIVATE KEY-----\nMC4CAQAwBQYDK2VwBCIEIKGg\n-----END PRIVATE KEY-----\n"}) {
        const auto k = KeyPair::from_pem(s);
        ASSERT_FALSE(k) << s;
        EXPECT_EQ(k.error(), KeyError::invalid_pem) << s;
    }
    EXPECT_EQ(KeyPair::from_pem(std::string(100'000, 'A')).error(), KeyError::invalid_pem);
}

TEST(Pem, RefusesOtherAlgorithms)
{
    const auto k = KeyPair::from_pem(x25519_pem);
    ASSERT_FALSE(k);
    EXPECT_EQ(k.error(), KeyError::not_ed25519);
}

TEST(Pem, RefusesEncryptedKeysWithoutAskingForAPassword)
{
    // The default OpenSSL callback would prompt on the terminal; a robot process must not block.
    const auto k = KeyPair::from_pem(encrypted_pem);
    ASSERT_FALSE(k);
    EXPECT_EQ(k.error(), KeyError::invalid_pem);
}

TEST(DeriveRobotKey, IsDeterministic)
{
    EXPECT_EQ(derive_robot_key(1, 0).value().public_key(), derive_robot_key(1, 0).value().public_key());
    EXPECT_EQ(derive_robot_key(1, 0).value().to_pem().value(), derive_robot_key(1, 0).value().to_pem().value());
}

TEST(DeriveRobotKey, IsPinned)
{
    // Changing the derivation changes every run's keys and block hashes: do it on purpose only.
    EXPECT_EQ(to_hex(derive_robot_key(1, 0).value().public_key()),
              "6c491bd62ed1329568070bde9291b52f1da41381e5c885d36a78c43e72ec0ebd");
}

TEST(DeriveRobotKey, DiffersBySeedAndByRobot)
{
    const auto base = derive_robot_key(1, 0).value().public_key();
    EXPECT_NE(derive_robot_key(2, 0).value().public_key(), base);
    EXPECT_NE(derive_robot_key(1, 1).value().public_key(), base);
    // Fixed-width fields: (seed, robot) pairs cannot run into each other.
    EXPECT_NE(derive_robot_key(0, 1).value().public_key(), derive_robot_key(1, 0).value().public_key());
    std::vector<PublicKey> keys;
    for (std::uint32_t r = 0; r < 50; ++r)
        keys.push_back(derive_robot_key(7, r).value().public_key());
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
}

TEST(KeyError, EveryReasonHasAName)
{
    EXPECT_EQ(to_string(KeyError::invalid_pem), "invalid_pem");
    EXPECT_EQ(to_string(KeyError::not_ed25519), "not_ed25519");
    EXPECT_EQ(to_string(KeyError::openssl_failure), "openssl_failure");
}

} // namespace
} // namespace swarm::chain::test
