// The YAML loader: the only code that sees yaml-cpp. It collects every key of the file and of the
// --set overrides into one table (path → value and where it came from), then reads and checks each
// field, then checks the fields against each other. Every error is one line,
// "FILE:LINE: key.path: reason" (or "--set KEY=VALUE: key.path: reason" for an override).
//
// One field table (fields(), below) says which keys there are, how each is read and checked and
// how it is written to the snapshot; the key lists, build() and to_yaml() all come from it. A new
// key is one row of the table, its member in config/scenario.hpp and its line in default.yaml
// (test/unit/config/fields_test.cpp checks that the three agree).
#include "config/loader.hpp"

#include "config/yaml_read.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

namespace swarm {
namespace {

using yaml::is_quoted;
using yaml::one_line;
using yaml::Parse;

constexpr std::string_view k_top_level = "(top level)";

constexpr int k_max_robots = 1000;
constexpr int k_max_dds_domain = 232; // Fast DDS: the highest domain id whose default ports fit in 16 bits
constexpr double k_max_total_ticks = 1e9;

// ---- messages -----------------------------------------------------------------------------------

[[noreturn]] void fail(const std::string& where, std::string_view path, const std::string& reason)
{
    std::string msg = where;
    msg += ": ";
    msg += path;
    msg += ": ";
    msg += reason;
    throw ConfigError(one_line(msg));
}

/// What a node is, for "expected X, got Y".
std::string describe(const YAML::Node& n)
{
    switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
        return "nothing (null)";
    case YAML::NodeType::Sequence:
        return "a sequence";
    case YAML::NodeType::Map:
        return "a map";
    case YAML::NodeType::Scalar:
        break;
    }
    std::string text = n.Scalar();
    constexpr std::size_t max_shown = 40;
    if (text.size() > max_shown)
        text = text.substr(0, max_shown) + "...";
    return (is_quoted(n) ? "the string '" : "'") + text + "'";
}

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

/// A number in a message: six significant digits are enough to see what is wrong.
std::string short_number(double v)
{
    std::array<char, 64> buf{};
    auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 6);
    return std::string(buf.data(), res.ptr);
}

template <class Names>
std::string join(const Names& names, std::string_view separator = ", ")
{
    std::string out;
    for (const auto& n : names) {
        if (!out.empty())
            out += separator;
        out += n;
    }
    return out;
}

std::string read_file(const std::string& path)
{
    try {
        return yaml::read_text_file(path);
    } catch (const std::runtime_error& e) {
        throw ConfigError(one_line(e.what()));
    }
}

// ---- one given value ----------------------------------------------------------------------------

/// One leaf key's value and where it came from.
struct Entry {
    YAML::Node value;
    int key_line = 0;           ///< 1-based line of the key in the file (file entries)
    std::string override_label; ///< "--set KEY=VALUE" for an override, empty for the file
};

std::string where_line(const std::string& file, const YAML::Node& node)
{
    return file + ":" + std::to_string(yaml::line_of(node).value_or(1));
}

/// A given value as a field reads it: its node, where its errors are reported, and the strict
/// number readers.
class Value {
public:
    Value(const Entry& entry, const std::string& file) : m_entry(entry), m_file(file) {}

    const YAML::Node& node() const { return m_entry.value; }
    std::string where() const { return where(m_entry.value); }
    /// Where an error about `part` (the value or an item of it) is reported.
    std::string where(const YAML::Node& part) const;

    double number(const YAML::Node& part, const std::string& path) const;
    /// The value as an integer; beyond long long, the nearest long long (out of every range).
    long long integer(const std::string& path) const;

private:
    const Entry& m_entry;
    const std::string& m_file;
};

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
    case Parse::ok:
        return v;
    case Parse::out_of_range:
        fail(where(part), path, "expected a finite number, got " + describe(part));
    case Parse::not_a_number:
        break;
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
    case Parse::ok:
        return v;
    case Parse::out_of_range:
        return v < 0 ? std::numeric_limits<long long>::min() : std::numeric_limits<long long>::max();
    case Parse::not_a_number:
        break;
    }
    fail(where(), path, "expected an integer, got " + describe(node));
}

