#pragma once
// The config's field table: every key, how its given YAML value is read and checked into a
// ScenarioConfig, and how the ScenarioConfig's value is written back for the snapshot. Private to
// swarm_config: config/loader.cpp collects the given values (file, --set, profile) and derives
// the key lists from the table; tests see the table through config_keys().
#include "config/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::config_fields {

constexpr int max_robots = 1000;

// ---- messages: "WHERE: key.path: reason" ---------------------------------------------------------

/// Throws the ConfigError "WHERE: PATH: REASON", on one line.
[[noreturn]] void fail(const std::string& where, std::string_view path, const std::string& reason);

/// What a node is, for "expected X, got Y".
std::string describe(const YAML::Node& n);

/// A number in a message: six significant digits are enough to see what is wrong.
std::string short_number(double v);

template <class Names> std::string join(const Names& names, std::string_view separator = ", ")
{
    std::string out;
    for (const auto& n : names) {
        if (!out.empty())
            out += separator;
        out += n;
    }
    return out;
}

// ---- one given value ----------------------------------------------------------------------------

/// One leaf key's value and where it came from.
struct Entry {
    YAML::Node value;
    int key_line = 0;           ///< 1-based line of the key in the file (file entries)
    std::string override_label; ///< "--set KEY=VALUE" for an override, empty for the file
};

/// "FILE:LINE" of `node`.
std::string where_line(const std::string& file, const YAML::Node& node);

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

// ---- the table ----------------------------------------------------------------------------------

/// One key: how its given value is read and checked into a ScenarioConfig, and how the
/// ScenarioConfig's value is written back as YAML.
struct Field {
    std::string_view path; ///< "section.key", or "key" for a top-level value
    /// Only called when the key was given; the fields before it in the table are read already.
    std::function<void(const Value&, ScenarioConfig&)> read;
    std::function<std::string(const ScenarioConfig&)> write;
    std::string_view example;  ///< a valid value other than the default (the tests set each)
    bool from_profile = false; ///< a comm model key: config/comm/NAME.yaml may give it
};

/// Every key, in the order of the snapshot and of reading (a field's check may use the fields
/// above it).
const std::vector<Field>& fields();

/// The field of `path`, which must be in the table.
const Field& field(std::string_view path);

} // namespace swarm::config_fields
