#include "run/metrics/metrics.hpp"

#include "node/chain/fork_choice.hpp"
#include "node/robot/local_clock.hpp"
#include "node/trigger/trigger.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace swarm::metrics {
namespace {

// Ticks and Δt are both "nice" decimals in s; compare with a tolerance far below one tick so that
// e.g. 3 ticks × 0.1 s is not found to exceed 0.3 s.
constexpr double time_epsilon = 1e-9;

struct Hit {
    Tick tick;
    int robot;
};

// In tick order; ties: lowest id first.
void sort_hits(std::vector<Hit>& hits)
{
    std::sort(hits.begin(), hits.end(),
              [](const Hit& a, const Hit& b) { return a.tick != b.tick ? a.tick < b.tick : a.robot < b.robot; });
}

// Via integer ms (the logs' resolution) so that tick 123 reads 12.3 s, not 12.300000000000001.
double tick_seconds(Tick t, double tick) { return static_cast<double>(t * std::llround(tick * 1000.0)) / 1000.0; }

std::optional<double> seconds(const std::optional<Tick>& t, double tick)
{
    if (!t)
        return std::nullopt;
    return tick_seconds(*t, tick);
}

Milestone milestone(const std::optional<Hit>& hit, double tick)
{
    if (!hit)
        return {};
    return {tick_seconds(hit->tick, tick), hit->robot};
}

std::optional<double> difference(const Milestone& later, const Milestone& earlier)
{
    if (!later.time || !earlier.time)
        return std::nullopt;
    return *later.time - *earlier.time;
}

/// The node's trigger_ms() (node/trigger/trigger.hpp) at Δt = `delay` s, in integer ms as it computes it.
std::int64_t state_trigger_ms(const RunInput& in, std::int64_t since_ms, std::int64_t block_ms, double delay)
{
    const auto ms = [](double s) { return static_cast<std::uint64_t>(std::llround(s * 1000.0)); };
    return static_cast<std::int64_t>(trigger::trigger_ms(
        static_cast<std::uint64_t>(since_ms), static_cast<std::uint64_t>(block_ms), ms(delay), ms(in.period)));
}

// When the final chain's robots shoot at Δt = `delay`, in s of sim time: t_s2 + Δt (the paper),
// or under glbs.ready_on: state the node's trigger_ms() with R_sync's last arrival (t_s1) as the
// start and t_s2 as the block that brought the state (docs/triggers.md).
std::optional<double> shot_time(const Milestones& m, const RunInput& in, double delay)
{
    if (!m.t_s2.time || (in.glbs.ready_on == ReadyOn::state && !m.t_s1.time))
        return std::nullopt;
    if (in.glbs.ready_on == ReadyOn::block)
        return *m.t_s2.time + delay;
    return std::max(*m.t_s1.time + delay, *m.t_s2.time + std::min(delay, in.period));
}

bool criterion_holds(const Milestones& m, const RunInput& in, double delay)
{
    const auto shot = shot_time(m, in, delay);
    return shot && m.t_s3.time && *m.t_s3.time <= *shot + time_epsilon;
}

/// S-GLBS time at Δt = `delay`: t_s1 to the shot (Section 5).
std::optional<double> s_glbs_time(const Milestones& m, const RunInput& in, double delay)
{
    const auto shot = shot_time(m, in, delay);
    if (!shot || !m.t_s1.time)
        return std::nullopt;
    return *shot - *m.t_s1.time;
}

// The first tick at which the robot's head named `block` (a reorg may take it away and bring it
// back: the first time counts).
std::optional<Tick> first_held(const std::vector<BlockView>& views, const std::optional<std::string>& block)
{
    if (!block)
        return std::nullopt;
    for (const BlockView& v : views)
        if (v.block == block)
            return v.from;
    return std::nullopt;
}

std::string short_hex(const std::string& hex) { return hex.substr(0, 16); }

// The members of one of the final chain's lists, as robot ids. An address no robot's final line
// gave belongs to a robot that did not finish (its id is unknown): counted, not named.
struct Members {
    std::vector<int> ids;
    int unknown = 0;
    bool contains(int id) const { return std::find(ids.begin(), ids.end(), id) != ids.end(); }
    int size() const { return static_cast<int>(ids.size()) + unknown; }
};

Members members(const std::vector<std::string>& list, const std::map<std::string, int>& by_address, int unfinished,
                const char* what)
{
    Members out;
    for (const std::string& a : list) {
        const auto it = by_address.find(a);
        if (it != by_address.end())
            out.ids.push_back(it->second);
        else
            ++out.unknown;
    }
    if (out.unknown > unfinished)
        throw InconsistentRun(std::string("the final chain's ") + what + " names " + std::to_string(out.unknown) +
                              " address(es) that no robot's final line gives, but only " + std::to_string(unfinished) +
                              " robot(s) did not finish");
    return out;
}

std::string describe(const char* name, const Milestone& m)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s = %.1f s (robot %d)", name, m.time.value_or(0.0), m.robot.value_or(-1));
    return buf;
}

