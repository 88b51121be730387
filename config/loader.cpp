// The YAML loader (with config/fields and config/yaml_read, the only config code that sees
// yaml-cpp). It collects every key of the file and of the --set overrides into one table (path →
// value and where it came from), then reads and checks each field, then checks the fields against
// each other. Every error is one line,
// "FILE:LINE: key.path: reason" (or "--set KEY=VALUE: key.path: reason" for an override).
//
// One field table (config/fields.cpp) says which keys there are, how each is read and checked and
// how it is written to the snapshot; the key lists, build() and to_yaml() all come from it. A new
// key is one row of the table, its member in config/scenario.hpp and its line in default.yaml
// (test/unit/config/fields_test.cpp checks that the three agree).
#include "config/loader.hpp"

#include "common/whole_file.hpp"

#include "common/file_error.hpp"
#include "config/fields.hpp"
#include "config/yaml_read.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

namespace swarm {
namespace {

using config_fields::describe;
using config_fields::Entry;
using config_fields::fail;
using config_fields::Field;
using config_fields::fields;
using config_fields::join;
using config_fields::max_robots;
using config_fields::short_number;
using config_fields::Value;
using yaml::one_line;

constexpr std::string_view top_level = "(top level)";

constexpr double max_total_ticks = 1e9;

std::string read_file(const std::string& path)
{
    try {
        return yaml::read_text_file(path);
    } catch (const std::runtime_error& e) {
        throw ConfigError(one_line(e.what()));
    }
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

/// Where a second YAML document of `text` starts, if there is one. Not YAML::LoadAll: yaml-cpp
/// 0.7's LoadAll never returns on a ',' outside a flow collection (",", "[a],": it adds empty
/// documents until memory runs out; found by test/fuzz/config_loader), so the parser is asked
/// for two documents at most, building nothing.
std::optional<YAML::Mark> second_document(const std::string& text)
{
    struct Starts : YAML::EventHandler {
        std::vector<YAML::Mark> documents;
        void OnDocumentStart(const YAML::Mark& mark) override { documents.push_back(mark); }
        void OnDocumentEnd() override {}
        void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
        void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
        void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
        void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override
        {
        }
        void OnSequenceEnd() override {}
        void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
        void OnMapEnd() override {}
    };
    std::istringstream in(text);
    YAML::Parser parser(in);
    Starts starts;
    int handled = 0;
    while (handled < 2 && parser.HandleNextDocument(starts))
        ++handled;
    if (starts.documents.size() < 2)
        return std::nullopt;
    return starts.documents[1];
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
    std::string where_line(const YAML::Node& node) const { return config_fields::where_line(m_name, node); }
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
        // An empty name (`'': 1`, `!: 1`) is no plain name either, and would leave the path empty.
        if (!key.IsScalar() || key.Scalar().empty())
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
    YAML::Node root;
    std::optional<YAML::Mark> second;
    try {
        root = YAML::Load(text); // the first document; Null for an empty file
        second = second_document(text);
    } catch (const YAML::Exception& e) {
        const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
        std::string msg = e.msg;
        if (!e.mark.is_null())
            msg += " (column " + std::to_string(e.mark.column + 1) + ")";
        fail(m_name + ":" + std::to_string(line), "YAML syntax", msg);
    }
    if (second)
        fail(m_name + ":" + std::to_string(std::max(second->line, 0) + 1), top_level,
             "expected one YAML document, a second one starts here");
    return root; // an empty file: Null, every key keeps its default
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
        fail(where_line(root), top_level, "expected a map of sections (" + allowed() + "), got " + describe(root));

    std::map<std::string, int, std::less<>> seen;
    for (const auto& kv : root) {
        const YAML::Node& key = kv.first;
        const YAML::Node& value = kv.second;
        if (!key.IsScalar() || key.Scalar().empty())
            fail(where_line(key), top_level, "keys must be plain names, got " + describe(key));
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
    // An empty first name (".area=14") names the whole key: the message must name something.
    if (section == nullptr)
        fail(label, top.empty() ? o.key : top, "unknown key; allowed at the top level: " + allowed_top_level());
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
        config_fields::field("comm.profile").read(Value(*named, m_name), c);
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
        if (!(n >= 1.0 && n <= max_robots))
            fail(where_any({"swarm.density", "arena.area"}), "swarm.density",
                 "round(arena.area x swarm.density) = round(" + short_number(c.arena.area) + " x " +
                     short_number(c.swarm.density) + ") gives " + short_number(n) + " robots, must be in [1, " +
                     std::to_string(max_robots) + "] (or set swarm.robots)");
        c.swarm.robots = static_cast<int>(n);
    }

    const double clearance = 2.0 * c.robot.body_radius;
    const double covered = c.swarm.robots * std::numbers::pi * clearance * clearance;
    if (covered > 0.5 * c.arena.area)
        fail(where_any({"swarm.robots", "swarm.density", "arena.area", "robot.body_radius"}), "swarm.robots",
             std::to_string(c.swarm.robots) +
                 " robots do not fit the arena: N x pi x (2 x robot.body_radius)^2 = " + short_number(covered) +
                 " m^2 exceeds half of arena.area (" + short_number(0.5 * c.arena.area) + " m^2)");

    if (c.fire.diameter >= c.arena.side())
        fail(where_any({"fire.diameter", "arena.area"}), "fire.diameter",
             "must be smaller than the arena side sqrt(arena.area) = " + short_number(c.arena.side()) + " m, got " +
                 short_number(c.fire.diameter));

    if (c.dds.discovery_server && c.dds.security)
        fail(where_any({"dds.discovery", "dds.security"}), "dds.discovery",
             "server does not go with dds.security: on: Fast DDS 2.9.1's discovery server aborts as soon as "
             "secured clients join (SecurityManager.cpp:2272, encode_rtps_message: Assertion "
             "'receiving_list.size() > 0'); use dds.discovery: simple");

    if (c.robot.wheel_base > 2.0 * c.robot.body_radius)
        fail(where_any({"robot.wheel_base", "robot.body_radius"}), "robot.wheel_base",
             "must be <= 2 x robot.body_radius = " + short_number(2.0 * c.robot.body_radius) + " m, got " +
                 short_number(c.robot.wheel_base));

    // The field checks given ground sensors against the body; the default ones are checked here,
    // since a smaller robot.body_radius alone can leave them sticking out (its snapshot, which
    // spells them out, was then refused; found by test/fuzz/config_loader).
    for (std::size_t i = 0; i < c.robot.ground_sensors.size(); ++i)
        if (c.robot.ground_sensors[i].norm() > c.robot.body_radius)
            fail(where_any({"robot.ground_sensors", "robot.body_radius"}),
                 "robot.ground_sensors[" + std::to_string(i) + "]",
                 "must lie under the body: distance " + short_number(c.robot.ground_sensors[i].norm()) +
                     " m from the centre exceeds robot.body_radius " + short_number(c.robot.body_radius) + " m");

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
    if (c.clock.duration / c.clock.tick > max_total_ticks)
        fail(where_any({"clock.tick", "clock.duration"}), "clock.duration",
             "clock.duration / clock.tick = " + short_number(c.clock.duration / c.clock.tick) +
                 " ticks, must be <= 1e9");

    // A block's timestamp is in sim time, which advances one tick at a time.
    if (c.chain.period < c.clock.tick)
        fail(where_any({"chain.period", "clock.tick"}), "chain.period",
             "must be >= clock.tick (" + short_number(c.clock.tick) + " s), got " + short_number(c.chain.period));
    // Fewer robots than |R_async| is a valid experiment whose result is a failure (issue 5), not a
    // config error.

    for (std::size_t i = 0; i < c.byzantine.size(); ++i)
        if (c.byzantine[i].robot >= c.swarm.robots)
            fail(where_any({"byzantine", "swarm.robots", "swarm.density"}),
                 "byzantine[" + std::to_string(i) + "].robot",
                 "robot " + std::to_string(c.byzantine[i].robot) + " is not one of the swarm's " +
                     std::to_string(c.swarm.robots) + " robots");

    // R_sync's proposals ride on timed arrivals, and only the paper's trigger waits a Δt.
    if (c.glbs.auto_delay && c.glbs.trigger != TriggerKind::paper)
        fail(where_any({"glbs.imposed_delay", "glbs.trigger"}), "glbs.imposed_delay",
             "auto needs glbs.trigger paper (the other triggers have no Δt), got " +
                 std::string(trigger_name(c.glbs.trigger)));
    if (c.glbs.auto_delay && c.glbs.ready_on != ReadyOn::state)
        fail(where_any({"glbs.imposed_delay", "glbs.ready_on"}), "glbs.imposed_delay",
             "auto needs glbs.ready_on state (the proposals ride on the timed arrivals), got block");
    if (c.glbs.delay_bounds[0] > c.glbs.delay_bounds[1])
        fail(where_any({"glbs.delay_bounds"}), "glbs.delay_bounds",
             "the least Δt must not exceed the largest, got [" + short_number(c.glbs.delay_bounds[0]) + ", " +
                 short_number(c.glbs.delay_bounds[1]) + "]");

    // The world relays a tick's chain messages with the next tick's sensors: only lockstep has a
    // next tick that waits for them.
    if (c.dds.chain_via_world && c.clock.mode != ClockMode::lockstep)
        fail(where_any({"dds.chain", "clock.mode"}), "dds.chain",
             "world needs clock.mode lockstep (the world relays a tick's chain messages with the next tick's "
             "sensors), got realtime");

    // A profile that is not there fails here, with its line, rather than in every DDS process.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(dds_profile_path(c.dds.profile), ec))
        fail(where_any({"dds.profile"}), "dds.profile",
             "no profile '" + c.dds.profile + "': " + dds_profile_path(c.dds.profile).string() + " does not exist");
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

std::vector<std::string> config_differences(const ScenarioConfig& a, const ScenarioConfig& b)
{
    std::vector<std::string> out;
    for (const Field& f : fields())
        if (const auto va = f.write(a), vb = f.write(b); va != vb)
            out.push_back(std::string(f.path) + ": " + va + ", not " + vb);
    return out;
}

std::filesystem::path dds_profile_path(const std::string& name)
{
    return std::filesystem::path(SWARM_CONFIG_DIR) / "dds" / (name + ".xml");
}

std::vector<ConfigKey> config_keys()
{
    std::vector<ConfigKey> out;
    for (const Field& f : fields())
        out.push_back(ConfigKey{std::string(f.path), std::string(f.example), f.from_profile});
    return out;
}

std::optional<std::string> config_value(const ScenarioConfig& config, std::string_view path)
{
    for (const Field& f : fields())
        if (f.path == path)
            return f.write(config);
    return std::nullopt;
}

void write_config_file(const std::string& path, const ScenarioConfig& config)
{
    write_whole_file(path, to_yaml(config), "config");
}

} // namespace swarm