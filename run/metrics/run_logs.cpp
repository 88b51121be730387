#include "run/metrics/run_logs.hpp"

#include "common/json.hpp"
#include "node/robot/event_record.hpp"
#include "run/layout.hpp"
#include "run/metrics/result_keys.hpp"
#include "world/io/fire_record.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

namespace swarm::metrics {
namespace {

namespace ev = robot::fields;
namespace summary_f = world::summary_fields;

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& reason)
{
    throw LogError(name + ":" + std::to_string(line) + ": " + reason);
}

std::string quoted(std::string_view key) { return "\"" + std::string(key) + "\""; }

// Calls `each(object, line)` for every non-blank line, which must be a JSON object with "tick",
// the ticks never going back: the records' views are in tick order (a log whose lines are out of
// order was accepted and read as if they were not; found by test/fuzz/event_log).
void for_each_line(std::string_view text, const std::string& name,
                   const std::function<void(const JsonValue&, Tick, std::size_t)>& each)
{
    std::size_t line_no = 0;
    std::size_t start = 0;
    std::optional<Tick> last;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos)
            end = text.size();
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++line_no;
        if (line.find_first_not_of(" \t\r") == std::string_view::npos)
            continue;
        JsonValue v;
        try {
            v = parse_json(line);
        } catch (const JsonError& e) {
            fail(name, line_no, e.what());
        }
        if (v.kind != JsonValue::Kind::object)
            fail(name, line_no, "expected a JSON object");
        const JsonValue* tick = v.find(ev::tick);
        if (!tick || tick->kind != JsonValue::Kind::integer || tick->integer < 0)
            fail(name, line_no, "missing or bad " + quoted(ev::tick) + " (a non-negative integer)");
        if (last && tick->integer < *last)
            fail(name, line_no,
                 quoted(ev::tick) + " " + std::to_string(tick->integer) + " after " + std::to_string(*last) +
                     ": the lines of a log go forward in time");
        last = tick->integer;
        each(v, tick->integer, line_no);
    }
}

void first(std::optional<Tick>& slot, Tick tick)
{
    if (!slot)
        slot = tick; // a fact regained after a reorg keeps its first time
}

/// The line as its record; a value that does not fit it fails naming the file and line.
template <record::Record R> R decode_line(const JsonValue& v, const std::string& name, std::size_t line)
{
    try {
        return record::decode<R>(v);
    } catch (const record::RecordError& e) {
        fail(name, line, e.what());
    }
}

std::optional<std::string> text_of(const record::OrNull<record::HashHex>& h)
{
    return h.value ? std::optional(h.value->text) : std::nullopt;
}

std::vector<std::string> texts(const std::vector<record::AddressHex>& items)
{
    std::vector<std::string> out;
    for (const auto& a : items)
        out.push_back(a.text);
    return out;
}

std::optional<PlaceMm> place(const std::optional<record::PlaceMm>& p)
{
    return p ? std::optional(PlaceMm{p->x_mm, p->y_mm}) : std::nullopt;
}

std::string ready_needs_times()
{
    return "a " + quoted(ev::ready_block) + " needs " + quoted(ev::ready_ms) + " and " + quoted(ev::trigger_ms);
}

FinalHead final_head(const robot::FinalRecord& f, const std::string& name, std::size_t line)
{
    FinalHead h{f.height, f.head.text, f.td, f.address.text, std::nullopt, f.genesis.text};
    if (!f.fire.value)
        return h;
    const robot::FinalFireRecord& fire = *f.fire.value;
    FinalFire x;
    x.location = place(fire.location);
    x.switch_block = text_of(fire.switch_block);
    x.ready_block = text_of(fire.ready_block);
    x.ready_ms = fire.ready_ms.value;
    x.trigger_ms = fire.trigger_ms.value;
    x.r_async = texts(fire.r_async);
    x.r_sync = texts(fire.r_sync);
    x.extinguishers = texts(fire.extinguishers);
    if (fire.ready_state)
        x.ready_state = text_of(*fire.ready_state);
    if (fire.state_ms)
        x.state_ms = fire.state_ms->value;
    x.delay_ms = fire.state_delay_ms;
    if (x.ready_block && !x.switch_block)
        fail(name, line, "a " + quoted(ev::ready_block) + " without a " + quoted(ev::switch_block));
    if (x.ready_block && (!x.ready_ms || !x.trigger_ms))
        fail(name, line, ready_needs_times());
    h.fire = std::move(x);
    return h;
}

