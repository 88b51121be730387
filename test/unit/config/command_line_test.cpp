#include "config/command_line.hpp"

#include <gtest/gtest.h>

namespace swarm {
namespace {

CommandLine parse(std::vector<std::string> words, std::initializer_list<std::string_view> options)
{
    std::vector<char*> argv{const_cast<char*>("tool")};
    for (auto& w : words)
        argv.push_back(w.data());
    return parse_command_line(static_cast<int>(argv.size()), argv.data(), options);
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

} // namespace
} // namespace swarm
