// The run records (common/record.hpp, node/robot/event_record.hpp, world/io/fire_record.hpp) are
// symmetric: every line a run writes decodes into its record and encodes back to the same bytes,
// so the reader reads exactly what the writer wrote. Checked on whole in-process runs: the
// paper's, one with an equivocating and a forging robot on the radio profile (dropped messages,
// equivocations, deeds, the network's losses), and one under glbs.ready_on: state.
#include "node/robot/event_record.hpp"
#include "run/sim/sim_run.hpp"
#include "run_fixture.hpp"
#include "world/io/fire_record.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace swarm::run::test {
namespace {

template <record::Record R> void expect_round_trip(const std::filesystem::path& file, std::set<std::string>& keys)
{
    const auto lines = read_lines(file);
    ASSERT_FALSE(lines.empty()) << file;
    for (const auto& line : lines) {
        const JsonValue v = parse_json(line);
        for (const auto& [key, value] : v.object)
            keys.insert(key);
        R r;
        ASSERT_NO_THROW(r = record::decode<R>(v)) << file << ": " << line;
        EXPECT_EQ(record::encode(r), line) << file;
    }
}

class Records : public RunsFixture {};

TEST_F(Records, EveryLineARunWritesDecodesAndEncodesBackToItsBytes)
{
    const std::vector<std::vector<std::string>> runs{
        {"clock.duration=120"},
        {"seed=7", "comm.profile=radio", "clock.duration=150",
         "byzantine=[{robot: 3, kind: equivocate}, {robot: 5, kind: forged_seal}]"},
        {"seed=2", "glbs.ready_on=state", "clock.duration=120"},
    };
    std::set<std::string> event_keys, fire_keys;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const auto config = scenario(runs[i]);
        const auto dir = run_dir("run" + std::to_string(i));
        sim::run_sim(config, dir);
        for (RobotId id = 0; id < static_cast<RobotId>(config.swarm.robots); ++id)
            expect_round_trip<robot::EventRecord>(dir.event_log(id), event_keys);
        expect_round_trip<world::FireLineRecord>(dir.fire_log(), fire_keys);
    }
    // The runs wrote most kinds of field, so the check covers them.
    for (const char* key : {"head", "sealed", "tx", "dropped", "net", "request", "report_at", "glbs", "switch_block",
                            "ready_block", "ready_state", "behaviour", "water", "byzantine", "equivocation", "final"})
        EXPECT_TRUE(event_keys.contains(key)) << "no line had \"" << key << "\"";
    EXPECT_TRUE(fire_keys.contains("fire_out"));
}

TEST(RecordSchema, ListsEveryFieldInTheOrderItIsWrittenWithNestedRecords)
{
    const auto fields = record::describe<robot::EventRecord>();
    ASSERT_GE(fields.size(), 4u);
    EXPECT_EQ(fields[0].key, "tick");
    EXPECT_EQ(fields[0].presence, "always");
    EXPECT_EQ(fields[1].key, "t_ms");
    EXPECT_EQ(fields[1].presence, "when set");
    const auto final = std::find_if(fields.begin(), fields.end(), [](const auto& f) { return f.key == "final"; });
    ASSERT_NE(final, fields.end());
    std::vector<std::string> keys;
    for (const auto& f : final->fields)
        keys.push_back(f.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"height", "head", "td", "address", "genesis", "fire"}));
}

} // namespace
} // namespace swarm::run::test