// ---- kinds of field -----------------------------------------------------------------------------

/// One key: how its given value is read and checked into a ScenarioConfig, and how the
/// ScenarioConfig's value is written back as YAML.
struct Field {
    std::string_view path; ///< "section.key", or "key" for a top-level value
    /// Only called when the key was given; the fields before it in the table are read already.
    std::function<void(const Value&, ScenarioConfig&)> read;
    std::function<std::string(const ScenarioConfig&)> write;
    std::string_view example; ///< a valid value other than the default (the tests set each)
    bool from_profile = false; ///< a comm model key: config/comm/NAME.yaml may give it
};

/// Where a field lives in ScenarioConfig: a member of one of its sections ...
template <class Section, class T>
struct Member {
    Section ScenarioConfig::*section;
    T Section::*member;
    T& operator()(ScenarioConfig& c) const { return c.*section.*member; }
    const T& operator()(const ScenarioConfig& c) const { return c.*section.*member; }
};

/// ... or a member of its own (a top-level value).
template <class T>
struct Top {
    T ScenarioConfig::*member;
    T& operator()(ScenarioConfig& c) const { return c.*member; }
    const T& operator()(const ScenarioConfig& c) const { return c.*member; }
};

/// A range check and how the message states it.
struct Rule {
    bool (*ok)(double);
    std::string_view text;
};

constexpr Rule k_positive{[](double v) { return v > 0.0; }, "must be > 0"};
constexpr Rule k_non_negative{[](double v) { return v >= 0.0; }, "must be >= 0"};

/// A comm model key, which a profile gives when the config does not.
Field from_profile(Field f)
{
    f.from_profile = true;
    return f;
}

template <class At>
Field number(std::string_view path, At at, Rule rule, std::string_view example)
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

/// Any std::uint64_t.
template <class At>
Field unsigned64(std::string_view path, At at, std::string_view example)
{
    return Field{
        .path = path,
        .read =
            [=](const Value& v, ScenarioConfig& c) {
                const std::string p(path);
                const YAML::Node& node = v.node();
                const std::string rule =
                    "must be an integer in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]";
                if (!node.IsScalar() || is_quoted(node))
                    fail(v.where(), p, "expected a non-negative integer, got " + describe(node));
                std::uint64_t x = 0;
                switch (yaml::parse_integer(node.Scalar(), x)) {
                case Parse::ok:
                    at(c) = x;
                    return;
                case Parse::out_of_range:
                    fail(v.where(), p, rule + ", got " + describe(node));
                case Parse::not_a_number:
                    break;
                }
                long long negative = 0;
                if (yaml::parse_integer(node.Scalar(), negative) != Parse::not_a_number)
                    fail(v.where(), p, rule + ", got " + describe(node));
                fail(v.where(), p, "expected a non-negative integer, got " + describe(node));
            },
        .write = [=](const ScenarioConfig& c) { return std::to_string(at(c)); },
        .example = example};
}

template <class At>
Field boolean(std::string_view path, At at, std::string_view example)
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

// ---- the field table ----------------------------------------------------------------------------

