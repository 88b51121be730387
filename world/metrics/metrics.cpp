#include "world/metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace swarm::metrics {
namespace {

// Ticks and Δt are both "nice" decimals in s; compare with a tolerance far below one tick so that
// e.g. 3 ticks × 0.1 s is not found to exceed 0.3 s.
constexpr double k_time_epsilon = 1e-9;

struct Hit {
    Tick tick;
    int robot;
};

// Earliest (ties: lowest id) of a field over the robots that pass `keep`.
template <typename Field, typename Keep>
std::vector<Hit> hits(const std::vector<RobotRecord>& records, Field field, Keep keep) {
    std::vector<Hit> out;
    for (const RobotRecord& r : records) {
        const std::optional<Tick>& t = r.*field;
        if (keep(r) && t) out.push_back({*t, r.id});
    }
    std::sort(out.begin(), out.end(),
              [](const Hit& a, const Hit& b) { return a.tick != b.tick ? a.tick < b.tick : a.robot < b.robot; });
    return out;
}

// Via integer ms (the logs' resolution) so that tick 123 reads 12.3 s, not 12.300000000000001.
double tick_seconds(Tick t, double tick) {
    return static_cast<double>(t * std::llround(tick * 1000.0)) / 1000.0;
}

std::optional<double> seconds(const std::optional<Tick>& t, double tick) {
    if (!t) return std::nullopt;
    return tick_seconds(*t, tick);
}

Milestone milestone(const Hit& hit, double tick) { return {tick_seconds(hit.tick, tick), hit.robot}; }

std::optional<double> difference(const Milestone& later, const Milestone& earlier) {
    if (!later.time || !earlier.time) return std::nullopt;
    return *later.time - *earlier.time;
}

bool criterion_holds(const Milestones& m, double delay) {
    if (!m.t_s2.time || !m.t_s3.time) return false;
    return *m.t_s3.time - *m.t_s2.time <= delay + k_time_epsilon;
}

// The world puts the fire out iff r_est robots at the patch start shooting in one tick. The
// extinguishers are the robots at the patch the contract picked; each shoots at the trigger tick
// if it holds the ready chain by then, or at once when it learns of it later.
/// Ground truth at Δt = `delay`, replayed from one run. A robot shoots at the first tick at which
/// its head names it an extinguisher of a ready block and the tick's sim time reaches that
/// block's timestamp + Δt (node/controller: a robot that learns late shoots at once). The fire
/// goes out iff r_est robots start in the same tick (world/core). Exact up to the first shot:
/// nothing before it depends on Δt (docs/metrics.md).
bool extinguish_in_sync(const RunInput& in, double delay) {
    std::vector<Tick> shots;
    for (const RobotRecord& r : in.records) {
        for (std::size_t i = 0; i < r.shot_views.size(); ++i) {
            const auto& view = r.shot_views[i];
            if (!view.ready_ms || !view.extinguisher) continue;
            const Tick at = std::max(view.from, trigger_tick(*view.ready_ms, delay, in.tick));
            if (i + 1 < r.shot_views.size() && at >= r.shot_views[i + 1].from) continue; // the view changed first
            shots.push_back(at);
            break;
        }
    }
    std::sort(shots.begin(), shots.end());
    for (std::size_t i = 0; i < shots.size();) {
        std::size_t j = i;
        while (j < shots.size() && shots[j] == shots[i]) ++j;
        if (static_cast<int>(j - i) >= in.glbs.r_est) return true;
        // Paper, Section 4.1: a shot that is not synchronous does not put the fire out; those
        // robots are done, so later shots cannot join it.
        i = j;
    }
    return false;
}

} // namespace

