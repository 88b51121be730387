#include "node/chain/keys.hpp"
#include "node/dds/chain_convert.hpp"

#include <gtest/gtest.h>

namespace swarm::node {
namespace {

using namespace swarm::chain;

Transaction signed_tx(Call call)
{
    const auto key = derive_robot_key(3, 1).value();
    Transaction tx;
    tx.nonce = 7;
    tx.call = call;
    sign(tx, 1, key);
    return tx;
}

Block some_block()
{
    Block b;
    b.header.parent[0] = 9;
    b.header.number = 12;
    b.header.timestamp = 24'100;
    b.header.sealer[3] = 4;
    b.header.difficulty = 2;
    b.header.tx_root[1] = 5;
    b.header.state_root[2] = 6;
    b.transactions = {signed_tx(ReportFire{Location{-1200, 345}}), signed_tx(ConfirmFire{2}),
                      signed_tx(ConfirmArrival{3})};
    b.seal[63] = 1;
    return b;
}

sync::ChainMessage message(sync::Payload p) { return sync::ChainMessage{4, 9, 1234, 56, std::move(p)}; }

Attestation some_attestation()
{
    Attestation a{3, Address{1}, Address{2}, 24'000, Location{-250, 410}, Signature{}};
    a.signature[0] = 9;
    return a;
}

TEST(ChainConvert, EveryPayloadRoundTrips)
{
    const std::vector<sync::Payload> payloads = {
        sync::Status{Hash{1, 2, 3}, 17, 33},
        sync::NewBlock{some_block()},
        sync::NewTransaction{signed_tx(ConfirmArrival{1})},
        sync::GetBlocks{{Hash{7}, Hash{8}}, 32},
        sync::Blocks{{some_block(), some_block()}},
        sync::NewTransaction{signed_tx(ConfirmArrival{3, {some_attestation(), some_attestation()}})},
        sync::NewTransaction{signed_tx(ConfirmArrival{3, {}, 0})},
        sync::NewTransaction{signed_tx(ConfirmArrival{3, {some_attestation()}, 71'250})},
        sync::NewTransaction{signed_tx(ConfirmArrival{3, {}, 71'250, 17'500})},
        sync::AttestationRequest{3, Address{7}},
        sync::AttestationAnswer{some_attestation()},
        sync::Countdown{2,
                        Hash{5},
                        {{Address{1}, Signature{3}}, {Address{4}, Signature{5}}},
                        std::nullopt,
                        Address{1},
                        Signature{8}},
        sync::Countdown{2, Hash{5}, {}, 0u, Address{2}, Signature{9}},
        sync::Countdown{0, Hash{}, {{Address{9}, Signature{}}}, 2'147'483'647u},
    };
    for (const auto& p : payloads) {
        const auto m = message(p);
        const auto back = from_msg(to_msg(m));
        ASSERT_TRUE(back.ok()) << "kind " << p.index();
        EXPECT_EQ(back.value(), m) << "kind " << p.index();
    }
}

TEST(ChainConvert, ConvertedBlocksKeepTheirHash)
{
    const auto b = some_block();
    const auto back = from_msg(to_msg(message(sync::NewBlock{b})));
    EXPECT_EQ(block_hash(std::get<sync::NewBlock>(back.value().payload).block), block_hash(b));
}

TEST(ChainConvert, MalformedSamplesAreRefusedWithAReason)
{
    auto unknown_kind = to_msg(message(sync::Status{}));
    unknown_kind.kind(9);
    EXPECT_EQ(from_msg(unknown_kind).error(), WireError::unknown_kind);

    auto two_blocks = to_msg(message(sync::NewBlock{some_block()}));
    two_blocks.blocks().push_back(two_blocks.blocks()[0]);
    EXPECT_EQ(from_msg(two_blocks).error(), WireError::wrong_count);

    auto no_attestation = to_msg(message(sync::AttestationAnswer{some_attestation()}));
    no_attestation.attestations().clear();
    EXPECT_EQ(from_msg(no_attestation).error(), WireError::wrong_count);

    auto attested_report = to_msg(message(sync::NewTransaction{signed_tx(ConfirmFire{1})}));
    attested_report.transactions()[0].attestations().push_back(
        to_msg(message(sync::AttestationAnswer{some_attestation()})).attestations()[0]);
    EXPECT_EQ(from_msg(attested_report).error(), WireError::wrong_count) << "only an arrival carries attestations";

    auto timed_report = to_msg(message(sync::NewTransaction{signed_tx(ConfirmFire{1})}));
    timed_report.transactions()[0].at_ms(5);
    EXPECT_EQ(from_msg(timed_report).error(), WireError::bad_time) << "only an arrival carries a time";
    auto before_zero = to_msg(message(sync::NewTransaction{signed_tx(ConfirmArrival{1})}));
    before_zero.transactions()[0].at_ms(-2);
    EXPECT_EQ(from_msg(before_zero).error(), WireError::bad_time) << "-1 alone means none";
    auto untimed_proposal = to_msg(message(sync::NewTransaction{signed_tx(ConfirmArrival{1})}));
    untimed_proposal.transactions()[0].delay_ms(4000);
    EXPECT_EQ(from_msg(untimed_proposal).error(), WireError::bad_time) << "a proposal rides on a timed arrival";
    auto negative_proposal = to_msg(message(sync::NewTransaction{signed_tx(ConfirmArrival{1, {}, 5})}));
    negative_proposal.transactions()[0].delay_ms(-2);
    EXPECT_EQ(from_msg(negative_proposal).error(), WireError::bad_time) << "-1 alone means none";

    auto bad_call = to_msg(message(sync::NewTransaction{signed_tx(ConfirmFire{1})}));
    bad_call.transactions()[0].call(7);
    EXPECT_EQ(from_msg(bad_call).error(), WireError::unknown_call);

    auto long_locator = to_msg(message(sync::GetBlocks{}));
    long_locator.locator().resize(1000);
    EXPECT_EQ(from_msg(long_locator).error(), WireError::oversized);

    auto no_countdown = to_msg(message(sync::Countdown{}));
    no_countdown.countdowns().clear();
    EXPECT_EQ(from_msg(no_countdown).error(), WireError::wrong_count);
    auto below_minus_one = to_msg(message(sync::Countdown{}));
    below_minus_one.countdowns()[0].steps(-2);
    EXPECT_EQ(from_msg(below_minus_one).error(), WireError::bad_steps) << "-1 alone means not counting";
    auto crowded = to_msg(message(sync::Countdown{}));
    crowded.countdowns()[0].holders().resize(2000);
    EXPECT_EQ(from_msg(crowded).error(), WireError::oversized);
}

TEST(ChainConvert, TheTickKeepsItsNumberFinalFlagChainCountsInOrderAndWhoIsAlive)
{
    swarm_msgs::ClockTick msg;
    msg.tick(41);
    msg.final_tick(true);
    swarm_msgs::ChainCount a;
    a.sender(3);
    a.receiver(1);
    a.count(2);
    swarm_msgs::ChainCount b;
    b.sender(0);
    b.receiver(4);
    b.count(5);
    msg.chain_counts({a, b});
    msg.alive({true, false, true});
    EXPECT_EQ(from_msg(msg), (TickAnnouncement{41, true, {{3, 1, 2}, {0, 4, 5}}, {true, false, true}}));
}

} // namespace
} // namespace swarm::node
