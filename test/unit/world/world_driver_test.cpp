// The world's side of a tick (world/drive/world_driver.hpp), over a transport the test plays and
// a clock it moves: lockstep takes every answer at once, realtime waits for each tick's deadline
// on the clock and takes the newest answers; the trace holds the poses before the move, with the
// behaviour each robot last reported.
#include "world/drive/world_driver.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace swarm::world {
namespace {

using namespace std::chrono_literals;

/// Time moves only when the driver sleeps.
class ManualClock final : public Clock {
public:
    time_point now() const override { return m_now; }
    void sleep_until(time_point t) override { m_now = std::max(m_now, t); }

private:
    time_point m_now{};
};

/// Robots that drive forward and report `answer_behaviour`; records when and how each tick's
/// answers were taken.
class ScriptedTransport final : public WorldTransport {
public:
    explicit ScriptedTransport(const Clock& clock) : m_clock(clock) {}

    void publish(const World& world, const std::vector<Behaviour>&) override
    {
        if (!m_start)
            m_start = m_clock.now();
        published.push_back(world.tick());
    }
    Answers await_answers(World& world, RunSummary&) override { return take(world, "lockstep"); }
    Answers newest_answers(World& world, RunSummary&) override { return take(world, "realtime"); }

    std::vector<Tick> published;
    std::vector<std::string> how;
    std::vector<double> taken_at_s; ///< on the clock, since the first publish
    Behaviour answer_behaviour = Behaviour::navigate_to_fire;

private:
    Answers take(World& world, const char* mode)
    {
        how.emplace_back(mode);
        taken_at_s.push_back(std::chrono::duration<double>(m_clock.now() - *m_start).count());
        Answers answers(world.robot_count());
        for (auto& a : answers)
            a = Actuation{0.05, 0.05, false, answer_behaviour};
        answers.back().reset(); // the last robot never answers
        return answers;
    }

    const Clock& m_clock;
    std::optional<Clock::time_point> m_start;
};

ScenarioConfig scene()
{
    ScenarioConfig config;
    config.swarm.robots = 3;
    config.arena.area = 4.0;
    config.clock.tick = 0.1;
    config.clock.duration = 1.0;
    return config;
}

/// A world of scene() driven in `mode` over the scripted transport and a manual clock, writing
/// into a directory of the test's own.
class WorldDriverTest : public ::testing::Test {
protected:
    WorldDriverTest()
        : m_dir(std::filesystem::temp_directory_path() /
                ("swarm-unit-world-driver-" + std::to_string(getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name()))
    {
        std::filesystem::create_directories(m_dir);
    }
    ~WorldDriverTest() override { std::filesystem::remove_all(m_dir); }

    std::string path(const char* name) const { return (m_dir / name).string(); }

    struct Rig {
        Rig(ClockMode mode, const std::string& trace_path, const std::string& fire_path)
            : world(config), trace(trace_path), fire_log(fire_path), transport(clock),
              driver(config, mode, world, trace, fire_log, clock)
        {
        }
        ScenarioConfig config = scene();
        World world;
        TraceWriter trace;
        FireLog fire_log;
        ManualClock clock;
        ScriptedTransport transport;
        WorldDriver driver;
    };
    Rig rig(ClockMode mode) const { return Rig(mode, path("trace.tsv"), path("fire.jsonl")); }

private:
    std::filesystem::path m_dir;
};

TEST_F(WorldDriverTest, RealtimeTakesEachTicksNewestAnswersAtItsDeadlineOnTheClock)
{
    auto r = rig(ClockMode::realtime);
    const auto& summary = r.driver.run(r.transport);

    EXPECT_EQ(summary.ticks, 10u);
    ASSERT_EQ(r.transport.how.size(), 10u);
    for (std::size_t k = 0; k < 10; ++k) {
        EXPECT_EQ(r.transport.how[k], "realtime") << "tick " << k;
        // Had realtime run lockstep, the clock would never have moved.
        EXPECT_NEAR(r.transport.taken_at_s[k], 0.1 * static_cast<double>(k + 1), 1e-9) << "tick " << k;
    }
    EXPECT_NEAR(summary.wall_seconds, 1.0, 1e-9) << "ten ticks of 0.1 s on the clock";
}

TEST_F(WorldDriverTest, LockstepTakesEveryAnswerAtOnceWithoutWaitingOnTheClock)
{
    auto r = rig(ClockMode::lockstep);
    r.driver.run(r.transport);

    EXPECT_EQ(r.transport.published, (std::vector<Tick>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    ASSERT_EQ(r.transport.how.size(), 10u);
    for (std::size_t k = 0; k < 10; ++k) {
        EXPECT_EQ(r.transport.how[k], "lockstep");
        EXPECT_EQ(r.transport.taken_at_s[k], 0.0) << "tick " << k;
    }
}

TEST_F(WorldDriverTest, TheTraceHoldsThePoseBeforeTheMoveAndTheLastReportedBehaviour)
{
    Pose start;
    {
        auto r = rig(ClockMode::lockstep);
        start = r.world.pose(0);
        ASSERT_TRUE(r.driver.tick(r.transport));
        EXPECT_NE(r.world.pose(0), start) << "robot 0 drove";
        EXPECT_EQ(r.driver.behaviour()[0], Behaviour::navigate_to_fire);
        EXPECT_EQ(r.driver.behaviour()[2], Behaviour::detect_fire) << "robot 2 never answered";
    }
    std::ifstream in(path("trace.tsv"));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    ASSERT_EQ(lines.size(), 4u) << "a header and one row per robot";
    char x[32];
    std::snprintf(x, sizeof x, "%.6f", start.x);
    EXPECT_EQ(lines[1].rfind("0\t0\t" + std::string(x) + "\t", 0), 0u) << lines[1];
    EXPECT_NE(lines[1].find("navigate_to_fire"), std::string::npos) << lines[1];
    EXPECT_NE(lines[3].find("detect_fire"), std::string::npos) << lines[3];
}

} // namespace
} // namespace swarm::world