// The report created the fire: a fire's location is its first report's place (the contract).
bool created(const RobotRecord::Report& report, const FinalFire& fire)
{
    return report.at && fire.location && *report.at == *fire.location;
}

// Orders no run can produce (docs/metrics.md "Impossible orders"). Compared in integer ms.
void check_order(const Milestones& m, std::optional<std::int64_t> ready_ms, bool drift)
{
    const auto ms = [](const Milestone& x) { return std::llround(*x.time * 1000.0); };
    struct Rule {
        const char* later_name;
        const Milestone* later;
        const char* earlier_name;
        const Milestone* earlier;
        const char* why;
    };
    const Rule rules[] = {
        {"t_a2", &m.t_a2, "t_a1", &m.t_a1, "the switch block's chain holds a fire report, sent at t_a1 or later"},
        {"t_s1", &m.t_s1, "t_a1", &m.t_a1,
         "a robot confirms its arrival only after its head switched, which needs a report"},
        {"t_a3", &m.t_a3, "t_a2", &m.t_a2, "t_a2 is the first of all robots to hold the switch block"},
        {"t_s2", &m.t_s2, "t_a2", &m.t_a2, "the ready block's chain holds the switch block"},
        {"t_s2", &m.t_s2, "t_s1", &m.t_s1, "the ready block holds every R_sync arrival, the last sent at t_s1"},
        {"t_s3", &m.t_s3, "t_s2", &m.t_s2, "t_s2 is the first of all robots to hold the ready block"},
    };
    for (const Rule& r : rules) {
        if (!r.later->time || !r.earlier->time || ms(*r.later) >= ms(*r.earlier))
            continue;
        throw InconsistentRun("impossible order: " + describe(r.later_name, *r.later) + " is before " +
                              describe(r.earlier_name, *r.earlier) + ", but " + r.why);
    }
    // Under clock.drift a block's timestamp is its sealer's clock, not world time: a robot may
    // hold it "before" it, by world time.
    if (!ready_ms || drift)
        return;
    char sealed[64];
    std::snprintf(sealed, sizeof sealed, "the ready block's timestamp (%.3f s)",
                  static_cast<double>(*ready_ms) / 1000.0);
    if (m.t_s2.time && *ready_ms > ms(m.t_s2))
        throw InconsistentRun(std::string("impossible order: ") + describe("t_s2", m.t_s2) + " is before " + sealed +
                              ", but no robot can hold a block before its sealer made it");
    if (m.t_s1.time && *ready_ms < ms(m.t_s1))
        throw InconsistentRun(std::string("impossible order: ") + sealed + " is before " + describe("t_s1", m.t_s1) +
                              ", but the ready block holds every R_sync arrival, the last sent at t_s1");
}

// The first tick at which a robot whose own clock is `clock` sees the trigger (the ready block's
// timestamp + Δt) come, as its trigger waits for it (node/trigger).
Tick drifted_trigger_tick(const robot::LocalClock& clock, std::int64_t ready_ms, double delay_s, double tick_s)
{
    const double trigger = static_cast<double>(ready_ms + std::llround(delay_s * 1000.0)) / 1000.0;
    const auto reads = [&](Tick k) {
        return clock.seconds(static_cast<double>(k) * tick_s) + trigger::same_instant >= trigger;
    };
    const double estimate = (trigger - clock.offset()) / (1.0 + clock.rate_ppm() * 1e-6) / tick_s;
    Tick k = estimate > 1.0 ? static_cast<Tick>(estimate) - 1 : 0;
    while (k > 0 && reads(k - 1))
        --k;
    while (!reads(k))
        ++k;
    return k;
}

