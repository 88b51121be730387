// swarm-monitor's MCAP recordings: what record writes reads back sample for sample, with the
// schema and channel layout Foxglove needs; a killed recorder keeps what it chunked; a file that
// is not a swarm recording is refused naming the message; bag-info lays it out as ros2 bag info.
#include "common/file_error.hpp"
#include "run/monitor/bag_info.hpp"
#include "run/monitor/mcap_recording.hpp"

#include <gtest/gtest.h>
#include <mcap/reader.hpp>
#include <mcap/writer.hpp>

#include <filesystem>
#include <string_view>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using namespace swarm;
using namespace swarm::monitor;

struct TempFile {
    explicit TempFile(const std::string& name)
        : path(std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "." + name))
    {
        std::filesystem::remove(path);
    }
    ~TempFile() { std::filesystem::remove(path); }
    std::string string() const { return path.string(); }
    std::filesystem::path path;
};

Sample tick_sample(std::uint64_t n)
{
    swarm_msgs::ClockTick tick;
    tick.tick(n);
    tick.alive({true, false, true});
    return Sample{find_codec("swarm/tick"), detail::serialize<swarm_msgs::ClockTickPubSubType>(tick)};
}

Sample chain_sample(std::uint32_t sender)
{
    swarm_msgs::ChainMessage message;
    message.sender(sender);
    return Sample{find_codec("swarm/chain"), detail::serialize<swarm_msgs::ChainMessagePubSubType>(message)};
}

TEST(McapRecording, ReadsBackEverySampleWithItsTopicTimeAndRun)
{
    const TempFile path("round.mcap");
    {
        const auto w = create_recording(path.string(), "00000000000000aa", 9);
        w->add(0.5, tick_sample(42));
        w->add(1.25, chain_sample(3));
        w->add(1.25, tick_sample(43));
        EXPECT_EQ(w->samples(), 3u);
    }
    ASSERT_TRUE(is_mcap(path.string())) << "a name ending in .mcap makes an MCAP file";
    const auto r = read_recording(path.string());
    EXPECT_EQ(r.format, "mcap");
    EXPECT_EQ(r.run, "00000000000000aa");
    EXPECT_EQ(r.domain, 9);
    ASSERT_TRUE(r.start_ns.has_value());
    ASSERT_EQ(r.samples.size(), 3u);
    EXPECT_EQ(r.samples[0].codec->topic, "swarm/tick");
    EXPECT_EQ(r.samples[1].codec->topic, "swarm/chain");
    EXPECT_NEAR(r.samples[0].t, 0.5, 1e-9);
    EXPECT_NEAR(r.samples[2].t, 1.25, 1e-9);
    EXPECT_EQ(r.samples[0].cdr, tick_sample(42).cdr);
    EXPECT_EQ(r.samples[1].cdr, chain_sample(3).cdr);
}

TEST(McapRecording, HasTheSchemasChannelsAndIndexesFoxgloveReads)
{
    const TempFile path("layout.mcap");
    {
        McapRecordingWriter w(path.string(), "00000000000000aa", 9);
        w.add(0.0, tick_sample(1));
        w.add(0.1, tick_sample(2));
        w.add(0.2, chain_sample(5));
    }
    mcap::McapReader reader;
    ASSERT_TRUE(reader.open(path.string()).ok());
    ASSERT_TRUE(reader.readSummary(mcap::ReadSummaryMethod::NoFallbackScan).ok()) << "the file has its summary";
    std::map<std::string, std::string> type_of; // channel topic -> schema name
    for (const auto& [id, channel] : reader.channels()) {
        EXPECT_EQ(channel->messageEncoding, "cdr");
        const auto schema = reader.schema(channel->schemaId);
        ASSERT_NE(schema, nullptr);
        EXPECT_EQ(schema->encoding, "omgidl");
        const std::string_view idl(reinterpret_cast<const char*>(schema->data.data()), schema->data.size());
        EXPECT_NE(idl.find("module swarm_msgs"), std::string_view::npos) << "the schema is msgs/Swarm.idl";
        type_of[channel->topic] = schema->name;
    }
    EXPECT_EQ(type_of, (std::map<std::string, std::string>{{"/swarm/chain", "swarm_msgs::ChainMessage"},
                                                           {"/swarm/tick", "swarm_msgs::ClockTick"}}));
    ASSERT_TRUE(reader.statistics().has_value());
    EXPECT_EQ(reader.statistics()->messageCount, 3u);
    EXPECT_FALSE(reader.chunkIndexes().empty()) << "chunk indexes let readers seek";
    std::uint32_t sequence = 0;
    for (const auto& view : reader.readMessages()) {
        if (view.channel->topic == "/swarm/tick") {
            EXPECT_EQ(view.message.sequence, sequence++);
        }
    }
    EXPECT_EQ(reader.metadataIndexes().count("swarm_run"), 1u);
}

