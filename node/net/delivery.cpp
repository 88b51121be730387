#include "node/net/delivery.hpp"

#include "node/chain/block.hpp"
#include "node/chain/transaction.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <type_traits>

namespace swarm::net {

namespace {

// sender, receiver, tick, sequence and kind, as a fixed-size frame header would carry them.
constexpr std::size_t header_bytes = 4 + 4 + 8 + 4 + 1;

std::int64_t to_us(double seconds) { return static_cast<std::int64_t>(std::llround(seconds * 1e6)); }

std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return (a + b - 1) / b; }

/// Each directed link draws from its own stream, so one link's traffic never shifts another's.
std::uint64_t link_stream(RobotId receiver, RobotId sender)
{
    return rng_stream::link_base + static_cast<std::uint64_t>(receiver) * rng_stream::link_stride + sender;
}

/// Sorted by (sender, seq, tick), stably. Indices are sorted, not the messages: moving variants
/// of vectors around inside std::sort trips GCC 12's -Wmaybe-uninitialized.
std::vector<sync::ChainMessage> in_sending_order(std::vector<sync::ChainMessage> messages)
{
    std::vector<std::size_t> order(messages.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::tie(messages[a].sender, messages[a].seq, messages[a].tick) <
               std::tie(messages[b].sender, messages[b].seq, messages[b].tick);
    });
    std::vector<sync::ChainMessage> out;
    out.reserve(messages.size());
    for (const std::size_t i : order)
        out.push_back(std::move(messages[i]));
    return out;
}

} // namespace

std::size_t encoded_size(const sync::ChainMessage& message) { return header_bytes + sync::wire_bytes(message.payload); }

Delivery::Delivery(const CommConfig& model, double tick_s, std::uint64_t seed, RobotId self, std::size_t robots)
    : m_model(model), m_tick_us(to_us(tick_s)),
      m_setup_ticks(static_cast<Tick>(std::ceil(model.setup_delay / tick_s - 1e-9))), m_seed(seed), m_self(self),
      m_robots(robots)
{
}

Tick Delivery::max_transit_ticks(const CommConfig& model, double tick_s)
{
    return std::max(transit_ticks(model, tick_s, false).second, transit_ticks(model, tick_s, true).second);
}

std::pair<Tick, Tick> Delivery::transit_ticks(const CommConfig& model, double tick_s, bool direct)
{
    // schedule(): due = max(sent + 1, ceil(arrival / tick)) with arrival = sent + latency (+ jitter
    // and the time in the link's queue).
    const double latency = direct ? model.direct_latency : model.latency;
    const double jitter = direct ? model.direct_jitter : model.jitter;
    const Tick least = std::max<Tick>(1, static_cast<Tick>(ceil_div(to_us(latency), to_us(tick_s))));
    std::int64_t us = to_us(latency + jitter);
    if (model.bandwidth > 0.0)
        us += to_us(model.queue / model.bandwidth);
    return {least, static_cast<Tick>(ceil_div(us, to_us(tick_s))) + 1};
}

bool Delivery::direct(const sync::ChainMessage& message)
{
    return std::holds_alternative<sync::Countdown>(message.payload);
}

Delivery::Link& Delivery::link(RobotId sender)
{
    auto it = m_links.find(sender);
    if (it == m_links.end())
        it = m_links.emplace(sender, Link(Rng(m_seed, link_stream(m_self, sender)))).first;
    return it->second;
}

bool Delivery::established(const Link& l, Tick k) const { return l.up_since && k - *l.up_since >= m_setup_ticks; }

Delivery::Step Delivery::step(Tick k, const std::vector<RobotId>& links, std::vector<sync::ChainMessage> arrived)
{
    Step out;
    // (sender, seq) order: each link's stream of draws and its queue see the same sequence
    // whatever order the transport handed the messages over in.
    for (auto& m : in_sending_order(std::move(arrived))) {
        const auto it = m_links.find(m.sender);
        // Honest traffic was sent in the previous tick over an established link. Anything else
        // (forged, misaddressed, replayed) goes straight to the sync core, which refuses it with
        // a reason for the log; the network does not model traffic that cannot exist.
        if (k == 0 || m.tick + 1 != k || m.receiver != m_self || m.sender == m_self || m.sender >= m_robots ||
            it == m_links.end() || !established(it->second, m.tick)) {
            out.delivered.push_back(std::move(m));
            continue;
        }
        schedule(it->second, std::move(m), out.report);
    }

    // Everything due by the start of tick k: its link stood through tick k−1 (a break empties it).
    // A direct message may be due before a block sent earlier.
    for (auto& [sender, l] : m_links) {
        const auto waiting = std::stable_partition(l.in_flight.begin(), l.in_flight.end(),
                                                   [&](const InFlight& f) { return f.due <= k; });
        for (auto f = l.in_flight.begin(); f != waiting; ++f)
            out.delivered.push_back(std::move(f->message));
        l.in_flight.erase(l.in_flight.begin(), waiting);
    }
    out.delivered = in_sending_order(std::move(out.delivered));

    // Tick k's contacts.
    for (auto& [sender, l] : m_links)
        if (l.up_since && !std::binary_search(links.begin(), links.end(), sender))
            break_link(l, out.report);
    for (const RobotId j : links) {
        if (j == m_self || j >= m_robots)
            continue;
        Link& l = link(j);
        if (!l.up_since)
            l.up_since = k;
        if (established(l, k))
            out.peers.push_back(j);
    }
    std::sort(out.peers.begin(), out.peers.end());
    out.peers.erase(std::unique(out.peers.begin(), out.peers.end()), out.peers.end());
    return out;
}

void Delivery::schedule(Link& l, sync::ChainMessage message, DeliveryReport& report)
{
    // Both draws every time, so a link's stream does not depend on earlier outcomes.
    const bool is_direct = direct(message);
    const bool lost = l.rng.uniform01() < m_model.loss;
    const std::int64_t jitter_us = to_us(l.rng.uniform(0.0, is_direct ? m_model.direct_jitter : m_model.jitter));

    const std::int64_t sent_us = static_cast<std::int64_t>(message.tick) * m_tick_us;
    std::int64_t done_us = sent_us;
    if (m_model.bandwidth > 0.0) {
        const auto bytes = static_cast<double>(encoded_size(message));
        const std::int64_t start_us = std::max(sent_us, l.busy_until_us);
        const double waiting_bytes = static_cast<double>(start_us - sent_us) * m_model.bandwidth / 1e6;
        if (waiting_bytes + bytes > m_model.queue) {
            ++report.overflow;
            return;
        }
        done_us = start_us + static_cast<std::int64_t>(std::ceil(bytes * 1e6 / m_model.bandwidth));
        l.busy_until_us = done_us;
    }
    if (lost) {
        ++report.lost;
        return;
    }
    auto& last_us = is_direct ? l.last_direct_arrival_us : l.last_arrival_us;
    const std::int64_t arrival_us =
        std::max(done_us + to_us(is_direct ? m_model.direct_latency : m_model.latency) + jitter_us, last_us);
    last_us = arrival_us;
    const Tick due = std::max<Tick>(message.tick + 1, static_cast<Tick>(ceil_div(arrival_us, m_tick_us)));
    l.in_flight.push_back(InFlight{due, std::move(message)});
}

void Delivery::break_link(Link& l, DeliveryReport& report)
{
    report.cut += l.in_flight.size();
    l.in_flight.clear();
    l.up_since.reset();
    l.busy_until_us = 0;
    l.last_arrival_us = 0;
    l.last_direct_arrival_us = 0;
}

} // namespace swarm::net
