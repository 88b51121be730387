// The field table (config/fields.hpp): one row per key, built from a few kinds of field (a
// number in a range, an integer, a name, N numbers, ...). A kind reads the given value strictly,
// checks it and reports "WHERE: key.path: reason" exactly as the loader always has.
#include "config/fields.hpp"

#include "config/loader.hpp"
#include "config/yaml_read.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

namespace swarm::config_fields {

using yaml::is_quoted;
using yaml::Parse;

// ---- messages -----------------------------------------------------------------------------------

[[noreturn]] void fail(const std::string& where, std::string_view path, const std::string& reason)
{
    std::string msg = where;
    msg += ": ";
    msg += path;
    msg += ": ";
    msg += reason;
    throw ConfigError(yaml::one_line(msg));
}

std::string describe(const YAML::Node& n)
{
    switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: break;
    }
    std::string text = n.Scalar();
    constexpr std::size_t max_shown = 40;
    if (text.size() > max_shown)
        text = text.substr(0, max_shown) + "...";
    return (is_quoted(n) ? "the string '" : "'") + text + "'";
}

std::string short_number(double v)
{
    std::array<char, 64> buf{};
    auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 6);
    return std::string(buf.data(), res.ptr);
}

// ---- one given value ----------------------------------------------------------------------------

std::string where_line(const std::string& file, const YAML::Node& node)
{
    return file + ":" + std::to_string(yaml::line_of(node).value_or(1));
}

std::string Value::where(const YAML::Node& part) const
{
    if (!m_entry.override_label.empty())
        return m_entry.override_label;
    // A null value's mark points past it (often at the next line): name the key's line instead.
    if (part.IsNull() || part.Mark().is_null())
        return m_file + ":" + std::to_string(m_entry.key_line);
    return where_line(m_file, part);
}

double Value::number(const YAML::Node& part, const std::string& path) const
{
    if (!part.IsScalar() || is_quoted(part))
        fail(where(part), path, "expected a number, got " + describe(part));
    double v = 0.0;
    switch (yaml::parse_double(part.Scalar(), v)) {
    case Parse::ok: return v;
    case Parse::out_of_range: fail(where(part), path, "expected a finite number, got " + describe(part));
    case Parse::not_a_number: break;
    }
    fail(where(part), path, "expected a number, got " + describe(part));
}

long long Value::integer(const std::string& path) const
{
    const YAML::Node& node = m_entry.value;
    if (!node.IsScalar() || is_quoted(node))
        fail(where(), path, "expected an integer, got " + describe(node));
    long long v = 0;
    switch (yaml::parse_integer(node.Scalar(), v)) {
    case Parse::ok: return v;
    case Parse::out_of_range:
        return v < 0 ? std::numeric_limits<long long>::min() : std::numeric_limits<long long>::max();
    case Parse::not_a_number: break;
    }
    fail(where(), path, "expected an integer, got " + describe(node));
}

