#include "node/chain/contract.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace swarm::chain {

namespace {

// Bumped whenever the encoding below changes, so old and new state roots can never collide.
constexpr std::uint8_t contract_encoding_version = 1;

bool contains(const std::vector<Address>& list, const Address& a)
{
    return std::find(list.begin(), list.end(), a) != list.end();
}

std::uint32_t count_of(const std::vector<Address>& list) { return static_cast<std::uint32_t>(list.size()); }

// Squared distance in mm², saturated at the u64 maximum. Integer only, so every node agrees to
// the last millimetre; each squared term fits (|d| < 2^32), only their sum can overflow, and a
// saturated sum is still above any radius² (radius < 2^32).
std::uint64_t distance_sq(const Location& a, const Location& b)
{
    const auto dx = static_cast<std::uint64_t>(std::llabs(std::int64_t{a.x_mm} - std::int64_t{b.x_mm}));
    const auto dy = static_cast<std::uint64_t>(std::llabs(std::int64_t{a.y_mm} - std::int64_t{b.y_mm}));
    const std::uint64_t x2 = dx * dx;
    const std::uint64_t y2 = dy * dy;
    constexpr auto max = std::numeric_limits<std::uint64_t>::max();
    return x2 > max - y2 ? max : x2 + y2;
}

void encode_stamp(Encoder& out, const BlockStamp& s)
{
    out.u64(s.number);
    out.u64(s.timestamp_ms);
}

void encode_optional_stamp(Encoder& out, const std::optional<BlockStamp>& s)
{
    out.boolean(s.has_value());
    if (s)
        encode_stamp(out, *s);
}

void encode_addresses(Encoder& out, const std::vector<Address>& list)
{
    out.count(list.size());
    for (const auto& a : list)
        out.fixed(a);
}

std::string location_text(const Location& l)
{
    return "(" + std::to_string(l.x_mm) + "," + std::to_string(l.y_mm) + ")mm";
}

std::string addresses_text(const std::vector<Address>& list)
{
    std::string s = "[";
    for (std::size_t i = 0; i < list.size(); ++i)
        s += (i ? "," : "") + short_hex(list[i]);
    return s + "]";
}

std::string stamp_text(const BlockStamp& b)
{
    return "block=" + std::to_string(b.number) + " t=" + std::to_string(b.timestamp_ms) + "ms";
}

template <class... F> struct Overloaded : F... {
    using F::operator()...;
};
template <class... F> Overloaded(F...) -> Overloaded<F...>;

} // namespace

std::string_view to_string(CallError e)
{
    switch (e) {
    case CallError::unknown_fire: return "unknown_fire";
    case CallError::duplicate_confirmation: return "duplicate_confirmation";
    case CallError::switch_already_on: return "switch_already_on";
    case CallError::async_not_switched: return "async_not_switched";
    case CallError::not_in_r_async: return "not_in_r_async";
    case CallError::duplicate_arrival: return "duplicate_arrival";
    case CallError::already_ready: return "already_ready";
    case CallError::not_corroborated: return "not_corroborated";
    case CallError::not_attested: return "not_attested";
    case CallError::arrival_time_out_of_range: return "arrival_time_out_of_range";
    case CallError::no_delay_proposal: return "no_delay_proposal";
    }
    return "unknown";
}

std::string to_string(const Event& e)
{
    return std::visit(Overloaded{
                          [](const FireReported& r) {
                              return "FireReported fire=" + std::to_string(r.fire) +
                                     " at=" + location_text(r.location) + " reporter=" + short_hex(r.reporter);
                          },
                          [](const FireConfirmed& c) {
                              return "FireConfirmed fire=" + std::to_string(c.fire) + " robot=" + short_hex(c.robot) +
                                     " confirmations=" + std::to_string(c.confirmations);
                          },
                          [](const AsyncSwitched& s) {
                              return "AsyncSwitched fire=" + std::to_string(s.fire) +
                                     " r_async=" + addresses_text(s.r_async) + " " + stamp_text(s.block);
                          },
                          [](const ArrivalConfirmed& a) {
                              return "ArrivalConfirmed fire=" + std::to_string(a.fire) +
                                     " robot=" + short_hex(a.robot) + " arrivals=" + std::to_string(a.arrivals);
                          },
                          [](const SyncReady& r) {
                              return "SyncReady fire=" + std::to_string(r.fire) +
                                     " r_sync=" + addresses_text(r.r_sync) +
                                     " extinguishers=" + addresses_text(r.extinguishers) +
                                     " trigger=" + std::to_string(r.trigger_time_ms) + "ms " + stamp_text(r.block);
                          },
                      },
                      e);
}

