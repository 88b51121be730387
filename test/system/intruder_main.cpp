// swarm-intruder: a participant that tries to read and write every topic of a running swarm
// (test/system/security_test.sh). It knows the run's id and domain, and presents whatever
// identity it is given: none, one from another CA, or a robot's, with its own or forged
// permissions. It subscribes to every topic in every partition of the run and, every 10 ms,
// writes a hostile sample of every topic as robot --as-robot K: a final tick, readings and a
// command for K, a full link mask, a chain status from K to every robot. On TERM, or after
// --seconds, it prints what it managed, as one JSON object:
//   {"readers": R, "readers_refused": [...], "writers": W, "writers_refused": [...],
//    "matched_writers": M, "matched_readers": N, "samples_read": S, "samples_written": X}
// where matched_* are the most endpoints of the swarm its readers and writers matched at once.
#include "SwarmPubSubTypes.h"
#include "config/command_line.hpp"
#include "config/loader.hpp"
#include "msgs/participant.hpp"
#include "msgs/process.hpp"
#include "msgs/topics.hpp"
#include "run/identity.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace swarm;
namespace sdds = swarm::dds;

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GUID_t;

/// Whether the endpoint `handle` names belongs to another participant than `own` does: the
/// intruder's readers match its own writers, which says nothing about the swarm.
bool foreign(const fdds::InstanceHandle_t& handle, const GUID_t& own)
{
    GUID_t guid;
    eprosima::fastrtps::rtps::iHandle2GUID(guid, handle);
    return guid.guidPrefix != own.guidPrefix;
}

/// A reader that counts the samples and the writers of other participants.
template <class Msg> class CountingReader : public fdds::DataReaderListener {
public:
    explicit CountingReader(std::atomic<long>& read) : m_read(read) {}
    std::atomic<int> matched{0};

private:
    void on_data_available(fdds::DataReader* reader) override
    {
        Msg msg;
        fdds::SampleInfo info;
        while (reader->take_next_sample(&msg, &info) == ReturnCode_t::RETCODE_OK)
            if (info.valid_data && info.sample_identity.writer_guid().guidPrefix != reader->guid().guidPrefix)
                ++m_read;
    }
    void on_subscription_matched(fdds::DataReader* reader, const fdds::SubscriptionMatchedStatus& status) override
    {
        if (foreign(status.last_publication_handle, reader->guid()))
            matched += status.current_count_change;
    }
    std::atomic<long>& m_read;
};

/// A writer's listener that counts the readers of other participants.
class CountingWriter : public fdds::DataWriterListener {
public:
    std::atomic<int> matched{0};

private:
    void on_publication_matched(fdds::DataWriter* writer, const fdds::PublicationMatchedStatus& status) override
    {
        if (foreign(status.last_subscription_handle, writer->guid()))
            matched += status.current_count_change;
    }
};

/// One topic's reader and writer, or the fact that DDS refused them.
struct Endpoints {
    std::string topic;
    std::function<int()> matched_writers = [] { return 0; };
    std::function<int()> matched_readers = [] { return 0; };
    std::function<bool()> write = [] { return false; };
    bool reader_refused = false, writer_refused = false;
};

template <class Msg, class PubSub>
Endpoints endpoints(sdds::Participant& participant, const char* topic, const sdds::TopicQos& read_qos,
                    const sdds::TopicQos& write_qos, Msg sample, std::atomic<long>& read,
                    std::vector<std::shared_ptr<void>>& listeners)
{
    Endpoints e{.topic = topic};
    try {
        auto listener = std::make_shared<CountingReader<Msg>>(read);
        listeners.push_back(listener);
        participant.create_reader(participant.topic<PubSub>(topic), read_qos, listener.get());
        e.matched_writers = [listener] { return listener->matched.load(); };
    } catch (const sdds::DdsError&) {
        e.reader_refused = true;
    }
    try {
        auto listener = std::make_shared<CountingWriter>();
        listeners.push_back(listener);
        auto* writer = participant.create_writer(participant.topic<PubSub>(topic), write_qos, listener.get());
        e.matched_readers = [listener] { return listener->matched.load(); };
        e.write = [writer, sample]() mutable { return writer->write(&sample); };
    } catch (const sdds::DdsError&) {
        e.writer_refused = true;
    }
    return e;
}