namespace {

// Fast DDS: the highest domain id whose default ports fit in 16 bits.
constexpr int max_dds_domain = 232;

/// Shortest text that reads back to exactly `v`, always with a '.' so that every YAML reader
/// (also YAML 1.1 ones such as PyYAML) sees a float: 7 → "7.0", 1e6 → "1.0e+06".
std::string format_double(double v)
{
    std::array<char, 64> buf{};
    auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    std::string s(buf.data(), res.ptr);
    if (!std::isfinite(v))
        return s;
    if (s.find('.') == std::string::npos) {
        auto e = s.find('e');
        if (e == std::string::npos)
            s += ".0";
        else
            s.insert(e, ".0");
    }
    return s;
}

// ---- kinds of field -----------------------------------------------------------------------------

/// Where a field lives in ScenarioConfig: a member of one of its sections ...
template <class Section, class T> struct Member {
    Section ScenarioConfig::*section;
    T Section::*member;
    T& operator()(ScenarioConfig& c) const { return c.*section.*member; }
    const T& operator()(const ScenarioConfig& c) const { return c.*section.*member; }
};

/// ... or a member of its own (a top-level value).
template <class T> struct Top {
    T ScenarioConfig::*member;
    T& operator()(ScenarioConfig& c) const { return c.*member; }
    const T& operator()(const ScenarioConfig& c) const { return c.*member; }
};

// Deduction guides for the two aggregates: clang 14 (the fuzz build) has no aggregate CTAD yet.
template <class Section, class T> Member(Section ScenarioConfig::*, T Section::*) -> Member<Section, T>;
template <class T> Top(T ScenarioConfig::*) -> Top<T>;

/// A range check and how the message states it.
struct Rule {
    bool (*ok)(double);
    std::string_view text;
};

constexpr Rule positive{[](double v) { return v > 0.0; }, "must be > 0"};
constexpr Rule non_negative{[](double v) { return v >= 0.0; }, "must be >= 0"};
constexpr Rule wall_wait{[](double v) { return v > 0.0 && v <= 3600.0; }, "must be in (0, 3600]"};

/// A comm model key, which a profile gives when the config does not.
Field from_profile(Field f)
{
    f.from_profile = true;
    return f;
}

template <class At> Field number(std::string_view path, At at, Rule rule, std::string_view example)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const std::string p(path);
                         const double x = v.number(v.node(), p);
                         if (!rule.ok(x))
                             fail(v.where(), p, std::string(rule.text) + ", got " + describe(v.node()));
                         at(c) = x;
                     },
                 .write = [=](const ScenarioConfig& c) { return format_double(at(c)); },
                 .example = example};
}

/// An int in [lo, hi]; `note` follows the range in the message.
template <class At>
Field integer(std::string_view path, At at, int lo, int hi, std::string_view example, std::string_view note = {})
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const std::string p(path);
                         const long long x = v.integer(p);
                         if (x < lo || x > hi)
                             fail(v.where(), p,
                                  "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" +
                                      std::string(note) + ", got " + describe(v.node()));
                         at(c) = static_cast<int>(x);
                     },
                 .write = [=](const ScenarioConfig& c) { return std::to_string(at(c)); },
                 .example = example};
}

/// An int in [lo, hi], or `auto` (stored as `automatic`).
template <class At>
Field integer_or_auto(std::string_view path, At at, int lo, int hi, int automatic, std::string_view example,
                      std::string_view note)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const std::string p(path);
                         const YAML::Node& node = v.node();
                         if (node.IsScalar() && !is_quoted(node) && node.Scalar() == "auto") {
                             at(c) = automatic;
                             return;
                         }
                         const std::string rule = "must be auto or an integer in [" + std::to_string(lo) + ", " +
                                                  std::to_string(hi) + "]" + std::string(note) + ", got " +
                                                  describe(node);
                         if (!node.IsScalar() || is_quoted(node))
                             fail(v.where(), p, rule);
                         long long x = 0;
                         if (yaml::parse_integer(node.Scalar(), x) != Parse::ok || x < lo || x > hi)
                             fail(v.where(), p, rule);
                         at(c) = static_cast<int>(x);
                     },
                 .write = [=](const ScenarioConfig& c) { return at(c) == automatic ? "auto" : std::to_string(at(c)); },
                 .example = example};
}

/// glbs.imposed_delay: seconds >= 0, or auto (R_sync proposes it, GlbsConfig::auto_delay).
Field delay_or_auto(std::string_view path, std::string_view example)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const std::string p(path);
                         const YAML::Node& node = v.node();
                         c.glbs.auto_delay = node.IsScalar() && !is_quoted(node) && node.Scalar() == "auto";
                         if (c.glbs.auto_delay)
                             return;
                         const std::string rule = "must be auto or a number of seconds >= 0, got " + describe(node);
                         double x = 0.0;
                         if (!node.IsScalar() || is_quoted(node) || yaml::parse_double(node.Scalar(), x) != Parse::ok ||
                             !non_negative.ok(x))
                             fail(v.where(), p, rule);
                         c.glbs.imposed_delay = x;
                     },
                 .write =
                     [](const ScenarioConfig& c) {
                         return c.glbs.auto_delay ? std::string("auto") : format_double(c.glbs.imposed_delay);
                     },
                 .example = example};
}

