#include "world/metrics/run_logs.hpp"

#include "world/metrics/json.hpp"

#include <charconv>
#include <fstream>
#include <functional>
#include <sstream>

namespace swarm::metrics {
namespace {

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& reason) {
    throw LogError(name + ":" + std::to_string(line) + ": " + reason);
}

// Calls `each(object, line)` for every non-blank line, which must be a JSON object with "tick".
void for_each_line(std::string_view text, const std::string& name,
                   const std::function<void(const JsonValue&, Tick, std::size_t)>& each) {
    std::size_t line_no = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++line_no;
        if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
        JsonValue v;
        try {
            v = parse_json(line);
        } catch (const JsonError& e) {
            fail(name, line_no, e.what());
        }
        if (v.kind != JsonValue::Kind::object) fail(name, line_no, "expected a JSON object");
        const JsonValue* tick = v.find("tick");
        if (!tick || tick->kind != JsonValue::Kind::integer || tick->integer < 0)
            fail(name, line_no, "missing or bad \"tick\" (a non-negative integer)");
        each(v, tick->integer, line_no);
    }
}

std::vector<std::string> strings(const JsonValue& v, const char* key, const std::string& name, std::size_t line) {
    std::vector<std::string> out;
    const JsonValue* a = v.find(key);
    if (!a) return out;
    if (a->kind != JsonValue::Kind::array) fail(name, line, std::string("\"") + key + "\" must be an array");
    for (const JsonValue& e : a->array) {
        if (e.kind != JsonValue::Kind::string)
            fail(name, line, std::string("\"") + key + "\" must hold strings");
        out.push_back(e.string);
    }
    return out;
}

std::optional<std::int64_t> integer(const JsonValue& v, const char* key, const std::string& name, std::size_t line) {
    const JsonValue* i = v.find(key);
    if (!i) return std::nullopt;
    if (i->kind != JsonValue::Kind::integer) fail(name, line, std::string("\"") + key + "\" must be an integer");
    return i->integer;
}

void first(std::optional<Tick>& slot, Tick tick) {
    if (!slot) slot = tick; // a fact regained after a reorg keeps its first time
}

} // namespace

RobotRecord parse_robot_events(std::string_view text, int id, const std::string& name) {
    RobotRecord r;
    r.id = id;
    std::optional<Tick> in_r_async, in_r_sync, extinguisher;
    RobotRecord::ShotView shot;
    for_each_line(text, name, [&](const JsonValue& v, Tick tick, std::size_t line) {
        RobotRecord::ShotView now = shot;
        now.from = tick;
        for (const std::string& fact : strings(v, "glbs", name, line))
            if (fact == "extinguisher") now.extinguisher = true;
        for (const std::string& fact : strings(v, "glbs_lost", name, line)) {
            if (fact == "extinguisher") now.extinguisher = false;
            if (fact == "sync_ready") now.ready_ms.reset();
        }
        if (const auto ready = integer(v, "ready_ms", name, line)) now.ready_ms = ready;
        if (now.ready_ms != shot.ready_ms || now.extinguisher != shot.extinguisher) {
            r.shot_views.push_back(now);
            shot = now;
        }
        for (const std::string& req : strings(v, "request", name, line)) {
            if (req == "report_fire") first(r.report, tick);
            else if (req == "confirm_fire") first(r.confirm, tick);
            else if (req == "confirm_arrival") first(r.arrival, tick);
        }
        for (const std::string& fact : strings(v, "glbs", name, line)) {
            if (fact == "async_switched") first(r.async_switched, tick);
            else if (fact == "in_r_async") first(in_r_async, tick);
            else if (fact == "in_r_sync") first(in_r_sync, tick);
            else if (fact == "extinguisher") first(extinguisher, tick);
            else if (fact == "sync_ready" && !r.sync_ready) {
                r.sync_ready = tick;
                r.ready_ms = integer(v, "ready_ms", name, line);
                r.trigger_ms = integer(v, "trigger_ms", name, line);
            }
        }
    });
    r.in_r_async = in_r_async.has_value();
    r.in_r_sync = in_r_sync.has_value();
    r.extinguisher = extinguisher.has_value();
    return r;
}

