// The YAML loader: the only code that sees yaml-cpp. It collects every key of the file and of the
// --set overrides into one table (path → value and where it came from), then reads and checks each
// field, then checks the fields against each other. Every error is one line,
// "FILE:LINE: key.path: reason" (or "--set KEY=VALUE: key.path: reason" for an override).
#include "config/loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <span>
#include <sstream>
#include <string_view>
#include <system_error>

namespace swarm {
namespace {

// ---- schema -------------------------------------------------------------------------------------

struct SectionSchema {
    std::string_view name;
    std::span<const std::string_view> keys;
};

constexpr std::string_view k_clock_keys[] = {"mode", "tick", "duration", "dead_robot_timeout",
                                             "startup_timeout"};
constexpr std::string_view k_arena_keys[] = {"area"};
constexpr std::string_view k_swarm_keys[] = {"density", "robots"};
constexpr std::string_view k_robot_keys[] = {"body_radius",     "wheel_base",           "cruise_speed",
                                             "max_wheel_speed", "proximity_range",      "proximity_angles_deg",
                                             "ground_sensors"};
constexpr std::string_view k_random_walk_keys[] = {"mean_leg", "max_turn", "avoid_threshold"};
constexpr std::string_view k_comm_keys[] = {"range",   "line_of_sight", "profile", "setup_delay", "latency",
                                            "jitter",  "bandwidth",     "queue",   "loss"};
/// What a config/comm/ profile file holds: the network model, not who is in range.
constexpr std::string_view k_comm_model_keys[] = {"setup_delay", "latency", "jitter", "bandwidth", "queue", "loss"};
constexpr SectionSchema k_profile_section{"comm", k_comm_model_keys};
constexpr std::string_view k_fire_keys[] = {"diameter"};
constexpr std::string_view k_chain_keys[] = {"period", "seal_until"};
constexpr std::string_view k_glbs_keys[] = {"r_est", "delta_r_sync", "delta_r_async", "imposed_delay"};
constexpr std::string_view k_dds_keys[] = {"domain"};

constexpr SectionSchema k_sections[] = {
    {"clock", k_clock_keys}, {"arena", k_arena_keys}, {"swarm", k_swarm_keys},
    {"robot", k_robot_keys}, {"random_walk", k_random_walk_keys}, {"comm", k_comm_keys},
    {"fire", k_fire_keys},   {"chain", k_chain_keys}, {"glbs", k_glbs_keys},
    {"dds", k_dds_keys},
};

/// Top-level keys that hold a value rather than a section.
constexpr std::string_view k_top_values[] = {"seed"};

constexpr std::string_view k_top_level = "(top level)";

constexpr int k_max_robots = 1000;
constexpr int k_max_dds_domain = 232; // Fast DDS: the highest domain id whose default ports fit in 16 bits
constexpr double k_max_total_ticks = 1e9;

const SectionSchema* find_section(std::string_view name)
{
    for (const auto& s : k_sections)
        if (s.name == name)
            return &s;
    return nullptr;
}

bool is_top_value(std::string_view name)
{
    for (auto v : k_top_values)
        if (v == name)
            return true;
    return false;
}

bool has_key(const SectionSchema& s, std::string_view key)
{
    for (auto k : s.keys)
        if (k == key)
            return true;
    return false;
}

std::string join(std::span<const std::string_view> names)
{
    std::string out;
    for (auto n : names) {
        if (!out.empty())
            out += ", ";
        out += n;
    }
    return out;
}

std::string allowed_top_level()
{
    std::string out = join(k_top_values);
    for (const auto& s : k_sections)
        out += std::string(", ") + std::string(s.name);
    return out;
}

// ---- messages -----------------------------------------------------------------------------------

/// Keeps a message on one line, whatever the YAML text held.
std::string one_line(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        if (ch == '\n')
            out += "\\n";
        else if (ch == '\r')
            out += "\\r";
        else if (ch == '\t')
            out += ' ';
        else
            out += ch;
    }
    return out;
}

[[noreturn]] void fail(const std::string& where, std::string_view path, const std::string& reason)
{
    std::string msg = where;
    msg += ": ";
    msg += path;
    msg += ": ";
    msg += reason;
    throw ConfigError(one_line(msg));
}

/// Quoted and block scalars (yaml-cpp tags them "!") are strings, never numbers or booleans.
bool is_quoted(const YAML::Node& n) { return n.Tag() == "!"; }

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

// ---- scalar parsing (strict: the whole text, plain scalars only) ---------------------------------

enum class Parse { ok, not_a_number, out_of_range };

Parse parse_double(std::string_view text, double& out)
{
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    if (text.empty() || text.front() == '+' || text.front() == ' ')
        return Parse::not_a_number;
    const char* end = text.data() + text.size();
    auto res = std::from_chars(text.data(), end, out, std::chars_format::general);
    if (res.ptr != end)
        return Parse::not_a_number;
    if (res.ec == std::errc::result_out_of_range)
        return Parse::out_of_range;
    if (res.ec != std::errc{})
        return Parse::not_a_number;
    return std::isfinite(out) ? Parse::ok : Parse::out_of_range; // "inf", "nan"
}

template <class Int>
Parse parse_integer(std::string_view text, Int& out)
{
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    if (text.empty() || text.front() == '+')
        return Parse::not_a_number;
    const char* end = text.data() + text.size();
    auto res = std::from_chars(text.data(), end, out, 10);
    if (res.ec == std::errc::result_out_of_range && res.ptr == end)
        return Parse::out_of_range;
    if (res.ec != std::errc{} || res.ptr != end)
        return Parse::not_a_number;
    return Parse::ok;
}

std::string read_file(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw ConfigError(one_line(path + ": cannot open: is a directory"));
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw ConfigError(one_line(path + ": cannot open: " + std::generic_category().message(err)));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        throw ConfigError(one_line(path + ": cannot read"));
    return text.str();
}

// ---- the collected document ---------------------------------------------------------------------

/// One leaf key's value and where it came from.
struct Entry {
    YAML::Node value;
    int key_line = 0;           ///< 1-based line of the key in the file (file entries)
    std::string override_label; ///< "--set KEY=VALUE" for an override, empty for the file
};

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
    /// Where an error about `node` (part of `e`'s value) is reported.
    std::string where(const Entry& e, const YAML::Node& node) const;
    std::string where(const Entry& e) const { return where(e, e.value); }
    std::string where_line(const YAML::Node& node) const;
    /// Where the first of `paths` that was given is; the file name when none was.
    std::string where_any(std::initializer_list<std::string_view> paths) const;
    const Entry* find(std::string_view path) const;

