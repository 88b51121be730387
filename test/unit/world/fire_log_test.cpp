#include "world/io/fire_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace swarm::world {
namespace {

// The expected text is what the printf-built log had, byte for byte.
TEST(FireLog, WritesALineForTheWaterAndOneWhenTheFireGoesOut)
{
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("fire_log_test_" + std::to_string(::getpid()) + ".jsonl");
    {
        FireLog log(path.string());
        log.write({50, {3}, {}, false});
        // Robot 7 started within fire.shot_window before: a shooter, not of this tick's water.
        log.write({18446744073709551615ull, {0, 1, 4294967295u}, {0, 4294967295u}, true, {7, 0, 4294967295u}});
    }
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    std::filesystem::remove(path);
    EXPECT_EQ(text.str(), "{\"tick\":50,\"water_on\":[3],\"at_patch\":[]}\n"
                          "{\"tick\":18446744073709551615,\"water_on\":[0,1,4294967295],\"at_patch\":[0,4294967295]}\n"
                          "{\"tick\":18446744073709551615,\"fire_out\":true,\"shooters\":[7,0,4294967295]}\n");
}

} // namespace
} // namespace swarm::world