// Appends a change of the head's block; the implicit start is "no block".
void change(std::vector<BlockView>& views, Tick tick, std::optional<std::string> block)
{
    const std::optional<std::string> before = views.empty() ? std::nullopt : views.back().block;
    if (block != before)
        views.push_back({tick, std::move(block)});
}

} // namespace

std::optional<FinalHead> parse_final_line(std::string_view line, const std::string& name, std::size_t line_no)
{
    JsonValue value;
    try {
        value = parse_json(line);
    } catch (const JsonError&) {
        return std::nullopt;
    }
    if (value.kind != JsonValue::Kind::object || value.find(ev::final_head) == nullptr)
        return std::nullopt;
    return final_head(*decode_line<robot::EventRecord>(value, name, line_no).final, name, line_no);
}

std::size_t torn_line(std::string_view text)
{
    if (text.empty() || text.back() == '\n')
        return 0;
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
}

RobotRecord parse_robot_events(std::string_view text, int id, const std::string& name, bool declared_dead,
                               std::vector<std::string>* warnings, std::int64_t tick_ms)
{
    if (const std::size_t torn = torn_line(text)) {
        // A node killed while writing (or, before issue 10, with output still buffered) leaves its
        // last line without a newline: only whole lines are its events.
        if (!declared_dead)
            fail(name, torn,
                 "a torn last line (no newline at the end: the node was killed while writing it, and "
                 "world-summary.json does not declare robot " +
                     std::to_string(id) + " dead)");
        if (warnings)
            warnings->push_back(name + ":" + std::to_string(torn) + ": a torn last line, ignored (robot " +
                                std::to_string(id) + " was declared dead)");
        const std::size_t last = text.rfind('\n');
        text = last == std::string_view::npos ? std::string_view() : text.substr(0, last + 1);
    }
    RobotRecord r;
    r.id = id;
    RobotRecord::ShotView shot, held;
    std::size_t final_at = 0;
    std::optional<std::pair<Tick, std::size_t>> last_step; // the tick and line of the last step's line
    for_each_line(text, name, [&](const JsonValue& v, Tick tick, std::size_t line) {
        if (final_at)
            fail(name, line, "a line after the final line (line " + std::to_string(final_at) + ")");
        const auto e = decode_line<robot::EventRecord>(v, name, line);
        if (e.final) {
            r.final = final_head(*e.final, name, line);
            final_at = line;
            return;
        }
        if (e.restart) {
            r.restarts.push_back({tick, e.restart->reloaded_blocks});
            last_step.reset(); // the tick its killed process logged but did not finish comes again
            return;
        }
        // A node writes one line a step, stamped with the step's time: a second line for a tick, or
        // a time that is not the tick's, is a log edited or spliced after the run (issue 24).
        if (e.t_ms) {
            if (last_step && tick <= last_step->first)
                fail(name, line,
                     "a second line for tick " + std::to_string(tick) + " (line " + std::to_string(last_step->second) +
                         " has tick " + std::to_string(last_step->first) + "): a node writes one line a tick");
            if (tick_ms > 0 && static_cast<std::int64_t>(tick) > std::numeric_limits<std::int64_t>::max() / tick_ms)
                fail(name, line, quoted(ev::tick) + " " + std::to_string(tick) + " is beyond any run's length");
            if (tick_ms > 0 && *e.t_ms != static_cast<std::int64_t>(tick) * tick_ms)
                fail(name, line,
                     quoted(ev::t_ms) + " " + std::to_string(*e.t_ms) + " is not tick " + std::to_string(tick) + "'s " +
                         std::to_string(static_cast<std::int64_t>(tick) * tick_ms) + " (clock.tick " +
                         std::to_string(tick_ms) + " ms)");
            last_step = {tick, line};
        }
        if (e.switch_block)
            change(r.switch_views, tick, text_of(*e.switch_block));
        std::optional<std::string> ready;
        if (e.ready_block) {
            ready = text_of(*e.ready_block);
            if (ready && (!e.ready_ms || !e.trigger_ms))
                fail(name, line, ready_needs_times());
            change(r.ready_views, tick, ready);
        }

        RobotRecord::ShotView now = shot;
        now.from = tick;
        std::optional<bool> extinguisher;
        for (const std::string& fact : e.glbs)
            if (fact == robot::values::extinguisher)
                extinguisher = true;
        bool sync_ready_lost = false;
        for (const std::string& fact : e.glbs_lost) {
            if (fact == robot::values::extinguisher)
                extinguisher = false;
            sync_ready_lost = sync_ready_lost || fact == robot::values::sync_ready;
        }
        now.extinguisher = extinguisher.value_or(now.extinguisher);
        if (sync_ready_lost || (e.ready_block && !ready))
            now.ready_ms.reset();
        if (e.ready_ms)
            now.ready_ms = e.ready_ms;
        if (now.ready_ms != shot.ready_ms || now.extinguisher != shot.extinguisher) {
            r.shot_views.push_back(now);
            shot = now;
        }
        // Under glbs.ready_on: state the facts are the held state's, and its time is state_ms.
        RobotRecord::ShotView state = held;
        state.from = tick;
        state.extinguisher = extinguisher.value_or(state.extinguisher);
        if (e.ready_state) {
            auto digest = text_of(*e.ready_state);
            state.ready_ms = digest ? e.state_ms : std::nullopt;
            const auto block_ms = digest ? e.state_block_ms : std::nullopt;
            if (digest && (!state.ready_ms || !block_ms))
                fail(name, line,
                     "a " + quoted(ev::ready_state) + " needs " + quoted(ev::state_ms) + " and " +
                         quoted(ev::state_block_ms));
            state.block_ms = block_ms.value_or(0);
            change(r.held_states, tick, std::move(digest));
        }
        if (state.ready_ms != held.ready_ms || state.extinguisher != held.extinguisher) {
            r.state_views.push_back(state);
            held = state;
        }
        // A robot reports at most once a tick (the controller waits while its report is pending,
        // and a lie is pending before the controller runs), so the place and the deed are that one's.
        const bool lie = e.byzantine.has(robot::deeds::false_fire);
        for (const std::string& req : e.request) {
            if (req == robot::values::report_fire)
                r.reports.push_back({tick, place(e.report_at), lie});
            else if (req == robot::values::confirm_fire)
                first(r.confirm, tick);
            else if (req == robot::values::confirm_arrival)
                first(r.arrival, tick);
        }
        r.reverted += static_cast<int>(e.reverted.size());
    });
    if (!r.final && !declared_dead)
        throw LogError(name + ": no final line (the node did not finish, and world-summary.json does not declare "
                              "it dead; or the log predates the final line's address and fire)");
    return r;
}