bool is_profile_name(const std::string& name)
{
    return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
        return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    });
}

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
        number("clock.dead_robot_timeout", Member{&C::clock, &ClockConfig::dead_robot_timeout}, k_positive, "2.5"),
        number("clock.startup_timeout", Member{&C::clock, &ClockConfig::startup_timeout}, k_positive, "30"),

        number("arena.area", Member{&C::arena, &ArenaConfig::area},
               {[](double v) { return v > 0.0 && v <= 10000.0; }, "must be in (0, 10000]"}, "14"),

        number("swarm.density", Member{&C::swarm, &SwarmConfig::density}, k_non_negative, "2"),
        integer("swarm.robots", Member{&C::swarm, &SwarmConfig::robots}, 1, k_max_robots, "10"),

        number("robot.body_radius", Member{&C::robot, &RobotConfig::body_radius}, k_positive, "0.04"),
        number("robot.wheel_base", Member{&C::robot, &RobotConfig::wheel_base}, k_positive, "0.05"),
        number("robot.cruise_speed", Member{&C::robot, &RobotConfig::cruise_speed}, k_positive, "0.08"),
        number("robot.max_wheel_speed", Member{&C::robot, &RobotConfig::max_wheel_speed}, k_positive, "0.15"),
        number("robot.proximity_range", Member{&C::robot, &RobotConfig::proximity_range}, k_positive, "0.12"),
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

        number("random_walk.mean_leg", Member{&C::random_walk, &RandomWalkConfig::mean_leg}, k_positive, "3.5"),
        number("random_walk.max_turn", Member{&C::random_walk, &RandomWalkConfig::max_turn}, k_positive, "0.5"),
        // Proximity readings are normalised to [0, 1] (ARGoS e-puck model).
        number("random_walk.avoid_threshold", Member{&C::random_walk, &RandomWalkConfig::avoid_threshold},
               {[](double v) { return v > 0.0 && v < 1.0; }, "must be in (0, 1)"}, "0.3"),

        number("comm.range", Member{&C::comm, &CommConfig::range}, k_positive, "0.5"),
        boolean("comm.line_of_sight", Member{&C::comm, &CommConfig::line_of_sight}, "false"),
        name("comm.profile", Member{&C::comm, &CommConfig::profile}, is_profile_name,
             "the name of a file in config/comm/ (lower-case letters, digits, _ and -)", "ideal"),
        from_profile(number("comm.setup_delay", Member{&C::comm, &CommConfig::setup_delay},
                            {seconds_up_to_60, "must be in [0, 60] s"}, "2")),
        from_profile(number("comm.latency", Member{&C::comm, &CommConfig::latency},
                            {seconds_up_to_10, "must be in [0, 10] s"}, "0.5")),
        from_profile(number("comm.jitter", Member{&C::comm, &CommConfig::jitter},
                            {seconds_up_to_10, "must be in [0, 10] s"}, "0.1")),
        from_profile(number("comm.bandwidth", Member{&C::comm, &CommConfig::bandwidth},
                            {k_non_negative.ok, "must be >= 0 (0: unlimited)"}, "50000")),
        from_profile(number("comm.queue", Member{&C::comm, &CommConfig::queue},
                            {[](double v) { return v >= 1.0 && v <= 1e9; }, "must be in [1, 1e9] bytes"}, "1024")),
        from_profile(number("comm.loss", Member{&C::comm, &CommConfig::loss},
                            {[](double v) { return v >= 0.0 && v < 1.0; }, "must be in [0, 1)"}, "0.1")),

        number("fire.diameter", Member{&C::fire, &FireConfig::diameter}, k_positive, "0.5"),

        number("chain.period", Member{&C::chain, &ChainConfig::period}, k_positive, "1.5"),
        number("chain.seal_until", Member{&C::chain, &ChainConfig::seal_until}, k_non_negative, "100"),

        integer("glbs.r_est", Member{&C::glbs, &GlbsConfig::r_est}, 1, k_max_robots, "5"),
        integer("glbs.delta_r_sync", Member{&C::glbs, &GlbsConfig::delta_r_sync}, 0, k_max_robots, "3"),
        integer("glbs.delta_r_async", Member{&C::glbs, &GlbsConfig::delta_r_async}, 0, k_max_robots, "2"),
        number("glbs.imposed_delay", Member{&C::glbs, &GlbsConfig::imposed_delay}, k_non_negative, "2.5"),

        integer("dds.domain", Member{&C::dds, &DdsConfig::domain}, 0, k_max_dds_domain, "7",
                " (Fast DDS default ports)"),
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

// ---- the key lists, from the table --------------------------------------------------------------

struct Section {
    std::string name;
    std::vector<std::string> keys;
};

