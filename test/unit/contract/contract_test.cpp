#include "test/unit/contract/fixture.hpp"

#include <gtest/gtest.h>

namespace swarm::chain::test {
namespace {

using ContractTest = ContractFixture;

template <class E> const E* event_at(const std::vector<Event>& events, std::size_t i)
{
    return i < events.size() ? std::get_if<E>(&events[i]) : nullptr;
}

// --- reports and confirmations -------------------------------------------------------------

TEST_F(ContractTest, ReportCreatesAFireAndCountsAsTheReportersConfirmation)
{
    const auto r = report(robot(1));
    ASSERT_TRUE(r);
    ASSERT_EQ(r->size(), 2u);
    EXPECT_EQ(*event_at<FireReported>(*r, 0), (FireReported{0, fire_location, robot(1)}));
    EXPECT_EQ(*event_at<FireConfirmed>(*r, 1), (FireConfirmed{0, robot(1), 1}));

    EXPECT_EQ(contract.fire_count(), 1u);
    const auto f = contract.fire(0);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->location, fire_location);
    EXPECT_EQ(f->reporter, robot(1));
    EXPECT_EQ(f->reported, block);
    EXPECT_EQ(f->confirmations, std::vector{robot(1)});
    EXPECT_TRUE(contract.is_reporter(0, robot(1)));
    EXPECT_TRUE(contract.has_confirmed(0, robot(1)));
    EXPECT_FALSE(contract.has_confirmed(0, robot(2)));
    EXPECT_EQ(contract.location(0), fire_location);
}

TEST_F(ContractTest, ReporterConfirmingItsOwnFireIsADuplicate)
{
    ASSERT_TRUE(report(robot(1)));
    const auto r = confirm(robot(1));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), CallError::duplicate_confirmation);
    EXPECT_EQ(contract.fire(0)->confirmations.size(), 1u);
}

TEST_F(ContractTest, DuplicateConfirmationRevertsAndCountsOnce)
{
    ASSERT_TRUE(report(robot(1)));
    ASSERT_TRUE(confirm(robot(2)));
    const GlbsContract before = contract;

    const auto r = confirm(robot(2));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), CallError::duplicate_confirmation);
    EXPECT_EQ(contract, before);
    EXPECT_EQ(contract.fire(0)->confirmations, (std::vector{robot(1), robot(2)}));
}

TEST_F(ContractTest, ConfirmingAnUnknownFireReverts)
{
    EXPECT_EQ(confirm(robot(1), 0).error(), CallError::unknown_fire);
    ASSERT_TRUE(report(robot(1)));
    EXPECT_EQ(confirm(robot(2), 1).error(), CallError::unknown_fire);
    EXPECT_EQ(arrive(robot(2), 1).error(), CallError::unknown_fire);
    EXPECT_FALSE(contract.fire(1));
    EXPECT_FALSE(contract.location(1));
}

TEST_F(ContractTest, SwitchNeedsExactlyRAsyncConfirmations)
{
    ASSERT_TRUE(report(robot(1)));
    // |R_async| − 1 = 6 confirmations in all (the report is one).
    ASSERT_TRUE(confirm_all(robots(2, 5)));
    EXPECT_FALSE(contract.async_switched(0));
    EXPECT_FALSE(contract.in_r_async(0, robot(1)));
    EXPECT_FALSE(contract.fire(0)->switched);
    EXPECT_TRUE(contract.fire(0)->r_async.empty());

    block = block_at(5);
    const auto r = confirm(robot(7));
    ASSERT_TRUE(r);
    ASSERT_EQ(r->size(), 2u);
    EXPECT_EQ(*event_at<FireConfirmed>(*r, 0), (FireConfirmed{0, robot(7), 7}));
    EXPECT_EQ(*event_at<AsyncSwitched>(*r, 1), (AsyncSwitched{0, robots(1, 7), block_at(5)}));

    EXPECT_TRUE(contract.async_switched(0));
    const auto f = contract.fire(0);
    EXPECT_EQ(f->r_async, robots(1, 7));
    EXPECT_EQ(f->switched, block_at(5));
    for (const auto& a : robots(1, 7))
        EXPECT_TRUE(contract.in_r_async(0, a));
    EXPECT_FALSE(contract.in_r_async(0, robot(8)));
}