FireRecord parse_fire_log(std::string_view text, const std::string& name)
{
    FireRecord f;
    for_each_line(text, name, [&](const JsonValue& v, Tick tick, std::size_t line) {
        const auto e = decode_line<world::FireLineRecord>(v, name, line);
        // Only water turned on at the patch counts for the fire (world/core), so only that here.
        if (e.at_patch)
            for (const auto& robot : *e.at_patch)
                f.first_water.emplace(static_cast<int>(robot.id), tick);
        if (!e.fire_out || !*e.fire_out || f.fire_out)
            return;
        f.fire_out = tick;
        if (e.shooters)
            for (const auto& robot : *e.shooters)
                f.shooters.push_back(static_cast<int>(robot.id));
    });
    return f;
}

WorldSummary parse_world_summary(std::string_view text, const std::string& name)
{
    JsonValue v;
    try {
        v = parse_json(text);
    } catch (const JsonError& e) {
        throw LogError(name + ": " + e.what());
    }
    if (v.kind != JsonValue::Kind::object)
        throw LogError(name + ": expected a JSON object");
    WorldSummary out;
    if (const JsonValue* ticks = v.find(summary_f::ticks)) {
        if (ticks->kind != JsonValue::Kind::integer || ticks->integer < 0)
            throw LogError(name + ": " + quoted(summary_f::ticks) + " must be a non-negative integer");
        out.ticks = static_cast<std::uint64_t>(ticks->integer);
    }
    if (const JsonValue* interrupted = v.find(summary_f::interrupted)) {
        if (interrupted->kind != JsonValue::Kind::boolean)
            throw LogError(name + ": " + quoted(summary_f::interrupted) + " must be a boolean");
        out.interrupted = interrupted->boolean;
    }
    const JsonValue* dead = v.find(summary_f::dead);
    if (!dead)
        return out;
    const std::string key = quoted(summary_f::dead);
    if (dead->kind != JsonValue::Kind::array)
        throw LogError(name + ": " + key + " must be an array");
    for (const JsonValue& e : dead->array) {
        if (e.kind != JsonValue::Kind::integer)
            throw LogError(name + ": " + key + " must hold robot ids");
        out.dead.push_back(static_cast<int>(e.integer));
    }
    return out;
}