struct Schema {
    std::vector<std::string> top_values; ///< top-level keys that hold a value rather than a section
    std::vector<Section> sections;
    Section profile; ///< what a config/comm/ profile file holds: the network model, not who is in range
};

const Schema& schema()
{
    static const Schema s = [] {
        Schema out;
        out.profile.name = "comm";
        for (const Field& f : fields()) {
            const auto dot = f.path.find('.');
            if (dot == std::string_view::npos) {
                out.top_values.emplace_back(f.path);
                continue;
            }
            const std::string section(f.path.substr(0, dot));
            const std::string key(f.path.substr(dot + 1));
            if (out.sections.empty() || out.sections.back().name != section)
                out.sections.push_back(Section{section, {}});
            out.sections.back().keys.push_back(key);
            if (f.from_profile)
                out.profile.keys.push_back(key);
        }
        return out;
    }();
    return s;
}

const Section* find_section(std::string_view name)
{
    for (const auto& s : schema().sections)
        if (s.name == name)
            return &s;
    return nullptr;
}

bool is_top_value(std::string_view name)
{
    const auto& values = schema().top_values;
    return std::find(values.begin(), values.end(), name) != values.end();
}

bool has_key(const Section& s, std::string_view key)
{
    return std::find(s.keys.begin(), s.keys.end(), key) != s.keys.end();
}

std::string allowed_top_level()
{
    std::string out = join(schema().top_values);
    for (const auto& s : schema().sections)
        out += ", " + s.name;
    return out;
}

// ---- the collected document ---------------------------------------------------------------------

class Loader {
public:
    explicit Loader(std::string name) : m_name(std::move(name)) {}

    void add_file(const std::string& text);
    void add_override(const ConfigOverride& o);
    /// The comm model keys that neither the file nor an override gave come from the profile
    /// named by comm.profile (default: CommConfig's), when one is named.
    void add_profile();
    ScenarioConfig build() const;

private:
    /// Where an error about `e`'s value is reported.
    std::string where(const Entry& e) const { return Value(e, m_name).where(); }
    std::string where_line(const YAML::Node& node) const { return swarm::where_line(m_name, node); }
    /// Where the first of `paths` that was given is; the file name when none was.
    std::string where_any(std::initializer_list<std::string_view> paths) const;
    const Entry* find(std::string_view path) const;

    void add_section(const Section& section, const YAML::Node& map, const std::string& override_label);
    void add_root(const YAML::Node& root, std::span<const Section> sections, bool whole_config);
    YAML::Node load_root(const std::string& text) const;

    void check_consistency(ScenarioConfig& c) const;

    std::string m_name;
    std::map<std::string, Entry, std::less<>> m_entries;
};

std::string Loader::where_any(std::initializer_list<std::string_view> paths) const
{
    for (auto p : paths)
        if (const Entry* e = find(p))
            return where(*e);
    return m_name;
}

const Entry* Loader::find(std::string_view path) const
{
    auto it = m_entries.find(path);
    return it == m_entries.end() ? nullptr : &it->second;
}

void Loader::add_section(const Section& section, const YAML::Node& map, const std::string& override_label)
{
    std::map<std::string, int, std::less<>> seen;
    for (const auto& kv : map) {
        const YAML::Node& key = kv.first;
        const std::string where_key = override_label.empty() ? where_line(key) : override_label;
        if (!key.IsScalar())
            fail(where_key, section.name, "keys must be plain names, got " + describe(key));
        const std::string path = std::string(section.name) + "." + key.Scalar();
        if (!has_key(section, key.Scalar()))
            fail(where_key, path, "unknown key; allowed in " + section.name + ": " + join(section.keys));
        const int line = key.Mark().line + 1;
        if (auto [it, fresh] = seen.emplace(key.Scalar(), line); !fresh)
            fail(where_key, path, "duplicate key (first at line " + std::to_string(it->second) + ")");
        m_entries[path] = Entry{kv.second, line, override_label};
    }
}

