#include "world/dds/world_summary.hpp"

#include <gtest/gtest.h>

namespace swarm::world {
namespace {

// The expected texts are what swarm-world's ostream wrote before the codec.
TEST(WorldSummary, IsTheTextTheOstreamWroteByteForByte)
{
    RunSummary s;
    s.ticks = 3000;
    s.acknowledged = {3000, 2999, 18446744073709551615ull};
    s.dead = {1, 4294967295u};
    s.died_at = {1200, 2500};
    s.invalid_actuations = 7;
    s.wall_seconds = 12.345678;
    s.interrupted = true;
    EXPECT_EQ(summary_json(s), "{\"ticks\":3000,\"acknowledged\":[3000,2999,18446744073709551615],\"dead\":[1,"
                               "4294967295],\"died_at\":[1200,2500],\"invalid_actuations\":7,\"wall_seconds\":12.3457,"
                               "\"interrupted\":true}\n");
    EXPECT_EQ(summary_json(RunSummary{}), "{\"ticks\":0,\"acknowledged\":[],\"dead\":[],\"died_at\":[],"
                                          "\"invalid_actuations\":0,\"wall_seconds\":0,\"interrupted\":false}\n");
}

TEST(WorldSummary, WallSecondsKeepSixSignificantDigits)
{
    const std::pair<double, const char*> cases[] = {{0.5, "0.5"},
                                                    {100.0, "100"},
                                                    {1234567.0, "1.23457e+06"},
                                                    {1e-7, "1e-07"},
                                                    {0.000123456789, "0.000123457"},
                                                    {59.99999999, "60"},
                                                    {3e21, "3e+21"}};
    for (const auto& [seconds, text] : cases) {
        RunSummary s;
        s.wall_seconds = seconds;
        EXPECT_EQ(summary_json(s), std::string("{\"ticks\":0,\"acknowledged\":[],\"dead\":[],\"died_at\":[],"
                                               "\"invalid_actuations\":0,\"wall_seconds\":") +
                                       text + ",\"interrupted\":false}\n");
    }
}

TEST(WorldSummary, RestartsAreListedOnlyWhenANodeRestarted)
{
    RunSummary s;
    s.ticks = 900;
    s.acknowledged = {900, 900};
    s.restarts = {{1, 478}, {0, 600}};
    EXPECT_EQ(summary_json(s), "{\"ticks\":900,\"acknowledged\":[900,900],\"dead\":[],\"died_at\":[],"
                               "\"restarts\":[{\"robot\":1,\"tick\":478},{\"robot\":0,\"tick\":600}],"
                               "\"invalid_actuations\":0,\"wall_seconds\":0,\"interrupted\":false}\n");
    s.restarts.clear();
    EXPECT_EQ(summary_json(s).find("restarts"), std::string::npos) << "a run without one keeps its bytes";
}

} // namespace
} // namespace swarm::world
