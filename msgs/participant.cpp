#include "msgs/participant.hpp"

#include "msgs/addressee_filter.hpp"

#include "SwarmTypeObject.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <sys/statvfs.h>

namespace swarm::dds {

namespace {

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

/// What one participant's shared-memory transport takes of /dev/shm with Fast DDS's defaults:
/// its segment and its two ports measured 654 KB (549,408 + 2 × 52,416 bytes, 512 descriptors
/// a port); with a margin, 1 MiB.
constexpr std::uint64_t shm_per_participant = std::uint64_t{1} << 20;
constexpr std::uint32_t shm_default_segment = 512 * 1024;
constexpr std::uint32_t shm_default_queue = 512;
constexpr std::uint64_t shm_bytes_per_descriptor = 52'416 / shm_default_queue + 1;

/// A participant's shared-memory segment and port queue. A port that is full drops what
/// arrives (Fast DDS 2.9.1 SharedMemTransport::send: "Port full. Buffer dropped", at info
/// level), and a reliable sample then waits for its writer's next heartbeat. A process that
/// holds many robots receives their readings, the clock and every chain writer's heartbeats
/// and gaps on one port, and the world sends every robot's readings from one segment: at 336
/// robots in 4 processes, the default 512 descriptors and 512 KB made each tick wait for
/// repairs (8 to 11 wall s per sim s; 3.1 to 4.2 with 4096 and 8 MB, issue 25). Beyond 4096
/// descriptors it was no faster.
struct ShmSize {
    std::uint32_t segment = shm_default_segment;
    std::uint32_t queue = shm_default_queue;
    /// With the margin that the default's 1 MiB has over its measured 654 KB.
    std::uint64_t bytes() const { return (segment + 2 * shm_bytes_per_descriptor * queue) * 3 / 2; }
};

ShmSize shm_size(int hosted_robots)
{
    const auto robots = static_cast<std::uint64_t>(std::max(hosted_robots, 1));
    return ShmSize{
        .segment =
            static_cast<std::uint32_t>(std::clamp<std::uint64_t>(robots * 24 * 1024, shm_default_segment, 8u << 20)),
        .queue = static_cast<std::uint32_t>(std::clamp<std::uint64_t>(robots * 48, shm_default_queue, 4096))};
}

/// The statistics topics of Fast DDS 2.9 (fastdds/statistics/topic_names.hpp) for dds.statistics:
/// all but four. NETWORK_LATENCY_TOPIC and RTPS_LOST_TOPIC are written from the transport's
/// receive threads, which in 2.9 may still run while the participant deletes their writers: a
/// node crashed there at exit (SIGSEGV in RTPSWriter::new_change under
/// StatisticsParticipantImpl::process_network_timestamp, 1 run in 10). PDP_PACKETS_TOPIC and
/// EDP_PACKETS_TOPIC are written from inside a discovery writer's send, with its lock held: a
/// world deadlocked there at exit, against a receive thread removing a departed participant
/// (StatisticsParticipantImpl::on_edp_packet, 2 runs in 15; docs/decisions.md).
constexpr const char* statistics_topics =
    "HISTORY_LATENCY_TOPIC;PUBLICATION_THROUGHPUT_TOPIC;SUBSCRIPTION_THROUGHPUT_TOPIC;"
    "RTPS_SENT_TOPIC;HEARTBEAT_COUNT_TOPIC;ACKNACK_COUNT_TOPIC;NACKFRAG_COUNT_TOPIC;"
    "GAP_COUNT_TOPIC;DATA_COUNT_TOPIC;RESENT_DATAS_TOPIC;SAMPLE_DATAS_TOPIC;"
    "DISCOVERY_TOPIC;PHYSICAL_DATA_TOPIC";

/// Free bytes in /dev/shm; 0 when it cannot be read (then shared memory is not used either).
std::uint64_t shm_free()
{
    struct statvfs fs {};
    if (::statvfs("/dev/shm", &fs) != 0)
        return 0;
    return static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
}

/// Whether this participant may use shared memory. Fast DDS maps its segment and writes into it
/// as it goes: on a full /dev/shm the write is a SIGBUS. The room asked for is the whole run's,
/// so that processes that start together and check before any of them has written cannot
/// overcommit it; one that starts later sees what the others took.
bool shm_has_room(const ParticipantOptions& options)
{
    // The others' share is counted at the default size: a run has one big participant, the
    // world, or a few packed ones.
    const std::uint64_t need =
        std::max(shm_size(options.hosted_robots).bytes(), shm_per_participant) +
        shm_per_participant * static_cast<std::uint64_t>(std::max(options.run_participants - 1, 0));
    const std::uint64_t free = shm_free();
    if (free >= need)
        return true;
    std::fprintf(stderr,
                 "%s: /dev/shm has %llu KiB free, less than the %llu KiB the run's %d participants need for "
                 "shared memory: this one uses UDP on 127.0.0.1 only\n",
                 options.name.c_str(), static_cast<unsigned long long>(free >> 10),
                 static_cast<unsigned long long>(need >> 10), options.run_participants);
    return false;
}

/// DDS Security's three builtin plugins, given this participant's identity in the run's folder
/// (launch/security.sh names its files). A file that is missing would only make Fast DDS refuse
/// the participant without saying which: it is named here.
void add_security(fdds::DomainParticipantQos& qos, const ParticipantOptions& options)
{
    if (options.identity.empty())
        throw DdsError(options.name + ": DDS Security is on, but this participant has no identity");
    const std::filesystem::path dir = options.run.security_dir;
    const auto file = [&](const std::string& name) {
        const auto path = dir / name;
        if (!std::filesystem::is_regular_file(path))
            throw DdsError(path.string() + ": missing: launch/security.sh makes a run's certificates and permissions");
        return "file://" + std::filesystem::absolute(path).string();
    };
    auto& p = qos.properties().properties();
    const std::string auth = "dds.sec.auth.builtin.PKI-DH.", access = "dds.sec.access.builtin.Access-Permissions.";
    p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    p.emplace_back(auth + "identity_ca", file("ca.pem"));
    p.emplace_back(auth + "identity_certificate", file(options.identity + ".pem"));
    p.emplace_back(auth + "private_key", file(options.identity + ".key"));
    p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    // One CA may issue the identities and sign the documents (launch/security.sh), or a second
    // one, permissions_ca.pem, the documents.
    p.emplace_back(access + "permissions_ca",
                   file(std::filesystem::exists(dir / "permissions_ca.pem") ? "permissions_ca.pem" : "ca.pem"));
    p.emplace_back(access + "governance", file("governance.p7s"));
    p.emplace_back(access + "permissions", file(options.identity + ".permissions.p7s"));
    p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

/// The participant QoS of the run's XML profile, or of the built-in default without one.
fdds::DomainParticipantQos profile_qos(const RunScope& run)
{
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    // Without load_profiles() first, an XML default profile (FASTRTPS_DEFAULT_PROFILES_FILE)
    // would be ignored by get_default_participant_qos() (measured: docs/decisions.md, "Fast DDS facts").
    factory->load_profiles();
    fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
    if (run.profile_file.empty()) {
        qos.transport().use_builtin_transports = false;
        qos.transport().user_transports.push_back(
            std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
        qos.transport().user_transports.push_back(
            std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
        return qos;
    }
    // Fast DDS keeps one profile table per process: a file is loaded once, by its first participant.
    static std::mutex mutex;
    static std::set<std::string> loaded;
    std::lock_guard lock(mutex);
    if (!loaded.contains(run.profile_file)) {
        if (factory->load_XML_profiles_file(run.profile_file) != ReturnCode_t::RETCODE_OK)
            throw DdsError(run.profile_file + ": not a Fast DDS XML profile file that loads (Fast DDS says why above)");
        loaded.insert(run.profile_file);
    }
    const std::string name = std::filesystem::path(run.profile_file).stem().string();
    if (factory->get_participant_qos_from_profile(name, qos) != ReturnCode_t::RETCODE_OK)
        throw DdsError(run.profile_file + ": no participant profile named '" + name + "' (the file's name)");
    return qos;
}

/// The run's discovery server's GUID prefix, which its clients must know beforehand: "SW", then
/// the run id's 8 bytes, then 0 0. Another run's server is another prefix, so no client of one
/// run can take another's server for its own.
eprosima::fastrtps::rtps::GuidPrefix_t server_prefix(const std::string& run_id)
{
    eprosima::fastrtps::rtps::GuidPrefix_t prefix;
    prefix.value[0] = 'S';
    prefix.value[1] = 'W';
    for (std::size_t i = 0; i < 8 && 2 * i + 1 < run_id.size(); ++i)
        prefix.value[2 + i] =
            static_cast<eprosima::fastrtps::rtps::octet>(std::stoul(run_id.substr(2 * i, 2), nullptr, 16));
    return prefix;
}

/// dds.discovery: server. The world's participant (id 0) is the server, at its own metatraffic
/// unicast port, which the domain alone gives (7400 + 250 × domain + 10); every other participant
/// announces itself to it only, instead of to every participant id of the run.
void use_discovery_server(fdds::DomainParticipantQos& qos, const ParticipantOptions& options)
{
    using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
    auto& builtin = qos.wire_protocol().builtin;
    Locator_t server;
    server.kind = LOCATOR_KIND_UDPv4;
    if (!IPLocator::setIPv4(server, options.run.server_host()))
        throw DdsError("'" + options.run.server_host() + "' is not an IPv4 address");
    server.port = static_cast<std::uint32_t>(options.run.server_port());
    const auto prefix = server_prefix(options.run.id);
    builtin.initialPeersList.clear();
    if (options.discovery == ParticipantOptions::Discovery::server) {
        builtin.discovery_config.discoveryProtocol = DiscoveryProtocol_t::SERVER;
        qos.wire_protocol().prefix = prefix;
        builtin.metatrafficUnicastLocatorList.clear();
        builtin.metatrafficUnicastLocatorList.push_back(server);
        return;
    }
    builtin.discovery_config.discoveryProtocol = options.discovery == ParticipantOptions::Discovery::observer
                                                     ? DiscoveryProtocol_t::SUPER_CLIENT
                                                     : DiscoveryProtocol_t::CLIENT;
    eprosima::fastdds::rtps::RemoteServerAttributes remote;
    remote.guidPrefix = prefix;
    remote.metatrafficUnicastLocatorList.push_back(server);
    builtin.discovery_config.m_DiscoveryServers.push_back(remote);
}

fdds::DomainParticipantQos loopback_qos(const ParticipantOptions& options)
{
    fdds::DomainParticipantQos qos = profile_qos(options.run);
    qos.name(options.name);
    qos.wire_protocol().participant_id = options.participant_id;

    // The profile chose the transports; the run decides where they reach. Shared memory reaches
    // no other host, and fills a /dev/shm that has no room; UDP goes on the run's interface and
    // probes every participant id of the run.
    auto& transports = qos.transport().user_transports;
    const bool shm_ok = !options.run.spread() && shm_has_room(options);
    std::erase_if(transports, [&](const auto& t) {
        return !shm_ok && std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t);
    });
    bool has_udp = false;
    for (auto& transport : transports)
        if (auto given_shm =
                std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(transport)) {
            const auto size = shm_size(options.hosted_robots);
            auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(*given_shm);
            shm->segment_size(size.segment);
            shm->port_queue_capacity(size.queue);
            transport = shm;
        } else if (auto given =
                       std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(transport)) {
            has_udp = true;
            // A copy: the profile's descriptor is shared by every participant of the process.
            auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(*given);
            udp->interfaceWhiteList.assign(1, options.run.interface);
            udp->maxInitialPeersRange = static_cast<std::uint32_t>(options.max_participant_id + 1);
            transport = udp;
        }
    // A packed process's robots share this participant, so a write reaches its own robots'
    // readers inside the writing thread (intraprocess delivery), which holds a send buffer and
    // the writer's mutex meanwhile, while a reader answering a heartbeat holds its own mutex and
    // waits for a buffer. The fixed pool (2 + one per receive thread) ran dry at 42 robots a
    // process and every thread waited in SendBuffersManager::get_buffer for good: 3 runs of 5
    // lost a process (issue 25). A pool that grows never makes a thread wait.
    qos.allocation().send_buffers.dynamic = true;
    if (options.run.statistics)
        qos.properties().properties().emplace_back("fastdds.statistics", statistics_topics);
    if (!options.run.security_dir.empty())
        add_security(qos, options);

    // Unicast discovery: probe, on every host, the metatraffic ports of every expected participant id.
    auto& builtin = qos.wire_protocol().builtin;
    builtin.initialPeersList.clear();
    const auto& hosts = options.run.peers.empty() ? std::vector<std::string>{options.run.interface} : options.run.peers;
    for (const auto& host : hosts) {
        Locator_t peer;
        peer.kind = LOCATOR_KIND_UDPv4;
        if (!IPLocator::setIPv4(peer, host))
            throw DdsError("'" + host + "' is not an IPv4 address");
        builtin.initialPeersList.push_back(peer);
    }
    builtin.metatrafficMulticastLocatorList.clear();
    builtin.avoid_builtin_multicast = true;
    // Under DDS Security, discovery and the handshakes go on one UDP port; user data still goes
    // on shared memory. With shared memory among the metatraffic locators a participant hears
    // each announcement on two receive threads, and Fast DDS 2.9.1 matches a discovered
    // participant's handshake endpoints through one temporary proxy per participant, unlocked
    // (SecurityManager::match_builtin_endpoints, SecurityManager.cpp:2050-2083; fixed upstream in
    // 2.9.2 by e5fa64f57c): two discoveries at once registered the wrong GUID, and one direction
    // of that pair's handshake never arrived (docs/security.md).
    if (shm_ok && has_udp && !options.run.security_dir.empty()) {
        Locator_t meta;
        meta.kind = LOCATOR_KIND_UDPv4;
        IPLocator::setIPv4(meta, options.run.interface);
        meta.port = 0; // Fast DDS fills in the participant's well-known metatraffic unicast port
        builtin.metatrafficUnicastLocatorList.clear();
        builtin.metatrafficUnicastLocatorList.push_back(meta);
    }
    if (options.run.discovery_server)
        use_discovery_server(qos, options);
    // Every participant announces itself to every other, so the run's announcements grow with
    // the square of its participants: at 169 processes on 2 cores, parsing them kept the load
    // above 50 with nothing else running. Beyond 30 participants each announces less often, so
    // that it hears about 10 announcements a second; the lease stays three periods and more.
    const double period = std::max(3.0, options.run_participants / 10.0);
    builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(std::max(10.0, 3.3 * period));
    builtin.discovery_config.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(period);
    // Discovery goes unicast to every probed port: announce often at start so that a swarm of
    // processes started together finds itself in a second or two.
    builtin.discovery_config.initial_announcements.count = 5;
    builtin.discovery_config.initial_announcements.period = eprosima::fastrtps::Duration_t(0, 200'000'000);
    return qos;
}

} // namespace

Participant::Participant(const ParticipantOptions& options)
    : m_run_partition("swarm/" + options.run.id), m_domain(options.run.domain)
{
    if (options.run.id.empty())
        throw DdsError("a DDS participant needs its run's id");
    // TypeObjects: content filters and generic tools need them. Registered here, once per process,
    // not by every message constructor (msgs/register_types_once.cmake).
    registerSwarmTypes();
    auto qos = loopback_qos(options);
    m_participant = fdds::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<fdds::DomainId_t>(options.run.domain), qos, options.listener,
        // Discovery callbacks ignore the mask; with data-on-readers in it, the participant's
        // listener would take the readers' samples from their own listeners.
        fdds::StatusMask::none());
    if (m_participant == nullptr)
        throw DdsError("cannot create a DDS participant on domain " + std::to_string(options.run.domain));
    if (options.run.discovery_server) {
        // What Fast DDS made of it, not what was asked: the log shows the run's discovery.
        // A client on another host is given the server's ADDR:PORT from this line (README).
        const auto& builtin = m_participant->get_qos().wire_protocol().builtin;
        std::ostringstream role;
        role << builtin.discovery_config.discoveryProtocol;
        if (options.discovery == ParticipantOptions::Discovery::server)
            for (const auto& at : builtin.metatrafficUnicastLocatorList)
                role << " on " << IPLocator::ip_to_string(at) << ":" << at.port;
        for (const auto& server : builtin.discovery_config.m_DiscoveryServers)
            for (const auto& at : server.metatrafficUnicastLocatorList)
                role << " of " << IPLocator::ip_to_string(at) << ":" << at.port;
        m_discovery = role.str();
        std::fprintf(stderr, "%s: discovery: %s\n", options.name.c_str(), m_discovery.c_str());
    }
    // Writers filter for the readers that announce this class only if their participant knows it.
    if (m_participant->register_content_filter_factory(addressee_filter_class, &addressee_filter_factory()) !=
        ReturnCode_t::RETCODE_OK)
        throw DdsError("cannot register the addressee filter");
}

std::string Participant::scoped(const std::string& partition) const
{
    return partition.empty() ? m_run_partition : m_run_partition + "/" + partition;
}

std::string robot_partition(std::uint32_t id) { return "robot/" + std::to_string(id); }

std::string robot_identity(std::uint32_t robot) { return "robot-" + std::to_string(robot); }

TopicQos TopicQos::robot_state(std::uint32_t robot)
{
    return TopicQos{.depth = 1, .max_instances = 1, .transient_local = true, .partition = robot_partition(robot)};
}

TopicQos TopicQos::per_robot_state(int robots)
{
    return TopicQos{.depth = 1, .max_instances = robots, .transient_local = true, .partition = every_robot_partition};
}

TopicQos TopicQos::chain_from(std::uint32_t sender)
{
    // One writer holds what its robot sends to every neighbour: a few ticks of a busy node's
    // messages, which a KEEP_LAST history must not overwrite before they are acknowledged. Its
    // heartbeat goes to every robot's inbox: at 10 Hz, 84 robot processes spent most of their
    // time on heartbeats and acknowledgements (docs/decisions.md). So inboxes do not acknowledge
    // at all: each heartbeat asked N inboxes for N answers, N² a second in the swarm; a
    // heartbeat now asks only an inbox that misses a sample, for its repair (issue 25). Every
    // inbox of a process still handles each heartbeat (it is sent to the process, not to one
    // reader), and at 336 robots in 4 processes that load on the receive thread made its port
    // overflow: every 2 s, not every 1 s, took 50 ticks from 16.5-19.8 wall s to 10 (every 3 s:
    // 7.7-11.3; 0.25 s: 38-78). A lost sample is repaired within the period, so a period must
    // stay well under the barrier's give-up (half of clock.dead_robot_timeout), after which a
    // run's bytes would no longer be swarm-sim's.
    return TopicQos{.depth = 1024,
                    .max_instances = 1,
                    .transient_local = true,
                    .partition = robot_partition(sender),
                    .heartbeat_s = 2.0,
                    .positive_acks_for_s = 3.0};
}

TopicQos TopicQos::chain_inbox()
{
    auto qos = chain_from(0);
    qos.partition = every_robot_partition;
    return qos;
}

TopicQos TopicQos::chain_observer()
{
    return TopicQos{
        .depth = chain_inbox().depth, .max_instances = 1, .transient_local = false, .partition = every_robot_partition};
}

fdds::Publisher* Participant::publisher(const std::string& partition)
{
    auto& pub = m_publishers[partition];
    if (pub == nullptr) {
        fdds::PublisherQos qos = fdds::PUBLISHER_QOS_DEFAULT;
        qos.partition().push_back(scoped(partition).c_str());
        pub = m_participant->create_publisher(qos);
        if (pub == nullptr)
            throw DdsError("cannot create a DDS publisher for partition '" + partition + "'");
    }
    return pub;
}

fdds::Subscriber* Participant::subscriber(const std::string& partition)
{
    auto& sub = m_subscribers[partition];
    if (sub == nullptr) {
        fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
        qos.partition().push_back(scoped(partition).c_str());
        sub = m_participant->create_subscriber(qos);
        if (sub == nullptr)
            throw DdsError("cannot create a DDS subscriber for partition '" + partition + "'");
    }
    return sub;
}

Participant::~Participant()
{
    m_participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(m_participant);
}

fdds::Topic* Participant::find_or_create_topic(const std::string& name, const std::string& type_name)
{
    if (auto* existing = dynamic_cast<fdds::Topic*>(m_participant->lookup_topicdescription(name)))
        return existing;
    auto* topic = m_participant->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr)
        throw DdsError("cannot create topic " + name);
    return topic;
}

fdds::TopicDescription* Participant::addressed_to(fdds::Topic* related, std::uint32_t robot)
{
    std::lock_guard lock(m_mutex);
    const std::string name = related->get_name() + "/to/" + std::to_string(robot);
    if (auto* existing = m_participant->lookup_topicdescription(name))
        return existing;
    const AddresseeMember* member = addressee_member(related->get_type_name());
    if (member == nullptr)
        throw DdsError("samples of " + related->get_type_name() + " are not addressed to a robot");
    auto* filtered = m_participant->create_contentfilteredtopic(name, related, std::string(member->member),
                                                                {std::to_string(robot)}, addressee_filter_class);
    if (filtered == nullptr)
        throw DdsError("cannot filter " + related->get_name() + " for robot " + std::to_string(robot));
    return filtered;
}

namespace {

template <class Qos> void apply(Qos& q, const TopicQos& t)
{
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    // A write that cannot go into its writer's history within this time is refused (Writer::send
    // says so). KEEP_LAST never waits for a reader, so only a writer's own lock held elsewhere
    // makes it wait: a short time-out keeps such a stall short.
    q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 50'000'000);
    q.durability().kind = t.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = t.depth;
    // Reader default max_instances is 10: a keyed topic of 40 robots would silently show 10.
    q.resource_limits().max_instances = t.max_instances;
    q.resource_limits().max_samples_per_instance = t.depth;
    q.resource_limits().max_samples = t.depth * t.max_instances;
    q.resource_limits().allocated_samples = std::min(q.resource_limits().max_samples, 16);
    // Unbounded IDL sequences make fastddsgen assume 100 elements each: a chain message's "maximum"
    // is megabytes, and the default (preallocated) history reserved that per sample, ~100 MiB per
    // node (measured). Samples here are small; allocate them at their real size.
    q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
}

} // namespace