YAML::Node Loader::load_root(const std::string& text) const
{
    std::vector<YAML::Node> docs;
    try {
        docs = YAML::LoadAll(text);
    } catch (const YAML::Exception& e) {
        const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
        std::string msg = e.msg;
        if (!e.mark.is_null())
            msg += " (column " + std::to_string(e.mark.column + 1) + ")";
        fail(m_name + ":" + std::to_string(line), "YAML syntax", msg);
    }
    if (docs.empty())
        return YAML::Node(); // an empty file: every key keeps its default
    if (docs.size() > 1)
        fail(where_line(docs[1]), k_top_level,
             "expected one YAML document, got " + std::to_string(docs.size()));
    return docs.front();
}

void Loader::add_file(const std::string& text) { add_root(load_root(text), schema().sections, true); }

void Loader::add_root(const YAML::Node& root, std::span<const Section> sections, bool whole_config)
{
    if (root.IsNull())
        return;
    // A whole config, or a profile file (its sections only, no top-level values).
    const auto allowed = [&] {
        std::string out;
        if (whole_config)
            return allowed_top_level();
        for (const auto& sec : sections)
            out += (out.empty() ? "" : ", ") + sec.name;
        return out;
    };
    if (!root.IsMap())
        fail(where_line(root), k_top_level, "expected a map of sections (" + allowed() + "), got " + describe(root));

    std::map<std::string, int, std::less<>> seen;
    for (const auto& kv : root) {
        const YAML::Node& key = kv.first;
        const YAML::Node& value = kv.second;
        if (!key.IsScalar())
            fail(where_line(key), k_top_level, "keys must be plain names, got " + describe(key));
        const std::string& name = key.Scalar();
        const int line = key.Mark().line + 1;
        if (auto [it, fresh] = seen.emplace(name, line); !fresh)
            fail(where_line(key), name, "duplicate key (first at line " + std::to_string(it->second) + ")");
        const Section* section = nullptr;
        for (const auto& sec : sections)
            if (sec.name == name)
                section = &sec;
        if (whole_config && is_top_value(name)) {
            m_entries[name] = Entry{value, line, {}};
        } else if (section != nullptr) {
            if (value.IsNull())
                continue; // "arena:" with nothing under it: all defaults
            if (!value.IsMap())
                fail(where(Entry{value, line, {}}), name,
                     "expected a map of keys (" + join(section->keys) + "), got " + describe(value));
            add_section(*section, value, {});
        } else {
            fail(where_line(key), name, "unknown key; allowed at the top level: " + allowed());
        }
    }
}

void Loader::add_override(const ConfigOverride& o)
{
    const std::string label = "--set " + o.key + "=" + o.value;
    YAML::Node value;
    try {
        value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
        fail(label, o.key, "the value is not valid YAML: " + e.msg);
    }

    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(o.key);
    while (std::getline(in, part, '.'))
        parts.push_back(part);
    if (!o.key.empty() && o.key.back() == '.')
        parts.emplace_back();
    if (parts.empty())
        fail(label, o.key, "empty key");

    const std::string& top = parts[0];
    if (is_top_value(top)) {
        if (parts.size() > 1)
            fail(label, o.key, top + " is a value, not a section");
        m_entries[top] = Entry{value, 0, label};
        return;
    }
    const Section* section = find_section(top);
    if (section == nullptr)
        fail(label, top, "unknown key; allowed at the top level: " + allowed_top_level());
    if (parts.size() == 1) {
        // A whole section, e.g. --set 'arena={area: 14}': merged key by key.
        if (!value.IsMap())
            fail(label, top, "expected a map of keys (" + join(section->keys) + "), got " + describe(value));
        add_section(*section, value, label);
        return;
    }
    const std::string path = top + "." + parts[1];
    if (!has_key(*section, parts[1]))
        fail(label, path, "unknown key; allowed in " + top + ": " + join(section->keys));
    if (parts.size() > 2)
        fail(label, o.key, path + " is a value, not a section");
    m_entries[path] = Entry{value, 0, label};
}