    void add_section(const SectionSchema& section, const YAML::Node& map, const std::string& override_label);
    void add_root(const YAML::Node& root, std::span<const SectionSchema> sections);
    YAML::Node load_root(const std::string& text) const;
    void read_profile_name(std::string& out) const;

    // Field readers: absent keys keep the default already in `out`.
    void read_double(std::string_view path, double& out, const std::function<bool(double)>& ok,
                     const std::string& rule) const;
    void read_int(std::string_view path, int& out, long long lo, long long hi, const std::string& rule) const;
    void read_seed(std::uint64_t& out) const;
    void read_bool(std::string_view path, bool& out) const;
    void read_clock_mode(ClockMode& out) const;
    void read_angles(std::array<double, 8>& out) const;
    void read_ground_sensors(std::array<Vec2, 3>& out, double body_radius) const;

    double number_at(const Entry& e, const YAML::Node& node, const std::string& path) const;
    long long integer_at(const Entry& e, const std::string& path) const;

    void check_consistency(ScenarioConfig& c) const;

    std::string m_name;
    std::map<std::string, Entry, std::less<>> m_entries;
};

std::string Loader::where_line(const YAML::Node& node) const
{
    const auto& mark = node.Mark();
    return m_name + ":" + std::to_string(mark.is_null() ? 1 : mark.line + 1);
}

std::string Loader::where(const Entry& e, const YAML::Node& node) const
{
    if (!e.override_label.empty())
        return e.override_label;
    // A null value's mark points past it (often at the next line): name the key's line instead.
    if (node.IsNull() || node.Mark().is_null())
        return m_name + ":" + std::to_string(e.key_line);
    return where_line(node);
}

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

