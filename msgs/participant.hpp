#pragma once
// The DDS edge every process shares: a loopback-only participant, the project's QoS, and small
// typed reader/writer wrappers whose listeners only convert-free enqueue (the main loop does work).
#include "msgs/keyed_type.hpp"
#include "msgs/participant_ids.hpp"
#include "msgs/run_scope.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::dds {

namespace fdds = eprosima::fastdds::dds;

/// A failure to build a DDS entity: only at construction, turned into one message by main.
class DdsError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ParticipantOptions {
    RunScope run;
    std::string name = "swarm";
    /// One of ParticipantIds; -1 lets Fast DDS choose. A port that another run holds (a shared
    /// domain) moves to the next free participant id's, still probed.
    int participant_id = -1;
    /// Unicast discovery probes 127.0.0.1 for participant ids 0..max_participant_id.
    int max_participant_id = 16;
    /// How many participants the run has (world and nodes): shared memory is used only when
    /// /dev/shm has room for all of theirs, else this participant goes UDP-only (and says so).
    int run_participants = 1;
    /// Robots whose endpoints this participant holds (the world: every robot's; a packed node
    /// process: its own). Its shared-memory segment and port queue grow with them.
    int hosted_robots = 1;
    /// Told of every endpoint discovered on the domain (swarm-monitor list); may be null.
    fdds::DomainParticipantListener* listener = nullptr;
    /// Under DDS Security, whose certificate, key and permissions this participant presents:
    /// security_identity(), e.g. "robot-3" (files NAME.pem, NAME.key, NAME.permissions.p7s).
    std::string identity{};
    /// Under dds.discovery: server, what this participant is to the run's discovery server.
    enum class Discovery {
        member,   ///< a client: told of the participants and the endpoints its own match
        server,   ///< the server itself (the world)
        observer, ///< a super-client, told of every endpoint (swarm-monitor)
    };
    Discovery discovery = Discovery::member;
};

/// The identities launch/security.sh makes: one per robot, the world's and a read-only monitor's.
std::string robot_identity(std::uint32_t robot);
inline constexpr const char* world_identity = "world";
inline constexpr const char* monitor_identity = "monitor";

/// How a topic keeps and delivers samples. Every topic here is reliable; state topics keep the
/// last sample per instance for late joiners.
struct TopicQos {
    int depth = 1;         ///< KEEP_LAST depth per instance
    int max_instances = 1; ///< keyed topics: one instance per robot
    bool transient_local = true;
    /// A DDS partition: entities match only within one. Addressing a sample to one robot by
    /// partition costs nothing per sample, but each addressee needs an endpoint of its own; a
    /// chain reader's addressee filter (msgs/addressee_filter.hpp) costs a 4-byte read per
    /// sample and reader, on a fixed set of endpoints.
    std::string partition;
    /// How often a writer with unacknowledged samples heartbeats: to every matched reader, and
    /// readers acknowledge only then. A lost sample is repaired within it, so a lockstep tick
    /// whose sample was lost stalls that long; no sample carries a heartbeat of its own (every
    /// sample of a full KEEP_LAST history did, and every reader answered each one: issue 25).
    double heartbeat_s = 1.0;
    /// > 0: readers never acknowledge (their heartbeats are final, answered only by a reader that
    /// misses a sample), and the writer takes a sample as delivered after this many seconds.
    double positive_acks_for_s = 0;

    // The project's non-default QoS, by what they carry (TopicQos{} is a state topic: the clock,
    // the link mask, the world state, a robot's actuation).

    /// State that concerns one robot alone, in that robot's partition: the readings addressed to
    /// it, and its own actuation (which DDS Security lets it alone write).
    static TopicQos robot_state(std::uint32_t robot);
    /// Every robot's state of one keyed topic, for an observer: one instance per robot, in
    /// every robot's partition.
    static TopicQos per_robot_state(int robots);
    /// A robot's chain messages to any robot, in the sender's partition. Transient-local with a
    /// deep history: a neighbour's reader may match this writer after its first samples to it.
    static TopicQos chain_from(std::uint32_t sender);
    /// A robot's chain inbox: every sender's partition, read through the addressee filter.
    static TopicQos chain_inbox();
    /// Every robot's chain messages, for a passive observer: volatile, so that it counts the
    /// traffic from when it joined rather than each writer's retained history.
    static TopicQos chain_observer();
};

/// What a TopicQos makes of a Fast DDS writer's or reader's QoS (Participant::create_writer and
/// create_reader apply them to their publisher's or subscriber's defaults).
void apply_writer_qos(fdds::DataWriterQos& wq, const TopicQos& qos);
void apply_reader_qos(fdds::DataReaderQos& rq, const TopicQos& qos);