/// Any std::uint64_t.
template <class At> Field unsigned64(std::string_view path, At at, std::string_view example)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const std::string p(path);
                         const YAML::Node& node = v.node();
                         const std::string rule = "must be an integer in [0, " +
                                                  std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]";
                         if (!node.IsScalar() || is_quoted(node))
                             fail(v.where(), p, "expected a non-negative integer, got " + describe(node));
                         std::uint64_t x = 0;
                         switch (yaml::parse_integer(node.Scalar(), x)) {
                         case Parse::ok: at(c) = x; return;
                         case Parse::out_of_range: fail(v.where(), p, rule + ", got " + describe(node));
                         case Parse::not_a_number: break;
                         }
                         long long negative = 0;
                         if (yaml::parse_integer(node.Scalar(), negative) != Parse::not_a_number)
                             fail(v.where(), p, rule + ", got " + describe(node));
                         fail(v.where(), p, "expected a non-negative integer, got " + describe(node));
                     },
                 .write = [=](const ScenarioConfig& c) { return std::to_string(at(c)); },
                 .example = example};
}

template <class At> Field boolean(std::string_view path, At at, std::string_view example)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const YAML::Node& node = v.node();
                         if (node.IsScalar() && !is_quoted(node)) {
                             // YAML 1.2 core schema booleans only: yes/no/on/off are not booleans there.
                             const std::string& s = node.Scalar();
                             if (s == "true" || s == "True" || s == "TRUE") {
                                 at(c) = true;
                                 return;
                             }
                             if (s == "false" || s == "False" || s == "FALSE") {
                                 at(c) = false;
                                 return;
                             }
                         }
                         fail(v.where(), path, "expected true or false, got " + describe(node));
                     },
                 .write = [=](const ScenarioConfig& c) { return std::string(at(c) ? "true" : "false"); },
                 .example = example};
}

/// One of a few names, each standing for a value of an enum.
template <class At, class Enum>
Field choice(std::string_view path, At at, std::vector<std::pair<std::string_view, Enum>> names,
             std::string_view example)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const YAML::Node& node = v.node();
                         if (node.IsScalar())
                             for (const auto& [name, value] : names)
                                 if (node.Scalar() == name) {
                                     at(c) = value;
                                     return;
                                 }
                         std::vector<std::string_view> alternatives;
                         for (const auto& name : names)
                             alternatives.push_back(name.first);
                         const std::string_view last = alternatives.back();
                         alternatives.pop_back();
                         fail(v.where(), path,
                              "expected " + join(alternatives) + " or " + std::string(last) + ", got " +
                                  describe(node));
                     },
                 .write =
                     [=](const ScenarioConfig& c) {
                         for (const auto& [name, value] : names)
                             if (at(c) == value)
                                 return std::string(name);
                         return std::string();
                     },
                 .example = example};
}

/// A name, written unquoted; `valid` keeps it a plain YAML scalar. `expected` says what it names.
template <class At>
Field name(std::string_view path, At at, bool (*valid)(const std::string&), std::string_view expected,
           std::string_view example)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const YAML::Node& node = v.node();
                         if (!node.IsScalar() || !valid(node.Scalar()))
                             fail(v.where(), path, "expected " + std::string(expected) + ", got " + describe(node));
                         at(c) = node.Scalar();
                     },
                 .write = [=](const ScenarioConfig& c) { return at(c); },
                 .example = example};
}

