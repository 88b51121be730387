// The world's file edge fails with FileError, naming the file.
#include "world/io/fire_log.hpp"
#include "world/io/link_script_file.hpp"
#include "world/io/trace_writer.hpp"

#include <gtest/gtest.h>

#include <string>

namespace swarm::world {
namespace {

const std::string missing_dir = "/nonexistent-swarm-test-dir";

TEST(WorldFiles, ATraceFileThatCannotBeCreatedIsAFileErrorNamingIt)
{
    try {
        TraceWriter trace(missing_dir + "/trace.tsv");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot create trace file " + missing_dir + "/trace.tsv");
    }
}

TEST(WorldFiles, AFireLogThatCannotBeCreatedIsAFileErrorNamingIt)
{
    try {
        FireLog log(missing_dir + "/fire.jsonl");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot create fire log " + missing_dir + "/fire.jsonl");
    }
}

TEST(WorldFiles, ALinkScriptThatCannotBeOpenedIsAFileErrorNamingIt)
{
    try {
        (void)read_link_script(missing_dir + "/links.txt", 4);
        FAIL();
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), missing_dir + "/links.txt: cannot open");
    }
}

} // namespace
} // namespace swarm::world
