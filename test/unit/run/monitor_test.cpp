// swarm-monitor's pure parts: a recording reads back what was written, refuses what is not one,
// and the chain table shows each robot's head and the forks it saw.
#include "common/file_error.hpp"
#include "common/hex.hpp"
#include "node/dds/chain_convert.hpp"
#include "run/monitor/chain_table.hpp"
#include "run/monitor/recording.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using namespace swarm;
using namespace swarm::monitor;

/// A path in the temporary directory, removed when the test ends.
struct TempFile {
    explicit TempFile(const std::string& name)
        : path(std::filesystem::temp_directory_path() / (name + "." + std::to_string(::getpid())))
    {
        std::filesystem::remove(path);
    }
    ~TempFile() { std::filesystem::remove(path); }
    std::string string() const { return path.string(); }
    std::filesystem::path path;
};

TEST(Recording, ReadsBackEverySampleWithItsTopicAndTime)
{
    const TempFile path("round.rec");
    swarm_msgs::ClockTick tick;
    tick.tick(42);
    tick.alive({true, true});
    swarm_msgs::ChainMessage message;
    message.sender(1);
    message.kind(0);
    {
        RecordingWriter w(path.string(), "00000000000000aa", 9);
        w.add(0.5, Sample{find_codec("swarm/tick"), detail::serialize<swarm_msgs::ClockTickPubSubType>(tick)});
        w.add(1.25, Sample{find_codec("swarm/chain"), detail::serialize<swarm_msgs::ChainMessagePubSubType>(message)});
        EXPECT_EQ(w.samples(), 2u);
    }
    const auto r = read_recording(path.string());
    EXPECT_EQ(r.run, "00000000000000aa");
    EXPECT_EQ(r.domain, 9);
    ASSERT_EQ(r.samples.size(), 2u);
    EXPECT_EQ(r.samples[0].codec->topic, "swarm/tick");
    EXPECT_DOUBLE_EQ(r.samples[1].t, 1.25);
    swarm_msgs::ClockTick back;
    ASSERT_TRUE(detail::deserialize<swarm_msgs::ClockTickPubSubType>(r.samples[0].cdr, back));
    EXPECT_EQ(back, tick);
    EXPECT_NE(r.samples[1].codec->json(r.samples[1].cdr)->find("\"sender\":1"), std::string::npos);
}

TEST(Recording, IsNeverOverwritten)
{
    const TempFile path("twice.rec");
    {
        RecordingWriter w(path.string(), "*", 1);
    }
    EXPECT_THROW(RecordingWriter(path.string(), "*", 1), FileError);
}

TEST(Recording, RefusesALineThatIsNotASampleNamingTheLine)
{
    const TempFile path("bad.rec");
    const auto expect_refused = [&](const std::string& text, const std::string& reason) {
        std::ofstream(path.path) << text;
        try {
            (void)read_recording(path.string());
            ADD_FAILURE() << "accepted: " << text;
        } catch (const FileError& e) {
            EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
        }
    };
    const std::string header = "{\"swarm_recording\":1,\"run\":\"*\",\"domain\":3}\n";
    expect_refused("", "empty");
    expect_refused("{\"swarm_recording\":2,\"run\":\"*\",\"domain\":3}\n", ":1: not a swarm-monitor recording");
    expect_refused(header + "{\"t\":0,\"topic\":\"swarm/nope\",\"cdr\":\"00\"}\n", ":2: no topic swarm/nope");
    expect_refused(header + "{\"t\":0,\"topic\":\"swarm/tick\",\"cdr\":\"0g\"}\n", ":2: \"cdr\" is not a sample");
    expect_refused(header + "{\"t\":0,\"topic\":\"swarm/tick\",\"cdr\":\"0001\"}\n", ":2: \"cdr\" is not a sample");
    expect_refused(header + "not json\n", ":2: not JSON");
}

