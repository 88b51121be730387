// swarm-monitor VERB (--run-dir DIR | --domain D [--run-id ID] [--robots N]) [options]
// A passive participant, modelled on `ros2 topic` and `ros2 bag`: it joins a running swarm
// (loopback only) and reads; only `replay` writes, and only into the run it is pointed at.
// The lockstep barrier counts only the robots' acknowledgements, so attaching one never changes
// a run (system test Monitor.*). The verbs are in usage below.
#include "common/robot_io.hpp"
#include "config/command_line.hpp"
#include "config/fields.hpp"
#include "config/loader.hpp"
#include "msgs/process.hpp"
#include "run/identity.hpp"
#include "run/monitor/bag_info.hpp"
#include "run/monitor/chain_table.hpp"
#include "run/monitor/field.hpp"
#include "run/monitor/foxglove_protocol.hpp"
#include "run/monitor/foxglove_scene.hpp"
#include "run/monitor/rates.hpp"
#include "run/monitor/recording.hpp"
#include "run/monitor/topic_codec.hpp"
#include "run/monitor/topic_info.hpp"
#include "run/monitor/ws_server.hpp"
#include "swarm_idl_text.hpp"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>

namespace {

using namespace swarm;
using monitor::Sample;

constexpr const char* usage =
    "usage: swarm-monitor [VERB] (--run-dir DIR | --domain D [--run-id ID] [--robots N]) [options]\n"
    "  finds a run by its directory (its config.yaml and run-id), or by DDS domain: every run of\n"
    "  domain D, or the one whose id is ID, of up to N robots (default 16; it sizes discovery and\n"
    "  the readers of keyed topics, so it must cover the run). Verbs:\n"
    "    summary               one line per sim second: tick, behaviours, fire, chain traffic (the default)\n"
    "    list                  every topic seen on the domain: type, writers, readers\n"
    "    info TOPIC [-v]       its type and how many write and read it; -v: every endpoint, its\n"
    "                          participant, partitions and QoS (like ros2 topic info -v)\n"
    "    echo TOPIC [--robot K] [--count C | --once] [--field a.b]\n"
    "                          one JSON object per sample, every field decoded; --robot K: only\n"
    "                          samples from, to or about robot K (swarm/sensors, swarm/actuation,\n"
    "                          swarm/chain); --field: only that field (robots.0.pose.x)\n"
    "    hz [TOPIC...]         rate and the period's min, max and std dev per topic, every wall second\n"
    "    bw [TOPIC...]         bytes per second and sample sizes per topic, every wall second\n"
    "    chain                 a live table: robot, behaviour, head height and hash, forks, neighbours\n"
    "    record FILE [--count C]\n"
    "                          every sample of every topic into FILE, never overwritten: MCAP when\n"
    "                          FILE ends in .mcap (Foxglove opens it), else JSON lines\n"
    "    foxglove [--port P]   a Foxglove WebSocket server on 127.0.0.1:P (default 8765, 0: any free):\n"
    "                          every topic with its IDL, and /swarm/scene and /swarm/chain_heads in\n"
    "                          Foxglove's schemas (open ws://127.0.0.1:P in Foxglove)\n"
    "    bag-info FILE         what a recording holds: topics, types, counts, duration, run (no run needed)\n"
    "    replay FILE [--rate R] [--wait W]\n"
    "                          publishes FILE's samples again into the run pointed at, at R times\n"
    "                          the recorded pace (0: at once, else at least 0.001; default 1), after waiting up to W "
    "s\n"
    "                          (default 10) for a reader of every topic\n"
    "  summary, record and foxglove --matched-file M (with --run-dir): create M once every writer of the run\n"
    "  that the verb reads is matched (a world started with --start-when M holds its first tick until\n"
    "  then: launch/swarm.sh --start-when, --record).\n"
    "  A TOPIC may have a leading slash (/swarm/tick). --seconds S: stop after S wall s (0, the default:\n"
    "  at Ctrl-C; list: 5). Numbers: S, W, R in\n"
    "  [0, 1000000], C in [1, 1e12], K in [0, 999], N in [1, 1000]. Exit: 0 done, 1 error, 2 usage\n"
    "  error.\n";

/// hz and bw take up to this many topics: every topic of a run, and a few repeated.
constexpr std::size_t max_topics = 16;

const std::set<std::string, std::less<>> verbs = {"summary", "list",   "echo",   "hz",       "bw",      "info",
                                                  "chain",   "record", "replay", "bag-info", "foxglove"};

/// Which run the monitor joins, and how it sizes its discovery.
struct Target {
    swarm::dds::RunScope scope;
    int robots = 16;
    bool chain_via_world = false; ///< dds.chain: world: the run has no swarm/chain writers to wait for
    monitor::SceneShape shape;    ///< for foxglove's scene: the arena's walls only with --run-dir
};

/// `watching`: the verb waits for the run's samples, which a run that has ended never sends
/// (replay writes into a run's scope, which outlives it).
Target target_of(const CommandLine& args, bool watching)
{
    const bool by_dir = args.options.contains("--run-dir"), by_domain = args.options.contains("--domain");
    if (!by_dir && !by_domain)
        throw UsageError("which run? --run-dir DIR (one launch/swarm.sh started) or --domain D [--run-id ID]");
    if (by_dir && by_domain)
        throw UsageError("--run-dir and --domain both name a run: give one");
    Target t;
    if (by_dir) {
        if (args.options.contains("--run-id") || args.options.contains("--robots"))
            throw UsageError("--run-id and --robots go with --domain: a run directory names both");
        const run::RunDir dir(args.required("--run-dir"));
        // Its world writes world-summary.json when it ends: a verb on it would wait for nothing.
        if (watching && std::filesystem::exists(dir.world_summary()))
            throw std::runtime_error("run " + dir.root().string() + " has ended (its " +
                                     dir.world_summary().filename().string() +
                                     " is written): nothing to watch; bag-info and replay read a recording of it");
        const auto config = load_config(dir.config().string());
        t.scope = run::run_scope(config, dir);
        t.robots = config.swarm.robots;
        t.chain_via_world = config.dds.chain_via_world;
        t.shape = {config.robot.body_radius, config.arena.side() / 2};
        return t;
    }
    t.scope.domain = static_cast<int>(args.integer("--domain", 0, 232));
    t.scope.id = args.option("--run-id", "*"); // a partition pattern: every run of the domain
    t.scope.profile_file = dds_profile_path(ScenarioConfig{}.dds.profile).string();
    t.robots = static_cast<int>(args.integer("--robots", 1, config_fields::max_robots, 16));
    return t;
}

swarm::dds::ParticipantOptions monitor_options(const Target& t,
                                               eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr)
{
    const swarm::dds::ParticipantIds ids(t.robots);
    swarm::dds::ParticipantOptions o{t.scope, "swarm-monitor", ids.monitor(), ids.probed(), ids.with_a_tool()};
    o.listener = listener;
    o.identity = swarm::dds::monitor_identity;
    o.discovery = swarm::dds::ParticipantOptions::Discovery::observer; // list and echo see every endpoint
    // It reads every robot's samples on one shared-memory port, as the world does: a port sized
    // for one robot overflowed, and a dropped state sample was replaced before its repair.
    o.hosted_robots = t.robots;
    return o;
}

/// Samples from the listener threads, taken by the main loop.
class SampleQueue {
public:
    std::function<void(Sample&&)> sink()
    {
        return [this](Sample&& s) {
            // Stamped under the lock: receive threads push in turn, and a recording's `t` never goes back.
            std::lock_guard lock(m_mutex);
            s.at_s = swarm::dds::seconds_since(m_start);
            m_samples.push_back(std::move(s));
        };
    }
    std::deque<Sample> take()
    {
        std::lock_guard lock(m_mutex);
        return std::exchange(m_samples, {});
    }

private:
    std::mutex m_mutex;
    std::deque<Sample> m_samples;
    swarm::dds::WallClock::time_point m_start = swarm::dds::WallClock::now();
};

std::vector<std::unique_ptr<monitor::Subscription>> subscribe_all(swarm::dds::Participant& participant, int robots,
                                                                  SampleQueue& queue)
{
    std::vector<std::unique_ptr<monitor::Subscription>> subs;
    for (const auto& codec : monitor::codecs())
        subs.push_back(codec.subscribe(participant, robots, queue.sink()));
    return subs;
}

/// How long a reader that joined a running swarm may hear nothing of a topic written every tick
/// before it is created anew (dds::Reader::renew_if_silent): a few ticks of a slow big swarm.
constexpr double silent_reader_s = 2.0;

void renew_silent(const std::vector<std::unique_ptr<monitor::Subscription>>& subs)
{
    for (const auto& sub : subs)
        sub->renew_if_silent(silent_reader_s);
}

/// Runs `step` every 20 ms until Ctrl-C, `seconds` of wall time (0: no limit) or step() says done.
template <class Step> void loop(double seconds, Step step)
{
    const auto start = swarm::dds::WallClock::now();
    while (!swarm::dds::stop_requested() && (seconds <= 0 || swarm::dds::seconds_since(start) < seconds)) {
        if (step(swarm::dds::seconds_since(start)))
            return;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    step(swarm::dds::seconds_since(start));
}

/// --matched-file M: M is created once the monitor has matched every writer of the run that its
/// verb reads, so that a world started with --start-when M holds its first tick until then.
class MatchedGate {
public:
    MatchedGate(const Target& t, const CommandLine& args) : m_file(args.option("--matched-file")), m_robots(t.robots)
    {
        if (!m_file.empty() && !args.options.contains("--run-dir"))
            throw UsageError("--matched-file needs --run-dir: the run's config says how many writers it has");
    }
    /// Whether the world waits for this monitor: then it is there before the first sample, not a
    /// late joiner whose readers may need renewing.
    [[nodiscard]] bool gating() const { return !m_file.empty(); }
    /// Once `every_writer_matched()`, creates the file with the topics the verb reads, one a line:
    /// the world then also waits for its own writers of them to have matched this monitor (a
    /// reader's match comes before the writer's, and a volatile reader misses what is written
    /// in between). Written whole, then renamed, so that the world never reads half of it.
    template <class Matched> void open_if(Matched every_writer_matched, const std::vector<std::string>& topics)
    {
        if (m_file.empty() || !every_writer_matched())
            return;
        std::string lines;
        for (const auto& topic : topics)
            lines += topic + "\n";
        const std::string partial = m_file + ".partial";
        if (!(std::ofstream(partial) << lines) || std::rename(partial.c_str(), m_file.c_str()) != 0)
            throw std::runtime_error("cannot create " + m_file);
        std::fprintf(stderr, "swarm-monitor: matched every writer of the run (the world and %d robots)\n", m_robots);
        m_file.clear();
    }

private:
    std::string m_file;
    int m_robots = 0;
};

// ---- summary -------------------------------------------------------------------------------------

const char* kind_name(int k)
{
    static const char* names[] = {"status", "block", "tx", "get_blocks", "blocks", "attest?", "attested", "countdown"};
    return k >= 0 && k < static_cast<int>(std::size(names)) ? names[k] : "?";
}

int summary(const Target& t, const CommandLine& args, double seconds)
{
    MatchedGate gate(t, args);
    struct Seen {
        std::mutex mutex;
        std::optional<swarm_msgs::WorldState> world;
        std::uint64_t chain_messages = 0;
        std::map<int, std::uint64_t> chain_by_kind;
    } seen;
    swarm::dds::Participant participant(monitor_options(t));
    swarm::dds::Reader<swarm_msgs::WorldState, swarm_msgs::WorldStatePubSubType> world(
        participant, topics::world, swarm::dds::TopicQos{}, [&](swarm_msgs::WorldState&& w) {
            std::lock_guard lock(seen.mutex);
            seen.world = std::move(w);
        });
    swarm::dds::Reader<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType> chain(
        participant, topics::chain, swarm::dds::TopicQos::chain_observer(), [&](swarm_msgs::ChainMessage&& m) {
            std::lock_guard lock(seen.mutex);
            ++seen.chain_messages;
            ++seen.chain_by_kind[m.kind()];
        });
    std::uint64_t last_second = ~0ULL;
    loop(seconds, [&](double) {
        gate.open_if([&] { return world.matched() >= 1 && (t.chain_via_world || chain.matched() >= t.robots); },
                     {topics::world, topics::chain});
        if (!gate.gating())
            world.renew_if_silent(silent_reader_s);
        std::lock_guard lock(seen.mutex);
        if (!seen.world)
            return false;
        // The world's last sample is printed before leaving when the world goes away.
        const bool world_gone = world.matched() == 0;
        const auto second = static_cast<std::uint64_t>(seen.world->sim_time());
        if (second == last_second)
            return world_gone;
        last_second = second;
        std::map<std::string_view, int> behaviours;
        for (const auto& r : seen.world->robots())
            ++behaviours[r.alive() ? to_string(static_cast<Behaviour>(r.behaviour())) : "dead"];
        std::printf("tick %llu  t %.1f s  fire %s ", static_cast<unsigned long long>(seen.world->tick()),
                    seen.world->sim_time(), seen.world->fire().burning() ? "burning" : "out");
        for (const auto& [name, count] : behaviours)
            std::printf(" %.*s=%d", static_cast<int>(name.size()), name.data(), count);
        std::printf("  chain msgs %llu (", static_cast<unsigned long long>(seen.chain_messages));
        for (const auto& [kind, count] : seen.chain_by_kind)
            std::printf(" %s=%llu", kind_name(kind), static_cast<unsigned long long>(count));
        std::printf(" )\n");
        std::fflush(stdout);
        return world_gone;
    });
    return 0;
}

// ---- list ----------------------------------------------------------------------------------------

/// A QoS duration as `info` prints it: nothing for infinite.
std::optional<double> seconds_of(const eprosima::fastrtps::Duration_t& d)
{
    if (d == eprosima::fastrtps::c_TimeInfinite)
        return std::nullopt;
    return static_cast<double>(d.to_ns()) / 1e9;
}

/// What discovery told of one endpoint, in info's terms.
template <class Qos>
monitor::EndpointInfo endpoint_info(bool writer, const eprosima::fastrtps::rtps::GUID_t& guid, const Qos& qos)
{
    namespace f = eprosima::fastrtps;
    monitor::EndpointInfo e;
    e.writer = writer;
    std::ostringstream id;
    id << guid;
    e.gid = id.str();
    e.partitions = qos.m_partition.names();
    e.reliability = qos.m_reliability.kind == f::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT";
    switch (qos.m_durability.kind) {
    case f::VOLATILE_DURABILITY_QOS: e.durability = "VOLATILE"; break;
    case f::TRANSIENT_LOCAL_DURABILITY_QOS: e.durability = "TRANSIENT_LOCAL"; break;
    case f::TRANSIENT_DURABILITY_QOS: e.durability = "TRANSIENT"; break;
    case f::PERSISTENT_DURABILITY_QOS: e.durability = "PERSISTENT"; break;
    }
    switch (qos.m_liveliness.kind) {
    case f::AUTOMATIC_LIVELINESS_QOS: e.liveliness = "AUTOMATIC"; break;
    case f::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS: e.liveliness = "MANUAL_BY_PARTICIPANT"; break;
    case f::MANUAL_BY_TOPIC_LIVELINESS_QOS: e.liveliness = "MANUAL_BY_TOPIC"; break;
    }
    e.lease_s = seconds_of(qos.m_liveliness.lease_duration);
    e.deadline_s = seconds_of(qos.m_deadline.period);
    e.lifespan_s = seconds_of(qos.m_lifespan.duration);
    return e;
}

/// Every endpoint discovered on the domain, by topic, and the names of their participants.
class EndpointBook : public eprosima::fastdds::dds::DomainParticipantListener {
public:
    explicit EndpointBook(std::string run_partition) : m_run(std::move(run_partition)) {}
    void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                  eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override
    {
        std::lock_guard lock(m_mutex);
        m_participants[info.info.m_guid.guidPrefix] = info.info.m_participantName.to_string();
    }
    void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override
    {
        using S = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
        note(info.info.topicName().to_string(), info.info.typeName().to_string(),
             endpoint_info(true, info.info.guid(), info.info.m_qos),
             info.status == S::DISCOVERED_WRITER || info.status == S::CHANGED_QOS_WRITER);
    }
    void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                 eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override
    {
        using S = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
        note(info.info.topicName().to_string(), info.info.typeName().to_string(),
             endpoint_info(false, info.info.guid(), info.info.m_qos),
             info.status == S::DISCOVERED_READER || info.status == S::CHANGED_QOS_READER);
    }
    void print() const
    {
        std::lock_guard lock(m_mutex);
        std::printf("%-40s %-28s %7s %7s  %s\n", "topic", "type", "writers", "readers", "partitions");
        for (const auto& [topic, t] : m_topics) {
            std::set<std::string> all;
            std::size_t writers = 0;
            for (const auto& [gid, e] : t.endpoints) {
                all.insert(e.partitions.begin(), e.partitions.end());
                writers += e.writer ? 1 : 0;
            }
            std::string partitions;
            for (const auto& p : all)
                partitions += (partitions.empty() ? "" : " ") + p;
            std::printf("%-40s %-28s %7zu %7zu  %s\n", topic.c_str(), t.type.c_str(), writers,
                        t.endpoints.size() - writers, partitions.empty() ? "-" : partitions.c_str());
        }
        std::fflush(stdout);
    }
    /// The topic's endpoints, each with its participant's name; nothing when none was discovered.
    std::optional<monitor::TopicInfo> topic(const std::string& name) const
    {
        std::lock_guard lock(m_mutex);
        const auto it = m_topics.find(name);
        if (it == m_topics.end())
            return std::nullopt;
        monitor::TopicInfo info{name, it->second.type, {}};
        for (const auto& [gid, e] : it->second.endpoints) {
            info.endpoints.push_back(e);
            const auto owner = m_participants.find(e.guid_prefix);
            if (owner != m_participants.end())
                info.endpoints.back().participant = owner->second;
        }
        return info;
    }

private:
    struct Endpoint : monitor::EndpointInfo {
        eprosima::fastrtps::rtps::GuidPrefix_t guid_prefix;
    };
    struct Topic {
        std::string type;
        std::map<std::string, Endpoint> endpoints; ///< by GID
    };
    void note(const std::string& topic, const std::string& type, monitor::EndpointInfo&& e, bool present)
    {
        // The run's endpoints, and those without a partition (Fast DDS's statistics topics).
        const auto& partitions = e.partitions;
        const bool ours = partitions.empty() || std::any_of(partitions.begin(), partitions.end(), [&](const auto& p) {
                              return m_run == "swarm/*" || p == m_run || p.rfind(m_run + "/", 0) == 0;
                          });
        if (!ours)
            return;
        std::lock_guard lock(m_mutex);
        Topic& t = m_topics[topic];
        t.type = type;
        if (!present) {
            t.endpoints.erase(e.gid);
            return;
        }
        Endpoint endpoint{std::move(e), {}};
        std::istringstream(endpoint.gid.substr(0, endpoint.gid.find('|'))) >> endpoint.guid_prefix;
        t.endpoints[endpoint.gid] = std::move(endpoint);
    }
    std::string m_run;
    mutable std::mutex m_mutex;
    std::map<std::string, Topic> m_topics;
    std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> m_participants;
};

int list(const Target& t, double seconds)
{
    EndpointBook book("swarm/" + t.scope.id);
    swarm::dds::Participant participant(monitor_options(t, &book));
    loop(seconds > 0 ? seconds : 5.0, [](double) { return false; });
    book.print();
    return 0;
}

// ---- info ----------------------------------------------------------------------------------------

std::string topic_names()
{
    std::string names;
    for (const auto& c : monitor::codecs())
        names += (names.empty() ? "" : ", ") + c.topic;
    return names;
}

/// The one TOPIC of info and echo.
const monitor::TopicCodec* the_topic(const CommandLine& args, const std::string& verb)
{
    if (args.positionals.size() != 2)
        throw UsageError(verb + " needs one TOPIC (swarm-monitor list shows them)");
    const auto* codec = monitor::find_codec(args.positionals[1]);
    if (codec == nullptr)
        throw UsageError(verb + ": no topic '" + args.positionals[1] + "' in a run (" + topic_names() + ")");
    return codec;
}

int info(const Target& t, const CommandLine& args, double seconds)
{
    const auto* codec = the_topic(args, "info");
    EndpointBook book("swarm/" + t.scope.id);
    swarm::dds::Participant participant(monitor_options(t, &book));
    // Discovery keeps coming for a while: every writer of the run, or the end of --seconds (5).
    const auto expected = codec->per_robot ? t.robots : 1;
    loop(seconds > 0 ? seconds : 5.0, [&](double) {
        const auto found = book.topic(codec->topic);
        return found && std::count_if(found->endpoints.begin(), found->endpoints.end(),
                                      [](const auto& e) { return e.writer; }) >= expected;
    });
    // The monitor's own participant is not in the book: it does not discover itself.
    const auto found = book.topic(codec->topic);
    std::fputs(monitor::topic_info_text(found ? *found : monitor::TopicInfo{codec->topic, codec->type, {}},
                                        args.flags.contains("-v") || args.flags.contains("--verbose"))
                   .c_str(),
               stdout);
    return 0;
}

// ---- echo ----------------------------------------------------------------------------------------

/// How long echo waits for a writer of its topic before it says it has none yet.
constexpr double no_writer_s = 5.0;

int echo(const Target& t, const CommandLine& args, double seconds)
{
    const auto* codec = the_topic(args, "echo");
    std::optional<std::uint32_t> robot;
    if (args.options.contains("--robot")) {
        if (!codec->involves)
            throw UsageError(
                "echo --robot: " + codec->topic +
                " carries the whole swarm; --robot applies to swarm/sensors, swarm/actuation and swarm/chain");
        robot = static_cast<std::uint32_t>(args.integer("--robot", 0, config_fields::max_robots - 1));
    }
    if (args.flags.contains("--once") && args.options.contains("--count"))
        throw UsageError("echo: --once is --count 1: give one of them");
    const auto count =
        args.flags.contains("--once")
            ? std::uint64_t{1}
            : static_cast<std::uint64_t>(args.integer("--count", 1, 1'000'000'000'000LL, 1'000'000'000'000LL));
    const std::string field = args.option("--field");
    swarm::dds::Participant participant(monitor_options(t));
    SampleQueue queue;
    const auto sub = codec->subscribe(participant, t.robots, queue.sink());
    std::uint64_t printed = 0;
    bool told = false;
    loop(seconds, [&](double now) {
        sub->renew_if_silent(silent_reader_s);
        if (!told && now > no_writer_s && sub->matched() == 0) {
            std::fprintf(stderr, "swarm-monitor: no writer of %s in run %s on domain %d after %.0f s; still waiting\n",
                         codec->topic.c_str(), t.scope.id.c_str(), t.scope.domain, no_writer_s);
            told = true;
        }
        for (const auto& s : queue.take()) {
            if (printed == count)
                break;
            if (robot && !codec->involves(s.cdr, *robot))
                continue;
            auto json = codec->json(s.cdr);
            if (!json)
                continue;
            if (!field.empty()) {
                json = monitor::select_field(*json, field);
                if (!json)
                    throw UsageError("echo --field: " + codec->topic + " has no field '" + field + "' (" +
                                     *codec->json(s.cdr) + ")");
            }
            std::printf("%s\n", json->c_str());
            ++printed;
        }
        std::fflush(stdout);
        return printed == count;
    });
    return 0;
}

// ---- hz and bw -----------------------------------------------------------------------------------

/// The codecs of hz's and bw's TOPIC arguments, every topic without any.
std::vector<const monitor::TopicCodec*> topics_of(const CommandLine& args, const char* verb)
{
    std::vector<const monitor::TopicCodec*> out;
    for (std::size_t i = 1; i < args.positionals.size(); ++i) {
        const auto* codec = monitor::find_codec(args.positionals[i]);
        if (codec == nullptr)
            throw UsageError(std::string(verb) + ": no topic '" + args.positionals[i] + "' in a run (" + topic_names() +
                             ")");
        out.push_back(codec);
    }
    if (out.empty())
        for (const auto& codec : monitor::codecs())
            out.push_back(&codec);
    return out;
}

/// hz: the rate and the spread of the time between samples, as ros2 topic hz prints them; bw: the
/// bytes per second and the sizes, as ros2 topic bw. A line per topic every wall second, and the
/// totals at the end of --seconds.
int rates(const Target& t, const CommandLine& args, double seconds, bool bandwidth)
{
    const auto topics = topics_of(args, bandwidth ? "bw" : "hz");
    swarm::dds::Participant participant(monitor_options(t));
    SampleQueue queue;
    std::vector<std::unique_ptr<monitor::Subscription>> subs;
    for (const auto* codec : topics)
        subs.push_back(codec->subscribe(participant, t.robots, queue.sink()));
    std::map<const monitor::TopicCodec*, monitor::TopicRates> rates;
    const auto line = [&](const char* label, const monitor::TopicCodec& codec, const monitor::RateStats& s,
                          double span) {
        if (bandwidth) {
            std::printf("%s%-18s %10.1f B/s  %llu samples in %.1f s  size mean %.0f B min %zu B max %zu B\n", label,
                        codec.topic.c_str(), s.bytes_per_s, static_cast<unsigned long long>(s.samples), span,
                        s.mean_bytes, s.min_bytes, s.max_bytes);
        } else if (s.min_period_s) {
            std::printf("%s%-18s %8.2f Hz  %llu samples in %.1f s  period min %.4f s max %.4f s std dev %.5f s\n",
                        label, codec.topic.c_str(), s.rate_hz, static_cast<unsigned long long>(s.samples), span,
                        *s.min_period_s, *s.max_period_s, *s.std_dev_period_s);
        } else {
            std::printf("%s%-18s %8.2f Hz  %llu samples in %.1f s\n", label, codec.topic.c_str(), s.rate_hz,
                        static_cast<unsigned long long>(s.samples), span);
        }
    };
    double window_start = 0;
    loop(seconds, [&](double now) {
        renew_silent(subs);
        for (const auto& s : queue.take())
            rates[s.codec].add(s.at_s, s.cdr.size());
        if (now - window_start >= 1.0) {
            for (const auto* codec : topics)
                line("", *codec, rates[codec].window(now - window_start), now - window_start);
            std::fflush(stdout);
            window_start = now;
        }
        return false;
    });
    if (seconds > 0) {
        for (const auto* codec : topics)
            line("total ", *codec, rates[codec].total(seconds), seconds);
        std::fflush(stdout);
    }
    return 0;
}

// ---- chain ---------------------------------------------------------------------------------------

int chain(const Target& t, double seconds)
{
    std::mutex mutex;
    monitor::ChainTable table;
    swarm::dds::Participant participant(monitor_options(t));
    swarm::dds::Reader<swarm_msgs::WorldState, swarm_msgs::WorldStatePubSubType> world(
        participant, topics::world, swarm::dds::TopicQos{}, [&](swarm_msgs::WorldState&& w) {
            std::lock_guard lock(mutex);
            table.on_world(w);
        });
    swarm::dds::Reader<swarm_msgs::Links, swarm_msgs::LinksPubSubType> links(
        participant, topics::links, swarm::dds::TopicQos{}, [&](swarm_msgs::Links&& l) {
            std::lock_guard lock(mutex);
            table.on_links(l);
        });
    swarm::dds::Reader<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType> messages(
        participant, topics::chain, swarm::dds::TopicQos::chain_observer(), [&](swarm_msgs::ChainMessage&& m) {
            std::lock_guard lock(mutex);
            table.on_chain(m);
        });
    // On a terminal the table is redrawn in place; on a pipe each second's table follows the last.
    const bool terminal = ::isatty(STDOUT_FILENO) == 1;
    double shown = -1;
    loop(seconds, [&](double now) {
        const bool last = seconds > 0 && now >= seconds; // loop()'s call at the end: the final table
        if (now - shown < 1.0 && !last)
            return false;
        shown = now;
        world.renew_if_silent(silent_reader_s);
        links.renew_if_silent(silent_reader_s);
        std::lock_guard lock(mutex);
        std::printf("%s%s%s", terminal ? "\033[H\033[2J" : "", table.render().c_str(), terminal ? "" : "\n");
        std::fflush(stdout);
        return false;
    });
    return 0;
}

// ---- record and replay ---------------------------------------------------------------------------

/// Whether each subscription has matched every writer a run of `robots` has of its topic: the
/// world's, and one per robot of a robot's topic.
std::vector<std::string> all_topics()
{
    std::vector<std::string> out;
    for (const auto& codec : monitor::codecs())
        out.push_back(codec.topic);
    return out;
}

bool every_writer_matched(const std::vector<std::unique_ptr<monitor::Subscription>>& subs, const Target& t)
{
    for (std::size_t i = 0; i < subs.size(); ++i) {
        if (t.chain_via_world && monitor::codecs()[i].topic == topics::chain)
            continue; // the world relays the chain inside the robot-state topics
        if (subs[i]->matched() < (monitor::codecs()[i].per_robot ? t.robots : 1))
            return false;
    }
    return true;
}

// ---- foxglove ------------------------------------------------------------------------------------

/// swarm-monitor foxglove: a Foxglove WebSocket server on the loopback. It offers every topic of
/// the run with its IDL, sends the samples each client subscribed to, and adds the swarm in
/// Foxglove's own schemas: /swarm/scene (foxglove.SceneUpdate) and /swarm/chain_heads.
int foxglove(const Target& t, const CommandLine& args, double seconds)
{
    const auto port = static_cast<std::uint16_t>(args.integer("--port", 0, 65535, 8765));
    MatchedGate gate(t, args);
    std::vector<monitor::FoxgloveChannel> channels;
    for (const auto& codec : monitor::codecs())
        channels.push_back({static_cast<std::uint32_t>(channels.size() + 1), "/" + codec.topic, "cdr", codec.type,
                            "omgidl", msgs::swarm_idl});
    const auto scene_id = static_cast<std::uint32_t>(channels.size() + 1);
    channels.push_back(
        {scene_id, "/swarm/scene", "json", "foxglove.SceneUpdate", "jsonschema", monitor::scene_update_schema});
    const auto heads_id = scene_id + 1;
    channels.push_back(
        {heads_id, "/swarm/chain_heads", "json", "swarm.ChainHeads", "jsonschema", monitor::chain_heads_schema});

    std::mutex mutex; // the subscriptions: the server's thread writes them, the main loop reads them
    monitor::FoxgloveSubscriptions subscriptions;
    std::unique_ptr<monitor::WsServer> server;
    monitor::WsServer::Handlers handlers;
    handlers.opened = [&](monitor::WsServer::Client client) {
        server->send_text(client, monitor::server_info("swarm-monitor " + t.scope.id, t.scope.id));
        server->send_text(client, monitor::advertise(channels));
    };
    handlers.closed = [&](monitor::WsServer::Client client) {
        std::lock_guard lock(mutex);
        subscriptions.forget(client);
    };
    handlers.text = [&](monitor::WsServer::Client client, const std::string& text) {
        std::optional<std::string> refused;
        {
            std::lock_guard lock(mutex);
            refused = subscriptions.on_text(client, text, channels);
        }
        if (refused)
            server->send_text(client, monitor::status(2, *refused));
    };
    server = std::make_unique<monitor::WsServer>(port, monitor::foxglove_subprotocol, handlers);
    std::fprintf(stderr, "swarm-monitor: Foxglove bridge on ws://127.0.0.1:%u (%zu channels)\n",
                 static_cast<unsigned>(server->port()), channels.size());

    swarm::dds::Participant participant(monitor_options(t));
    SampleQueue queue;
    const auto subs = subscribe_all(participant, t.robots, queue);
    monitor::ChainTable table;
    std::optional<swarm_msgs::Links> links;
    const auto send = [&](std::uint32_t channel, const std::string& payload, std::uint64_t ns) {
        std::vector<std::pair<monitor::WsServer::Client, std::uint32_t>> to;
        {
            std::lock_guard lock(mutex);
            to = subscriptions.of(channel);
        }
        for (const auto& [client, subscription] : to)
            server->send_binary(client, monitor::message_data(subscription, ns, payload));
    };
    const auto wall_ns = [] {
        return static_cast<std::uint64_t>(
            std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
                .count());
    };
    loop(seconds, [&](double) {
        gate.open_if([&] { return every_writer_matched(subs, t); }, all_topics());
        if (!gate.gating())
            renew_silent(subs);
        for (const auto& s : queue.take()) {
            const auto ns = wall_ns();
            const auto index = static_cast<std::uint32_t>(s.codec - monitor::codecs().data());
            send(index + 1, std::string(s.cdr.begin(), s.cdr.end()), ns);
            if (s.codec->topic == topics::links) {
                swarm_msgs::Links l;
                if (monitor::detail::deserialize<swarm_msgs::LinksPubSubType>(s.cdr, l))
                    links = std::move(l);
            } else if (s.codec->topic == topics::chain) {
                swarm_msgs::ChainMessage m;
                if (monitor::detail::deserialize<swarm_msgs::ChainMessagePubSubType>(s.cdr, m))
                    table.on_chain(m);
            } else if (s.codec->topic == topics::world) {
                swarm_msgs::WorldState w;
                if (!monitor::detail::deserialize<swarm_msgs::WorldStatePubSubType>(s.cdr, w))
                    continue;
                table.on_world(w);
                send(scene_id, monitor::scene_update(w, links ? &*links : nullptr, t.shape, ns), ns);
                send(heads_id, monitor::chain_heads(w.tick(), table.heights(), w.robots().size()), ns);
            }
        }
        return false;
    });
    return 0;
}

int record(const Target& t, const CommandLine& args, double seconds)
{
    if (args.positionals.size() != 2)
        throw UsageError("record needs one FILE");
    const auto count = static_cast<std::uint64_t>(args.integer("--count", 1, 1'000'000'000'000LL, 1'000'000'000'000LL));
    MatchedGate gate(t, args);
    const auto file = monitor::create_recording(args.positionals[1], t.scope.id, t.scope.domain);
    swarm::dds::Participant participant(monitor_options(t));
    SampleQueue queue;
    const auto subs = subscribe_all(participant, t.robots, queue);
    double chunked = 0;
    // A recording ends where replay's bound on `t` is, so that every one replays.
    loop(seconds > 0 ? seconds : monitor::max_recording_s, [&](double now) {
        gate.open_if([&] { return every_writer_matched(subs, t); }, all_topics());
        if (!gate.gating())
            renew_silent(subs);
        for (const auto& s : queue.take()) {
            if (file->samples() == count)
                break;
            file->add(s.at_s, s);
        }
        if (now - chunked >= 1.0) {
            file->chunk();
            chunked = now;
        }
        return file->samples() == count;
    });
    std::fprintf(stderr, "swarm-monitor: recorded %llu samples into %s\n",
                 static_cast<unsigned long long>(file->samples()), args.positionals[1].c_str());
    return 0;
}

int bag_info(const CommandLine& args)
{
    if (args.positionals.size() != 2)
        throw UsageError("bag-info needs one FILE");
    const std::string& path = args.positionals[1];
    const auto recording = monitor::read_recording(path);
    std::error_code error;
    const auto bytes = std::filesystem::file_size(path, error);
    std::fputs(monitor::bag_info(path, error ? 0 : bytes, recording).c_str(), stdout);
    return 0;
}

int replay(const Target& t, const CommandLine& args, double seconds)
{
    if (args.positionals.size() != 2)
        throw UsageError("replay needs one FILE");
    const double rate = args.number("--rate", 0.0, 1e6, 1.0);
    if (rate > 0 && rate < 1e-3)
        throw UsageError("--rate " + std::to_string(rate) +
                         ": 0 (at once) or at least 0.001: slower would pace a "
                         "recording's " +
                         std::to_string(static_cast<long long>(monitor::max_recording_s)) + " s over years");
    const double wait = args.number("--wait", 0.0, 1e6, 10.0);
    if (t.scope.id == "*")
        throw UsageError("replay writes into one run: --run-id ID (or --run-dir DIR)");
    const auto recording = monitor::read_recording(args.positionals[1]);
    swarm::dds::Participant participant(monitor_options(t));
    std::map<std::string, std::unique_ptr<monitor::Republisher>> out; // by topic
    for (const auto& s : recording.samples) {
        auto& r = out[s.codec->topic];
        if (!r)
            r = s.codec->republisher(participant, t.robots);
        (void)r->prepare(s.cdr);
    }
    // Readers that match a writer after its samples went out get only its last one per instance.
    const auto unmatched = [&] {
        std::string names;
        for (const auto& [topic, r] : out)
            if (r->matched() == 0)
                names += (names.empty() ? "" : ", ") + topic;
        return names;
    };
    loop(wait, [&](double) { return unmatched().empty(); });
    if (const auto missing = unmatched(); !missing.empty())
        std::fprintf(stderr, "swarm-monitor: after %.0f s no reader of %s: replaying anyway\n", wait, missing.c_str());
    std::uint64_t sent = 0, refused = 0;
    std::size_t next = 0;
    loop(seconds, [&](double now) {
        for (; next < recording.samples.size(); ++next) {
            const auto& s = recording.samples[next];
            if (rate > 0 && s.t / rate > now)
                return false;
            (out[s.codec->topic]->publish(s.cdr) ? sent : refused) += 1;
        }
        return true;
    });
    for (auto& [topic, r] : out)
        r->flush(5.0);
    std::fprintf(stderr, "swarm-monitor: replayed %llu of %zu samples into run %s on domain %d (%llu refused)\n",
                 static_cast<unsigned long long>(sent), recording.samples.size(), t.scope.id.c_str(), t.scope.domain,
                 static_cast<unsigned long long>(refused));
    return refused == 0 && sent == recording.samples.size() ? 0 : 1;
}

} // namespace

int main(int argc, char** argv)
{
    // The monitor takes the run's own scenario: --config and --set are not among its options.
    // Unlike the swarm's processes, the monitor deletes its participant at its end: it comes and
    // goes while a swarm runs, and one that left without a goodbye stayed a reader the swarm kept
    // writing to until its lease ran out (docs/decisions.md, issue 24).
    return run_tool("swarm-monitor", usage, [&] {
        const auto args = parse_command_line(
            argc, argv,
            CommandLineSpec{.options = {"--run-dir", "--domain", "--run-id", "--robots", "--seconds", "--robot",
                                        "--count", "--rate", "--wait", "--matched-file", "--field", "--port"},
                            .flags = {"--once", "-v", "--verbose"},
                            .max_positionals = 1 + max_topics,
                            .scenario = false});
        const std::string verb = args.positionals.empty() ? "summary" : args.positionals[0];
        if (!verbs.contains(verb))
            throw UsageError("no verb '" + verb +
                             "': summary, list, info, echo, hz, bw, chain, record, replay, bag-info or foxglove");
        if (verb == "bag-info")
            return bag_info(args); // a file, not a run
        const bool takes_topics = verb == "hz" || verb == "bw";
        const bool takes_one = verb == "echo" || verb == "info" || verb == "record" || verb == "replay";
        if (!takes_topics && !takes_one && args.positionals.size() > 1)
            throw UsageError(verb + " takes no argument ('" + args.positionals[1] + "')");
        if (takes_one && args.positionals.size() > 2)
            throw UsageError(verb + " takes one argument ('" + args.positionals[2] + "' is a second)");
        if (verb != "echo" && (args.flags.contains("--once") || args.options.contains("--field")))
            throw UsageError("--once and --field go with echo");
        if (verb != "info" && (args.flags.contains("-v") || args.flags.contains("--verbose")))
            throw UsageError("-v goes with info");
        if (verb != "summary" && verb != "record" && verb != "foxglove" && args.options.contains("--matched-file"))
            throw UsageError("--matched-file goes with summary, record and foxglove");
        const double seconds = args.number("--seconds", 0.0, 1e6, 0.0);
        const Target t = target_of(args, verb != "replay");
        swarm::dds::install_stop_handlers();
        if (verb == "list")
            return list(t, seconds);
        if (verb == "echo")
            return echo(t, args, seconds);
        if (verb == "info")
            return info(t, args, seconds);
        if (verb == "foxglove")
            return foxglove(t, args, seconds);
        if (verb == "hz" || verb == "bw")
            return rates(t, args, seconds, verb == "bw");
        if (verb == "chain")
            return chain(t, seconds);
        if (verb == "record")
            return record(t, args, seconds);
        if (verb == "replay")
            return replay(t, args, seconds);
        return summary(t, args, seconds);
    });
}