std::vector<int> parse_dead_robots(std::string_view text, const std::string& name)
{
    return parse_world_summary(text, name).dead;
}

RunInput read_run(const std::string& dir, const ScenarioConfig& config, std::vector<std::string>& warnings)
{
    Completeness check;
    return read_run(dir, config, warnings, check, false);
}

RunInput read_run(const std::string& dir, const ScenarioConfig& config, std::vector<std::string>& warnings,
                  Completeness& check, bool partial)
{
    const run::RunDir run(dir);
    RunInput in;
    in.seed = config.seed;
    in.robots = config.swarm.robots;
    in.tick = config.clock.tick;
    in.glbs = config.glbs;
    in.shot_window = config.fire.shot_window;
    in.period = config.chain.period;
    in.clock = config.clock;
    check = {};
    // A DDS run has the keys and genesis swarm-keygen wrote (swarm-sim makes its chain in memory
    // and writes neither), and its world writes the summary: who it gave up on, how far it got.
    const std::filesystem::path summary = run.world_summary();
    const bool dds_run = std::filesystem::exists(run.genesis());
    const std::string summary_text =
        std::filesystem::exists(summary) ? read_text_file(summary.string()) : std::string();
    if (std::filesystem::exists(summary) && summary_text.empty()) {
        // A world that could not write it (a full disk) left an empty file: the run is incomplete.
        check.missing.push_back(summary.string() + ": empty (the world could not write its summary)");
    } else if (std::filesystem::exists(summary)) {
        const WorldSummary s = parse_world_summary(summary_text, summary.string());
        check.dead = s.dead;
        if (s.ticks == 0)
            check.missing.push_back(summary.string() + ": the world never started (ticks 0)");
        if (s.interrupted)
            check.missing.push_back(summary.string() + ": interrupted after " + std::to_string(s.ticks) +
                                    " ticks (the run stopped before clock.duration)");
    } else if (dds_run) {
        check.missing.push_back(summary.string() +
                                ": missing (a DDS run, it has genesis.yaml: the world did not finish)");
    }
    const auto tick_ms = static_cast<std::int64_t>(std::llround(config.clock.tick * 1000.0));
    for (int k = 0; k < config.swarm.robots; ++k) {
        const std::string path = run.event_log(static_cast<RobotId>(k)).string();
        const bool declared_dead = std::find(check.dead.begin(), check.dead.end(), k) != check.dead.end();
        std::string text;
        if (std::filesystem::exists(path)) {
            text = read_text_file(path);
        } else if (declared_dead) {
            warnings.push_back(path + ": missing (robot " + std::to_string(k) + " was declared dead)");
        } else {
            check.missing.push_back(path + ": missing");
        }
        if (const std::size_t torn = torn_line(text); torn && !declared_dead)
            check.missing.push_back(path + ":" + std::to_string(torn) + ": a torn last line (no newline: robot " +
                                    std::to_string(k) + " was not declared dead)");
        // Read as a dead robot's log: what is missing was noted above, and --partial takes the rest.
        std::vector<std::string> notes;
        in.records.push_back(parse_robot_events(text, k, path, true, &notes, tick_ms));
        if (declared_dead)
            warnings.insert(warnings.end(), notes.begin(), notes.end());
        if (!in.records.back().final) {
            if (declared_dead)
                warnings.push_back(path + ": no final line (robot " + std::to_string(k) +
                                   " was declared dead): its events count, its address is unknown");
            else if (std::filesystem::exists(path))
                check.missing.push_back(path + ": no final line (robot " + std::to_string(k) +
                                        " did not finish, and world-summary.json does not declare it dead; or the "
                                        "log predates the final line's address and fire)");
        }
    }
    if (!check.missing.empty() && !partial) {
        std::string what = "incomplete run (swarm-metrics --partial accepts it):";
        for (const std::string& m : check.missing)
            what += "\n  " + m;
        throw IncompleteRun(what);
    }
    const std::filesystem::path fire = run.fire_log();
    if (std::filesystem::exists(fire))
        in.fire = parse_fire_log(read_text_file(fire.string()), fire.string());
    else
        warnings.push_back(fire.string() + " missing; ground truth unknown");
    return in;
}

