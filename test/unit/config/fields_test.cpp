// The loader's field table against the other places a key lives: config/scenario.hpp (every key
// reaches its own member, which ScenarioConfig's == and the snapshot see) and config/default.yaml
// and config/comm/ (the same keys, so the three cannot drift apart).
#include "config/loader.hpp"
#include "test/unit/config/print_config.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace swarm {
namespace {

const std::string config_dir = std::string(SWARM_SOURCE_DIR) + "/config";

/// The leaf keys of a config file, "section.key" (or "key" at the top level), in file order.
std::vector<std::string> leaf_keys(const YAML::Node& root)
{
    std::vector<std::string> out;
    for (const auto& top : root) {
        const std::string name = top.first.Scalar();
        if (!top.second.IsMap()) {
            out.push_back(name);
            continue;
        }
        for (const auto& kv : top.second)
            out.push_back(name + "." + kv.first.Scalar());
    }
    return out;
}

std::set<std::string> as_set(const std::vector<std::string>& keys) { return {keys.begin(), keys.end()}; }

std::string file_text(const std::string& path)
{
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The value at "section.key" (or "key") of a config's YAML tree.
YAML::Node at_path(const YAML::Node& root, const std::string& path)
{
    const auto dot = path.find('.');
    if (dot == std::string::npos)
        return root[path];
    return root[path.substr(0, dot)][path.substr(dot + 1)];
}

/// Whether two YAML values say the same: scalars of equal text or of equal numbers (the snapshot
/// writes 30 as 30.0), sequences item by item.
bool same_value(const YAML::Node& a, const YAML::Node& b)
{
    if (a.Type() != b.Type())
        return false;
    if (a.IsSequence()) {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (!same_value(a[i], b[i]))
                return false;
        return true;
    }
    if (a.IsMap()) { // byzantine's {robot: K, kind: NAME}
        if (a.size() != b.size())
            return false;
        for (const auto& kv : a)
            if (!b[kv.first.Scalar()] || !same_value(kv.second, b[kv.first.Scalar()]))
                return false;
        return true;
    }
    if (!a.IsScalar())
        return false;
    if (a.Scalar() == b.Scalar())
        return true;
    double x = 0.0;
    double y = 0.0;
    return YAML::convert<double>::decode(a, x) && YAML::convert<double>::decode(b, y) && x == y;
}

/// The keys whose values differ between two snapshots (both write every key of the table).
std::vector<std::string> differing_keys(const YAML::Node& a, const YAML::Node& b)
{
    std::vector<std::string> out;
    for (const ConfigKey& key : config_keys())
        if (!same_value(at_path(a, key.path), at_path(b, key.path)))
            out.push_back(key.path);
    return out;
}

TEST(ConfigKeys, EveryKeySetAloneToItsExampleChangesThatKeyAloneInTheConfigAndTheSnapshot)
{
    const ScenarioConfig defaults = load_config(config_dir + "/default.yaml");
    // The snapshot spells out every key (swarm.robots and the profile's too), so an override of
    // one key changes that field and nothing else.
    const std::string snapshot = to_yaml(defaults);
    const YAML::Node default_tree = YAML::Load(snapshot);
    for (const ConfigKey& key : config_keys()) {
        SCOPED_TRACE(key.path + "=" + key.example);
        ScenarioConfig changed;
        ASSERT_NO_THROW(changed = load_config_text(snapshot, "snap", {parse_override(key.path + "=" + key.example)}));
        EXPECT_NE(changed, defaults) << "the example is the default, or == does not see the field";
        const std::string text = to_yaml(changed);
        const YAML::Node tree = YAML::Load(text);
        EXPECT_TRUE(same_value(at_path(tree, key.path), YAML::Load(key.example)))
            << "the snapshot's " << key.path << " is not the example: the row reads or writes another member\n"
            << text;
        EXPECT_EQ(differing_keys(default_tree, tree), std::vector<std::string>{key.path});
        EXPECT_EQ(load_config_text(text, "snap"), changed);
    }
}

TEST(ConfigKeys, AreTheKeysOfDefaultYamlAndOfTheCommProfiles)
{
    std::set<std::string> in_default;
    std::set<std::string> from_profile;
    for (const ConfigKey& key : config_keys())
        (key.from_profile ? from_profile : in_default).insert(key.path);

    // default.yaml leaves swarm.robots out on purpose (N then follows the density) and says so.
    in_default.erase("swarm.robots");
    const std::string default_yaml = config_dir + "/default.yaml";
    EXPECT_NE(file_text(default_yaml).find("\n  # robots: N "), std::string::npos);
    EXPECT_EQ(as_set(leaf_keys(YAML::LoadFile(default_yaml))), in_default);

    // Every profile gives the whole network model.
    int profiles = 0;
    for (const auto& file : std::filesystem::directory_iterator(config_dir + "/comm")) {
        SCOPED_TRACE(file.path().string());
        EXPECT_EQ(as_set(leaf_keys(YAML::LoadFile(file.path().string()))), from_profile);
        ++profiles;
    }
    EXPECT_GE(profiles, 3);
}

TEST(ConfigKeys, TheSnapshotWritesEveryKeyOnceInTableOrder)
{
    std::vector<std::string> expected;
    for (const ConfigKey& key : config_keys())
        expected.push_back(key.path);
    EXPECT_EQ(leaf_keys(YAML::Load(to_yaml(ScenarioConfig{}))), expected);
}

TEST(ConfigKeys, AKeyOutsideTheTableIsUnknown)
{
    EXPECT_THROW(load_config_text("", "x.yaml", {parse_override("arena.side=3")}), ConfigError);
    EXPECT_THROW(load_config_text("", "x.yaml", {parse_override("glbs.r_sync=3")}), ConfigError);
}

} // namespace
} // namespace swarm