GlbsContract::GlbsContract(ContractParams params) : m_params(params) {}

Result<std::vector<Event>, CallError> GlbsContract::apply(const Address& from, const Call& call,
                                                          const BlockStamp& block)
{
    return std::visit(Overloaded{
                          [&](const ReportFire& c) { return report(from, c.location, block); },
                          [&](const ConfirmFire& c) { return confirm(from, c.fire, block); },
                          [&](const ConfirmArrival& c) { return arrive(from, c, block); },
                      },
                      call);
}

Result<std::vector<Event>, CallError> GlbsContract::report(const Address& from, const Location& location,
                                                           const BlockStamp& block)
{
    // Two robots that find the same fire before either has heard of the other's report both
    // report it: the later report (in block order) is a confirmation of the earlier fire, with
    // that call's rules (so it may revert as a duplicate or after the switch).
    if (const auto near = fire_near(location)) {
        Fire& fire = m_fires[*near];
        // A second robot's own sighting corroborates the fire; its report is also its confirmation.
        if (!corroborated(fire) && !contains(fire.reporters, from)) {
            fire.reporters.push_back(from);
            std::vector<Event> events;
            confirm_unchecked(fire, *near, from, block, events);
            return events;
        }
        return confirm(from, *near, block);
    }

    const auto id = static_cast<FireId>(m_fires.size());
    Fire& fire = m_fires.emplace_back();
    fire.location = location;
    fire.reporter = from;
    fire.reported = block;
    fire.reporters.push_back(from);
    std::vector<Event> events{FireReported{id, location, from}};
    // The reporter's report counts as its confirmation.
    confirm_unchecked(fire, id, from, block, events);
    return events;
}

Result<std::vector<Event>, CallError> GlbsContract::confirm(const Address& from, FireId id, const BlockStamp& block)
{
    if (id >= m_fires.size())
        return CallError::unknown_fire;
    Fire& fire = m_fires[id];
    // Checked before the switch so that a member of R_async that confirms again is told that
    // it already counts, not merely that the switch is on.
    if (contains(fire.confirmations, from))
        return CallError::duplicate_confirmation;
    // Hearsay of a fire only one robot saw does not count: a lie of one robot stays its own.
    if (!corroborated(fire))
        return CallError::not_corroborated;
    // Once R_async is fixed, extra confirmations would not change it; refusing them keeps
    // R_async exactly the first r_async confirmers.
    if (fire.switched)
        return CallError::switch_already_on;
    std::vector<Event> events;
    confirm_unchecked(fire, id, from, block, events);
    return events;
}

void GlbsContract::confirm_unchecked(Fire& fire, FireId id, const Address& from, const BlockStamp& block,
                                     std::vector<Event>& events)
{
    fire.confirmations.push_back(from);
    events.push_back(FireConfirmed{id, from, count_of(fire.confirmations)});
    // ≥ rather than ==: with (invalid) params r_async = 0 the first report still switches
    // instead of never switching; with valid params the two are the same.
    if (count_of(fire.confirmations) >= m_params.r_async()) {
        fire.switched = block;
        events.push_back(AsyncSwitched{id, fire.confirmations, block});
    }
}