void check_genesis(const RunInput& in, const std::string& dir, const RunGenesis& run)
{
    for (const RobotRecord& r : in.records)
        if (r.final && r.final->genesis != run.hash)
            throw LogError(run::RunDir(dir).event_log(static_cast<RobotId>(r.id)).string() +
                           ": its final line names genesis " + r.final->genesis + ", and this run's (" + run.source +
                           ") is " + run.hash + ": a log of another run's chain");
}

std::string read_text_file(const std::string& path)
{
    // An ifstream opens a directory and reads nothing: a directory named like a log read as an
    // empty log, "no final line", which --partial then accepted.
    if (std::filesystem::is_directory(path))
        throw LogError(path + ": is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw LogError(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad())
        throw LogError(path + ": read error");
    return s.str();
}

std::vector<double> parse_delays(std::string_view spec)
{
    double parts[3] = {0, 0, 0};
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t end = i < 2 ? spec.find(':', start) : spec.size();
        if (end == std::string_view::npos)
            throw std::invalid_argument("--delays wants A:B:STEP");
        const std::string_view part = spec.substr(start, end - start);
        const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), parts[i]);
        if (ec != std::errc() || ptr != part.data() + part.size() || part.empty())
            throw std::invalid_argument("--delays: bad number '" + std::string(part) + "'");
        start = end + 1;
    }
    if (!std::isfinite(parts[0]) || !std::isfinite(parts[1]) || !std::isfinite(parts[2]) || parts[0] < 0.0 ||
        parts[1] < parts[0] || parts[2] <= 0.0)
        throw std::invalid_argument("--delays wants finite 0 <= A <= B and STEP > 0");
    // A bound on the work and the memory: every Δt is judged for every robot.
    constexpr double max_values = 10'000;
    if ((parts[1] - parts[0]) / parts[2] + 1.0 > max_values + 0.5)
        throw std::invalid_argument("--delays: " + std::string(spec) + " gives more than 10000 values");
    return delay_range(parts[0], parts[1], parts[2]);
}

