// Progress: the follower reads only complete lines as files grow, names each milestone once with
// the earliest robot, and the printer's pipe form prints a status line per tenth of the duration.
#include "run/progress/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace {

using namespace swarm;
using namespace swarm::progress;

struct TempRun {
    TempRun() : root(std::filesystem::temp_directory_path() / ("progress-test." + std::to_string(::getpid())))
    {
        std::filesystem::remove_all(root);
        std::filesystem::create_directories(root / "events");
    }
    ~TempRun() { std::filesystem::remove_all(root); }
    void append(const std::filesystem::path& file, const std::string& text) const
    {
        std::ofstream(root / file, std::ios::app) << text;
    }
    std::filesystem::path root;
};

TEST(Progress, FollowsGrowingFilesAndNamesEachMilestoneOnceWithTheEarliestRobot)
{
    const TempRun run;
    const run::RunDir dir(run.root);
    RunFollower follower(dir, 2, 0.1);
    EXPECT_TRUE(follower.poll().empty()); // no file yet
    run.append("trace.tsv", "tick\trobot\tx\ty\ttheta\tbehaviour\n0\t0\t0\t0\t0\tdetect_fire\n9\t1\t0\t0\t0\tdet");
    run.append("events/node-0.jsonl", "{\"tick\":9,\"t_ms\":900,\"in\":0,\"out\":0,\"glbs\":[\"fire_known\"]}\n");
    run.append("events/node-1.jsonl", "{\"tick\":4,\"t_ms\":400,\"request\":[\"report_fire\"]}\n"
                                      "{\"tick\":7,\"glbs\":[\"fire_known\"]}\n{\"tick\":8,\"glbs\":[\"arr");
    auto m = follower.poll();
    EXPECT_DOUBLE_EQ(follower.sim_time(), 0.1); // tick 9's line is not complete yet
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].what, "fire reported (t_a1)");
    EXPECT_EQ(m[0].robot, 1u);
    EXPECT_EQ(m[1].what, "the fire is on the chain");
    EXPECT_EQ(m[1].robot, 1u); // robot 1 at 0.7 s, before robot 0 at 0.9 s
    EXPECT_NEAR(m[1].t, 0.7, 1e-9);

    run.append("trace.tsv", "ect_fire\n");
    run.append("events/node-1.jsonl", "ived\"]}\n{\"tick\":20,\"glbs\":[\"fire_known\"]}\n");
    run.append("fire.jsonl", "{\"tick\":30,\"fire_out\":true,\"shooters\":[1,0]}\n");
    m = follower.poll();
    EXPECT_DOUBLE_EQ(follower.sim_time(), 1.0);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].what, "arrived at the fire");
    EXPECT_EQ(m[1].what, "fire out");
    EXPECT_EQ(m[1].robot, 1u);
}

TEST(Progress, StatusLineGivesRateAndEta)
{
    EXPECT_EQ(status_line(30, 90, 10), "t 30.0 / 90.0 s  3.0x real time  ETA 20 s");
    EXPECT_EQ(status_line(0, 90, 0), "t 0.0 / 90.0 s");
}

TEST(Progress, AFollowerThatFirstSawTheRunPastZeroCountsTheRateFromThere)
{
    // Its first look found 5.7 s of sim time: that took no wall time of its watching.
    EXPECT_EQ(status_line(5.7, 30, 0.0, 5.7), "t 5.7 / 30.0 s");
    EXPECT_EQ(status_line(25.7, 30, 2.0, 5.7), "t 25.7 / 30.0 s  10.0x real time  ETA 0 s");
}

TEST(Progress, OnAPipeThePrinterWritesPlainLinesATenthOfTheDurationApart)
{
    char* text = nullptr;
    std::size_t size = 0;
    std::FILE* out = ::open_memstream(&text, &size);
    ProgressPrinter printer(out, false, "x: ", 100);
    printer.update(5, 1, {});
    printer.update(10, 2, {Milestone{3, 2, "fire reported (t_a1)"}});
    printer.update(15, 3, {});
    printer.update(35, 4, {});
    printer.finish();
    std::fclose(out);
    const std::string s(text, size);
    std::free(text);
    EXPECT_EQ(s, "x: t 3.0 s  fire reported (t_a1), first robot 2\n"
                 "x: t 10.0 / 100.0 s  5.0x real time  ETA 18 s\n"
                 "x: t 35.0 / 100.0 s  8.8x real time  ETA 7 s\n");
}

} // namespace