Result<std::vector<Event>, CallError> GlbsContract::arrive(const Address& from, const ConfirmArrival& call,
                                                           const BlockStamp& block)
{
    const FireId id = call.fire;
    if (id >= m_fires.size())
        return CallError::unknown_fire;
    Fire& fire = m_fires[id];
    if (!fire.switched)
        return CallError::async_not_switched;
    if (!contains(fire.confirmations, from))
        return CallError::not_in_r_async;
    if (contains(fire.arrivals, from))
        return CallError::duplicate_arrival;
    // Later arrivals would not change R_sync nor the extinguishers; refusing them keeps the
    // ready block's facts final.
    if (fire.ready)
        return CallError::already_ready;
    if (!attested(fire, call, block))
        return CallError::not_attested;
    const bool timed = m_params.ready_on == ReadyOn::state;
    // No lower bound: a reorg can seal the switch again after the robots arrived. A backdated
    // time moves the wait's start only when it is R_sync's latest, so at most to the second latest.
    if (timed && (!call.at_ms || *call.at_ms > block.timestamp_ms))
        return CallError::arrival_time_out_of_range;
    const bool proposing = m_params.auto_delay.has_value();
    if (proposing && !call.delay_ms)
        return CallError::no_delay_proposal;

    fire.arrivals.push_back(from);
    if (timed)
        fire.arrived_ms.push_back(*call.at_ms);
    if (proposing)
        fire.proposed_ms.push_back(*call.delay_ms);
    std::vector<Event> events{ArrivalConfirmed{id, from, count_of(fire.arrivals)}};
    if (count_of(fire.arrivals) >= m_params.r_sync()) {
        fire.ready = block;
        events.push_back(SyncReady{id, fire.arrivals, extinguishers_of(fire), trigger_of(fire), block});
    }
    return events;
}

std::vector<Address> GlbsContract::extinguishers_of(const Fire& fire) const
{
    if (!fire.ready)
        return {};
    const auto n = std::min<std::size_t>(m_params.r_est, fire.arrivals.size());
    // The paper's first r_est arrivals depend on the order a block lists them in, which differs
    // between two forks' blocks of the same arrivals; every member of R_sync is at the fire, so
    // under ready_on: state the r_est lowest addresses shoot, the same on every fork.
    auto chosen = fire.arrivals;
    if (m_params.ready_on == ReadyOn::state)
        std::sort(chosen.begin(), chosen.end());
    chosen.resize(n);
    return chosen;
}

TimestampMs GlbsContract::trigger_of(const Fire& fire) const
{
    // The ready block's timestamp is when its sealer, the first holder, made it (the paper's
    // t_s2 as the robots can know it); Δt on top gives the others time to receive it.
    return fire.ready->timestamp_ms + delay_of(fire);
}

TimestampMs GlbsContract::delay_of(const Fire& fire) const
{
    return m_params.auto_delay ? chosen_delay_ms(fire.proposed_ms, *m_params.auto_delay) : m_params.imposed_delay_ms;
}

TimestampMs chosen_delay_ms(std::vector<TimestampMs> proposals, const DelayBounds& bounds)
{
    if (proposals.empty())
        return bounds.min_ms;
    const auto k = proposals.begin() + static_cast<std::ptrdiff_t>(proposals.size() / 2);
    std::nth_element(proposals.begin(), k, proposals.end());
    return std::clamp(*k, bounds.min_ms, bounds.max_ms);
}

const GlbsContract::Fire* GlbsContract::find(FireId id) const { return id < m_fires.size() ? &m_fires[id] : nullptr; }

bool GlbsContract::corroborated(const Fire& fire) const { return fire.reporters.size() >= m_params.witnesses; }

bool GlbsContract::attested(const Fire& fire, const ConfirmArrival& call, const BlockStamp& block) const
{
    // Who signed each attestation, about whom and which fire, was checked with the transaction
    // (chain::check); here, what they say: the caller near the fire, lately.
    const auto radius = static_cast<std::uint64_t>(m_params.same_fire_radius_mm);
    std::uint32_t good = 0;
    for (const auto& a : call.attestations)
        if (a.time_ms <= block.timestamp_ms &&
            block.timestamp_ms - a.time_ms <= ContractParams::attestation_max_age_ms &&
            distance_sq(a.subject_at, fire.location) <= radius * radius)
            ++good;
    return good + 1 >= m_params.witnesses;
}

std::optional<FireView> GlbsContract::counted_fire() const
{
    for (FireId id = 0; id < m_fires.size(); ++id)
        if (corroborated(m_fires[id]))
            return fire(id);
    return std::nullopt;
}