void Loader::add_section(const SectionSchema& section, const YAML::Node& map, const std::string& override_label)
{
    std::map<std::string, int, std::less<>> seen;
    for (const auto& kv : map) {
        const YAML::Node& key = kv.first;
        const std::string where_key = override_label.empty() ? where_line(key) : override_label;
        if (!key.IsScalar())
            fail(where_key, section.name, "keys must be plain names, got " + describe(key));
        const std::string path = std::string(section.name) + "." + key.Scalar();
        if (!has_key(section, key.Scalar()))
            fail(where_key, path, "unknown key; allowed in " + std::string(section.name) + ": " + join(section.keys));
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

void Loader::add_file(const std::string& text) { add_root(load_root(text), k_sections); }

void Loader::add_root(const YAML::Node& root, std::span<const SectionSchema> sections)
{
    if (root.IsNull())
        return;
    // A whole config, or a profile file (its sections only, no top-level values).
    const bool whole_config = sections.data() == std::data(k_sections);
    const auto allowed = [&] {
        std::string out;
        if (whole_config)
            return allowed_top_level();
        for (const auto& sec : sections)
            out += (out.empty() ? "" : ", ") + std::string(sec.name);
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
        const SectionSchema* section = nullptr;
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
    const SectionSchema* section = find_section(top);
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

void Loader::read_profile_name(std::string& out) const
{
    const Entry* e = find("comm.profile");
    if (e == nullptr)
        return;
    const YAML::Node& node = e->value;
    const auto valid = [](const std::string& name) {
        return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
            return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
        });
    };
    if (!node.IsScalar() || !valid(node.Scalar()))
        fail(where(*e), "comm.profile",
             "expected the name of a file in config/comm/ (lower-case letters, digits, _ and -), got " +
                 describe(node));
    out = node.Scalar();
}

void Loader::add_profile()
{
    std::string name = CommConfig{}.profile;
    read_profile_name(name);
    const bool complete = std::all_of(std::begin(k_comm_model_keys), std::end(k_comm_model_keys),
                                      [&](std::string_view key) { return find("comm." + std::string(key)); });
    // A snapshot names its profile and spells out every value: it loads without the profile file.
    if (complete || (find("comm.profile") == nullptr))
        return;
    // Beside the config first (a run directory or an experiment may bring its own), then the
    // project's own config/comm/.
    const std::filesystem::path beside = std::filesystem::path(m_name).parent_path() / "comm" / (name + ".yaml");
    const std::filesystem::path shipped = std::filesystem::path(SWARM_CONFIG_DIR) / "comm" / (name + ".yaml");
    std::error_code ec;
    const std::filesystem::path path = std::filesystem::is_regular_file(beside, ec) ? beside : shipped;
    if (!std::filesystem::is_regular_file(path, ec))
        fail(where(*find("comm.profile")), "comm.profile",
             "no profile '" + name + "': neither " + beside.string() + " nor " + shipped.string() + " exists");
    Loader profile(path.string());
    profile.add_root(profile.load_root(read_file(path.string())), std::span(&k_profile_section, 1));
    for (auto& [key, entry] : profile.m_entries)
        if (find(key) == nullptr) {
            Entry e = entry;
            e.override_label = profile.where(entry);
            m_entries[key] = e;
        }
}

// ---- field readers ------------------------------------------------------------------------------

double Loader::number_at(const Entry& e, const YAML::Node& node, const std::string& path) const
{
    if (!node.IsScalar() || is_quoted(node))
        fail(where(e, node), path, "expected a number, got " + describe(node));
    double v = 0.0;
    switch (parse_double(node.Scalar(), v)) {
    case Parse::ok:
        return v;
    case Parse::out_of_range:
        fail(where(e, node), path, "expected a finite number, got " + describe(node));
    case Parse::not_a_number:
        break;
    }
    fail(where(e, node), path, "expected a number, got " + describe(node));
}

long long Loader::integer_at(const Entry& e, const std::string& path) const
{
    const YAML::Node& node = e.value;
    if (!node.IsScalar() || is_quoted(node))
        fail(where(e), path, "expected an integer, got " + describe(node));
    long long v = 0;
    switch (parse_integer(node.Scalar(), v)) {
    case Parse::ok:
        return v;
    case Parse::out_of_range:
        return v < 0 ? std::numeric_limits<long long>::min() : std::numeric_limits<long long>::max();
    case Parse::not_a_number:
        break;
    }
    fail(where(e), path, "expected an integer, got " + describe(node));
}

void Loader::read_double(std::string_view path, double& out, const std::function<bool(double)>& ok,
                         const std::string& rule) const
{
    const Entry* e = find(path);
    if (e == nullptr)
        return;
    const std::string p(path);
    const double v = number_at(*e, e->value, p);
    if (!ok(v))
        fail(where(*e), p, rule + ", got " + describe(e->value));
    out = v;
}

void Loader::read_int(std::string_view path, int& out, long long lo, long long hi, const std::string& rule) const
{
    const Entry* e = find(path);
    if (e == nullptr)
        return;
    const std::string p(path);
    const long long v = integer_at(*e, p);
    if (v < lo || v > hi)
        fail(where(*e), p, rule + ", got " + describe(e->value));
    out = static_cast<int>(v);
}

void Loader::read_seed(std::uint64_t& out) const
{
    const Entry* e = find("seed");
    if (e == nullptr)
        return;
    const YAML::Node& node = e->value;
    const std::string rule = "must be an integer in [0, 18446744073709551615]";
    if (!node.IsScalar() || is_quoted(node))
        fail(where(*e), "seed", "expected a non-negative integer, got " + describe(node));
    std::uint64_t v = 0;
    switch (parse_integer(node.Scalar(), v)) {
    case Parse::ok:
        out = v;
        return;
    case Parse::out_of_range:
        fail(where(*e), "seed", rule + ", got " + describe(node));
    case Parse::not_a_number:
        break;
    }
    long long negative = 0;
    if (parse_integer(node.Scalar(), negative) != Parse::not_a_number)
        fail(where(*e), "seed", rule + ", got " + describe(node));
    fail(where(*e), "seed", "expected a non-negative integer, got " + describe(node));
}

void Loader::read_bool(std::string_view path, bool& out) const
{
    const Entry* e = find(path);
    if (e == nullptr)
        return;
    const YAML::Node& node = e->value;
    if (node.IsScalar() && !is_quoted(node)) {
        // YAML 1.2 core schema booleans only: yes/no/on/off are not booleans there.
        const std::string& s = node.Scalar();
        if (s == "true" || s == "True" || s == "TRUE") {
            out = true;
            return;
        }
        if (s == "false" || s == "False" || s == "FALSE") {
            out = false;
            return;
        }
    }
    fail(where(*e), path, "expected true or false, got " + describe(node));
}

void Loader::read_clock_mode(ClockMode& out) const
{
    const Entry* e = find("clock.mode");
    if (e == nullptr)
        return;
    const YAML::Node& node = e->value;
    if (node.IsScalar()) {
        if (node.Scalar() == "lockstep") {
            out = ClockMode::lockstep;
            return;
        }
        if (node.Scalar() == "realtime") {
            out = ClockMode::realtime;
            return;
        }
    }
    fail(where(*e), "clock.mode", "expected lockstep or realtime, got " + describe(node));
}

void Loader::read_angles(std::array<double, 8>& out) const
{
    constexpr std::string_view path = "robot.proximity_angles_deg";
    const Entry* e = find(path);
    if (e == nullptr)
        return;
    const YAML::Node& seq = e->value;
    const std::string p(path);
    if (!seq.IsSequence())
        fail(where(*e), p, "expected a sequence of 8 numbers (degrees), got " + describe(seq));
    if (seq.size() != out.size())
        fail(where(*e), p, "expected exactly 8 numbers, got " + std::to_string(seq.size()));
    std::array<double, 8> angles{};
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const YAML::Node item = seq[i];
        const std::string item_path = p + "[" + std::to_string(i) + "]";
        const double v = number_at(*e, item, item_path);
        if (!(v >= 0.0 && v < 360.0))
            fail(where(*e, item), item_path, "must be in [0, 360), got " + describe(item));
        angles[i] = v;
    }
    out = angles;
}

void Loader::read_ground_sensors(std::array<Vec2, 3>& out, double body_radius) const
{
    constexpr std::string_view path = "robot.ground_sensors";
    const Entry* e = find(path);
    if (e == nullptr)
        return;
    const YAML::Node& seq = e->value;
    const std::string p(path);
    if (!seq.IsSequence())
        fail(where(*e), p, "expected a sequence of 3 [x, y] pairs (m), got " + describe(seq));
    if (seq.size() != out.size())
        fail(where(*e), p, "expected exactly 3 [x, y] pairs, got " + std::to_string(seq.size()));
    std::array<Vec2, 3> sensors;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
        const YAML::Node pair = seq[i];
        const std::string item_path = p + "[" + std::to_string(i) + "]";
        if (!pair.IsSequence() || pair.size() != 2)
            fail(where(*e, pair), item_path, "expected an [x, y] pair, got " + describe(pair));
        const double x = number_at(*e, pair[0], item_path + "[0]");
        const double y = number_at(*e, pair[1], item_path + "[1]");
        sensors[i] = Vec2{x, y};
        // A ground sensor looks at the floor under the robot: it cannot stick out of the body.
        if (sensors[i].norm() > body_radius)
            fail(where(*e, pair), item_path,
                 "must lie under the body: distance " + short_number(sensors[i].norm()) +
                     " m from the centre exceeds robot.body_radius " + short_number(body_radius) + " m");
    }
    out = sensors;
}

