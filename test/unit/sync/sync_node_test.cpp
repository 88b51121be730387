// The sync protocol on the toy lockstep bus (swarm_fixture.hpp): multi-hop convergence, late
// joiners catching up in batches, partitions and Clique's minority stall, hostile inputs, relay
// without echoes, determinism.
#include "swarm_fixture.hpp"

#include "node/chain/clique.hpp"

#include <map>
#include <set>
#include <tuple>

namespace swarm::sync::test {
namespace {

std::set<chain::Address> canonical_sealers(const chain::BlockTree& tree)
{
    std::set<chain::Address> out;
    for (chain::BlockNumber n = 1; n <= tree.height(); ++n)
        out.insert(tree.find(*tree.canonical(n))->header.sealer);
    return out;
}

bool on_canonical_chain(const chain::BlockTree& tree, const chain::Transaction& tx, chain::BlockNumber from = 1)
{
    for (chain::BlockNumber n = from; n <= tree.height(); ++n)
        for (const auto& t : tree.find(*tree.canonical(n))->transactions)
            if (t == tx)
                return true;
    return false;
}

template <class P> std::size_t count_payloads(const std::vector<ChainMessage>& msgs, RobotId receiver)
{
    std::size_t n = 0;
    for (const auto& m : msgs)
        n += m.receiver == receiver && std::holds_alternative<P>(m.payload);
    return n;
}

std::size_t count_drops(const StepReport& r, DropReason reason, RobotId sender)
{
    std::size_t n = 0;
    for (const auto& d : r.dropped)
        n += d.reason == reason && d.sender == sender;
    return n;
}

const StepReport::Rejected* find_drop(const StepReport& r, DropReason reason, RobotId sender)
{
    for (const auto& d : r.dropped)
        if (d.reason == reason && d.sender == sender)
            return &d;
    return nullptr;
}

SyncParams sealing_until(chain::TimestampMs t)
{
    SyncParams p;
    p.seal_until = t;
    return p;
}

TEST(KnownSet, ForgetsTheOldestBeyondItsCapacity)
{
    KnownSet known(2);
    const chain::Hash a{1}, b{2}, c{3};
    known.insert(a);
    known.insert(b);
    known.insert(a); // already known: keeps its place
    known.insert(c);
    EXPECT_FALSE(known.contains(a));
    EXPECT_TRUE(known.contains(b));
    EXPECT_TRUE(known.contains(c));
    EXPECT_EQ(known.size(), 2u);
}

// Attestations (issue 13's defence against a false arrival): a neighbour attests what its own
// range-and-bearing sensor shows, signed; the asker keeps the answers that are about itself.
TEST(SyncNode, ANeighbourAttestsWhereItSeesTheAskerAndNothingItDoesNotSee)
{
    Swarm swarm(3, 1, sealing_until(0), full());
    const chain::Location where{1'200, -300};
    swarm.nodes[1].see({{0, where}}); // robot 1 sees robot 0 there
    swarm.nodes[2].see({});           // robot 2 sees nobody
    swarm.nodes[0].request_attestations(4);
    swarm.run_until(5);
    const auto got = swarm.nodes[0].attestations(4, 0);
    ASSERT_EQ(got.size(), 1u) << "robot 2 does not see robot 0: no answer";
    EXPECT_EQ(got[0].attester, swarm.nodes[1].address());
    EXPECT_EQ(got[0].subject, swarm.nodes[0].address());
    EXPECT_EQ(got[0].fire, 4u);
    EXPECT_EQ(got[0].subject_at, where);
    EXPECT_TRUE(chain::verify(got[0], swarm.genesis)) << "signed by robot 1";
    EXPECT_TRUE(swarm.nodes[0].attestations(5, 0).empty()) << "another fire";
    EXPECT_TRUE(swarm.nodes[0].attestations(4, got[0].time_ms + 1).empty()) << "taken before `since`";
}

TEST(SyncNode, AnAttestationNobodyAskedForOrNotSignedByItsAttesterIsDropped)
{
    Swarm swarm(2, 1, sealing_until(0), full());
    swarm.nodes[1].see({{0, chain::Location{1, 2}}});
    bool forge = false;
    swarm.tamper = [&](Tick, RobotId receiver, std::vector<ChainMessage>& inbox) {
        for (auto& m : inbox)
            if (auto* a = std::get_if<AttestationAnswer>(&m.payload); a && receiver == 0 && forge)
                a->attestation.subject_at.x_mm += 1'000; // not what robot 1 signed
    };
    swarm.nodes[0].request_attestations(0);
    swarm.run_until(5);
    ASSERT_EQ(swarm.nodes[0].attestations(0, 0).size(), 1u);
    forge = true;
    swarm.nodes[0].request_attestations(0);
    swarm.run_until(10);
    std::size_t invalid = 0;
    for (const auto& r : swarm.reports[0])
        invalid += count_drops(r, DropReason::invalid_attestation, 1);
    EXPECT_EQ(invalid, 1u);
    EXPECT_EQ(swarm.nodes[0].attestations(0, 0)[0].subject_at, (chain::Location{1, 2})) << "the forged one is not kept";

    // Unasked: robot 1 answers a request robot 0 never made (one injected in its name).
    Swarm other(2, 1, sealing_until(0), full());
    other.nodes[1].see({{0, chain::Location{1, 2}}});
    other.tamper = [&](Tick, RobotId receiver, std::vector<ChainMessage>& inbox) {
        if (receiver == 1 && other.tick == 1)
            inbox.push_back(ChainMessage{0, 1, 0, 999, AttestationRequest{3, other.nodes[0].address()}});
    };
    other.run_until(5);
    std::size_t unsolicited = 0;
    for (const auto& r : other.reports[0])
        unsolicited += count_drops(r, DropReason::unsolicited, 1);
    EXPECT_EQ(unsolicited, 1u) << "robot 0 asked about no fire";
    EXPECT_TRUE(other.nodes[0].attestations(3, 0).empty());
}

TEST(SyncNode, EightRobotsOnALineConvergeOnOneChainFromSeveralSealers)
{
    Swarm swarm(8, 1, sealing_until(120'000), line());
    swarm.run_until(1200);
    ASSERT_TRUE(swarm.settle(swarm.all(), 20)) << "heads differ 2 s after sealing stopped";
    const auto& tree = swarm.nodes[7].tree();
    EXPECT_GE(tree.height(), 40u) << "about one block per 2 s period";
    const auto sealers = canonical_sealers(tree);
    EXPECT_GE(sealers.size(), 4u) << "blocks come from several sealers";
    // Multi-hop: the far ends built on each other's blocks, seven hops apart.
    EXPECT_TRUE(sealers.count(swarm.nodes[0].address()) && sealers.count(swarm.nodes[7].address()));
}

TEST(SyncNode, ALateJoinerCatchesUpInSeveralBatches)
{
    constexpr RobotId late = 5;
    constexpr Tick join = 600;
    // Sealing stops when the late robot joins: no new block is relayed to it, so only its own
    // GetBlocks requests can bring it the chain.
    SyncParams params = sealing_until(join * tick_ms);
    params.batch_blocks = 4;
    Swarm swarm(6, 2, params, [](RobotId a, RobotId b, Tick k) {
        if (b == late)
            return a == 4 && k >= join;
        return a + 1 == b;
    });
    swarm.run_until(join);
    EXPECT_LE(swarm.nodes[late].tree().height(), 1u) << "alone, a sealer seals at most one block (EIP-225)";
    const auto height = swarm.nodes[0].tree().height();
    ASSERT_GE(height, 20u);
    const std::size_t before = swarm.sent.size();
    // A batch per round trip (2 ticks), asked again at once rather than at the next beacon.
    ASSERT_TRUE(swarm.settle(swarm.all(), 2 * (height / 4 + 1) + 4));

    const std::vector<ChainMessage> after(swarm.sent.begin() + static_cast<std::ptrdiff_t>(before), swarm.sent.end());
    std::size_t answers = 0;
    for (const auto& m : after)
        if (const auto* b = std::get_if<Blocks>(&m.payload); b && m.receiver == late && !b->blocks.empty()) {
            ++answers;
            EXPECT_LE(b->blocks.size(), 4u) << "at most batch_blocks per answer";
        }
    EXPECT_GT(answers, 1u) << "caught up in more than one batch";
    for (const auto& m : after) {
        if (const auto* g = std::get_if<GetBlocks>(&m.payload); g && m.sender == late) {
            EXPECT_EQ(g->locator.back(), *swarm.nodes[late].tree().canonical(0)) << "the locator ends with genesis";
        }
    }
}

TEST(SyncNode, PartitionsMergeAndTheStalledMinorityIsReorganisedKeepingItsTransaction)
{
    constexpr Tick split = 100, merge = 600;
    const std::set<RobotId> minority = {0, 1}; // floor(5/2) = 2 sealers
    Swarm swarm(5, 3, sealing_until(120'000), partitions(minority, split, merge));
    swarm.run_until(split + 1);
    chain::BlockNumber split_height = 0;
    for (const auto& n : swarm.nodes)
        split_height = std::max(split_height, n.tree().height());
    const auto tx = swarm.nodes[0].submit(chain::ReportFire{chain::Location{100, 200}});
    EXPECT_EQ(tx.nonce, 0u);
    swarm.run_until(merge);

    for (const RobotId i : minority) {
        EXPECT_LE(swarm.nodes[i].tree().height(), split_height + minority.size()) << "node " << i;
        std::size_t sealed = 0;
        for (Tick k = split; k < merge; ++k)
            sealed += swarm.reports[i][k].sealed.size();
        EXPECT_LE(sealed, 1u) << "node " << i << " sealed more than one block in the minority";
    }
    ASSERT_TRUE(on_canonical_chain(swarm.nodes[0].tree(), tx, split_height))
        << "precondition: the minority included the transaction";
    EXPECT_GE(swarm.nodes[2].tree().height(), split_height + 15) << "the majority keeps sealing";
    EXPECT_EQ(swarm.nodes[2].tree().head_state().nonce(swarm.nodes[0].address()), 0u);

    const std::size_t before_merge = swarm.sent.size();
    swarm.run_until(1200);
    ASSERT_TRUE(swarm.settle(swarm.all(), 20));
    for (const RobotId i : minority) {
        std::optional<Tick> reorganised;
        for (Tick k = merge; k < swarm.tick && !reorganised; ++k)
            for (const auto& h : swarm.reports[i][k].head_changes)
                if (h.reorg)
                    reorganised = k;
        ASSERT_TRUE(reorganised) << "node " << i;
        // The reorg hands the abandoned transaction to the neighbours that never had it.
        bool handed = false;
        for (auto it = swarm.sent.begin() + static_cast<std::ptrdiff_t>(before_merge); it != swarm.sent.end(); ++it)
            if (const auto* t = std::get_if<NewTransaction>(&it->payload))
                handed |= it->sender == i && it->tick == *reorganised && !minority.count(it->receiver) && t->tx == tx;
        EXPECT_TRUE(handed) << "node " << i;
    }
    const auto& tree = swarm.nodes[4].tree();
    EXPECT_TRUE(on_canonical_chain(tree, tx)) << "the abandoned transaction is in the final chain";
    EXPECT_EQ(tree.head_state().nonce(swarm.nodes[0].address()), 1u);
    EXPECT_EQ(tree.head_state().contract().fire_count(), 1u);
}

TEST(SyncNode, HostileInputsAreDroppedWithTheirReasonAndTheNodeKeepsWorking)
{
    constexpr Tick attack = 300;
    constexpr RobotId victim = 2; // on the line 0-1-2-3-4: linked to 1 and 3 only
    Swarm swarm(5, 4, sealing_until(80'000), line());
    const auto& g = swarm.genesis;

    const chain::BlockTree fresh(g);
    const auto forged_block =
        chain::build_block(g, fresh.head().header, fresh.head_hash(), fresh.head_state(), {}, 2'000, outsider_key());
    chain::Transaction bad_signature;
    bad_signature.call = chain::ConfirmFire{0};
    chain::sign(bad_signature, g.chain_id, robot_key(3));
    bad_signature.signature[5] ^= 0x10;
    chain::Transaction outsider_tx;
    outsider_tx.call = chain::ConfirmFire{0};
    chain::sign(outsider_tx, g.chain_id, outsider_key());

    swarm.tamper = [&](Tick k, RobotId i, std::vector<ChainMessage>& inbox) {
        if (k != attack || i != victim)
            return;
        const Tick sent = k - 1;
        std::uint32_t seq = 1'000'000;
        inbox.push_back({1, victim, sent, seq++, NewBlock{forged_block}});
        inbox.push_back({3, victim, sent, seq++, NewTransaction{bad_signature}});
        inbox.push_back({3, victim, sent, seq++, NewTransaction{outsider_tx}});
        inbox.push_back({99, victim, sent, seq++, Status{}});
        inbox.push_back({0, victim, sent, seq++, Status{}});      // 0 is two hops away
        inbox.push_back({3, victim, 2, seq++, Status{}});         // older than the link history
        inbox.push_back({3, 4, sent, seq++, Status{}});           // for someone else
        inbox.push_back({victim, victim, sent, seq++, Status{}}); // from itself
        inbox.push_back({3, victim, sent, seq++, Blocks{{forged_block}}});
        for (int f = 0; f < 80; ++f)
            inbox.push_back({1, victim, sent, seq++, Status{}});
    };
    swarm.run_until(attack + 1);
    const StepReport& r = swarm.reports[victim][attack];

    const auto* block = find_drop(r, DropReason::invalid_block, 1);
    ASSERT_NE(block, nullptr);
    EXPECT_EQ(block->detail, "unknown_sealer");
    std::multiset<std::string> tx_details;
    for (const auto& d : r.dropped)
        if (d.reason == DropReason::invalid_transaction && d.sender == 3)
            tx_details.insert(d.detail);
    EXPECT_EQ(tx_details, (std::multiset<std::string>{"bad_signature", "unknown_sender"}));
    EXPECT_EQ(count_drops(r, DropReason::unknown_sender, 99), 1u);
    EXPECT_EQ(count_drops(r, DropReason::not_linked, 0), 1u);
    EXPECT_EQ(count_drops(r, DropReason::not_linked, 3), 1u);
    EXPECT_EQ(count_drops(r, DropReason::misaddressed, 3), 1u);
    EXPECT_EQ(count_drops(r, DropReason::misaddressed, victim), 1u);
    EXPECT_EQ(count_drops(r, DropReason::unsolicited, 3), 1u);
    // Node 1's own messages of the tick come first (lower seq); the flood fills the rest of its
    // max_inbox_per_peer = 64 and is cut there.
    const std::size_t from_1 = 81; // the forged block and 80 beacons
    std::size_t honest_from_1 = 0;
    for (const auto& m : swarm.sent)
        honest_from_1 += m.sender == 1 && m.receiver == victim && m.tick == attack - 1;
    EXPECT_EQ(count_drops(r, DropReason::flood, 1), from_1 + honest_from_1 - 64);
    EXPECT_FALSE(swarm.nodes[victim].tree().contains(chain::block_hash(forged_block)));
    EXPECT_FALSE(swarm.nodes[victim].tree().holds(chain::block_hash(forged_block)));

    swarm.run_until(900);
    ASSERT_TRUE(swarm.settle(swarm.all(), 20)) << "the victim still converges with the others";
    EXPECT_GE(swarm.nodes[victim].tree().height(), 30u);
}

TEST(SyncNode, AForkDeeperThanOneBatchIsFetchedBatchAfterBatch)
{
    // The minority is the two sealers in turn right after the split: its two blocks weigh 4, so
    // one block of the majority's chain per answer leaves the head on the minority fork, and the
    // next request must resume after the fetched block instead of naming the same fork point.
    constexpr Tick split = 100, merge = 600;
    SyncParams params = sealing_until(80'000);
    params.batch_blocks = 1;
    std::set<RobotId> minority;
    Swarm swarm(5, 3, params, [&](RobotId a, RobotId b, Tick k) {
        return k < split || k >= merge || minority.count(a) == minority.count(b);
    });
    swarm.run_until(split);
    ASSERT_TRUE(swarm.heads_equal(swarm.all()));
    const auto& tree = swarm.nodes[0].tree();
    const auto base = tree.height();
    const auto base_td = tree.total_difficulty();
    for (RobotId i = 0; i < 5; ++i) {
        const auto index = *swarm.genesis.sealer_index(swarm.nodes[i].address());
        if (index == (base + 1) % 5 || index == (base + 2) % 5)
            minority.insert(i);
    }
    swarm.run_until(merge);
    const RobotId in_minority = *minority.begin();
    ASSERT_EQ(swarm.nodes[in_minority].tree().height(), base + 2);
    ASSERT_EQ(swarm.nodes[in_minority].tree().total_difficulty(), base_td + 4) << "precondition: two blocks in turn";
    EXPECT_TRUE(swarm.settle(swarm.all(), 100)) << "caught up within 10 s of the merge";
}

TEST(SyncNode, AnOrphanMakesTheNodeAskItsSenderForTheMissingBlocks)
{
    // Robots 0 and 1 seal; 2 is away. Robot 1 relays a block whose parent robot 0 never saw.
    Swarm swarm(3, 8, {}, [](RobotId a, RobotId b, Tick) { return a == 0 && b == 1; });
    swarm.run_until(100);
    const auto& tree = swarm.nodes[0].tree();
    const auto now = swarm.tick * tick_ms;
    const auto parent = chain::build_block(swarm.genesis, tree.head().header, tree.head_hash(), tree.head_state(), {},
                                           now, robot_key(2));
    const auto child = chain::build_block(swarm.genesis, parent.header, chain::block_hash(parent), tree.head_state(),
                                          {}, now + 100, robot_key(2));
    const Tick at = swarm.tick;
    swarm.tamper = [&](Tick k, RobotId i, std::vector<ChainMessage>& inbox) {
        if (k == at && i == 0)
            inbox.push_back({1, 0, k - 1, 3'000'000, NewBlock{child}});
    };
    const std::size_t before = swarm.sent.size();
    swarm.step();
    EXPECT_TRUE(tree.holds(chain::block_hash(child)));
    std::size_t requests = 0;
    for (auto it = swarm.sent.begin() + static_cast<std::ptrdiff_t>(before); it != swarm.sent.end(); ++it)
        requests += it->sender == 0 && it->receiver == 1 && std::holds_alternative<GetBlocks>(it->payload);
    EXPECT_EQ(requests, 1u);
}

TEST(SyncNode, ABlockFromTheFutureIsHeldAndRelayedWhenItsTimeComes)
{
    // Robots 0, 1 and 3 seal (a majority of 4); 2 is away, so its key may seal on any head.
    Swarm swarm(4, 8, {}, [](RobotId a, RobotId b, Tick) { return a != 2 && b != 2; });
    swarm.run_until(100);
    const auto& tree = swarm.nodes[0].tree();
    const auto stamp = swarm.tick * tick_ms + 3'000;
    const auto block = chain::build_block(swarm.genesis, tree.head().header, tree.head_hash(), tree.head_state(), {},
                                          stamp, robot_key(2));
    const auto hash = chain::block_hash(block);
    const Tick at = swarm.tick;
    swarm.tamper = [&](Tick k, RobotId i, std::vector<ChainMessage>& inbox) {
        if (k == at && i == 0)
            inbox.push_back({1, 0, k - 1, 3'000'000, NewBlock{block}});
    };
    std::optional<Tick> relayed;
    for (std::size_t from = swarm.sent.size(); swarm.tick < at + 40; from = swarm.sent.size()) {
        swarm.step();
        for (std::size_t m = from; m < swarm.sent.size(); ++m)
            if (const auto* nb = std::get_if<NewBlock>(&swarm.sent[m].payload);
                nb && swarm.sent[m].sender == 0 && swarm.sent[m].receiver == 3 && chain::block_hash(nb->block) == hash)
                relayed = relayed.value_or(swarm.sent[m].tick);
        if (swarm.tick == at + 1) {
            EXPECT_TRUE(tree.holds(hash)) << "held, not accepted, before its time";
        }
    }
    ASSERT_TRUE(relayed) << "relayed once accepted";
    EXPECT_EQ(*relayed, (stamp - chain::future_tolerance_ms) / tick_ms) << "as soon as the clock reaches it";
    EXPECT_TRUE(tree.contains(hash));
}

TEST(SyncNode, ARequestToAPeerThatLeftIsForgottenSoTheNextMeetingAsksAgainAtOnce)
{
    // Robots 1 and 2 seal; robot 0 meets 1 at tick T, asks it for blocks at T + 1, and the link
    // breaks at T + 2 before the answer can come back. It is up again from T + 3.
    constexpr Tick T = 200;
    Swarm swarm(3, 11, {}, [](RobotId a, RobotId b, Tick k) {
        if (a == 1 && b == 2)
            return true;
        return a == 0 && b == 1 && (k == T || k == T + 1 || k >= T + 3);
    });
    swarm.run_until(T + 3);
    auto requests_at = [&](Tick k) {
        std::size_t n = 0;
        for (const auto& m : swarm.sent)
            n += m.tick == k && m.sender == 0 && m.receiver == 1 && std::holds_alternative<GetBlocks>(m.payload);
        return n;
    };
    ASSERT_EQ(requests_at(T + 1), 1u) << "precondition: robot 0 asked before the link broke";
    ASSERT_LT(swarm.nodes[0].tree().height(), swarm.nodes[1].tree().height());
    // Delivered at T + 2 although the link is gone: it was sent while linked (delivery rule).
    EXPECT_TRUE(swarm.reports[1][T + 2].dropped.empty());
    swarm.run_until(T + 5);
    EXPECT_EQ(requests_at(T + 4), 1u) << "the unanswered request does not wait for its timeout";
    EXPECT_TRUE(swarm.settle(swarm.all(), 4));
}

TEST(SyncNode, ARobotMetForTheFirstTimeGetsOurPendingTransactions)
{
    constexpr Tick meet = 50;
    SyncParams params = sealing_until(0); // nobody seals: the transactions stay pending
    params.max_pool_on_meet = 2;
    Swarm swarm(2, 12, params, [](RobotId, RobotId, Tick k) { return k >= meet; });
    swarm.run_until(10);
    std::vector<chain::Transaction> txs;
    for (int i = 0; i < 3; ++i)
        txs.push_back(swarm.nodes[0].submit(chain::ConfirmFire{0}));
    swarm.run_until(meet + 2);
    std::vector<chain::Transaction> handed;
    for (const auto& m : swarm.sent)
        if (const auto* t = std::get_if<NewTransaction>(&m.payload); t && m.sender == 0) {
            EXPECT_EQ(m.tick, meet);
            handed.push_back(t->tx);
        }
    EXPECT_EQ(handed, (std::vector<chain::Transaction>{txs[0], txs[1]})) << "the first max_pool_on_meet, in order";
    EXPECT_TRUE(swarm.nodes[1].pool().contains(swarm.nodes[0].address(), 1));
}

TEST(SyncNode, InAFullMeshEachBlockCrossesEachLinkAtMostOncePerDirectionAndNeverEchoes)
{
    Swarm swarm(5, 5, sealing_until(60'000), full());
    swarm.run_until(600);
    ASSERT_TRUE(swarm.settle(swarm.all(), 20));
    ASSERT_GE(swarm.nodes[0].tree().height(), 20u);

    std::map<std::tuple<RobotId, RobotId, chain::Hash>, Tick> first_sent; // (from, to, block) → tick
    std::size_t new_blocks = 0;
    for (const auto& m : swarm.sent) {
        const auto* nb = std::get_if<NewBlock>(&m.payload);
        if (!nb)
            continue;
        ++new_blocks;
        const auto hash = chain::block_hash(nb->block);
        EXPECT_TRUE(first_sent.emplace(std::tuple(m.sender, m.receiver, hash), m.tick).second)
            << "block " << chain::short_hex(hash) << " sent twice from " << m.sender << " to " << m.receiver;
        // The receiver already sent it to us in an earlier tick: we knew it had it.
        const auto back = first_sent.find(std::tuple(m.receiver, m.sender, hash));
        EXPECT_FALSE(back != first_sent.end() && back->second < m.tick)
            << "block " << chain::short_hex(hash) << " echoed from " << m.sender << " to " << m.receiver;
    }
    EXPECT_GT(new_blocks, 0u);
}

TEST(SyncNode, TheMessagesArePureFunctionOfTheInputsNotOfTheDeliveryOrder)
{
    // The DDS run and the in-process runner deliver the same messages in different orders: the
    // outboxes must not notice.
    auto run = [](std::uint64_t seed, std::uint64_t shuffle_seed) {
        Swarm swarm(5, seed, sealing_until(50'000), partitions({0, 1}, 100, 300), shuffle_seed);
        swarm.run_until(101);
        swarm.nodes[0].submit(chain::ReportFire{chain::Location{1, 2}});
        swarm.nodes[3].submit(chain::ConfirmFire{0});
        swarm.run_until(600);
        return swarm.sent;
    };
    const auto a = run(6, 1);
    const auto b = run(6, 2);
    EXPECT_EQ(a.size(), b.size());
    EXPECT_TRUE(a == b) << "the outboxes are a pure function of the inputs";
    EXPECT_TRUE(a == run(6, 1)) << "and the same run twice is the same";
    EXPECT_FALSE(a == run(7, 1)) << "another seed, other wiggles, other messages";
}

// test/fuzz/corpus/sync_node/regression-repeated-seq: two messages that agree on sender,
// sequence, receiver, tick and kind (a dishonest sender) were processed in delivery order.
TEST(SyncNode, MessagesThatRepeatASequenceNumberAreProcessedInAnOrderOfTheirOwn)
{
    const chain::Genesis g = swarm_genesis(4);
    // Robot 2's nonce 0, twice: the pool keeps one of them, and the node passes it on.
    chain::Transaction confirm;
    confirm.call = chain::ConfirmFire{0};
    chain::sign(confirm, g.chain_id, robot_key(2));
    chain::Transaction report;
    report.call = chain::ReportFire{chain::Location{5, 5}};
    chain::sign(report, g.chain_id, robot_key(2));
    const auto outbox = [&](bool confirm_first) {
        SyncNode node(g, 0, 4, robot_key(0), Rng(1, rng_stream::sealer_base));
        std::vector<ChainMessage> inbox = {{2, 0, 0, 7, NewTransaction{confirm}}, {2, 0, 0, 7, NewTransaction{report}}};
        if (!confirm_first)
            std::swap(inbox[0], inbox[1]);
        StepReport r;
        return node.step(0, 0, {1, 2, 3}, std::move(inbox), r);
    };
    const auto a = outbox(true);
    EXPECT_TRUE(a == outbox(false));
    EXPECT_TRUE(std::any_of(a.begin(), a.end(), [](const ChainMessage& m) {
        return std::holds_alternative<NewTransaction>(m.payload);
    })) << "one of the two is relayed";
}

TEST(SyncNode, AnswersGetBlocksFromTheFirstCanonicalLocatorHashCappedByTheBatch)
{
    SyncParams params;
    params.batch_blocks = 3;
    // Two of three sealers are a majority: they seal alternately.
    Swarm swarm(3, 8, params, [](RobotId a, RobotId b, Tick) { return a == 0 && b == 1; });
    swarm.run_until(300);
    const auto& tree = swarm.nodes[0].tree();
    ASSERT_GE(tree.height(), 10u);
    const chain::Hash unknown{0xAB};
    const Tick at = swarm.tick;
    swarm.tamper = [&](Tick k, RobotId i, std::vector<ChainMessage>& inbox) {
        if (k == at && i == 0) {
            inbox.push_back({1, 0, k - 1, 2'000'000, GetBlocks{{unknown, *tree.canonical(4), *tree.canonical(0)}, 2}});
            inbox.push_back({1, 0, k - 1, 2'000'001, GetBlocks{{*tree.canonical(6), *tree.canonical(0)}, 100}});
        }
    };
    const std::size_t before = swarm.sent.size();
    swarm.step();
    std::vector<std::vector<chain::BlockNumber>> answers;
    for (auto it = swarm.sent.begin() + static_cast<std::ptrdiff_t>(before); it != swarm.sent.end(); ++it)
        if (const auto* b = std::get_if<Blocks>(&it->payload); b && it->sender == 0 && it->receiver == 1) {
            answers.emplace_back();
            for (const auto& block : b->blocks)
                answers.back().push_back(block.header.number);
        }
    EXPECT_EQ(answers, (std::vector<std::vector<chain::BlockNumber>>{{5, 6}, {7, 8, 9}}));
}

TEST(SyncNode, AForgedCountdownIsDroppedWithAReasonAndTheNodeGoesOn)
{
    const auto genesis = swarm_genesis(4);
    SyncNode node(genesis, 0, 4, robot_key(0), Rng(1, rng_stream::sealer_base));
    StepReport report;
    (void)node.step(0, 0, {1, 2}, {}, report);
    Countdown honest{0, chain::Hash{3}, {{robot_key(1).address(), {}}}, 2u};
    sign(honest, genesis.chain_id, robot_key(1));
    Countdown lowered = honest; // a relay that lowers a signed count
    lowered.steps = 0;
    Countdown named = honest; // robot 2 names robot 1's holding without its signature
    named.holders[0].signature = {};
    sign(named, genesis.chain_id, robot_key(2)); // its own signature over the whole is good
    Countdown outsider{0, chain::Hash{3}, {}, 0u};
    sign(outsider, genesis.chain_id, outsider_key()); // no sealer of this swarm
    StepReport r;
    (void)node.step(1, 100, {1, 2},
                    {ChainMessage{1, 0, 0, 0, lowered}, ChainMessage{2, 0, 0, 0, named},
                     ChainMessage{2, 0, 0, 1, outsider}, ChainMessage{1, 0, 0, 1, honest}},
                    r);
    EXPECT_EQ(count_drops(r, DropReason::invalid_countdown, 1), 1u);
    EXPECT_EQ(count_drops(r, DropReason::invalid_countdown, 2), 2u);
    ASSERT_EQ(node.countdowns().size(), 1u);
    EXPECT_EQ(node.countdowns()[0].second, honest);
}

TEST(SyncNode, CountdownsFromLinkedNeighboursAreHandedOnAsTheyCameAndToldToEveryNeighbourAfterTheStepsOwn)
{
    const auto genesis = swarm_genesis(4);
    SyncNode node(genesis, 0, 4, robot_key(0), Rng(1, rng_stream::sealer_base));
    StepReport report;
    (void)node.step(0, 0, {1, 2}, {}, report);
    // Signed by robots 2 and 1, with robot 1's holding (issue 23).
    Countdown go{0, chain::Hash{3}, {}, 5u};
    sign(go, genesis.chain_id, robot_key(2));
    Countdown wait{0, chain::Hash{3}, {{robot_key(1).address(), {}}}, std::nullopt};
    sign(wait, genesis.chain_id, robot_key(1));
    auto out =
        node.step(1, 100, {1, 2},
                  {ChainMessage{2, 0, 0, 0, go}, ChainMessage{1, 0, 0, 4, wait}, ChainMessage{3, 0, 0, 0, go}}, report);
    ASSERT_EQ(node.countdowns().size(), 2u) << "robot 3 was not linked";
    EXPECT_EQ(node.countdowns()[0], (std::pair<RobotId, Countdown>{1, wait})) << "in (sender, seq) order";
    EXPECT_EQ(node.countdowns()[1], (std::pair<RobotId, Countdown>{2, go}));
    EXPECT_EQ(count_drops(report, DropReason::not_linked, 3), 1u);
    const Countdown mine{0, chain::Hash{3}, {{node.address(), {}}}, 4u};
    const auto told = node.tell_neighbours(mine);
    ASSERT_EQ(told.size(), 2u);
    std::uint32_t last = 0;
    for (const auto& m : out)
        last = std::max(last, m.seq);
    for (const auto& m : told) {
        EXPECT_GT(m.seq, last) << "after the step's own messages";
        EXPECT_EQ(m.tick, 1u);
        const auto& said = std::get<Countdown>(m.payload);
        EXPECT_EQ(said.signer, node.address()) << "signed as its own";
        EXPECT_TRUE(verify(said, genesis)) << "its holding and the whole";
        EXPECT_EQ(said.steps, mine.steps);
    }
    EXPECT_EQ(told[0].receiver, 1u);
    EXPECT_EQ(told[1].receiver, 2u);
    (void)node.step(2, 200, {1, 2}, {}, report);
    EXPECT_TRUE(node.countdowns().empty()) << "only the last step's";
}

TEST(SyncNode, BeaconsAreStaggeredByRobotId)
{
    SyncParams params;
    params.status_interval = 10;
    Swarm swarm(4, 9, params, full());
    swarm.run_until(100);
    for (const auto& m : swarm.sent) {
        if (std::holds_alternative<Status>(m.payload) && m.tick > 0) {
            EXPECT_EQ((m.tick + m.sender) % 10, 0u) << "robot " << m.sender << " at tick " << m.tick;
        }
    }
    EXPECT_EQ(count_payloads<Status>(swarm.sent, 0), 3u * 10u + 3u) << "robot 0 hears 3 robots: meet + 10 beacons";
}

TEST(SyncNode, SubmittedTransactionsTakeConsecutiveNoncesAndAreReportedAndRelayedNextStep)
{
    Swarm swarm(3, 10, {}, full());
    swarm.run_until(5);
    const auto t0 = swarm.nodes[0].submit(chain::ReportFire{chain::Location{5, 5}});
    const auto t1 = swarm.nodes[0].submit(chain::ConfirmFire{0});
    EXPECT_EQ(t0.nonce, 0u);
    EXPECT_EQ(t1.nonce, 1u);
    EXPECT_EQ(chain::check(t1, swarm.genesis), std::nullopt);
    const std::size_t before = swarm.sent.size();
    swarm.step();
    EXPECT_EQ(swarm.reports[0][5].sent, (std::vector<chain::Transaction>{t0, t1}));
    std::size_t relayed = 0;
    for (auto it = swarm.sent.begin() + static_cast<std::ptrdiff_t>(before); it != swarm.sent.end(); ++it)
        relayed += it->sender == 0 && std::holds_alternative<NewTransaction>(it->payload);
    EXPECT_EQ(relayed, 4u) << "two transactions to two neighbours";
    swarm.run_until(100);
    EXPECT_EQ(swarm.nodes[2].tree().head_state().nonce(swarm.nodes[0].address()), 2u);
    EXPECT_EQ(swarm.nodes[0].submit(chain::ConfirmArrival{0}).nonce, 2u) << "after inclusion, from the head state";
}

TEST(SyncNode, ARestartedNodeRestoresItsStoredChainAndSealsOnlyOnceANeighbourShowsItIsNotBehind)
{
    Swarm swarm(4, 3);
    swarm.run_until(300);
    // A robot that EIP-225's signer limit lets seal on its head: then only the restore can stop it.
    RobotId r = 0;
    while (r < 4) {
        const auto& t = swarm.nodes[r].tree();
        const auto recent = t.recent_sealers(t.head_hash());
        if (std::find(recent.begin(), recent.end(), swarm.nodes[r].address()) == recent.end())
            break;
        ++r;
    }
    ASSERT_LT(r, 4u);
    const auto& tree = swarm.nodes[r].tree();
    ASSERT_GE(tree.height(), 10u);
    std::vector<Block> stored;
    for (const auto& h : tree.accepted())
        stored.push_back(*tree.find(h));
    const auto fresh = [&] { return SyncNode(swarm.genesis, r, 4, robot_key(r), Rng(3, rng_stream::sealer_base + r)); };

    SyncNode restored = fresh();
    ASSERT_FALSE(restored.restore(stored));
    EXPECT_EQ(restored.tree().head_hash(), tree.head_hash());
    EXPECT_EQ(restored.tree().accepted(), tree.accepted());
    EXPECT_EQ(restored.tree().size(), tree.size());

    // Alone for 10 s: the node that never stopped seals on that head; the restarted one waits to
    // learn whether it is behind.
    SyncNode original = swarm.nodes[r];
    bool original_sealed = false;
    bool restored_sealed = false;
    for (Tick k = 300; k < 400; ++k) {
        StepReport a, b;
        (void)original.step(k, k * tick_ms, {}, {}, a);
        (void)restored.step(k, k * tick_ms, {}, {}, b);
        original_sealed = original_sealed || !a.sealed.empty();
        restored_sealed = restored_sealed || !b.sealed.empty();
    }
    EXPECT_TRUE(original_sealed) << "precondition: the head lets this robot seal";
    EXPECT_FALSE(restored_sealed);

    // A neighbour's beacon naming the same head: not behind it, so the node seals again.
    const RobotId peer = (r + 1) % 4;
    const Status same{tree.head_hash(), tree.height(), tree.total_difficulty()};
    for (Tick k = 400; k < 500 && !restored_sealed; ++k) {
        std::vector<ChainMessage> inbox;
        if (k == 400)
            inbox.push_back(ChainMessage{peer, r, k, 0, same});
        StepReport b;
        (void)restored.step(k, k * tick_ms, {peer}, std::move(inbox), b);
        restored_sealed = !b.sealed.empty();
    }
    EXPECT_TRUE(restored_sealed);
}

TEST(SyncNode, AStoredChainWithAMissingParentOrAForgedSealIsRefusedNamingTheBlock)
{
    Swarm swarm(4, 3);
    swarm.run_until(100);
    const auto& tree = swarm.nodes[1].tree();
    std::vector<Block> stored;
    for (const auto& h : tree.accepted())
        stored.push_back(*tree.find(h));
    ASSERT_GE(stored.size(), 3u);
    const auto fresh = [&] { return SyncNode(swarm.genesis, 1, 4, robot_key(1), Rng(3, rng_stream::sealer_base + 1)); };

    auto missing = stored;
    missing.erase(missing.begin());
    const auto orphan = fresh().restore(missing);
    ASSERT_TRUE(orphan);
    EXPECT_EQ(to_string(*orphan), "stored block 1 was orphan");

    auto forged = stored;
    forged[1].seal[0] ^= 0x01;
    const auto invalid = fresh().restore(forged);
    ASSERT_TRUE(invalid);
    EXPECT_EQ(to_string(*invalid), "stored block 2 was invalid (bad_seal)");

    auto twice = stored;
    twice.push_back(stored.front());
    const auto duplicate = fresh().restore(twice);
    ASSERT_TRUE(duplicate);
    EXPECT_EQ(duplicate->index, stored.size());
    EXPECT_EQ(duplicate->status, chain::AddStatus::duplicate);
}

} // namespace
} // namespace swarm::sync::test