std::optional<FireView> GlbsContract::fire(FireId id) const
{
    const Fire* f = find(id);
    if (!f)
        return std::nullopt;
    FireView v;
    v.id = id;
    v.location = f->location;
    v.reporter = f->reporter;
    v.reported = f->reported;
    v.reporters = f->reporters;
    v.corroborated = corroborated(*f);
    v.confirmations = f->confirmations;
    v.switched = f->switched;
    if (f->switched)
        v.r_async = f->confirmations;
    v.arrivals = f->arrivals;
    v.arrived_ms = f->arrived_ms;
    v.proposed_ms = f->proposed_ms;
    v.ready = f->ready;
    if (f->ready) {
        v.r_sync = f->arrivals;
        v.extinguishers = extinguishers_of(*f);
        v.trigger_time_ms = trigger_of(*f);
        if (m_params.auto_delay)
            v.delay_ms = delay_of(*f);
    }
    return v;
}

std::optional<FireId> GlbsContract::fire_near(const Location& location) const
{
    const std::uint64_t r = m_params.same_fire_radius_mm;
    const std::uint64_t r2 = r * r;
    std::optional<FireId> best;
    std::uint64_t best_d2 = 0;
    for (std::size_t i = 0; i < m_fires.size(); ++i) {
        const auto d2 = distance_sq(location, m_fires[i].location);
        // Strictly nearer only: on a tie the earlier (lower-id) fire keeps it.
        if (d2 <= r2 && (!best || d2 < best_d2)) {
            best = static_cast<FireId>(i);
            best_d2 = d2;
        }
    }
    return best;
}

std::optional<Location> GlbsContract::location(FireId id) const
{
    const Fire* f = find(id);
    return f ? std::optional<Location>(f->location) : std::nullopt;
}

bool GlbsContract::async_switched(FireId id) const
{
    const Fire* f = find(id);
    return f && f->switched;
}

bool GlbsContract::in_r_async(FireId id, const Address& robot) const
{
    const Fire* f = find(id);
    return f && f->switched && contains(f->confirmations, robot);
}

bool GlbsContract::sync_ready(FireId id) const
{
    const Fire* f = find(id);
    return f && f->ready;
}

bool GlbsContract::is_extinguisher(FireId id, const Address& robot) const
{
    const Fire* f = find(id);
    return f && contains(extinguishers_of(*f), robot);
}

std::optional<TimestampMs> GlbsContract::trigger_time_ms(FireId id) const
{
    const Fire* f = find(id);
    if (!f || !f->ready)
        return std::nullopt;
    return trigger_of(*f);
}

bool GlbsContract::is_reporter(FireId id, const Address& robot) const
{
    const Fire* f = find(id);
    return f && f->reporter == robot;
}

bool GlbsContract::has_confirmed(FireId id, const Address& robot) const
{
    const Fire* f = find(id);
    return f && contains(f->confirmations, robot);
}

bool GlbsContract::has_arrived(FireId id, const Address& robot) const
{
    const Fire* f = find(id);
    return f && contains(f->arrivals, robot);
}

void GlbsContract::encode(Encoder& out) const
{
    out.u8(contract_encoding_version);
    // The params are fixed by the genesis, but covering them means two chains with different
    // genesis params can never share a state root.
    out.u32(m_params.r_est);
    out.u32(m_params.delta_r_sync);
    out.u32(m_params.delta_r_async);
    // Δt is left out on purpose: it is applied by whoever reads the ready stamp and changes no
    // state transition, so swarms that differ only in Δt build identical chains up to the
    // trigger, and one run answers every Δt (issue 5).
    out.u32(m_params.same_fire_radius_mm);
    const bool witnessed = m_params.witnesses != 1; // at 1, the paper's encoding, byte for byte
    if (witnessed)
        out.u32(m_params.witnesses);
    // Only the primary state: R_async, R_sync, extinguishers and the trigger time follow from it.
    out.count(m_fires.size());
    for (const Fire& f : m_fires) {
        out.i32(f.location.x_mm);
        out.i32(f.location.y_mm);
        out.fixed(f.reporter);
        if (witnessed)
            encode_addresses(out, f.reporters);
        encode_stamp(out, f.reported);
        encode_addresses(out, f.confirmations);
        encode_optional_stamp(out, f.switched);
        encode_addresses(out, f.arrivals);
        if (m_params.ready_on == ReadyOn::state) // the paper's encoding stays, byte for byte
            for (const TimestampMs t : f.arrived_ms)
                out.u64(t);
        for (const TimestampMs d : f.proposed_ms) // none unless auto: the other encodings stay
            out.u64(d);
        encode_optional_stamp(out, f.ready);
    }
}

} // namespace swarm::chain