std::string_view failure_name(Failure failure) {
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

Tick trigger_tick(std::int64_t ready_ms, double delay_s, double tick_s) {
    // Integer ms, as the controller's timestamps: avoids 2.1 s × 1000 landing a hair above 2100.
    const std::int64_t trigger_ms = ready_ms + std::llround(delay_s * 1000.0);
    const std::int64_t tick_ms = std::llround(tick_s * 1000.0);
    const std::int64_t q = trigger_ms / tick_ms;
    return (trigger_ms % tick_ms != 0 && trigger_ms > 0) ? q + 1 : q;
}

std::vector<double> delay_range(double from, double to, double step) {
    std::vector<double> out;
    if (step <= 0.0 || to < from) return out;
    const auto n = static_cast<long long>(std::floor((to - from) / step + k_time_epsilon * 1e3));
    for (long long i = 0; i <= n; ++i) {
        const double d = from + static_cast<double>(i) * step;
        out.push_back(std::round(d * 1e9) / 1e9);
    }
    return out;
}

std::vector<double> default_delays() { return delay_range(2.0, 30.0, 0.1); }

RunMetrics compute_metrics(const RunInput& in) {
    RunMetrics out;
    out.seed = in.seed;
    out.robots = in.robots;
    out.imposed_delay = in.glbs.imposed_delay;
    const double tick = in.tick;
    const auto all = [](const RobotRecord&) { return true; };
    const auto async_member = [](const RobotRecord& r) { return r.in_r_async; };
    const auto sync_member = [](const RobotRecord& r) { return r.in_r_sync; };

    for (const RobotRecord& r : in.records) {
        out.robot_times.push_back({r.id, r.in_r_async, r.in_r_sync, r.extinguisher, seconds(r.report, tick),
                                   seconds(r.confirm, tick), seconds(r.async_switched, tick),
                                   seconds(r.arrival, tick), seconds(r.sync_ready, tick)});
    }

    Milestones& m = out.milestones;
    if (const auto reports = hits(in.records, &RobotRecord::report, all); !reports.empty())
        m.t_a1 = milestone(reports.front(), tick);
    if (const auto switched = hits(in.records, &RobotRecord::async_switched, all); !switched.empty())
        m.t_a2 = milestone(switched.front(), tick);

    // t_a3: every member of R_async has switched; a member that never did leaves it unreached.
    int async_members = 0;
    for (const RobotRecord& r : in.records) async_members += r.in_r_async ? 1 : 0;
    const auto async_switches = hits(in.records, &RobotRecord::async_switched, async_member);
    if (async_members >= in.glbs.r_async() && static_cast<int>(async_switches.size()) == async_members)
        m.t_a3 = milestone(async_switches.back(), tick);

    // t_s1 = t_a4: the |R_sync|-th arrival confirmation sent by a member of R_sync.
    const auto arrivals = hits(in.records, &RobotRecord::arrival, sync_member);
    if (static_cast<int>(arrivals.size()) >= in.glbs.r_sync())
        m.t_s1 = milestone(arrivals[static_cast<std::size_t>(in.glbs.r_sync() - 1)], tick);

    const auto ready_all = hits(in.records, &RobotRecord::sync_ready, all);
    if (!ready_all.empty()) {
        m.t_s2 = milestone(ready_all.front(), tick);
        for (const RobotRecord& r : in.records) {
            if (r.id != ready_all.front().robot) continue;
            if (r.trigger_ms) m.trigger = static_cast<double>(*r.trigger_ms) / 1000.0;
        }
    }
    // t_s3: r_est members of R_sync hold the ready chain.
    const auto ready_sync = hits(in.records, &RobotRecord::sync_ready, sync_member);
    if (in.glbs.r_est > 0 && static_cast<int>(ready_sync.size()) >= in.glbs.r_est)
        m.t_s3 = milestone(ready_sync[static_cast<std::size_t>(in.glbs.r_est - 1)], tick);

    out.a_glbs_time = difference(m.t_a3, m.t_a1);
    out.navigation_time = difference(m.t_s1, m.t_a2);
    out.dissemination_time = difference(m.t_s2, m.t_s1);
    if (out.dissemination_time) out.s_glbs_time = *out.dissemination_time + in.glbs.imposed_delay;
    out.criterion = criterion_holds(m, in.glbs.imposed_delay);
    if (in.fire) out.ground_truth = in.fire->fire_out.has_value();

    if (in.robots < in.glbs.r_async()) out.failure = Failure::too_few_robots;
    else if (!m.t_a1.time) out.failure = Failure::fire_not_found;
    else if (!m.t_a3.time) out.failure = Failure::async_not_switched;
    else if (!m.t_s2.time) out.failure = Failure::sync_not_ready;
    else if (!out.criterion) out.failure = Failure::s_glbs_missed;

    for (const double d : in.delays) {
        DelayResult r;
        r.delay = d;
        r.criterion = criterion_holds(m, d);
        r.ground_truth = extinguish_in_sync(in, d);
        if (out.dissemination_time) r.s_glbs_time = *out.dissemination_time + d;
        out.by_delay.push_back(r);
    }
    return out;
}

} // namespace swarm::metrics