void apply_writer_qos(fdds::DataWriterQos& wq, const TopicQos& qos)
{
    apply(wq, qos);
    wq.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(qos.heartbeat_s);
    wq.reliable_writer_qos().disable_heartbeat_piggyback = true;
    // Each sample sent to a reader arms that reader's nack-suppression timer; at Fast DDS's 0 s it
    // fired at once, one wake-up of the event thread per sample and reader. At 50 ms it is still
    // armed when the next tick's sample goes out (perf, docs/decisions.md).
    wq.reliable_writer_qos().times.nackSupressionDuration = eprosima::fastrtps::Duration_t(0, 50'000'000);
    if (qos.positive_acks_for_s > 0) {
        wq.reliable_writer_qos().disable_positive_acks.enabled = true;
        wq.reliable_writer_qos().disable_positive_acks.duration =
            eprosima::fastrtps::Duration_t(qos.positive_acks_for_s);
    }
    // A chain writer has every other robot's inbox as a filtered reader; beyond the default 32,
    // Fast DDS would send the rest every sample and leave them to filter it.
    wq.writer_resource_limits().reader_filters_allocation =
        eprosima::fastrtps::ResourceLimitedContainerConfig::dynamic_allocation_configuration();
}

void apply_reader_qos(fdds::DataReaderQos& rq, const TopicQos& qos) { apply(rq, qos); }