/// Exactly N numbers, each within `rule`, in `unit`.
template <std::size_t N, class At>
Field numbers(std::string_view path, At at, Rule rule, std::string_view unit, std::string_view example)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const std::string p(path);
                         const YAML::Node& seq = v.node();
                         if (!seq.IsSequence())
                             fail(v.where(), p,
                                  "expected a sequence of " + std::to_string(N) + " numbers (" + std::string(unit) +
                                      "), got " + describe(seq));
                         if (seq.size() != N)
                             fail(v.where(), p,
                                  "expected exactly " + std::to_string(N) + " numbers, got " +
                                      std::to_string(seq.size()));
                         std::array<double, N> out{};
                         for (std::size_t i = 0; i < N; ++i) {
                             const YAML::Node item = seq[i];
                             const std::string item_path = p + "[" + std::to_string(i) + "]";
                             const double x = v.number(item, item_path);
                             if (!rule.ok(x))
                                 fail(v.where(item), item_path, std::string(rule.text) + ", got " + describe(item));
                             out[i] = x;
                         }
                         at(c) = out;
                     },
                 .write =
                     [=](const ScenarioConfig& c) {
                         std::vector<std::string> items;
                         for (const double x : at(c))
                             items.push_back(format_double(x));
                         return "[" + join(items) + "]";
                     },
                 .example = example};
}

/// Why a point may not be where it is (nothing when it may), from the fields read before it.
using PointCheck = std::optional<std::string> (*)(const Vec2& point, const ScenarioConfig& c);

/// Exactly N [x, y] points in `unit`, each passing `check`.
template <std::size_t N, class At>
Field points(std::string_view path, At at, PointCheck check, std::string_view unit, std::string_view example)
{
    return Field{.path = path,
                 .read =
                     [=](const Value& v, ScenarioConfig& c) {
                         const std::string p(path);
                         const YAML::Node& seq = v.node();
                         if (!seq.IsSequence())
                             fail(v.where(), p,
                                  "expected a sequence of " + std::to_string(N) + " [x, y] pairs (" +
                                      std::string(unit) + "), got " + describe(seq));
                         if (seq.size() != N)
                             fail(v.where(), p,
                                  "expected exactly " + std::to_string(N) + " [x, y] pairs, got " +
                                      std::to_string(seq.size()));
                         std::array<Vec2, N> out;
                         for (std::size_t i = 0; i < N; ++i) {
                             const YAML::Node pair = seq[i];
                             const std::string item_path = p + "[" + std::to_string(i) + "]";
                             if (!pair.IsSequence() || pair.size() != 2)
                                 fail(v.where(pair), item_path, "expected an [x, y] pair, got " + describe(pair));
                             const double x = v.number(pair[0], item_path + "[0]");
                             const double y = v.number(pair[1], item_path + "[1]");
                             out[i] = Vec2{x, y};
                             if (const auto why = check(out[i], c))
                                 fail(v.where(pair), item_path, *why);
                         }
                         at(c) = out;
                     },
                 .write =
                     [=](const ScenarioConfig& c) {
                         std::vector<std::string> items;
                         for (const Vec2& q : at(c))
                             items.push_back("[" + format_double(q.x()) + ", " + format_double(q.y()) + "]");
                         return "[" + join(items) + "]";
                     },
                 .example = example};
}