// Ground truth at Δt = `delay`, replayed from one run. A robot shoots at the first tick at which
// its head names it an extinguisher of a ready block and the tick's sim time reaches that
// block's timestamp + Δt (node/trigger: a robot that learns late shoots at once). The fire
// goes out iff r_est robots start within fire.shot_window (world/core). Exact up to the first shot:
// nothing before it depends on Δt (docs/metrics.md). The views are each robot's own head, on
// whatever fork: that is what its controller acted on.
bool extinguish_in_sync(const RunInput& in, double delay)
{
    const bool on_state = in.glbs.ready_on == ReadyOn::state;
    std::vector<Tick> shots;
    for (const RobotRecord& r : in.records) {
        const auto& views = on_state ? r.state_views : r.shot_views;
        for (std::size_t i = 0; i < views.size(); ++i) {
            const auto& view = views[i];
            if (!view.ready_ms || !view.extinguisher)
                continue;
            const auto clock = robot::LocalClock::of(in.clock, in.seed, static_cast<RobotId>(r.id));
            std::int64_t ready_ms = *view.ready_ms;
            double wait = delay;
            if (on_state) {
                ready_ms = state_trigger_ms(in, ready_ms, view.block_ms, delay);
                wait = 0.0;
            }
            const Tick at = std::max(view.from, clock ? drifted_trigger_tick(*clock, ready_ms, wait, in.tick)
                                                      : trigger_tick(ready_ms, wait, in.tick));
            if (i + 1 < views.size() && at >= views[i + 1].from)
                continue; // the view changed first
            shots.push_back(at);
            break;
        }
    }
    std::sort(shots.begin(), shots.end());
    // Paper, Section 4.1: only shots that start together put the fire out, within
    // fire.shot_window (one tick by default) as the world judges it.
    const auto window = static_cast<Tick>(std::llround(in.shot_window / in.tick));
    for (std::size_t i = 0; i < shots.size(); ++i) {
        std::size_t j = i;
        while (j < shots.size() && shots[j] <= shots[i] + window)
            ++j;
        if (static_cast<int>(j - i) >= in.glbs.r_est)
            return true;
    }
    return false;
}

} // namespace

std::string_view failure_name(Failure failure)
{
    switch (failure) {
    case Failure::none: return "none";
    case Failure::too_few_robots: return "too_few_robots";
    case Failure::fire_not_found: return "fire_not_found";
    case Failure::async_not_switched: return "async_not_switched";
    case Failure::sync_not_ready: return "sync_not_ready";
    case Failure::s_glbs_missed: return "s_glbs_missed";
    }
    return "unknown";
}

Tick trigger_tick(std::int64_t ready_ms, double delay_s, double tick_s)
{
    // Integer ms, as the controller's timestamps: avoids 2.1 s × 1000 landing a hair above 2100.
    const std::int64_t trigger_ms = ready_ms + std::llround(delay_s * 1000.0);
    const std::int64_t tick_ms = std::llround(tick_s * 1000.0);
    const std::int64_t q = trigger_ms / tick_ms;
    return (trigger_ms % tick_ms != 0 && trigger_ms > 0) ? q + 1 : q;
}

std::vector<double> delay_range(double from, double to, double step)
{
    std::vector<double> out;
    if (step <= 0.0 || to < from)
        return out;
    const auto n = static_cast<long long>(std::floor((to - from) / step + time_epsilon * 1e3));
    for (long long i = 0; i <= n; ++i) {
        const double d = from + static_cast<double>(i) * step;
        out.push_back(std::round(d * 1e9) / 1e9);
    }
    return out;
}

std::vector<double> default_delays() { return delay_range(2.0, 30.0, 0.1); }

bool better_head(const FinalHead& a, const FinalHead& b)
{
    using Rank = chain::HeadRank<std::string>;
    return chain::better_head(Rank{a.td, a.height, a.head}, Rank{b.td, b.height, b.head});
}