FireRecord parse_fire_log(std::string_view text, const std::string& name) {
    FireRecord f;
    for_each_line(text, name, [&](const JsonValue& v, Tick tick, std::size_t line) {
        const JsonValue* out = v.find("fire_out");
        if (!out) return;
        if (out->kind != JsonValue::Kind::boolean) fail(name, line, "\"fire_out\" must be a boolean");
        if (!out->boolean || f.fire_out) return;
        f.fire_out = tick;
        if (const JsonValue* s = v.find("shooters")) {
            if (s->kind != JsonValue::Kind::array) fail(name, line, "\"shooters\" must be an array");
            for (const JsonValue& e : s->array) {
                if (e.kind != JsonValue::Kind::integer) fail(name, line, "\"shooters\" must hold robot ids");
                f.shooters.push_back(static_cast<int>(e.integer));
            }
        }
    });
    return f;
}

std::string read_text_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw LogError(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw LogError(path + ": read error");
    return s.str();
}

std::vector<double> parse_delays(std::string_view spec) {
    double parts[3] = {0, 0, 0};
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t end = i < 2 ? spec.find(':', start) : spec.size();
        if (end == std::string_view::npos) throw std::invalid_argument("--delays wants A:B:STEP");
        const std::string_view part = spec.substr(start, end - start);
        const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), parts[i]);
        if (ec != std::errc() || ptr != part.data() + part.size() || part.empty())
            throw std::invalid_argument("--delays: bad number '" + std::string(part) + "'");
        start = end + 1;
    }
    if (parts[0] < 0.0 || parts[1] < parts[0] || parts[2] <= 0.0)
        throw std::invalid_argument("--delays wants 0 <= A <= B and STEP > 0");
    return delay_range(parts[0], parts[1], parts[2]);
}

std::string to_json(const RunMetrics& m) {
    JsonWriter w;
    w.begin_object();
    w.key("seed").value(m.seed);
    w.key("robots").value(m.robots);
    w.key("imposed_delay").value(m.imposed_delay);
    const Milestones& ms = m.milestones;
    w.key("milestones").begin_object();
    w.key("t_a1").value(ms.t_a1.time);
    w.key("t_a2").value(ms.t_a2.time);
    w.key("t_a3").value(ms.t_a3.time);
    w.key("t_s1").value(ms.t_s1.time);
    w.key("t_s2").value(ms.t_s2.time);
    w.key("t_s3").value(ms.t_s3.time);
    w.key("trigger").value(ms.trigger);
    w.end_object();
    w.key("a_glbs_time").value(m.a_glbs_time);
    w.key("navigation_time").value(m.navigation_time);
    w.key("dissemination_time").value(m.dissemination_time);
    w.key("s_glbs_time").value(m.s_glbs_time);
    w.key("success").begin_object();
    w.key("criterion").value(m.criterion);
    w.key("ground_truth").value(m.ground_truth);
    w.end_object();
    w.key("failure");
    if (m.failure == Failure::none) w.null();
    else w.value(failure_name(m.failure));
    w.key("per_robot");
    w.begin_array();
    for (const RobotTimes& r : m.robot_times) {
        w.begin_object();
        w.key("id").value(r.id);
        w.key("in_r_async").value(r.in_r_async);
        w.key("in_r_sync").value(r.in_r_sync);
        w.key("extinguisher").value(r.extinguisher);
        w.key("report").value(r.report);
        w.key("confirm").value(r.confirm);
        w.key("async_switched").value(r.async_switched);
        w.key("arrival").value(r.arrival);
        w.key("sync_ready").value(r.sync_ready);
        w.end_object();
    }
    w.end_array();
    w.key("by_delay").begin_array();
    for (const DelayResult& d : m.by_delay) {
        w.begin_object();
        w.key("delay").value(d.delay);
        w.key("criterion").value(d.criterion);
        w.key("ground_truth").value(d.ground_truth);
        w.key("s_glbs_time").value(d.s_glbs_time);
        w.end_object();
    }
    w.end_array();
    w.end_object();
    return w.str() + "\n";
}

} // namespace swarm::metrics