fdds::DataWriter* Participant::create_writer(fdds::Topic* topic, const TopicQos& qos,
                                             fdds::DataWriterListener* listener)
{
    std::lock_guard lock(m_mutex);
    auto* pub = publisher(qos.partition);
    fdds::DataWriterQos wq = pub->get_default_datawriter_qos();
    apply_writer_qos(wq, qos);
    auto* writer = pub->create_datawriter(topic, wq, listener);
    if (writer == nullptr)
        throw DdsError("cannot create a writer on " + topic->get_name());
    return writer;
}

fdds::DataReader* Participant::create_reader(fdds::TopicDescription* topic, const TopicQos& qos,
                                             fdds::DataReaderListener* listener)
{
    std::lock_guard lock(m_mutex);
    auto* sub = subscriber(qos.partition);
    fdds::DataReaderQos rq = sub->get_default_datareader_qos();
    apply_reader_qos(rq, qos);
    auto* reader = sub->create_datareader(topic, rq, listener);
    if (reader == nullptr)
        throw DdsError("cannot create a reader on " + topic->get_name());
    return reader;
}

void Participant::delete_writer(fdds::DataWriter* writer)
{
    std::lock_guard lock(m_mutex);
    if (writer == nullptr)
        return;
    for (auto& [partition, pub] : m_publishers)
        if (pub == writer->get_publisher())
            pub->delete_datawriter(writer);
}

void Participant::delete_reader(fdds::DataReader* reader)
{
    std::lock_guard lock(m_mutex);
    if (reader == nullptr)
        return;
    for (auto& [partition, sub] : m_subscribers)
        if (sub == reader->get_subscriber())
            sub->delete_datareader(reader);
}

} // namespace swarm::dds
