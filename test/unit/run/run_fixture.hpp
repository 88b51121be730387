#pragma once
// What the run-layer tests share: configs loaded as swarm-sim loads them (config/default.yaml and
// --set overrides), a private temporary directory per test (ctest runs tests in parallel), and
// swarm-metrics' steps from a run directory to result.json, in-process.
#include "common/json.hpp"
#include "config/loader.hpp"
#include "run/layout.hpp"
#include "run/metrics/metrics.hpp"
#include "run/metrics/run_logs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace swarm::run::test {

/// config/default.yaml with `sets` ("key=value", as swarm-sim --set).
inline ScenarioConfig scenario(const std::vector<std::string>& sets = {})
{
    std::vector<ConfigOverride> overrides;
    for (const auto& s : sets)
        overrides.push_back(parse_override(s));
    return load_config(std::string(SWARM_SOURCE_DIR) + "/config/default.yaml", overrides);
}

inline std::string read_file(const std::filesystem::path& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline std::vector<std::string> read_lines(const std::filesystem::path& path)
{
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

/// The member `key` of a JSON object; a test failure and a null value when there is none (a
/// missing key fails the test that reads it instead of crashing the binary).
inline const JsonValue& at(const JsonValue& object, std::string_view key)
{
    static const JsonValue missing;
    if (const JsonValue* v = object.find(key))
        return *v;
    ADD_FAILURE() << "no key \"" << key << "\" in the JSON object";
    return missing;
}

/// swarm-metrics RUN [--delays ...] without the process: result.json's text, parsed.
inline JsonValue result_of(const RunDir& dir, const ScenarioConfig& config,
                           const std::vector<double>& delays = metrics::default_delays())
{
    std::vector<std::string> warnings;
    auto in = metrics::read_run(dir.root().string(), config, warnings);
    in.delays = delays;
    return parse_json(metrics::to_json(metrics::compute_metrics(in)));
}

/// The id an in-process swarm built by a test stamps its block stores with.
inline const std::string test_run_id = "0123456789abcdef";

/// A test's name as one path component: a parameterised test's suite holds a '/', which would
/// make the scratch directory a child of a directory nobody removes.
inline std::string safe_name(std::string name)
{
    std::replace(name.begin(), name.end(), '/', '-');
    return name;
}

/// A fresh directory for the running test's runs (`tag` tells two of one test apart), removed
/// when it goes.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag = "")
    {
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        m_root = std::filesystem::temp_directory_path() /
                 ("swarm-unit-run-" + std::to_string(getpid()) + "-" +
                  safe_name(std::string(test->test_suite_name()) + "." + test->name() + tag));
        std::filesystem::remove_all(m_root);
        std::filesystem::create_directories(m_root);
    }
    ~ScratchDir() { std::filesystem::remove_all(m_root); }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    RunDir run_dir(const std::string& name = "run") const { return RunDir(m_root / name); }

private:
    std::filesystem::path m_root;
};

/// A fresh directory for this test's runs, removed afterwards.
class RunsFixture : public ::testing::Test {
protected:
    RunDir run_dir(const std::string& name) const { return m_scratch.run_dir(name); }

private:
    ScratchDir m_scratch;
};

} // namespace swarm::run::test
