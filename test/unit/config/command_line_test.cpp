#include "config/command_line.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace swarm {
namespace {

CommandLine parse(std::vector<std::string> words, const CommandLineSpec& spec)
{
    std::vector<char*> argv{const_cast<char*>("tool")};
    for (auto& w : words)
        argv.push_back(w.data());
    return parse_command_line(static_cast<int>(argv.size()), argv.data(), spec);
}

CommandLine parse(std::vector<std::string> words, std::initializer_list<std::string_view> options)
{
    return parse(std::move(words), CommandLineSpec{.options = options});
}

/// The UsageError message of `f`, or "" when it throws none.
template <class F> std::string usage_error(F f)
{
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

TEST(CommandLine, ReadsConfigOverridesAndTheToolsOwnOptions)
{
    const auto line = parse({"--id", "3", "--set", "arena.area=14", "--config", "x.yaml", "--set", "seed=2"}, {"--id"});
    EXPECT_EQ(line.config_path, "x.yaml");
    ASSERT_EQ(line.overrides.size(), 2u);
    EXPECT_EQ(line.overrides[1].key, "seed");
    EXPECT_EQ(line.required("--id"), "3");
    EXPECT_EQ(line.option("--links", "none"), "none");
}

TEST(CommandLine, UnknownOptionsMissingValuesAndMissingRequiredOptionsAreUsageErrors)
{
    EXPECT_THROW(parse({"--bogus", "1"}, {"--id"}), UsageError);
    EXPECT_THROW(parse({"--id"}, {"--id"}), UsageError);
    EXPECT_THROW(parse({}, {"--id"}).required("--id"), UsageError);
    EXPECT_THROW(parse({"--set", "novalue"}, {}), ConfigError);
}

TEST(CommandLine, HelpOrHAnywhereAsksForTheUsageEvenAfterABadOption)
{
    EXPECT_THROW(parse({"--help"}, {"--id"}), HelpRequested);
    EXPECT_THROW(parse({"-h"}, {}), HelpRequested);
    EXPECT_THROW(parse({"--bogus", "1", "--help"}, {"--id"}), HelpRequested);
    EXPECT_THROW(parse({"--id", "--help"}, {"--id"}), HelpRequested);
    EXPECT_THROW(parse({"RUN", "--help"}, CommandLineSpec{.options = {}, .max_positionals = 1}), HelpRequested);
}

TEST(CommandLine, IntegersAreReadWholeAndInRangeOrRefusedNamingTheOption)
{
    EXPECT_EQ(parse_integer("--id", "3", 0, 9), 3);
    EXPECT_EQ(parse_integer("--at", "-4", -5, 5), -4);
    EXPECT_EQ(usage_error([] { (void)parse_integer("--id", "1x", 0, 9); }), "--id: '1x' is not an integer in [0, 9]");
    EXPECT_EQ(usage_error([] { (void)parse_integer("--id", "abc", 0, 9); }), "--id: 'abc' is not an integer in [0, 9]");
    for (const char* bad : {"", " 1", "1 ", "+1", "1.0", "10", "-1", "0x1", "99999999999999999999"})
        EXPECT_THROW((void)parse_integer("--id", bad, 0, 9), UsageError) << "'" << bad << "'";
}

TEST(CommandLine, NumbersAreReadWholeFiniteAndInRangeOrRefusedNamingTheOption)
{
    EXPECT_DOUBLE_EQ(parse_number("--seconds", "2.5", 0, 1e6), 2.5);
    EXPECT_DOUBLE_EQ(parse_number("--seconds", "1e3", 0, 1e6), 1000.0);
    EXPECT_EQ(usage_error([] { (void)parse_number("--seconds", "-1", 0, 1e6); }),
              "--seconds: '-1' is not a number in [0, 1000000]");
    EXPECT_EQ(usage_error([] { (void)parse_number("--x", "0.1", 0.5, 1e300); }),
              "--x: '0.1' is not a number in [0.5, 1e+300]");
    for (const char* bad : {"", "soon", "1s", "nan", "inf", "-inf", "1e400", " 1", "2e6"})
        EXPECT_THROW((void)parse_number("--seconds", bad, 0, 1e6), UsageError) << "'" << bad << "'";
}

TEST(CommandLine, NumericOptionsTakeTheirFallbackOnlyWhenAbsentAndAreRequiredWithoutOne)
{
    const auto line = parse({"--robots", "4", "--seconds", "x"}, {"--robots", "--seconds", "--domain"});
    EXPECT_EQ(line.integer("--robots", 1, 1000), 4);
    EXPECT_EQ(line.integer("--domain", 0, 232, 7), 7);
    EXPECT_EQ(usage_error([&] { (void)line.integer("--domain", 0, 232); }), "--domain is required");
    EXPECT_THROW((void)line.number("--seconds", 0, 1, 0.0), UsageError);
    EXPECT_THROW((void)line.integer("--robots", 5, 1000), UsageError);
}

TEST(CommandLine, FlagsAndPositionalsAreAcceptedOnlyWhereTheToolHasThem)
{
    const CommandLineSpec metrics{
        .options = {"--delays"}, .flags = {"--quiet"}, .max_positionals = 1, .scenario = false};
    const auto line = parse({"--quiet", "runs/a", "--delays", "2:3:1"}, metrics);
    EXPECT_TRUE(line.flag("--quiet"));
    EXPECT_FALSE(line.flag("--heads"));
    EXPECT_EQ(line.positionals, std::vector<std::string>{"runs/a"});
    EXPECT_EQ(line.option("--delays"), "2:3:1");
    EXPECT_EQ(usage_error([&] { (void)parse({"a", "b"}, metrics); }), "unexpected argument 'b'");
    EXPECT_EQ(usage_error([&] { (void)parse({"--config", "x.yaml"}, metrics); }), "unknown option '--config'");
    EXPECT_EQ(usage_error([&] { (void)parse({"stray"}, {"--id"}); }), "unexpected argument 'stray'");
    EXPECT_EQ(usage_error([&] { (void)parse({"--quiet=1"}, metrics); }), "unknown option '--quiet=1'");
}

TEST(CommandLine, TheDefaultConfigIsFoundFromAnyDirectoryAndAGivenOneStaysRelativeToTheCwd)
{
    const auto cwd = std::filesystem::current_path();
    std::filesystem::current_path(std::filesystem::temp_directory_path());
    const auto line = parse({}, {});
    EXPECT_TRUE(line.config_path.empty());
    EXPECT_TRUE(std::filesystem::path(line.config_file()).is_absolute());
    ScenarioConfig config;
    EXPECT_NO_THROW(config = line.load());
    EXPECT_TRUE(config == load_config(std::string(SWARM_SOURCE_DIR) + "/config/default.yaml"));
    EXPECT_EQ(parse({"--config", "x.yaml"}, {}).config_file(), "x.yaml");
    std::filesystem::current_path(cwd);
}

TEST(CommandLine, RunToolGivesZeroForHelpTwoForAUsageErrorAndOneForAnyOtherError)
{
    EXPECT_EQ(run_tool("t", "usage: t\n", [] { return 5; }), 5);
    EXPECT_EQ(run_tool("t", "usage: t\n", []() -> int { throw HelpRequested{}; }), 0);
    EXPECT_EQ(run_tool("t", "usage: t\n", []() -> int { throw UsageError("bad"); }), 2);
    EXPECT_EQ(run_tool("t", "usage: t\n", []() -> int { throw std::runtime_error("broken"); }), 1);
    EXPECT_EQ(run_tool("t", "usage: t\n", []() -> int { throw ConfigError("x.yaml:1: seed: bad"); }), 1);
}

} // namespace
} // namespace swarm