/// The partition, within a run, that holds what robot `id` alone receives (its sensors) or
/// sends (its chain messages).
std::string robot_partition(std::uint32_t id);
/// A partition pattern that matches every robot_partition().
inline constexpr const char* every_robot_partition = "robot/*";

/// A domain participant that never leaves this machine: shared memory (when /dev/shm has room)
/// plus UDPv4 bound to 127.0.0.1, and unicast discovery on loopback (multicast on `lo` is off
/// on most hosts).
class Participant {
public:
    explicit Participant(const ParticipantOptions& options);
    ~Participant();
    int domain() const { return m_domain; }
    /// Under dds.discovery: server, what this participant is to the server and where it is, e.g.
    /// "CLIENT of 127.0.0.1:12010"; empty under simple discovery.
    const std::string& discovery() const { return m_discovery; }
    Participant(const Participant&) = delete;
    Participant& operator=(const Participant&) = delete;

    /// The topic `name` of type PubSub (registered on first use).
    template <class PubSub> fdds::Topic* topic(const std::string& name)
    {
        std::lock_guard lock(m_mutex);
        PubSub probe;
        const std::string type_name = probe.getName();
        if (m_participant->find_type(type_name).empty()) {
            fdds::TypeSupport type(new KeyLocked<PubSub>());
            // Discovery carries no TypeObject or TypeInformation: with them, every participant
            // built a DynamicType for every endpoint it discovered, the largest share of a node's
            // CPU at 84 processes (perf, docs/decisions.md); and other vendors refuse the
            // type-information parameter (docs/decisions.md, "Seeing a swarm"). Types match by name, as in DDS before
            // XTypes.
            type->auto_fill_type_object(false);
            type->auto_fill_type_information(false);
            if (type.register_type(m_participant) != ReturnCode_t::RETCODE_OK)
                throw DdsError("cannot register type " + type_name);
        }
        return find_or_create_topic(name, type_name);
    }
    /// The topic `name`, filtered to the samples addressed to `robot` (msgs/addressee_filter.hpp).
    template <class PubSub> fdds::TopicDescription* addressed_to(const std::string& name, std::uint32_t robot)
    {
        return addressed_to(topic<PubSub>(name), robot);
    }

    fdds::DataWriter* create_writer(fdds::Topic* topic, const TopicQos& qos, fdds::DataWriterListener* listener);
    fdds::DataReader* create_reader(fdds::TopicDescription* topic, const TopicQos& qos,
                                    fdds::DataReaderListener* listener);
    /// Deleting an entity before its listener dies keeps callbacks off freed memory.
    void delete_writer(fdds::DataWriter* writer);
    void delete_reader(fdds::DataReader* reader);

private:
    fdds::Topic* find_or_create_topic(const std::string& name, const std::string& type_name);
    fdds::TopicDescription* addressed_to(fdds::Topic* related, std::uint32_t robot);
    /// `partition` ("" or "robot/K") within this participant's run.
    std::string scoped(const std::string& partition) const;
    fdds::Publisher* publisher(const std::string& partition);
    fdds::Subscriber* subscriber(const std::string& partition);

    std::string m_run_partition;
    int m_domain;
    std::string m_discovery;
    /// Several robots' nodes share one participant (one thread each) and create writers as
    /// they meet neighbours: entity creation and deletion, and the maps below, are serialised.
    mutable std::recursive_mutex m_mutex;
    fdds::DomainParticipant* m_participant = nullptr;
    std::map<std::string, fdds::Publisher*> m_publishers;   ///< by partition
    std::map<std::string, fdds::Subscriber*> m_subscribers; ///< by partition
};