TEST_F(ContractTest, RAsyncIsInConfirmationOrder)
{
    ASSERT_TRUE(report(robot(9)));
    const std::vector order{robot(4), robot(2), robot(8), robot(3), robot(7), robot(5)};
    ASSERT_TRUE(confirm_all(order));

    std::vector expected{robot(9)};
    expected.insert(expected.end(), order.begin(), order.end());
    EXPECT_EQ(contract.fire(0)->r_async, expected);
}

TEST_F(ContractTest, ConfirmationAfterTheSwitchRevertsAndLeavesRAsync)
{
    switch_fire();
    const GlbsContract before = contract;
    EXPECT_EQ(confirm(robot(8)).error(), CallError::switch_already_on);
    // A member confirming again is told it already counts.
    EXPECT_EQ(confirm(robot(3)).error(), CallError::duplicate_confirmation);
    EXPECT_EQ(contract, before);
    EXPECT_FALSE(contract.in_r_async(0, robot(8)));
}

TEST_F(ContractTest, SwitchThresholdFollowsTheParams)
{
    contract = GlbsContract{ContractParams{.r_est = 1, .delta_r_sync = 1, .delta_r_async = 1}};
    ASSERT_TRUE(report(robot(1)));
    ASSERT_TRUE(confirm(robot(2)));
    EXPECT_FALSE(contract.async_switched(0));
    ASSERT_TRUE(confirm(robot(3)));
    EXPECT_EQ(contract.fire(0)->r_async, robots(1, 3));
}

// --- the same fire, several fires ----------------------------------------------------------

TEST_F(ContractTest, SecondReportNearAKnownFireConfirmsIt)
{
    ASSERT_TRUE(report(robot(1)));
    const auto r = report(robot(2), Location{fire_location.x_mm + 400, fire_location.y_mm - 400});
    ASSERT_TRUE(r);
    ASSERT_EQ(r->size(), 1u);
    EXPECT_EQ(*event_at<FireConfirmed>(*r, 0), (FireConfirmed{0, robot(2), 2}));
    EXPECT_EQ(contract.fire_count(), 1u);
    EXPECT_EQ(contract.fire(0)->confirmations, (std::vector{robot(1), robot(2)}));
    EXPECT_FALSE(contract.is_reporter(0, robot(2)));
    EXPECT_EQ(contract.location(0), fire_location); // the first report's location stays
}

TEST_F(ContractTest, RepeatedReportNearAKnownFireIsADuplicateConfirmation)
{
    ASSERT_TRUE(report(robot(1)));
    EXPECT_EQ(report(robot(1)).error(), CallError::duplicate_confirmation);
    EXPECT_EQ(contract.fire_count(), 1u);
}

TEST_F(ContractTest, ReportNearASwitchedFireReverts)
{
    switch_fire();
    EXPECT_EQ(report(robot(8)).error(), CallError::switch_already_on);
    EXPECT_EQ(contract.fire_count(), 1u);
}

TEST_F(ContractTest, SameFireRadiusIsInclusive)
{
    ASSERT_TRUE(report(robot(1), Location{0, 0}));
    EXPECT_EQ(contract.fire_near(Location{600, 0}), FireId{0});
    EXPECT_EQ(contract.fire_near(Location{0, -600}), FireId{0});
    EXPECT_EQ(contract.fire_near(Location{601, 0}), std::nullopt);
    EXPECT_EQ(contract.fire_near(Location{425, 425}), std::nullopt); // 601 mm away
    EXPECT_EQ(contract.fire_near(Location{424, 424}), FireId{0});    // 599.6 mm away
}

