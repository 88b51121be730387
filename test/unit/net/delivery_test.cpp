// The delivery core: the ideal rule, then each parameter of the comm model on its own.
#include "node/net/delivery.hpp"

#include <gtest/gtest.h>

#include <map>

namespace swarm::net {
namespace {

constexpr double tick_s = 0.1;
constexpr RobotId self = 0;
constexpr std::size_t robots = 4;

CommConfig ideal()
{
    CommConfig c;
    c.setup_delay = c.latency = c.jitter = c.bandwidth = c.loss = 0.0;
    return c;
}

sync::ChainMessage beacon(RobotId sender, Tick tick, std::uint32_t seq)
{
    return sync::ChainMessage{sender, self, tick, seq, sync::Status{}};
}

/// Drives one receiver: robot 1 (and whoever `links` names) in contact from tick 0 on.
class Receiver {
public:
    explicit Receiver(CommConfig model, std::uint64_t seed = 7) : m_delivery(model, tick_s, seed, self, robots) {}

    Delivery::Step step(std::vector<sync::ChainMessage> arrived, std::vector<RobotId> links = {1})
    {
        auto out = m_delivery.step(m_tick++, links, std::move(arrived));
        for (const auto& m : out.delivered)
            delivered_at[m.seq] = m_tick - 1;
        lost += out.report.lost;
        cut += out.report.cut;
        overflow += out.report.overflow;
        return out;
    }
    /// Steps with no new messages until `tick` has run.
    void run_until(Tick tick, std::vector<RobotId> links = {1})
    {
        while (m_tick <= tick)
            step({}, links);
    }
    Tick tick() const { return m_tick; }