/// `byzantine`: a list of {robot: K, kind: NAME} maps, or one such map. The robot's range is
/// checked with the swarm's size, once the loader knows it.
Field byzantine(std::string_view example)
{
    return Field{
        .path = "byzantine",
        .read =
            [](const Value& v, ScenarioConfig& c) {
                const YAML::Node& node = v.node();
                const std::string p = "byzantine";
                if (!node.IsSequence() && !node.IsMap())
                    fail(v.where(), p, "expected a list of {robot: K, kind: NAME} maps, got " + describe(node));
                std::vector<YAML::Node> items;
                if (node.IsMap())
                    items.push_back(node);
                else
                    for (const auto& item : node)
                        items.push_back(item);
                std::vector<std::string_view> names;
                for (const auto kind : byzantine_kinds)
                    names.push_back(to_string(kind));
                c.byzantine.clear();
                for (std::size_t i = 0; i < items.size(); ++i) {
                    const YAML::Node& item = items[i];
                    const std::string item_path = node.IsMap() ? p : p + "[" + std::to_string(i) + "]";
                    if (!item.IsMap() || item.size() != 2 || !item["robot"] || !item["kind"])
                        fail(v.where(item), item_path, "expected {robot: K, kind: NAME}, got " + describe(item));
                    ByzantineRobot b;
                    const double robot = v.number(item["robot"], item_path + ".robot");
                    if (robot != std::floor(robot) || robot < 0 || robot >= max_robots)
                        fail(v.where(item["robot"]), item_path + ".robot",
                             "expected a robot id in [0, " + std::to_string(max_robots) + "), got " +
                                 describe(item["robot"]));
                    b.robot = static_cast<int>(robot);
                    // One kind a robot: the adversary acts as one liar (and the list stays at most N long).
                    for (std::size_t j = 0; j < c.byzantine.size(); ++j)
                        if (c.byzantine[j].robot == b.robot)
                            fail(v.where(item["robot"]), item_path + ".robot",
                                 "robot " + std::to_string(b.robot) + " is listed already (" + p + "[" +
                                     std::to_string(j) + "]): one kind a robot");
                    const YAML::Node kind = item["kind"];
                    const auto it =
                        std::find_if(std::begin(byzantine_kinds), std::end(byzantine_kinds),
                                     [&](ByzantineKind k) { return kind.IsScalar() && kind.Scalar() == to_string(k); });
                    if (it == std::end(byzantine_kinds))
                        fail(v.where(kind), item_path + ".kind",
                             "expected one of " + join(names) + ", got " + describe(kind));
                    b.kind = *it;
                    c.byzantine.push_back(b);
                }
            },
        .write =
            [](const ScenarioConfig& c) {
                std::vector<std::string> items;
                for (const auto& b : c.byzantine)
                    items.push_back("{robot: " + std::to_string(b.robot) + ", kind: " + std::string(to_string(b.kind)) +
                                    "}");
                return "[" + join(items) + "]";
            },
        .example = example};
}

// ---- the field table ----------------------------------------------------------------------------

bool is_profile_name(const std::string& name)
{
    return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
        return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    });
}

} // namespace