void Loader::add_profile()
{
    std::string name = CommConfig{}.profile;
    const Entry* named = find("comm.profile");
    if (named != nullptr) {
        ScenarioConfig c;
        field("comm.profile").read(Value(*named, m_name), c);
        name = c.comm.profile;
    }
    const Section& model = schema().profile;
    const bool complete = std::all_of(model.keys.begin(), model.keys.end(),
                                      [&](const std::string& key) { return find(model.name + "." + key); });
    // A snapshot names its profile and spells out every value: it loads without the profile file.
    if (complete || named == nullptr)
        return;
    // Beside the config first (a run directory or an experiment may bring its own), then the
    // project's own config/comm/.
    const std::filesystem::path beside = std::filesystem::path(m_name).parent_path() / "comm" / (name + ".yaml");
    const std::filesystem::path shipped = std::filesystem::path(SWARM_CONFIG_DIR) / "comm" / (name + ".yaml");
    std::error_code ec;
    const std::filesystem::path path = std::filesystem::is_regular_file(beside, ec) ? beside : shipped;
    if (!std::filesystem::is_regular_file(path, ec))
        fail(where(*named), "comm.profile",
             "no profile '" + name + "': neither " + beside.string() + " nor " + shipped.string() + " exists");
    Loader profile(path.string());
    profile.add_root(profile.load_root(read_file(path.string())), std::span(&model, 1), false);
    for (auto& [key, entry] : profile.m_entries)
        if (find(key) == nullptr) {
            Entry e = entry;
            e.override_label = profile.where(entry);
            m_entries[key] = e;
        }
}

ScenarioConfig Loader::build() const
{
    ScenarioConfig c;
    for (const Field& f : fields())
        if (const Entry* e = find(f.path))
            f.read(Value(*e, m_name), c);
    check_consistency(c);
    return c;
}

void Loader::check_consistency(ScenarioConfig& c) const
{
    // N: explicit swarm.robots wins; otherwise N = round(area × density), as in the paper's Table 1.
    if (find("swarm.robots") == nullptr) {
        const double n = std::round(c.arena.area * c.swarm.density);
        if (!(n >= 1.0 && n <= k_max_robots))
            fail(where_any({"swarm.density", "arena.area"}), "swarm.density",
                 "round(arena.area x swarm.density) = round(" + short_number(c.arena.area) + " x " +
                     short_number(c.swarm.density) + ") gives " + short_number(n) + " robots, must be in [1, " +
                     std::to_string(k_max_robots) + "] (or set swarm.robots)");
        c.swarm.robots = static_cast<int>(n);
    }

    const double clearance = 2.0 * c.robot.body_radius;
    const double covered = c.swarm.robots * std::numbers::pi * clearance * clearance;
    if (covered > 0.5 * c.arena.area)
        fail(where_any({"swarm.robots", "swarm.density", "arena.area", "robot.body_radius"}), "swarm.robots",
             std::to_string(c.swarm.robots) + " robots do not fit the arena: N x pi x (2 x robot.body_radius)^2 = " +
                 short_number(covered) + " m^2 exceeds half of arena.area (" + short_number(0.5 * c.arena.area) +
                 " m^2)");

    if (c.fire.diameter >= c.arena.side())
        fail(where_any({"fire.diameter", "arena.area"}), "fire.diameter",
             "must be smaller than the arena side sqrt(arena.area) = " + short_number(c.arena.side()) + " m, got " +
                 short_number(c.fire.diameter));

    if (c.robot.wheel_base > 2.0 * c.robot.body_radius)
        fail(where_any({"robot.wheel_base", "robot.body_radius"}), "robot.wheel_base",
             "must be <= 2 x robot.body_radius = " + short_number(2.0 * c.robot.body_radius) + " m, got " +
                 short_number(c.robot.wheel_base));

    if (c.robot.cruise_speed > c.robot.max_wheel_speed)
        fail(where_any({"robot.cruise_speed", "robot.max_wheel_speed"}), "robot.cruise_speed",
             "must be <= robot.max_wheel_speed = " + short_number(c.robot.max_wheel_speed) + " m/s, got " +
                 short_number(c.robot.cruise_speed));

    // Bodies keep centres at least 2 radii apart, so a shorter range could never link two robots.
    if (c.comm.range <= clearance)
        fail(where_any({"comm.range", "robot.body_radius"}), "comm.range",
             "must be > 2 x robot.body_radius = " + short_number(clearance) + " m (robots never come closer), got " +
                 short_number(c.comm.range));

    // The receiver keeps its links that long to judge a sender (node/net/delivery.hpp).
    if (c.comm.bandwidth > 0.0 && c.comm.queue / c.comm.bandwidth > 60.0)
        fail(where_any({"comm.queue", "comm.bandwidth"}), "comm.queue",
             "comm.queue / comm.bandwidth = " + short_number(c.comm.queue / c.comm.bandwidth) +
                 " s of waiting, must be <= 60 s");

    if (c.clock.duration < c.clock.tick)
        fail(where_any({"clock.duration", "clock.tick"}), "clock.duration",
             "must be at least one clock.tick (" + short_number(c.clock.tick) + " s), got " +
                 short_number(c.clock.duration));
    if (c.clock.duration / c.clock.tick > k_max_total_ticks)
        fail(where_any({"clock.tick", "clock.duration"}), "clock.duration",
             "clock.duration / clock.tick = " + short_number(c.clock.duration / c.clock.tick) +
                 " ticks, must be <= 1e9");

    // A block's timestamp is in sim time, which advances one tick at a time.
    if (c.chain.period < c.clock.tick)
        fail(where_any({"chain.period", "clock.tick"}), "chain.period",
             "must be >= clock.tick (" + short_number(c.clock.tick) + " s), got " + short_number(c.chain.period));
    // Fewer robots than |R_async| is a valid experiment whose result is a failure (issue 5), not a
    // config error.
}

} // namespace