    std::map<std::uint32_t, Tick> delivered_at; ///< seq → tick of delivery
    std::size_t lost = 0, cut = 0, overflow = 0;

private:
    Delivery m_delivery;
    Tick m_tick = 0;
};

TEST(Delivery, TheIdealNetworkDeliversAtTheNextTickInSenderAndSequenceOrder)
{
    Receiver r(ideal());
    r.step({}, {1, 2});
    const auto out = r.step({beacon(2, 0, 5), beacon(1, 0, 9), beacon(1, 0, 3)}, {1, 2});
    ASSERT_EQ(out.delivered.size(), 3u);
    EXPECT_EQ(out.delivered[0].sender, 1u);
    EXPECT_EQ(out.delivered[0].seq, 3u);
    EXPECT_EQ(out.delivered[1].seq, 9u);
    EXPECT_EQ(out.delivered[2].sender, 2u);
    EXPECT_EQ(out.peers, (std::vector<RobotId>{1, 2}));
}

TEST(Delivery, AMessageFromARobotThatWasNotLinkedIsLeftToTheSyncCoreToRefuse)
{
    // A forged or stale message is not network traffic: it passes straight through, so that the
    // sync core drops it with its reason (not_linked) for the log.
    Receiver r(ideal());
    r.step({}, {1});
    const auto out = r.step({beacon(3, 0, 1)}, {1});
    ASSERT_EQ(out.delivered.size(), 1u);
    EXPECT_EQ(out.delivered[0].sender, 3u);
    EXPECT_EQ(r.lost + r.cut, 0u);
}

TEST(Delivery, LatencyDelaysEveryMessageToTheTickItArrivesBy)
{
    auto model = ideal();
    model.latency = 0.35; // sent during tick 10 (t = 1.0 s): arrives at 1.35 s, delivered at tick 14
    Receiver r(model);
    r.run_until(10);
    r.step({beacon(1, 10, 1)});
    r.run_until(20);
    EXPECT_EQ(r.delivered_at.at(1), 14u);
}

TEST(Delivery, JitterStaysWithinItsBoundAndKeepsEachLinkInOrder)
{
    auto model = ideal();
    model.latency = 0.2;
    model.jitter = 0.5;
    Receiver r(model);
    r.step({});
    std::uint32_t seq = 0;
    std::map<std::uint32_t, Tick> sent_at;
    for (int k = 1; k <= 200; ++k) {
        sent_at[seq] = r.tick() - 1;
        r.step({beacon(1, r.tick() - 1, seq++)});
    }
    r.run_until(r.tick() + 20);
    ASSERT_EQ(r.delivered_at.size(), sent_at.size());
    std::set<Tick> transit;
    Tick previous = 0;
    for (const auto& [s, at] : r.delivered_at) {
        const Tick t = at - sent_at.at(s);
        EXPECT_GE(t, 2u) << "latency 0.2 s";
        EXPECT_LE(t, 7u) << "latency + jitter = 0.7 s";
        EXPECT_GE(at, previous) << "message " << s << " overtook one sent before it";
        previous = at;
        transit.insert(t);
    }
    EXPECT_GE(transit.size(), 3u) << "the jitter varies";
}

TEST(Delivery, ALinkCarriesNothingUntilTheContactHasLastedTheSetUpDelay)
{
    auto model = ideal();
    model.setup_delay = 0.5; // 5 ticks
    Receiver r(model);
    for (Tick k = 0; k < 5; ++k)
        EXPECT_TRUE(r.step({}).peers.empty()) << "tick " << k;
    EXPECT_EQ(r.step({}).peers, (std::vector<RobotId>{1})) << "established at tick 5";
    // A contact broken before its set-up completes starts again from zero.
    r.step({}, {});
    for (Tick k = 0; k < 5; ++k)
        EXPECT_TRUE(r.step({}).peers.empty());
    EXPECT_FALSE(r.step({}).peers.empty());
}

TEST(Delivery, BandwidthQueuesMessagesByTheirEncodedSize)
{
    auto model = ideal();
    const auto bytes = static_cast<double>(encoded_size(beacon(1, 0, 0)));
    model.bandwidth = bytes / 0.25; // one message per 0.25 s
    model.queue = 10.0 * bytes;
    Receiver r(model);
    r.step({});
    r.step({});
    // Four sent in tick 1 (t = 0.1 s): done at 0.35, 0.6, 0.85 and 1.1 s.
    r.step({beacon(1, 1, 0), beacon(1, 1, 1), beacon(1, 1, 2), beacon(1, 1, 3)});
    r.run_until(20);
    EXPECT_EQ(r.delivered_at.at(0), 4u);
    EXPECT_EQ(r.delivered_at.at(1), 6u);
    EXPECT_EQ(r.delivered_at.at(2), 9u);
    EXPECT_EQ(r.delivered_at.at(3), 11u);
}

TEST(Delivery, AFullQueueDropsWhatDoesNotFit)
{
    auto model = ideal();
    const auto bytes = static_cast<double>(encoded_size(beacon(1, 0, 0)));
    model.bandwidth = bytes; // one message per second
    model.queue = 3.0 * bytes;
    Receiver r(model);
    r.step({});
    std::vector<sync::ChainMessage> burst;
    for (std::uint32_t s = 0; s < 6; ++s)
        burst.push_back(beacon(1, 0, s));
    r.step(std::move(burst));
    r.run_until(60);
    EXPECT_EQ(r.delivered_at.size(), 3u);
    EXPECT_EQ(r.overflow, 3u);
}

TEST(Delivery, LossDropsAboutItsShareAndTheSameSeedLosesTheSameMessages)
{
    auto model = ideal();
    model.loss = 0.3;
    const auto fates = [&](std::uint64_t seed) {
        Receiver r(model, seed);
        r.step({});
        for (std::uint32_t s = 0; s < 1000; ++s)
            r.step({beacon(1, r.tick() - 1, s)});
        r.run_until(r.tick() + 2);
        EXPECT_EQ(r.delivered_at.size() + r.lost, 1000u);
        return r.delivered_at;
    };
    const auto a = fates(7);
    EXPECT_GT(a.size(), 640u);
    EXPECT_LT(a.size(), 760u);
    EXPECT_EQ(fates(7), a);
    EXPECT_NE(fates(8), a);
}

TEST(Delivery, WhatIsInFlightWhenTheLinkBreaksIsLost)
{
    auto model = ideal();
    model.latency = 0.5;
    Receiver r(model);
    r.step({});
    r.step({});
    r.step({beacon(1, 1, 0)}); // sent at 0.1 s, due at tick 6
    r.step({}, {1});
    r.step({}, {}); // the robots part at tick 4
    r.run_until(10, {1});
    EXPECT_TRUE(r.delivered_at.empty());
    EXPECT_EQ(r.cut, 1u);
}

TEST(Delivery, AMessageDueBeforeTheBreakStillArrives)
{
    // Delivered at the start of tick k iff the link stood through tick k−1: a break at tick k does
    // not take it (the ideal rule: linked in the sending tick is enough).
    Receiver r(ideal());
    r.step({});
    r.step({}, {1});
    const auto out = r.step({beacon(1, 1, 0)}, {}); // sent in tick 1, the robots part at tick 2
    EXPECT_EQ(out.delivered.size(), 1u);
}

TEST(Delivery, ADirectMessageTakesTheDirectLatencyAndOvertakesABlockStillInTheFetchersWait)
{
    auto model = ideal();
    model.latency = 0.5; // geth's fetcher wait for a block
    model.direct_latency = 0.0;
    Receiver r(model);
    r.run_until(10);
    auto countdown = beacon(1, 10, 2);
    countdown.payload = sync::Countdown{};
    ASSERT_TRUE(Delivery::direct(countdown));
    ASSERT_FALSE(Delivery::direct(beacon(1, 10, 1)));
    r.step({beacon(1, 10, 1), countdown}); // the beacon first, on the same link
    r.run_until(20);
    EXPECT_EQ(r.delivered_at.at(2), 11u);
    EXPECT_EQ(r.delivered_at.at(1), 15u);
}

TEST(Delivery, TheTransitBoundsOfEachKindOfMessage)
{
    auto model = ideal();
    model.latency = 0.25;
    model.jitter = 0.5;
    model.direct_latency = 0.01;
    model.direct_jitter = 0.02;
    EXPECT_EQ(Delivery::transit_ticks(model, tick_s, false), (std::pair<Tick, Tick>{3, 9}));
    EXPECT_EQ(Delivery::transit_ticks(model, tick_s, true), (std::pair<Tick, Tick>{1, 2}));
    EXPECT_EQ(Delivery::transit_ticks(ideal(), tick_s, true), (std::pair<Tick, Tick>{1, 1})) << "at least a tick";
    EXPECT_EQ(Delivery::max_transit_ticks(model, tick_s), 9u);
    model.direct_latency = 2.0;
    EXPECT_EQ(Delivery::max_transit_ticks(model, tick_s), 22u) << "the slower kind bounds a link's history";
}

TEST(Delivery, TheMaximumTransitCoversLatencyJitterAndAFullQueue)
{
    auto model = ideal();
    model.latency = 0.3;
    model.jitter = 0.2;
    EXPECT_EQ(Delivery::max_transit_ticks(model, tick_s), 6u);
    model.bandwidth = 1000.0;
    model.queue = 2000.0;
    EXPECT_EQ(Delivery::max_transit_ticks(model, tick_s), 26u);
}

} // namespace
} // namespace swarm::net