/// Every key, in the order of the snapshot and of reading (a field's check may use the fields
/// above it). The ranges are what the cores can run with; the defaults are scenario.hpp's.
const std::vector<Field>& fields()
{
    using C = ScenarioConfig;
    const auto seconds_up_to_60 = [](double v) { return v >= 0.0 && v <= 60.0; };
    const auto seconds_up_to_10 = [](double v) { return v >= 0.0 && v <= 10.0; };
    static const std::vector<Field> table = {
        unsigned64("seed", Top{&C::seed}, "18446744073709551615"),

        choice("clock.mode", Member{&C::clock, &ClockConfig::mode},
               std::vector<std::pair<std::string_view, ClockMode>>{{"lockstep", ClockMode::lockstep},
                                                                   {"realtime", ClockMode::realtime}},
               "realtime"),
        number("clock.tick", Member{&C::clock, &ClockConfig::tick},
               {[](double v) { return v > 0.0 && v <= 1.0; }, "must be in (0, 1]"}, "0.05"),
        number("clock.duration", Member{&C::clock, &ClockConfig::duration},
               {[](double v) { return v > 0.0 && v <= 1e6; }, "must be in (0, 1e6]"}, "120.5"),
        // Wall-time waits: bounded, so that a typo cannot stall a run for good.
        number("clock.dead_robot_timeout", Member{&C::clock, &ClockConfig::dead_robot_timeout}, wall_wait, "2.5"),
        number("clock.startup_timeout", Member{&C::clock, &ClockConfig::startup_timeout}, wall_wait, "30"),
        boolean("clock.drift", Member{&C::clock, &ClockConfig::drift}, "true"),
        number("clock.max_offset", Member{&C::clock, &ClockConfig::max_offset},
               {[](double v) { return v >= 0.0 && v <= 3600.0; }, "must be in [0, 3600]"}, "0.05"),
        number("clock.max_rate_error", Member{&C::clock, &ClockConfig::max_rate_error},
               {[](double v) { return v >= 0.0 && v <= 1e5; }, "must be in [0, 1e5]"}, "20"),

        number("arena.area", Member{&C::arena, &ArenaConfig::area},
               {[](double v) { return v > 0.0 && v <= 10000.0; }, "must be in (0, 10000]"}, "14"),

        number("swarm.density", Member{&C::swarm, &SwarmConfig::density}, non_negative, "2"),
        integer("swarm.robots", Member{&C::swarm, &SwarmConfig::robots}, 1, max_robots, "10"),

        number("robot.body_radius", Member{&C::robot, &RobotConfig::body_radius}, positive, "0.04"),
        number("robot.wheel_base", Member{&C::robot, &RobotConfig::wheel_base}, positive, "0.05"),
        number("robot.cruise_speed", Member{&C::robot, &RobotConfig::cruise_speed}, positive, "0.08"),
        number("robot.max_wheel_speed", Member{&C::robot, &RobotConfig::max_wheel_speed}, positive, "0.15"),
        number("robot.proximity_range", Member{&C::robot, &RobotConfig::proximity_range}, positive, "0.12"),
        numbers<8>("robot.proximity_angles_deg", Member{&C::robot, &RobotConfig::proximity_angles_deg},
                   {[](double v) { return v >= 0.0 && v < 360.0; }, "must be in [0, 360)"}, "degrees",
                   "[0, 45, 90, 135, 180, 225, 270, 315]"),
        points<3>(
            "robot.ground_sensors", Member{&C::robot, &RobotConfig::ground_sensors},
            [](const Vec2& sensor, const ScenarioConfig& c) -> std::optional<std::string> {
                // A ground sensor looks at the floor under the robot: it cannot stick out of the body.
                if (!(sensor.norm() > c.robot.body_radius))
                    return std::nullopt;
                return "must lie under the body: distance " + short_number(sensor.norm()) +
                       " m from the centre exceeds robot.body_radius " + short_number(c.robot.body_radius) + " m";
            },
            "m", "[[0.02, -0.01], [0.02, 0.0], [0.02, 0.01]]"),

        number("random_walk.mean_leg", Member{&C::random_walk, &RandomWalkConfig::mean_leg}, positive, "3.5"),
        number("random_walk.max_turn", Member{&C::random_walk, &RandomWalkConfig::max_turn}, positive, "0.5"),
        // Proximity readings are normalised to [0, 1] (ARGoS e-puck model).
        number("random_walk.avoid_threshold", Member{&C::random_walk, &RandomWalkConfig::avoid_threshold},
               {[](double v) { return v > 0.0 && v < 1.0; }, "must be in (0, 1)"}, "0.3"),

        number("comm.range", Member{&C::comm, &CommConfig::range}, positive, "0.5"),
        boolean("comm.line_of_sight", Member{&C::comm, &CommConfig::line_of_sight}, "false"),
        name("comm.profile", Member{&C::comm, &CommConfig::profile}, is_profile_name,
             "the name of a file in config/comm/ (lower-case letters, digits, _ and -)", "ideal"),
        from_profile(number("comm.setup_delay", Member{&C::comm, &CommConfig::setup_delay},
                            {seconds_up_to_60, "must be in [0, 60] s"}, "2")),
        from_profile(number("comm.latency", Member{&C::comm, &CommConfig::latency},
                            {seconds_up_to_10, "must be in [0, 10] s"}, "0.5")),
        from_profile(number("comm.jitter", Member{&C::comm, &CommConfig::jitter},
                            {seconds_up_to_10, "must be in [0, 10] s"}, "0.1")),
        from_profile(number("comm.direct_latency", Member{&C::comm, &CommConfig::direct_latency},
                            {seconds_up_to_10, "must be in [0, 10] s"}, "0.01")),
        from_profile(number("comm.direct_jitter", Member{&C::comm, &CommConfig::direct_jitter},
                            {seconds_up_to_10, "must be in [0, 10] s"}, "0.02")),
        from_profile(number("comm.bandwidth", Member{&C::comm, &CommConfig::bandwidth},
                            {non_negative.ok, "must be >= 0 (0: unlimited)"}, "50000")),
        from_profile(number("comm.queue", Member{&C::comm, &CommConfig::queue},
                            {[](double v) { return v >= 1.0 && v <= 1e9; }, "must be in [1, 1e9] bytes"}, "1024")),
        from_profile(number("comm.loss", Member{&C::comm, &CommConfig::loss},
                            {[](double v) { return v >= 0.0 && v < 1.0; }, "must be in [0, 1)"}, "0.1")),

        number("fire.diameter", Member{&C::fire, &FireConfig::diameter}, positive, "0.5"),
        number("fire.shot_window", Member{&C::fire, &FireConfig::shot_window},
               {seconds_up_to_10, "must be in [0, 10] s"}, "0.2"),

        number("chain.period", Member{&C::chain, &ChainConfig::period}, positive, "1.5"),
        number("chain.seal_until", Member{&C::chain, &ChainConfig::seal_until}, non_negative, "100"),

        integer("glbs.r_est", Member{&C::glbs, &GlbsConfig::r_est}, 1, max_robots, "5"),
        integer("glbs.delta_r_sync", Member{&C::glbs, &GlbsConfig::delta_r_sync}, 0, max_robots, "3"),
        integer("glbs.delta_r_async", Member{&C::glbs, &GlbsConfig::delta_r_async}, 0, max_robots, "2"),
        delay_or_auto("glbs.imposed_delay", "2.5"),
        numbers<2>("glbs.delay_bounds", Member{&C::glbs, &GlbsConfig::delay_bounds}, non_negative, "s", "[5.0, 60.0]"),
        integer("glbs.witnesses", Member{&C::glbs, &GlbsConfig::witnesses}, 1, max_robots, "2"),
        choice("glbs.trigger", Member{&C::glbs, &GlbsConfig::trigger},
               std::vector<std::pair<std::string_view, TriggerKind>>{
                   {trigger_name(TriggerKind::paper), TriggerKind::paper},
                   {trigger_name(TriggerKind::chain_paced), TriggerKind::chain_paced},
                   {trigger_name(TriggerKind::local), TriggerKind::local}},
               "local"),
        integer("glbs.trigger_blocks", Member{&C::glbs, &GlbsConfig::trigger_blocks}, 1, 1000, "3"),
        choice("glbs.ready_on", Member{&C::glbs, &GlbsConfig::ready_on},
               std::vector<std::pair<std::string_view, ReadyOn>>{{ready_on_name(ReadyOn::block), ReadyOn::block},
                                                                 {ready_on_name(ReadyOn::state), ReadyOn::state}},
               "block"),

        integer_or_auto("dds.domain", Member{&C::dds, &DdsConfig::domain}, 0, max_dds_domain, DdsConfig::auto_domain,
                        "7", " (Fast DDS default ports)"),
        name("dds.profile", Member{&C::dds, &DdsConfig::profile}, is_profile_name,
             "the name of a file in config/dds/ (lower-case letters, digits, _ and -)", "udp"),
        boolean("dds.statistics", Member{&C::dds, &DdsConfig::statistics}, "true"),
        choice("dds.security", Member{&C::dds, &DdsConfig::security},
               std::vector<std::pair<std::string_view, bool>>{{"off", false}, {"on", true}}, "on"),
        choice("dds.discovery", Member{&C::dds, &DdsConfig::discovery_server},
               std::vector<std::pair<std::string_view, bool>>{{"simple", false}, {"server", true}}, "server"),
        choice("dds.chain", Member{&C::dds, &DdsConfig::chain_via_world},
               std::vector<std::pair<std::string_view, bool>>{{"peers", false}, {"world", true}}, "world"),

        byzantine("[{robot: 0, kind: equivocate}, {robot: 1, kind: spam}]"),
    };
    return table;
}

const Field& field(std::string_view path)
{
    for (const Field& f : fields())
        if (f.path == path)
            return f;
    throw std::logic_error("no field " + std::string(path));
}

} // namespace swarm::config_fields