RunMetrics compute_metrics(const RunInput& in)
{
    RunMetrics out;
    out.seed = in.seed;
    out.robots = in.robots;
    out.auto_delay = in.glbs.auto_delay;
    if (!in.glbs.auto_delay)
        out.imposed_delay = in.glbs.imposed_delay;
    out.trigger = std::string(trigger_name(in.glbs.trigger));
    const double tick = in.tick;

    // Robot ids by address, from each node's own final line.
    std::map<std::string, int> by_address;
    int unfinished = 0;
    const RobotRecord* best = nullptr;
    for (const RobotRecord& r : in.records) {
        if (!r.final) {
            ++unfinished;
            continue;
        }
        if (const auto [it, fresh] = by_address.emplace(r.final->address, r.id); !fresh)
            throw InconsistentRun("robots " + std::to_string(it->second) + " and " + std::to_string(r.id) +
                                  " give the same address " + r.final->address);
        if (!best || better_head(*r.final, *best->final))
            best = &r;
    }
    if (!best)
        throw InconsistentRun("no robot's event log has a final line");

    // The final chain: the best final head. Its fire is the run's fire.
    const FinalHead& head = *best->final;
    FinalChain& chain = out.final_chain;
    chain.head = head.head;
    chain.height = head.height;
    chain.td = head.td;
    chain.robot = best->id;
    for (const RobotRecord& r : in.records) {
        if (!r.final || r.final->head != head.head)
            continue;
        ++chain.holders;
        chain.robot = std::min(chain.robot, r.id);
    }
    const FinalFire none;
    const FinalFire& fire = head.fire ? *head.fire : none;
    for (const RobotRecord& r : in.records) {
        if (!r.final)
            continue;
        const FinalFire& f = r.final->fire ? *r.final->fire : none;
        chain.agreeing += f.switch_block == fire.switch_block && f.ready_block == fire.ready_block;
    }
    const std::optional<std::string>& switch_block = fire.switch_block;
    const std::optional<std::string>& ready_block = fire.ready_block;
    chain.switch_block = switch_block;
    chain.fire = fire.location;
    if (fire.location) {
        bool made_up = false;
        for (const RobotRecord& r : in.records)
            for (const RobotRecord::Report& report : r.reports)
                made_up = made_up || (report.made_up && created(report, fire));
        chain.fire_made_up = made_up;
    }
    chain.ready_block = ready_block;
    if (ready_block && fire.ready_ms)
        chain.ready = static_cast<double>(*fire.ready_ms) / 1000.0;

    // The contract's lists mean something only once their block exists; then they have the
    // config's sizes (node/chain/contract.hpp).
    const std::string where =
        " (the final chain, head " + short_hex(head.head) + " of robot " + std::to_string(chain.robot) + ")";
    if (ready_block && !switch_block)
        throw InconsistentRun("a ready block without a switch block" + where);
    if (ready_block && (!fire.ready_ms || !fire.trigger_ms))
        throw InconsistentRun("a ready block without ready_ms and trigger_ms" + where);
    const Members r_async = switch_block ? members(fire.r_async, by_address, unfinished, "R_async") : Members{};
    const Members r_sync = ready_block ? members(fire.r_sync, by_address, unfinished, "R_sync") : Members{};
    const Members extinguishers =
        ready_block ? members(fire.extinguishers, by_address, unfinished, "extinguishers") : Members{};
    const auto size_check = [&](const char* what, std::size_t have, int want) {
        if (static_cast<int>(have) != want)
            throw InconsistentRun(std::string(what) + " has " + std::to_string(have) + " members, the config says " +
                                  std::to_string(want) + where);
    };
    if (switch_block)
        size_check("R_async", fire.r_async.size(), in.glbs.r_async());
    if (ready_block) {
        size_check("R_sync", fire.r_sync.size(), in.glbs.r_sync());
        size_check("the extinguishers", fire.extinguishers.size(), in.glbs.r_est);
        // The contract's choice (node/chain/contract.cpp): lowercase hex of equal length sorts as
        // the addresses' bytes do.
        auto chosen = fire.r_sync;
        if (in.glbs.ready_on == ReadyOn::state)
            std::sort(chosen.begin(), chosen.end());
        for (std::size_t i = 0; i < fire.extinguishers.size(); ++i)
            if (fire.extinguishers[i] != chosen[i])
                throw InconsistentRun(std::string("the extinguishers are not the ") +
                                      (in.glbs.ready_on == ReadyOn::state ? "lowest r_est addresses" : "first r_est") +
                                      " of R_sync" + where);
        for (const std::string& a : fire.r_sync)
            if (std::find(fire.r_async.begin(), fire.r_async.end(), a) == fire.r_async.end())
                throw InconsistentRun("R_sync member " + a + " is not in R_async" + where);
    }

    // Each robot's times, with the blocks of the final chain.
    struct Held {
        std::optional<Tick> switched, ready;
    };
    std::vector<Held> held;
    for (const RobotRecord& r : in.records) {
        const Held h{first_held(r.switch_views, switch_block), first_held(r.ready_views, ready_block)};
        held.push_back(h);
        RobotTimes t;
        t.id = r.id;
        if (r.final)
            t.address = r.final->address;
        t.in_r_async = r_async.contains(r.id);
        t.in_r_sync = r_sync.contains(r.id);
        t.extinguisher = extinguishers.contains(r.id);
        t.report = seconds(r.first_report(), tick);
        t.confirm = seconds(r.confirm, tick);
        t.arrival = seconds(r.arrival, tick);
        t.async_switched = seconds(h.switched, tick);
        t.sync_ready = seconds(h.ready, tick);
        t.reverted = r.reverted;
        out.robot_times.push_back(t);
        for (const auto& restart : r.restarts)
            out.restarts.push_back({r.id, restart.tick, tick_seconds(restart.tick, tick), restart.reloaded_blocks});
        // A member's transaction is on the final chain, so its log must show the request.
        if (t.in_r_async && r.reports.empty() && !r.confirm)
            throw InconsistentRun("robot " + std::to_string(r.id) +
                                  " is in the final R_async but its log has no report_fire or confirm_fire request");
        if (t.in_r_sync && !r.arrival)
            throw InconsistentRun("robot " + std::to_string(r.id) +
                                  " is in the final R_sync but its log has no confirm_arrival request");
    }

    // Hits of one per-robot time, over all robots or over one list's members, in tick order.
    const auto collect = [&](auto time_of, const Members* among) {
        std::vector<Hit> hits;
        for (std::size_t i = 0; i < in.records.size(); ++i) {
            const RobotRecord& r = in.records[i];
            if (among && !among->contains(r.id))
                continue;
            if (const std::optional<Tick> t = time_of(r, held[i]))
                hits.push_back({*t, r.id});
        }
        sort_hits(hits);
        return hits;
    };
    const auto first = [](const std::vector<Hit>& hits) -> std::optional<Hit> {
        if (hits.empty())
            return std::nullopt;
        return hits.front();
    };
    const auto nth = [](const std::vector<Hit>& hits, int n) -> std::optional<Hit> {
        if (n < 1 || static_cast<int>(hits.size()) < n)
            return std::nullopt;
        return hits[static_cast<std::size_t>(n - 1)];
    };
    // t_a1 is the first report of the fire the swarm acts on: a made-up report (issue 13) only
    // when it created that fire, and never when the final chain acts on none. A report without a
    // place is from a log older than report_at: it counts, as every report did then.
    const auto report_of = [&](const RobotRecord& r, const Held&) -> std::optional<Tick> {
        for (const RobotRecord::Report& report : r.reports)
            if (!report.made_up || !report.at || created(report, fire))
                return report.tick;
        return std::nullopt;
    };
    const auto arrival_of = [](const RobotRecord& r, const Held&) { return r.arrival; };
    const auto switched_of = [](const RobotRecord&, const Held& h) { return h.switched; };
    const auto ready_of = [](const RobotRecord&, const Held& h) { return h.ready; };

    Milestones& m = out.milestones;
    m.t_a1 = milestone(first(collect(report_of, nullptr)), tick);
    m.t_a2 = milestone(first(collect(switched_of, nullptr)), tick);
    // t_a3: every member of the final R_async holds the switch block; a member that never did
    // (or whose log ended first) leaves it unreached.
    if (switch_block && r_async.size() == in.glbs.r_async() && r_async.unknown == 0) {
        const auto switched = collect(switched_of, &r_async);
        if (static_cast<int>(switched.size()) == r_async.size())
            m.t_a3 = milestone(switched.back(), tick);
    }
    if (ready_block) {
        // t_s1 = t_a4: the |R_sync|-th arrival request of the final R_sync (every member's).
        m.t_s1 = milestone(nth(collect(arrival_of, &r_sync), in.glbs.r_sync()), tick);
        m.t_s2 = milestone(first(collect(ready_of, nullptr)), tick);
        m.t_s3 = milestone(nth(collect(ready_of, &r_sync), in.glbs.r_est), tick);
        // Another trigger does not wait for a time + Δt; under ready_on: state the final chain's
        // state and ready block give the node's trigger_ms().
        // Under imposed_delay: auto the Δt is the one the final chain's R_sync chose.
        if (in.glbs.auto_delay && fire.delay_ms)
            out.imposed_delay = static_cast<double>(*fire.delay_ms) / 1000.0;
        if (in.glbs.trigger == TriggerKind::paper && out.imposed_delay)
            m.trigger =
                in.glbs.ready_on == ReadyOn::state && fire.state_ms && fire.ready_ms
                    ? static_cast<double>(state_trigger_ms(in, *fire.state_ms, *fire.ready_ms, *out.imposed_delay)) /
                          1000.0
                    : static_cast<double>(*fire.trigger_ms) / 1000.0;
    }
    check_order(m, ready_block ? fire.ready_ms : std::nullopt, in.clock.drift);

    out.a_glbs_time = difference(m.t_a3, m.t_a1);
    out.navigation_time = difference(m.t_s1, m.t_a2);
    out.dissemination_time = difference(m.t_s2, m.t_s1);
    // The switch to extinguish as the world judged it (fire.jsonl): every robot's first water-on
    // at the patch, whatever fork made it an extinguisher. The first R_est of them are the shot
    // that could put the fire out.
    std::vector<Tick> shots;
    if (in.fire)
        for (const auto& [id, t] : in.fire->first_water)
            shots.push_back(t);
    std::sort(shots.begin(), shots.end());
    out.shooters = static_cast<int>(shots.size());
    const auto r_est = static_cast<std::size_t>(in.glbs.r_est);
    if (shots.size() >= r_est)
        out.shot_spread = static_cast<double>(shots[r_est - 1] - shots.front()) * tick;

    const bool paper = in.glbs.trigger == TriggerKind::paper;
    if (paper && out.imposed_delay) {
        out.s_glbs_time = s_glbs_time(m, in, *out.imposed_delay);
        out.criterion = criterion_holds(m, in, *out.imposed_delay);
    } else if (!paper) {
        // No Δt: the S-GLBS took from t_s1 to the first switch. A shot before the final chain's
        // t_s1 came from a fork's ready block: the final chain's S-GLBS has no time then.
        if (m.t_s1.time && !shots.empty() && static_cast<double>(shots.front()) * tick >= *m.t_s1.time)
            out.s_glbs_time = static_cast<double>(shots.front()) * tick - *m.t_s1.time;
        // In ticks, as the world counts fire.shot_window.
        out.criterion = shots.size() >= r_est &&
                        shots[r_est - 1] - shots.front() <= static_cast<Tick>(std::llround(in.shot_window / tick));
    }
    if (in.fire)
        out.ground_truth = in.fire->fire_out.has_value();
    if (in.fire && in.fire->fire_out) {
        // The block each shooter's head named as ready when the fire went out; under
        // glbs.ready_on: state, the state it held.
        const bool on_state = in.glbs.ready_on == ReadyOn::state;
        const auto& final_name = on_state ? fire.ready_state : ready_block;
        bool on_final = !in.fire->shooters.empty();
        for (const int shooter : in.fire->shooters) {
            const auto it = std::find_if(in.records.begin(), in.records.end(),
                                         [&](const RobotRecord& r) { return r.id == shooter; });
            std::optional<std::string> named;
            if (it != in.records.end())
                for (const BlockView& v : on_state ? it->held_states : it->ready_views)
                    if (v.from <= *in.fire->fire_out)
                        named = v.block;
            on_final = on_final && final_name && named == final_name;
        }
        out.shot_on_final_chain = on_final;
    }

    if (in.glbs.ready_on == ReadyOn::state) {
        // held_states lists changes only: a state followed by anything was let go of.
        const auto let_go = [](const BlockView& state, const BlockView&) { return state.block.has_value(); };
        int contradicted = 0;
        for (const RobotRecord& r : in.records)
            contradicted +=
                std::adjacent_find(r.held_states.begin(), r.held_states.end(), let_go) != r.held_states.end();
        out.contradicted = contradicted;
    }

    if (in.robots < in.glbs.r_async())
        out.failure = Failure::too_few_robots;
    else if (!m.t_a1.time)
        out.failure = Failure::fire_not_found;
    else if (!m.t_a3.time)
        out.failure = Failure::async_not_switched;
    else if (!m.t_s2.time)
        out.failure = Failure::sync_not_ready;
    else if (!out.criterion)
        out.failure = Failure::s_glbs_missed;

    // Under auto every robot at the fire waits the Δt its R_sync chose: a replay at another has
    // nothing to say about this swarm.
    for (const double d : paper && !in.glbs.auto_delay ? in.delays : std::vector<double>{}) {
        DelayResult r;
        r.delay = d;
        r.criterion = criterion_holds(m, in, d);
        r.ground_truth = extinguish_in_sync(in, d);
        r.s_glbs_time = s_glbs_time(m, in, d);
        out.by_delay.push_back(r);
    }
    return out;
}

} // namespace swarm::metrics