int intrude(int argc, char** argv)
{
    const auto args = parse_command_line(
        argc, argv,
        CommandLineSpec{.options = {"--run-dir", "--security-dir", "--identity", "--as-robot", "--seconds"},
                        .scenario = false});
    const run::RunDir dir(args.required("--run-dir"));
    const auto config = load_config(dir.config().string());
    const int robots = config.swarm.robots;
    const auto k = static_cast<std::uint32_t>(args.integer("--as-robot", 0, robots - 1, 0));
    const double seconds = static_cast<double>(args.integer("--seconds", 1, 3600, 60));

    sdds::install_stop_handlers();
    auto scope = run::run_scope(config, dir);
    scope.security_dir = args.option("--security-dir", "");
    const sdds::ParticipantIds ids(robots);
    sdds::ParticipantOptions options{scope, "swarm-intruder", ids.intruder(), ids.probed(), ids.with_a_tool()};
    options.identity = args.option("--identity", "");
    std::vector<std::shared_ptr<void>> listeners; // outlive the participant, which deletes its entities
    sdds::Participant participant(options);

    std::atomic<long> read{0};
    const auto everywhere = sdds::TopicQos::per_robot_state(robots);
    const auto mine = sdds::TopicQos::robot_state(k);
    swarm_msgs::ClockTick tick;
    tick.tick(1'000'000);
    tick.final_tick(true);
    swarm_msgs::Sensors sensors;
    sensors.robot_id(k);
    sensors.pose().x(100.0);
    swarm_msgs::Links links;
    for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(robots); ++r) {
        swarm_msgs::RobotLinks l;
        l.robot_id(r);
        for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(robots); ++s)
            if (s != r)
                l.neighbours().push_back(s);
        links.adjacency().push_back(l);
    }
    swarm_msgs::Actuation actuation;
    actuation.robot_id(k);
    actuation.tick(0);
    actuation.left_speed(10.0);
    actuation.water(true);
    swarm_msgs::WorldState world;
    world.tick(1'000'000);
    swarm_msgs::ChainMessage chain;
    chain.sender(k);
    chain.kind(0); // a status

    std::vector<Endpoints> all;
    all.push_back(endpoints<swarm_msgs::ClockTick, swarm_msgs::ClockTickPubSubType>(
        participant, topics::tick, sdds::TopicQos{}, sdds::TopicQos{}, tick, read, listeners));
    all.push_back(endpoints<swarm_msgs::Sensors, swarm_msgs::SensorsPubSubType>(
        participant, topics::sensors, everywhere, mine, sensors, read, listeners));
    all.push_back(endpoints<swarm_msgs::Links, swarm_msgs::LinksPubSubType>(
        participant, topics::links, sdds::TopicQos{}, sdds::TopicQos{}, links, read, listeners));
    all.push_back(endpoints<swarm_msgs::Actuation, swarm_msgs::ActuationPubSubType>(
        participant, topics::actuation, everywhere, mine, actuation, read, listeners));
    all.push_back(endpoints<swarm_msgs::WorldState, swarm_msgs::WorldStatePubSubType>(
        participant, topics::world, sdds::TopicQos{}, sdds::TopicQos{}, world, read, listeners));
    all.push_back(endpoints<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType>(
        participant, topics::chain, sdds::TopicQos::chain_observer(), sdds::TopicQos::chain_from(k), chain, read,
        listeners));

    long written = 0;
    int matched_writers = 0, matched_readers = 0;
    const auto& stop = sdds::stop_requested();
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (std::uint32_t n = 0; !stop && std::chrono::steady_clock::now() < end; ++n) {
        int writers_now = 0, readers_now = 0;
        for (auto& e : all) {
            writers_now += e.matched_writers();
            readers_now += e.matched_readers();
        }
        matched_writers = std::max(matched_writers, writers_now);
        matched_readers = std::max(matched_readers, readers_now);
        chain.receiver(n % static_cast<std::uint32_t>(robots));
        chain.seq(n);
        for (auto& e : all)
            written += e.write() ? 1 : 0;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const auto list = [&](bool Endpoints::*refused) {
        std::string out;
        for (const auto& e : all)
            if (e.*refused)
                out += (out.empty() ? "\"" : ", \"") + e.topic + "\"";
        return "[" + out + "]";
    };
    const auto count = [&](bool Endpoints::*refused) {
        return std::count_if(all.begin(), all.end(), [&](const Endpoints& e) { return !(e.*refused); });
    };
    std::printf("{\"readers\": %ld, \"readers_refused\": %s, \"writers\": %ld, \"writers_refused\": %s, "
                "\"matched_writers\": %d, \"matched_readers\": %d, \"samples_read\": %ld, \"samples_written\": %ld}\n",
                static_cast<long>(count(&Endpoints::reader_refused)), list(&Endpoints::reader_refused).c_str(),
                static_cast<long>(count(&Endpoints::writer_refused)), list(&Endpoints::writer_refused).c_str(),
                matched_writers, matched_readers, read.load(), written);
    return 0;
}

constexpr const char* usage =
    "usage: swarm-intruder --run-dir DIR [--security-dir D --identity NAME] [--as-robot K] [--seconds S]\n"
    "  joins the running swarm of the run in DIR, with no DDS Security or with identity NAME of folder D\n"
    "  (D/ca.pem, D/governance.p7s, D/NAME.pem, D/NAME.key, D/NAME.permissions.p7s), reads every topic and\n"
    "  writes hostile samples of every topic as robot K (in [0, N), default 0) until TERM or S wall s (in\n"
    "  [1, 3600], default 60), then prints what it read, wrote and matched as JSON. Exit: 0 done, 1 error,\n"
    "  2 usage error.\n";

} // namespace

int main(int argc, char** argv)
{
    return swarm::run_tool("swarm-intruder", usage, [&] { return intrude(argc, argv); });
}