ConfigOverride parse_override(const std::string& argument)
{
    const auto trim = [](std::string s) {
        const auto first = s.find_first_not_of(" \t");
        if (first == std::string::npos)
            return std::string{};
        const auto last = s.find_last_not_of(" \t");
        return s.substr(first, last - first + 1);
    };
    const auto eq = argument.find('=');
    if (eq == std::string::npos)
        throw ConfigError(one_line("--set " + argument + ": expected KEY=VALUE (e.g. arena.area=14), no '='"));
    ConfigOverride o{trim(argument.substr(0, eq)), argument.substr(eq + 1)};
    if (o.key.empty())
        throw ConfigError(one_line("--set " + argument + ": expected KEY=VALUE (e.g. arena.area=14), empty key"));
    return o;
}

ScenarioConfig load_config(const std::string& path, const std::vector<ConfigOverride>& overrides)
{
    return load_config_text(read_file(path), path, overrides);
}

ScenarioConfig load_config_text(const std::string& text, const std::string& name,
                                const std::vector<ConfigOverride>& overrides)
{
    Loader loader(name);
    loader.add_file(text);
    for (const auto& o : overrides)
        loader.add_override(o);
    loader.add_profile();
    return loader.build();
}

std::string to_yaml(const ScenarioConfig& c)
{
    std::ostringstream out;
    out << "# swarmswitch effective scenario config: every key, swarm.robots explicit.\n";
    std::string_view section;
    for (const Field& f : fields()) {
        const auto dot = f.path.find('.');
        if (dot == std::string_view::npos) {
            out << f.path << ": " << f.write(c) << "\n";
            section = {};
            continue;
        }
        if (f.path.substr(0, dot) != section) {
            section = f.path.substr(0, dot);
            out << section << ":\n";
        }
        out << "  " << f.path.substr(dot + 1) << ": " << f.write(c) << "\n";
    }
    return out.str();
}

std::vector<ConfigKey> config_keys()
{
    std::vector<ConfigKey> out;
    for (const Field& f : fields())
        out.push_back(ConfigKey{std::string(f.path), std::string(f.example), f.from_profile});
    return out;
}

} // namespace swarm