TEST(McapRecording, IsNeverOverwritten)
{
    const TempFile path("exists.mcap");
    {
        McapRecordingWriter w(path.string(), "*", 1);
    }
    EXPECT_THROW(McapRecordingWriter(path.string(), "*", 1), FileError);
}

TEST(McapRecording, AKilledRecorderKeepsWhatItChunked)
{
    const TempFile path("killed.mcap");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // No destructor runs: the file has no summary and no footer, as after a SIGKILL.
        auto* w = new McapRecordingWriter(path.string(), "00000000000000aa", 2);
        w->add(0.0, tick_sample(1));
        w->add(0.5, tick_sample(2));
        w->chunk();
        w->add(0.9, tick_sample(3));
        ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    const auto r = read_recording(path.string());
    ASSERT_EQ(r.samples.size(), 2u) << "the chunked samples, not the one after";
    EXPECT_EQ(r.run, "00000000000000aa");
    EXPECT_EQ(r.samples[1].cdr, tick_sample(2).cdr);
}

/// An MCAP file made with the library itself: one channel `topic` with `data` as its message.
void write_foreign(const std::string& path, const std::string& topic, const std::string& encoding, const Bytes& data)
{
    mcap::McapWriter writer;
    mcap::McapWriterOptions options("");
    options.compression = mcap::Compression::None;
    ASSERT_TRUE(writer.open(path, options).ok());
    mcap::Schema schema("swarm_msgs::ClockTick", "omgidl", std::string_view("module swarm_msgs {};"));
    writer.addSchema(schema);
    mcap::Channel channel(topic, encoding, schema.id);
    writer.addChannel(channel);
    mcap::Message message;
    message.channelId = channel.id;
    message.logTime = message.publishTime = 1'000'000'000;
    message.data = reinterpret_cast<const std::byte*>(data.data());
    message.dataSize = data.size();
    ASSERT_TRUE(writer.write(message).ok());
    writer.close();
}

TEST(McapRecording, RefusesWhatIsNotASwarmRecordingNamingTheMessage)
{
    const TempFile path("foreign.mcap");
    const auto expect_refused = [&](const std::string& topic, const std::string& encoding, const Bytes& data,
                                    const std::string& reason) {
        std::filesystem::remove(path.path);
        write_foreign(path.string(), topic, encoding, data);
        try {
            (void)read_recording(path.string());
            ADD_FAILURE() << "accepted " << topic;
        } catch (const FileError& e) {
            EXPECT_EQ(std::string(e.what()), path.string() + ": message 1 (" + topic + "): " + reason);
        }
    };
    expect_refused("/camera/image", "cdr", tick_sample(1).cdr, "no topic /camera/image in a swarm run");
    expect_refused("/swarm/tick", "json", tick_sample(1).cdr, "message encoding json, not cdr");
    expect_refused("/swarm/tick", "cdr", Bytes{0, 1, 0, 0, 9}, "not a sample of swarm/tick");
    // Without swarm_run metadata a recording begins at its first message.
    std::filesystem::remove(path.path);
    write_foreign(path.string(), "swarm/tick", "cdr", tick_sample(4).cdr);
    const auto r = read_recording(path.string());
    ASSERT_EQ(r.samples.size(), 1u);
    EXPECT_EQ(r.samples[0].t, 0.0);
    EXPECT_EQ(r.start_ns, 1'000'000'000u);
}

TEST(BagInfo, ListsTopicsTypesCountsDurationAndTheRunAsRos2BagInfoDoes)
{
    Recording r;
    r.format = "mcap";
    r.run = "00000000000000aa";
    r.domain = 9;
    r.start_ns = 1'766'640'600'000'000'000u; // Dec 25 2025 05:30:00 UTC
    r.samples = {{0.0, find_codec("swarm/tick"), {}},
                 {0.25, find_codec("swarm/chain"), {}},
                 {1.5, find_codec("swarm/tick"), {}}};
    EXPECT_EQ(bag_info("run.mcap", 2048, r),
              "Files:             run.mcap\n"
              "Bag size:          2.0 KiB\n"
              "Storage id:        mcap\n"
              "Duration:          1.500s\n"
              "Start:             Dec 25 2025 05:30:00.000 UTC (1766640600.000000000)\n"
              "End:               Dec 25 2025 05:30:01.500 UTC (1766640601.500000000)\n"
              "Messages:          3\n"
              "Run:               00000000000000aa (domain 9)\n"
              "Topic information: Topic: /swarm/tick | Type: swarm_msgs::ClockTick | Count: 2 | Serialization "
              "Format: cdr\n"
              "                   Topic: /swarm/chain | Type: swarm_msgs::ChainMessage | Count: 1 | Serialization "
              "Format: cdr\n");
    r.format = "jsonl";
    r.start_ns.reset();
    const auto text = bag_info("run.rec", 100, r);
    EXPECT_NE(text.find("Storage id:        swarm-monitor JSON lines\n"), std::string::npos);
    EXPECT_EQ(text.find("Start:"), std::string::npos) << "JSON lines keep no wall time";
}

} // namespace
