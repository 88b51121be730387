// heads.txt (run/metrics/heads.hpp), each robot's final head from the last line of its event log:
// a finished node's final line, a node that stopped without one, a node killed mid-line, a
// missing log; and write_heads, which puts the text where RunDir says.
#include "common/file_error.hpp"
#include "run/metrics/heads.hpp"
#include "run/metrics/run_logs.hpp"
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarm::metrics {
namespace {

using run::test::read_file;
using Heads = run::test::RunsFixture;

const std::string head_hash = "0123456789abcdef" + std::string(48, 'e');

std::string final_line(int tick, int height)
{
    return "{\"tick\":" + std::to_string(tick) + ",\"final\":{\"height\":" + std::to_string(height) + ",\"head\":\"" +
           head_hash + "\",\"td\":" + std::to_string(2 * height) + ",\"address\":\"" + std::string(40, 'a') +
           "\",\"genesis\":\"" + std::string(64, 'd') + "\",\"fire\":null}}";
}

void write_log(const std::filesystem::path& path, const std::string& text)
{
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

TEST_F(Heads, EachRobotsLineNamesItsFinalHeadOrSaysItDidNotFinish)
{
    const auto dir = run_dir("run");
    const std::string event = "{\"tick\":3,\"t_ms\":300,\"in\":1,\"out\":0}";
    write_log(dir.event_log(0), event + "\n" + final_line(99, 12) + "\n");
    write_log(dir.event_log(1), event + "\n");                                // stopped without its final line
    write_log(dir.event_log(2), final_line(99, 12).substr(0, 40));            // killed while writing it
    write_log(dir.event_log(3), event + "\n{\"tick\":4,\"t_ms\":400,\"in\""); // killed mid-line
    // robot 4 left no log at all
    write_log(dir.event_log(5), final_line(7, 3)); // complete, though unterminated
    EXPECT_EQ(heads_text(dir, 6), "robot 0: height 12 head 0123456789abcdef\n"
                                  "robot 1: no final head (the node did not finish)\n"
                                  "robot 2: no final head (the node did not finish)\n"
                                  "robot 3: no final head (the node did not finish)\n"
                                  "robot 4: no final head (the node did not finish)\n"
                                  "robot 5: height 3 head 0123456789abcdef\n");
}

TEST_F(Heads, WriteHeadsPutsTheTextInHeadsTxtAndThrowsWhenItCannot)
{
    const auto dir = run_dir("run");
    std::filesystem::create_directories(dir.root());
    write_heads(dir, "robot 0: height 1 head 0123456789abcdef\n");
    EXPECT_EQ(read_file(dir.heads()), "robot 0: height 1 head 0123456789abcdef\n");
    EXPECT_THROW(write_heads(run_dir("missing"), "x\n"), FileError);
}

} // namespace
} // namespace swarm::metrics