TEST(Recording, RefusesATimeThatWouldHoldTheReplayOrRunBackwards)
{
    const TempFile path("times.rec");
    swarm_msgs::ClockTick tick;
    const auto cdr = detail::serialize<swarm_msgs::ClockTickPubSubType>(tick);
    const auto line = [&](const std::string& t) {
        return "{\"t\":" + t + ",\"topic\":\"swarm/tick\",\"cdr\":\"" + to_hex(cdr.data(), cdr.size()) + "\"}\n";
    };
    const std::string header = "{\"swarm_recording\":1,\"run\":\"*\",\"domain\":3}\n";
    const auto refusal = [&](const std::string& text) -> std::string {
        std::ofstream(path.path) << text;
        try {
            (void)read_recording(path.string());
        } catch (const FileError& e) {
            return e.what();
        }
        return "(accepted)";
    };
    EXPECT_EQ(refusal(header + line("1e12")),
              path.string() + ":2: \"t\" 1e+12 is not a time within a recording (0 to 1e+06 s)");
    EXPECT_EQ(refusal(header + line("-5")),
              path.string() + ":2: \"t\" -5 is not a time within a recording (0 to 1e+06 s)");
    EXPECT_EQ(refusal(header + line("2") + line("1.5")),
              path.string() + ":3: \"t\" 1.5 is before the previous sample's 2: a recording keeps the order samples "
                              "arrived in");
    EXPECT_EQ(refusal(header + line("0") + line("0") + line("1000000")), "(accepted)");
}

TEST(Recording, RefusesBytesBeyondTheSample)
{
    // A decoder stops where the type ends: a megabyte of zeros decodes as a sensors sample of
    // zeros, and a real sample with bytes after it as that sample.
    swarm_msgs::ClockTick tick;
    tick.tick(7);
    auto cdr = detail::serialize<swarm_msgs::ClockTickPubSubType>(tick);
    swarm_msgs::ClockTick back;
    ASSERT_TRUE(detail::deserialize<swarm_msgs::ClockTickPubSubType>(cdr, back));
    cdr.push_back(0);
    EXPECT_FALSE(detail::deserialize<swarm_msgs::ClockTickPubSubType>(cdr, back));
    const Bytes zeros(1 << 20, 0);
    for (const auto& codec : codecs())
        EXPECT_FALSE(codec.json(zeros)) << codec.topic;
}

sync::ChainMessage status(RobotId sender, std::uint64_t height, std::uint8_t head)
{
    sync::Status s;
    s.height = height;
    s.head[0] = head;
    return sync::ChainMessage{.sender = sender, .receiver = 0, .tick = 1, .seq = 0, .payload = s};
}

TEST(ChainTable, ShowsEachRobotsHeadBehaviourNeighboursAndForks)
{
    ChainTable table;
    swarm_msgs::WorldState world;
    world.tick(30);
    world.robots().resize(2);
    world.robots()[0].id(0);
    world.robots()[0].alive(true);
    world.robots()[1].id(1);
    world.robots()[1].alive(true);
    world.robots()[1].behaviour(static_cast<std::uint8_t>(Behaviour::navigate_to_fire));
    table.on_world(world);
    swarm_msgs::Links links;
    links.adjacency().resize(2);
    links.adjacency()[0].robot_id(0);
    links.adjacency()[0].neighbours({1});
    links.adjacency()[1].robot_id(1);
    links.adjacency()[1].neighbours({0});
    table.on_links(links);
    // Robot 1 announces two heads at height 3: it switched branches there.
    table.on_chain(node::to_msg(status(1, 3, 0xaa)));
    table.on_chain(node::to_msg(status(1, 3, 0xbb)));
    table.on_chain(node::to_msg(status(0, 2, 0xcc)));
    swarm_msgs::ChainMessage bad;
    bad.kind(9);
    table.on_chain(bad);

    const std::string text = table.render();
    EXPECT_NE(text.find("tick 30"), std::string::npos) << text;
    EXPECT_NE(text.find("    0  detect_fire            2  cc000000      0  1"), std::string::npos) << text;
    EXPECT_NE(text.find("    1  navigate_to_fire       3  bb000000      1  0"), std::string::npos) << text;
    EXPECT_NE(text.find("swarm: 1 heights with two blocks or more, 4 chain messages (1 malformed)"), std::string::npos)
        << text;
}

} // namespace