/// A typed writer that counts its matched readers.
template <class Msg, class PubSub> class Writer : private fdds::DataWriterListener {
public:
    Writer(Participant& participant, const std::string& topic_name, const TopicQos& qos)
        : m_participant(participant), m_topic(topic_name)
    {
        m_writer = participant.create_writer(participant.topic<PubSub>(topic_name), qos, this);
    }
    ~Writer() override { m_participant.delete_writer(m_writer); }
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;
    /// False when DDS refused the sample (e.g. a reliable history still full after its blocking
    /// time): the caller decides what a lost sample means for its protocol.
    [[nodiscard]] bool write(const Msg& msg) { return m_writer->write(const_cast<Msg*>(&msg)); }
    /// Writes `msg` where the protocol above already handles a sample that never arrives (a
    /// node's barrier gives up on it, the world declares a silent node dead): a refusal is only
    /// said on stderr, "<who>: tick T: DDS refused a sample on <topic>", to name such a stall's cause.
    /// One attempt: a time-out here meant a writer's lock held by a thread that waited for a send
    /// buffer, which the growing pool (participant.cpp) ended; 50 packed 168-robot runs without a
    /// retry refused no write (docs/decisions.md, issue 25).
    /// True when DDS took the sample.
    bool send(const Msg& msg, std::string_view who, std::uint64_t tick)
    {
        const ReturnCode_t code = m_writer->write(const_cast<Msg*>(&msg), fdds::HANDLE_NIL);
        if (code != ReturnCode_t::RETCODE_OK)
            std::fprintf(stderr, "%.*s: tick %llu: DDS refused a sample on %s (return code %d)\n",
                         static_cast<int>(who.size()), who.data(), static_cast<unsigned long long>(tick),
                         m_topic.c_str(), static_cast<int>(code()));
        return code == ReturnCode_t::RETCODE_OK;
    }
    int matched() const { return m_matched.load(); }
    /// Waits until every matched reader has every sample, or the timeout passes.
    bool flush(double timeout_s)
    {
        return m_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) ==
               ReturnCode_t::RETCODE_OK;
    }

private:
    void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override
    {
        m_matched = status.current_count;
    }
    Participant& m_participant;
    std::string m_topic;
    std::atomic<int> m_matched{0};
    fdds::DataWriter* m_writer = nullptr;
};

/// A typed reader that hands each valid sample to `on_sample` from the listener thread. The
/// callback must only enqueue. `on_matched` sees the number of matched writers after a change.
template <class Msg, class PubSub> class Reader : private fdds::DataReaderListener {
public:
    using SampleFn = std::function<void(Msg&&)>;
    using MatchedFn = std::function<void(int)>;

    Reader(Participant& participant, fdds::TopicDescription* topic, const TopicQos& qos, SampleFn on_sample,
           MatchedFn on_matched = {})
        : m_participant(participant), m_topic(topic), m_qos(qos), m_on_sample(std::move(on_sample)),
          m_on_matched(std::move(on_matched))
    {
        m_reader = participant.create_reader(topic, qos, this);
    }
    ~Reader() override { m_participant.delete_reader(m_reader); }
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;
    Reader(Participant& participant, const std::string& topic_name, const TopicQos& qos, SampleFn on_sample,
           MatchedFn on_matched = {})
        : Reader(participant, participant.topic<PubSub>(topic_name), qos, std::move(on_sample), std::move(on_matched))
    {
    }
    int matched() const { return m_matched.load(); }

    /// For a reader that joins a running swarm, of a topic written every tick. Fast DDS 2.9
    /// sometimes never hands such a reader a sample of a writer it has matched: a monitor's chain
    /// verb, started 25 times in a row beside a live realtime swarm, had matched the world's
    /// writers and held no sample of them in 2 to 5 of 25 starts, for as long as it ran, whether
    /// the reader was transient-local or volatile, on shared memory or UDP, on the same or
    /// another participant id; the same reader deleted and created again 3 s later got the
    /// world's state in 25 of 25. So a reader that has matched and heard nothing for `silence_s`
    /// is created anew, and again after twice as long, and so on. True when it was.
    bool renew_if_silent(double silence_s)
    {
        const auto now = std::chrono::steady_clock::now();
        if (m_samples.load() > 0 || m_matched.load() == 0) {
            m_quiet_since = now;
            return false;
        }
        const double quiet = std::chrono::duration<double>(now - m_quiet_since).count();
        if (quiet < silence_s * static_cast<double>(1 << std::min(m_renewals, 4)))
            return false;
        m_participant.delete_reader(m_reader);
        m_matched = 0;
        m_reader = m_participant.create_reader(m_topic, m_qos, this);
        ++m_renewals;
        m_quiet_since = now;
        return true;
    }

private:
    void on_data_available(fdds::DataReader* reader) override
    {
        Msg msg;
        fdds::SampleInfo info;
        while (reader->take_next_sample(&msg, &info) == ReturnCode_t::RETCODE_OK) {
            if (info.valid_data) {
                ++m_samples;
                m_on_sample(std::move(msg));
            }
        }
    }
    void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override
    {
        m_matched = status.current_count;
        if (m_on_matched)
            m_on_matched(status.current_count);
    }

    Participant& m_participant;
    fdds::TopicDescription* m_topic;
    TopicQos m_qos;
    std::atomic<std::uint64_t> m_samples{0};
    std::chrono::steady_clock::time_point m_quiet_since = std::chrono::steady_clock::now();
    int m_renewals = 0;
    SampleFn m_on_sample;
    MatchedFn m_on_matched;
    std::atomic<int> m_matched{0};
    fdds::DataReader* m_reader = nullptr;
};

} // namespace swarm::dds