TEST_F(ContractTest, ReportFarAwayIsANewFire)
{
    ASSERT_TRUE(report(robot(1)));
    const auto r = report(robot(2), far_location);
    ASSERT_TRUE(r);
    EXPECT_EQ(*event_at<FireReported>(*r, 0), (FireReported{1, far_location, robot(2)}));
    EXPECT_EQ(contract.fire_count(), 2u);
    EXPECT_EQ(contract.fire(1)->confirmations, std::vector{robot(2)});
    EXPECT_EQ(contract.fire(0)->confirmations, std::vector{robot(1)});
}

TEST_F(ContractTest, ReportJoinsTheNearestFire)
{
    ASSERT_TRUE(report(robot(1), Location{0, 0}));
    ASSERT_TRUE(report(robot(2), Location{1'000, 0}));
    ASSERT_TRUE(report(robot(3), Location{550, 0})); // within both radii, nearer to fire 1
    EXPECT_TRUE(contract.has_confirmed(1, robot(3)));
    EXPECT_FALSE(contract.has_confirmed(0, robot(3)));
    // Equidistant: the earlier fire.
    EXPECT_EQ(contract.fire_near(Location{500, 0}), FireId{0});
}

TEST_F(ContractTest, FarApartCoordinatesDoNotOverflowTheDistance)
{
    ASSERT_TRUE(report(robot(1), Location{INT32_MIN, INT32_MIN}));
    ASSERT_TRUE(report(robot(2), Location{INT32_MAX, INT32_MAX}));
    EXPECT_EQ(contract.fire_count(), 2u);
}

TEST_F(ContractTest, SeveralFiresProgressIndependently)
{
    ASSERT_TRUE(report(robot(1)));
    ASSERT_TRUE(report(robot(11), far_location));
    ASSERT_TRUE(confirm_all(robots(2, 6), 0));
    // A robot may confirm both fires; fire 1 is not switched by fire 0's confirmations.
    ASSERT_TRUE(confirm(robot(2), 1));
    EXPECT_TRUE(contract.async_switched(0));
    EXPECT_FALSE(contract.async_switched(1));
    EXPECT_EQ(contract.fire(1)->confirmations, (std::vector{robot(11), robot(2)}));
    EXPECT_EQ(arrive(robot(2), 1).error(), CallError::async_not_switched);
    ASSERT_TRUE(arrive(robot(2), 0));
    EXPECT_FALSE(contract.has_arrived(1, robot(2)));

    ASSERT_TRUE(confirm_all(robots(12, 5), 1));
    EXPECT_EQ(contract.fire(1)->r_async,
              (std::vector{robot(11), robot(2), robot(12), robot(13), robot(14), robot(15), robot(16)}));
    EXPECT_EQ(contract.fire(0)->r_async, robots(1, 7));
}

// --- arrivals and the S-GLBS ---------------------------------------------------------------

TEST_F(ContractTest, ArrivalBeforeTheSwitchReverts)
{
    ASSERT_TRUE(report(robot(1)));
    EXPECT_EQ(arrive(robot(1)).error(), CallError::async_not_switched);
    EXPECT_FALSE(contract.has_arrived(0, robot(1)));
}

TEST_F(ContractTest, ArrivalFromOutsideRAsyncReverts)
{
    switch_fire();
    const GlbsContract before = contract;
    EXPECT_EQ(arrive(robot(8)).error(), CallError::not_in_r_async);
    EXPECT_EQ(contract, before);
}

TEST_F(ContractTest, DuplicateArrivalReverts)
{
    switch_fire();
    ASSERT_TRUE(arrive(robot(3)));
    EXPECT_EQ(arrive(robot(3)).error(), CallError::duplicate_arrival);
    EXPECT_EQ(contract.fire(0)->arrivals, std::vector{robot(3)});
}

TEST_F(ContractTest, ReadyNeedsExactlyRSyncArrivals)
{
    switch_fire();
    const std::vector order{robot(6), robot(2), robot(7), robot(1), robot(4), robot(3)};
    // |R_sync| − 1 arrivals.
    ASSERT_TRUE(arrive_all({order.begin(), order.end() - 1}));
    EXPECT_FALSE(contract.sync_ready(0));
    EXPECT_FALSE(contract.trigger_time_ms(0));
    EXPECT_FALSE(contract.is_extinguisher(0, robot(6)));
    EXPECT_TRUE(contract.fire(0)->r_sync.empty());

    const auto r = arrive(order.back());
    ASSERT_TRUE(r);
    ASSERT_EQ(r->size(), 2u);
    EXPECT_EQ(*event_at<ArrivalConfirmed>(*r, 0), (ArrivalConfirmed{0, robot(3), 6}));
    const auto* ready = event_at<SyncReady>(*r, 1);
    ASSERT_TRUE(ready);
    EXPECT_EQ(ready->r_sync, order);

    EXPECT_TRUE(contract.sync_ready(0));
    const auto f = contract.fire(0);
    EXPECT_EQ(f->r_sync, order);
    EXPECT_EQ(f->ready, block);
}

TEST_F(ContractTest, ExtinguishersAreTheFirstREstArrivals)
{
    switch_fire();
    const std::vector order{robot(6), robot(2), robot(7), robot(1), robot(4), robot(3)};
    ASSERT_TRUE(arrive_all(order));

    const std::vector expected(order.begin(), order.begin() + 4);
    EXPECT_EQ(contract.fire(0)->extinguishers, expected);
    for (const auto& a : expected)
        EXPECT_TRUE(contract.is_extinguisher(0, a));
    EXPECT_FALSE(contract.is_extinguisher(0, robot(4))); // 5th arrival: in R_sync, not an extinguisher
    EXPECT_FALSE(contract.is_extinguisher(0, robot(3)));
    EXPECT_FALSE(contract.is_extinguisher(0, robot(5))); // in R_async, never arrived
}

TEST_F(ContractTest, ArrivalAfterReadyReverts)
{
    switch_fire();
    ASSERT_TRUE(arrive_all(robots(1, 6)));
    const GlbsContract before = contract;
    EXPECT_EQ(arrive(robot(7)).error(), CallError::already_ready);
    EXPECT_EQ(contract, before);
}

TEST_F(ContractTest, TriggerTimeIsTheReadyBlocksTimestampPlusTheImposedDelay)
{
    contract = GlbsContract{ContractParams{.imposed_delay_ms = 7'300}};
    switch_fire();
    block = BlockStamp{10, 20'000};
    ASSERT_TRUE(arrive_all(robots(1, 5)));
    block = BlockStamp{11, 22'500}; // the block that makes it ready
    const auto r = arrive(robot(6));
    ASSERT_TRUE(r);
    EXPECT_EQ(event_at<SyncReady>(*r, 1)->trigger_time_ms, 22'500u + 7'300u);
    EXPECT_EQ(contract.trigger_time_ms(0), 22'500u + 7'300u);
    EXPECT_EQ(contract.fire(0)->trigger_time_ms, 22'500u + 7'300u);
}

TEST_F(ContractTest, QueriesOnAnUnknownFireAreFalse)
{
    EXPECT_EQ(contract.fire_count(), 0u);
    EXPECT_FALSE(contract.fire(0));
    EXPECT_FALSE(contract.async_switched(0));
    EXPECT_FALSE(contract.in_r_async(0, robot(1)));
    EXPECT_FALSE(contract.sync_ready(0));
    EXPECT_FALSE(contract.is_extinguisher(0, robot(1)));
    EXPECT_FALSE(contract.trigger_time_ms(0));
    EXPECT_FALSE(contract.is_reporter(0, robot(1)));
    EXPECT_FALSE(contract.has_confirmed(0, robot(1)));
    EXPECT_FALSE(contract.has_arrived(0, robot(1)));
    EXPECT_FALSE(contract.fire_near(fire_location));
}

// --- names for logs ------------------------------------------------------------------------

TEST(ContractNames, EveryCallErrorHasItsName)
{
    EXPECT_EQ(to_string(CallError::unknown_fire), "unknown_fire");
    EXPECT_EQ(to_string(CallError::duplicate_confirmation), "duplicate_confirmation");
    EXPECT_EQ(to_string(CallError::switch_already_on), "switch_already_on");
    EXPECT_EQ(to_string(CallError::async_not_switched), "async_not_switched");
    EXPECT_EQ(to_string(CallError::not_in_r_async), "not_in_r_async");
    EXPECT_EQ(to_string(CallError::duplicate_arrival), "duplicate_arrival");
    EXPECT_EQ(to_string(CallError::already_ready), "already_ready");
}

TEST(ContractNames, EventsDescribeThemselves)
{
    EXPECT_EQ(to_string(Event{FireReported{0, Location{1, -2}, robot(0xab)}}),
              "FireReported fire=0 at=(1,-2)mm reporter=ab000000");
    EXPECT_EQ(to_string(Event{FireConfirmed{3, robot(1), 2}}), "FireConfirmed fire=3 robot=01000000 confirmations=2");
    EXPECT_EQ(to_string(Event{AsyncSwitched{0, robots(1, 2), BlockStamp{4, 8'000}}}),
              "AsyncSwitched fire=0 r_async=[01000000,02000000] block=4 t=8000ms");
    EXPECT_EQ(to_string(Event{ArrivalConfirmed{0, robot(2), 1}}), "ArrivalConfirmed fire=0 robot=02000000 arrivals=1");
    EXPECT_EQ(to_string(Event{SyncReady{0, robots(1, 2), robots(1, 1), 18'000, BlockStamp{4, 8'000}}}),
              "SyncReady fire=0 r_sync=[01000000,02000000] extinguishers=[01000000] trigger=18000ms block=4 t=8000ms");
}

// --- witnesses: issue 13's defence against a false report -----------------------------------

TEST(WitnessesTest, AFireCountsOnlyOnceASecondRobotReportsItFromItsOwnSighting)
{
    ContractParams p;
    p.witnesses = 2;
    GlbsContract c(p);
    const BlockStamp b = block_at(1);
    ASSERT_TRUE(c.apply(robot(1), ReportFire{fire_location}, b));
    EXPECT_FALSE(c.fire(0)->corroborated);
    EXPECT_FALSE(c.counted_fire()) << "one robot's word is not a fire";
    const auto hearsay = c.apply(robot(2), ConfirmFire{0}, b);
    ASSERT_FALSE(hearsay);
    EXPECT_EQ(hearsay.error(), CallError::not_corroborated);
    EXPECT_FALSE(c.apply(robot(1), ReportFire{fire_location}, b)) << "the same robot twice is one witness";

    ASSERT_TRUE(c.apply(robot(3), ReportFire{Location{fire_location.x_mm + 200, fire_location.y_mm}}, b));
    const auto f = c.fire(0);
    EXPECT_TRUE(f->corroborated);
    EXPECT_EQ(f->reporters, (std::vector{robot(1), robot(3)}));
    EXPECT_EQ(f->confirmations, (std::vector{robot(1), robot(3)})) << "a witness's report is its confirmation";
    EXPECT_EQ(c.counted_fire()->id, 0u);
    EXPECT_TRUE(c.apply(robot(2), ConfirmFire{0}, b)) << "hearsay of a witnessed fire counts";
}

TEST(WitnessesTest, TheSwarmActsOnTheFirstWitnessedFireNotTheFirstReported)
{
    ContractParams p;
    p.witnesses = 2;
    GlbsContract c(p);
    const BlockStamp b = block_at(1);
    ASSERT_TRUE(c.apply(robot(9), ReportFire{far_location}, b)); // a lie: fire 0
    ASSERT_TRUE(c.apply(robot(1), ReportFire{fire_location}, b));
    ASSERT_TRUE(c.apply(robot(2), ReportFire{fire_location}, b));
    EXPECT_EQ(c.counted_fire()->id, 1u);
    GlbsContract paper; // one witness: the first report counts, as in the paper
    ASSERT_TRUE(paper.apply(robot(9), ReportFire{far_location}, b));
    EXPECT_EQ(paper.counted_fire()->id, 0u);
    EXPECT_TRUE(paper.fire(0)->corroborated);
}

TEST(WitnessesTest, AnArrivalCountsOnlyWithANeighboursRecentAttestationThatPutsItAtTheFire)
{
    ContractParams p;
    p.witnesses = 2;
    GlbsContract c(p);
    const BlockStamp b = block_at(5); // t = 10 s
    ASSERT_TRUE(c.apply(robot(1), ReportFire{fire_location}, b));
    ASSERT_TRUE(c.apply(robot(2), ReportFire{fire_location}, b));
    for (std::uint8_t k = 3; k <= 7; ++k)
        ASSERT_TRUE(c.apply(robot(k), ConfirmFire{0}, b));
    ASSERT_TRUE(c.async_switched(0));

    // What robot 2 says it saw; the signature was checked with the transaction (chain::check).
    const auto seen = [&](Location at, TimestampMs t) {
        Attestation a;
        a.subject = robot(1);
        a.attester = robot(2);
        a.subject_at = at;
        a.time_ms = t;
        return ConfirmArrival{0, {a}};
    };
    const Location near{fire_location.x_mm + 599, fire_location.y_mm}; // same_fire_radius_mm: 600
    const std::pair<ConfirmArrival, const char*> refused[] = {
        {ConfirmArrival{0}, "its own word"},
        {seen(far_location, 9'000), "seen far from the fire"},
        {seen(Location{fire_location.x_mm + 601, fire_location.y_mm}, 9'000), "seen just outside"},
        {seen(near, 10'000 - ContractParams::attestation_max_age_ms - 1), "seen too long ago"},
        {seen(near, 10'001), "seen after the block"},
    };
    for (const auto& [call, why] : refused) {
        const auto r = c.apply(robot(1), call, b);
        ASSERT_FALSE(r) << why;
        EXPECT_EQ(r.error(), CallError::not_attested) << why;
    }
    EXPECT_TRUE(c.fire(0)->arrivals.empty());
    const auto r = c.apply(robot(1), seen(near, 10'000 - ContractParams::attestation_max_age_ms), b);
    ASSERT_TRUE(r) << to_string(r.error());
    EXPECT_EQ(c.fire(0)->arrivals, std::vector{robot(1)});
    // The paper's protocol takes a robot's word for it.
    GlbsContract paper;
    ASSERT_TRUE(paper.apply(robot(1), ReportFire{fire_location}, b));
    for (std::uint8_t k = 2; k <= 7; ++k)
        ASSERT_TRUE(paper.apply(robot(k), ConfirmFire{0}, b));
    EXPECT_TRUE(paper.apply(robot(1), ConfirmArrival{0}, b));
}

TEST(WitnessesTest, OneWitnessKeepsThePapersEncodingByteForByte)
{
    const BlockStamp b = block_at(1);
    ContractParams one, two;
    two.witnesses = 2;
    GlbsContract a(one), c(two);
    ASSERT_TRUE(a.apply(robot(1), ReportFire{fire_location}, b));
    ASSERT_TRUE(c.apply(robot(1), ReportFire{fire_location}, b));
    Encoder ea, ec;
    a.encode(ea);
    c.encode(ec);
    // The witnesses param (4 bytes) and the fire's reporters (a count and one address) are all
    // that the defence adds; a paper run's state roots are those it always had.
    const Bytes one_bytes = ea.take(), two_bytes = ec.take();
    EXPECT_EQ(two_bytes.size(), one_bytes.size() + 4 + 4 + 20);
}

} // namespace
} // namespace swarm::chain::test