// ---- the config ---------------------------------------------------------------------------------

ScenarioConfig Loader::build() const
{
    ScenarioConfig c;
    const auto positive = [](double v) { return v > 0.0; };
    const auto non_negative = [](double v) { return v >= 0.0; };

    read_seed(c.seed);

    read_clock_mode(c.clock.mode);
    read_double("clock.tick", c.clock.tick, [](double v) { return v > 0.0 && v <= 1.0; }, "must be in (0, 1]");
    read_double("clock.duration", c.clock.duration, [](double v) { return v > 0.0 && v <= 1e6; },
                "must be in (0, 1e6]");
    read_double("clock.dead_robot_timeout", c.clock.dead_robot_timeout, positive, "must be > 0");
    read_double("clock.startup_timeout", c.clock.startup_timeout, positive, "must be > 0");

    read_double("arena.area", c.arena.area, [](double v) { return v > 0.0 && v <= 10000.0; },
                "must be in (0, 10000]");

    read_double("swarm.density", c.swarm.density, non_negative, "must be >= 0");
    read_int("swarm.robots", c.swarm.robots, 1, k_max_robots, "must be in [1, " + std::to_string(k_max_robots) + "]");

    read_double("robot.body_radius", c.robot.body_radius, positive, "must be > 0");
    read_double("robot.wheel_base", c.robot.wheel_base, positive, "must be > 0");
    read_double("robot.cruise_speed", c.robot.cruise_speed, positive, "must be > 0");
    read_double("robot.max_wheel_speed", c.robot.max_wheel_speed, positive, "must be > 0");
    read_double("robot.proximity_range", c.robot.proximity_range, positive, "must be > 0");
    read_angles(c.robot.proximity_angles_deg);
    read_ground_sensors(c.robot.ground_sensors, c.robot.body_radius);

    read_double("random_walk.mean_leg", c.random_walk.mean_leg, positive, "must be > 0");
    read_double("random_walk.max_turn", c.random_walk.max_turn, positive, "must be > 0");
    // Proximity readings are normalised to [0, 1] (ARGoS e-puck model).
    read_double("random_walk.avoid_threshold", c.random_walk.avoid_threshold,
                [](double v) { return v > 0.0 && v < 1.0; }, "must be in (0, 1)");

    read_double("comm.range", c.comm.range, positive, "must be > 0");
    read_bool("comm.line_of_sight", c.comm.line_of_sight);
    read_profile_name(c.comm.profile);
    const auto seconds_up_to = [](double max) { return [max](double v) { return v >= 0.0 && v <= max; }; };
    read_double("comm.setup_delay", c.comm.setup_delay, seconds_up_to(60.0), "must be in [0, 60] s");
    read_double("comm.latency", c.comm.latency, seconds_up_to(10.0), "must be in [0, 10] s");
    read_double("comm.jitter", c.comm.jitter, seconds_up_to(10.0), "must be in [0, 10] s");
    read_double("comm.bandwidth", c.comm.bandwidth, non_negative, "must be >= 0 (0: unlimited)");
    read_double("comm.queue", c.comm.queue, [](double v) { return v >= 1.0 && v <= 1e9; },
                "must be in [1, 1e9] bytes");
    read_double("comm.loss", c.comm.loss, [](double v) { return v >= 0.0 && v < 1.0; }, "must be in [0, 1)");

    read_double("fire.diameter", c.fire.diameter, positive, "must be > 0");
    read_double("chain.period", c.chain.period, positive, "must be > 0");
    read_double("chain.seal_until", c.chain.seal_until, non_negative, "must be >= 0");

    read_int("glbs.r_est", c.glbs.r_est, 1, k_max_robots, "must be in [1, " + std::to_string(k_max_robots) + "]");
    read_int("glbs.delta_r_sync", c.glbs.delta_r_sync, 0, k_max_robots,
             "must be in [0, " + std::to_string(k_max_robots) + "]");
    read_int("glbs.delta_r_async", c.glbs.delta_r_async, 0, k_max_robots,
             "must be in [0, " + std::to_string(k_max_robots) + "]");
    read_double("glbs.imposed_delay", c.glbs.imposed_delay, non_negative, "must be >= 0");

    read_int("dds.domain", c.dds.domain, 0, k_max_dds_domain,
             "must be in [0, " + std::to_string(k_max_dds_domain) + "] (Fast DDS default ports)");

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
    const auto d = [](double v) { return format_double(v); };
    std::ostringstream out;
    out << "# swarmswitch effective scenario config: every key, swarm.robots explicit.\n";
    out << "seed: " << c.seed << "\n";
    out << "clock:\n";
    out << "  mode: " << (c.clock.mode == ClockMode::lockstep ? "lockstep" : "realtime") << "\n";
    out << "  tick: " << d(c.clock.tick) << "\n";
    out << "  duration: " << d(c.clock.duration) << "\n";
    out << "  dead_robot_timeout: " << d(c.clock.dead_robot_timeout) << "\n";
    out << "  startup_timeout: " << d(c.clock.startup_timeout) << "\n";
    out << "arena:\n";
    out << "  area: " << d(c.arena.area) << "\n";
    out << "swarm:\n";
    out << "  density: " << d(c.swarm.density) << "\n";
    out << "  robots: " << c.swarm.robots << "\n";
    out << "robot:\n";
    out << "  body_radius: " << d(c.robot.body_radius) << "\n";
    out << "  wheel_base: " << d(c.robot.wheel_base) << "\n";
    out << "  cruise_speed: " << d(c.robot.cruise_speed) << "\n";
    out << "  max_wheel_speed: " << d(c.robot.max_wheel_speed) << "\n";
    out << "  proximity_range: " << d(c.robot.proximity_range) << "\n";
    out << "  proximity_angles_deg: [";
    for (std::size_t i = 0; i < c.robot.proximity_angles_deg.size(); ++i)
        out << (i == 0 ? "" : ", ") << d(c.robot.proximity_angles_deg[i]);
    out << "]\n";
    out << "  ground_sensors: [";
    for (std::size_t i = 0; i < c.robot.ground_sensors.size(); ++i)
        out << (i == 0 ? "" : ", ") << "[" << d(c.robot.ground_sensors[i].x()) << ", "
            << d(c.robot.ground_sensors[i].y()) << "]";
    out << "]\n";
    out << "random_walk:\n";
    out << "  mean_leg: " << d(c.random_walk.mean_leg) << "\n";
    out << "  max_turn: " << d(c.random_walk.max_turn) << "\n";
    out << "  avoid_threshold: " << d(c.random_walk.avoid_threshold) << "\n";
    out << "comm:\n";
    out << "  range: " << d(c.comm.range) << "\n";
    out << "  line_of_sight: " << (c.comm.line_of_sight ? "true" : "false") << "\n";
    out << "  profile: " << c.comm.profile << "\n";
    out << "  setup_delay: " << d(c.comm.setup_delay) << "\n";
    out << "  latency: " << d(c.comm.latency) << "\n";
    out << "  jitter: " << d(c.comm.jitter) << "\n";
    out << "  bandwidth: " << d(c.comm.bandwidth) << "\n";
    out << "  queue: " << d(c.comm.queue) << "\n";
    out << "  loss: " << d(c.comm.loss) << "\n";
    out << "fire:\n";
    out << "  diameter: " << d(c.fire.diameter) << "\n";
    out << "chain:\n";
    out << "  period: " << d(c.chain.period) << "\n";
    out << "  seal_until: " << d(c.chain.seal_until) << "\n";
    out << "glbs:\n";
    out << "  r_est: " << c.glbs.r_est << "\n";
    out << "  delta_r_sync: " << c.glbs.delta_r_sync << "\n";
    out << "  delta_r_async: " << c.glbs.delta_r_async << "\n";
    out << "  imposed_delay: " << d(c.glbs.imposed_delay) << "\n";
    out << "dds:\n";
    out << "  domain: " << c.dds.domain << "\n";
    return out.str();
}

} // namespace swarm