std::string to_json(const RunMetrics& m, const Completeness& check, const std::vector<std::string>& warnings,
                    bool partial)
{
    namespace rk = result_key;
    JsonWriter w;
    w.begin_object();
    w.key(rk::seed).value(m.seed);
    w.key(rk::robots).value(m.robots);
    w.key(rk::imposed_delay).value(m.imposed_delay);
    if (m.auto_delay)
        w.key(rk::auto_delay).value(true);
    w.key(rk::trigger).value(m.trigger);
    const FinalChain& c = m.final_chain;
    w.key(rk::final_chain).begin_object();
    w.key("head").value(c.head);
    w.key("height").value(c.height);
    w.key("td").value(c.td);
    w.key("robot").value(c.robot);
    w.key("holders").value(c.holders);
    w.key("agreeing").value(c.agreeing);
    w.key("switch_block").value(c.switch_block);
    w.key("ready_block").value(c.ready_block);
    w.key("ready").value(c.ready);
    w.key("fire");
    if (c.fire)
        w.begin_array().value(c.fire->x).value(c.fire->y).end_array();
    else
        w.null();
    w.key("fire_made_up").value(c.fire_made_up);
    w.end_object();
    const Milestones& ms = m.milestones;
    w.key(rk::milestones).begin_object();
    w.key("t_a1").value(ms.t_a1.time);
    w.key("t_a2").value(ms.t_a2.time);
    w.key("t_a3").value(ms.t_a3.time);
    w.key("t_s1").value(ms.t_s1.time);
    w.key("t_s2").value(ms.t_s2.time);
    w.key("t_s3").value(ms.t_s3.time);
    w.key("trigger").value(ms.trigger);
    w.end_object();
    w.key(rk::a_glbs_time).value(m.a_glbs_time);
    w.key(rk::navigation_time).value(m.navigation_time);
    w.key(rk::dissemination_time).value(m.dissemination_time);
    w.key(rk::s_glbs_time).value(m.s_glbs_time);
    w.key(rk::success).begin_object();
    w.key("criterion").value(m.criterion);
    w.key("ground_truth").value(m.ground_truth);
    w.key("shot_on_final_chain").value(m.shot_on_final_chain);
    w.key("shot_spread").value(m.shot_spread);
    w.key("shooters").value(m.shooters);
    w.key("contradicted").value(m.contradicted);
    w.end_object();
    w.key(rk::failure);
    if (m.failure == Failure::none)
        w.null();
    else
        w.value(failure_name(m.failure));
    w.key(rk::per_robot);
    w.begin_array();
    for (const RobotTimes& r : m.robot_times) {
        w.begin_object();
        w.key("id").value(r.id);
        w.key("address").value(r.address);
        w.key("in_r_async").value(r.in_r_async);
        w.key("in_r_sync").value(r.in_r_sync);
        w.key("extinguisher").value(r.extinguisher);
        w.key("report").value(r.report);
        w.key("confirm").value(r.confirm);
        w.key("async_switched").value(r.async_switched);
        w.key("arrival").value(r.arrival);
        w.key("sync_ready").value(r.sync_ready);
        w.key("reverted").value(r.reverted);
        w.end_object();
    }
    w.end_array();
    w.key(rk::by_delay).begin_array();
    for (const DelayResult& d : m.by_delay) {
        w.begin_object();
        w.key("delay").value(d.delay);
        w.key("criterion").value(d.criterion);
        w.key("ground_truth").value(d.ground_truth);
        w.key("s_glbs_time").value(d.s_glbs_time);
        w.end_object();
    }
    w.end_array();
    // Only when there is something to say, so that complete runs keep their bytes (issue 10).
    if (!check.dead.empty())
        w.key(rk::dead).array(check.dead);
    if (!m.restarts.empty()) {
        w.key(rk::restarts).begin_array();
        for (const RestartTimes& r : m.restarts) {
            w.begin_object().key("robot").value(r.robot).key("tick").value(r.tick).key("t").value(r.t);
            w.key("reloaded_blocks").value(r.reloaded_blocks).end_object();
        }
        w.end_array();
    }
    if (!warnings.empty())
        w.key(rk::warnings).array(warnings);
    if (partial)
        w.key(rk::incomplete).array(check.missing);
    w.end_object();
    return w.str() + "\n";
}

} // namespace swarm::metrics
