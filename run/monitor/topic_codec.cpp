#include "run/monitor/topic_codec.hpp"

namespace swarm::monitor {

namespace {

/// A monitor reads every sample it can: a reader's history deeper than the writers' keeps a
/// burst from overwriting samples before the listener takes them.
constexpr int monitor_depth = 64;
/// Replayed samples leave faster than a live run makes them; KEEP_LAST must not drop them.
constexpr int replay_depth = 1024;

template <class Msg, class PubSub> class TypedSubscription final : public Subscription {
public:
    TypedSubscription(dds::Participant& participant, const TopicCodec& codec, const dds::TopicQos& qos,
                      std::function<void(Sample&&)> on_sample)
        : m_reader(participant, codec.topic, qos,
                   [codec = &codec, on_sample = std::move(on_sample)](Msg&& msg) {
                       on_sample(Sample{codec, detail::serialize<PubSub>(msg)});
                   }),
          m_every_tick(codec.topic != topics::chain)
    {
    }
    int matched() const override { return m_reader.matched(); }
    void renew_if_silent(double silence_s) override
    {
        if (m_every_tick)
            m_reader.renew_if_silent(silence_s);
    }

private:
    dds::Reader<Msg, PubSub> m_reader;
    bool m_every_tick;
};

template <class Msg, class PubSub> class TypedRepublisher final : public Republisher {
public:
    using QosOf = std::function<dds::TopicQos(const Msg&)>;
    TypedRepublisher(dds::Participant& participant, std::string topic, QosOf qos_of)
        : m_participant(participant), m_topic(std::move(topic)), m_qos_of(std::move(qos_of))
    {
    }
    bool prepare(const Bytes& cdr) override
    {
        Msg msg;
        return detail::deserialize<PubSub>(cdr, msg) && writer(msg) != nullptr;
    }
    bool publish(const Bytes& cdr) override
    {
        Msg msg;
        return detail::deserialize<PubSub>(cdr, msg) && writer(msg)->write(msg);
    }
    int matched() const override
    {
        int fewest = 0;
        bool first = true;
        for (const auto& [partition, w] : m_writers) {
            fewest = first ? w->matched() : std::min(fewest, w->matched());
            first = false;
        }
        return fewest;
    }
    void flush(double timeout_s) override
    {
        for (auto& [partition, w] : m_writers)
            (void)w->flush(timeout_s);
    }

private:
    dds::Writer<Msg, PubSub>* writer(const Msg& msg)
    {
        dds::TopicQos qos = m_qos_of(msg);
        qos.depth = replay_depth;
        auto& w = m_writers[qos.partition];
        if (!w)
            w = std::make_unique<dds::Writer<Msg, PubSub>>(m_participant, m_topic, qos);
        return w.get();
    }
    dds::Participant& m_participant;
    std::string m_topic;
    QosOf m_qos_of;
    std::map<std::string, std::unique_ptr<dds::Writer<Msg, PubSub>>> m_writers; ///< by partition
};

/// `reader_qos(robots)` for the monitor's reader, `writer_qos(msg, robots)` for the partition and
/// QoS its writer in a run has; `involves`, when given, names the robots a sample involves, and
/// then each robot writes the topic on a writer of its own.
template <class Msg, class PubSub>
TopicCodec codec(const char* topic, std::function<dds::TopicQos(int)> reader_qos,
                 std::function<dds::TopicQos(const Msg&, int)> writer_qos,
                 std::function<bool(const Msg&, std::uint32_t)> involves = {})
{
    TopicCodec c;
    c.topic = topic;
    c.type = detail::type_support<PubSub>().getName();
    c.per_robot = static_cast<bool>(involves);
    if (involves)
        c.involves = [involves](const Bytes& cdr, std::uint32_t robot) {
            Msg msg;
            return detail::deserialize<PubSub>(cdr, msg) && involves(msg, robot);
        };
    c.json = [](const Bytes& cdr) -> std::optional<std::string> {
        Msg msg;
        if (!detail::deserialize<PubSub>(cdr, msg))
            return std::nullopt;
        return dds::to_json(msg);
    };
    // The table's own entry, found by name: a Sample points at it, and the table outlives it.
    c.subscribe = [topic = std::string(topic), reader_qos](dds::Participant& participant, int robots,
                                                           std::function<void(Sample &&)> on_sample) {
        return std::make_unique<TypedSubscription<Msg, PubSub>>(participant, *find_codec(topic), reader_qos(robots),
                                                                std::move(on_sample));
    };
    c.republisher = [topic = std::string(topic), writer_qos](dds::Participant& participant, int robots) {
        return std::make_unique<TypedRepublisher<Msg, PubSub>>(
            participant, topic, [writer_qos, robots](const Msg& msg) { return writer_qos(msg, robots); });
    };
    return c;
}

} // namespace

const std::vector<TopicCodec>& codecs()
{
    using dds::TopicQos;
    const auto run_state = [](int) {
        TopicQos qos;
        qos.depth = monitor_depth;
        return qos;
    };
    const auto every_robot = [](int robots) {
        auto qos = TopicQos::per_robot_state(robots);
        qos.depth = monitor_depth;
        return qos;
    };
    const auto same_state = [](const auto&, int) { return TopicQos{}; };
    static const std::vector<TopicCodec> table = {
        codec<swarm_msgs::ClockTick, swarm_msgs::ClockTickPubSubType>(topics::tick, run_state, same_state),
        codec<swarm_msgs::Sensors, swarm_msgs::SensorsPubSubType>(
            topics::sensors, every_robot,
            [](const swarm_msgs::Sensors& m, int) { return TopicQos::robot_state(m.robot_id()); },
            [](const swarm_msgs::Sensors& m, std::uint32_t robot) { return m.robot_id() == robot; }),
        codec<swarm_msgs::Links, swarm_msgs::LinksPubSubType>(topics::links, run_state, same_state),
        codec<swarm_msgs::Actuation, swarm_msgs::ActuationPubSubType>(
            topics::actuation, every_robot,
            [](const swarm_msgs::Actuation& m, int) { return TopicQos::robot_state(m.robot_id()); },
            [](const swarm_msgs::Actuation& m, std::uint32_t robot) { return m.robot_id() == robot; }),
        codec<swarm_msgs::WorldState, swarm_msgs::WorldStatePubSubType>(topics::world, run_state, same_state),
        codec<swarm_msgs::ChainMessage, swarm_msgs::ChainMessagePubSubType>(
            topics::chain, [](int) { return TopicQos::chain_observer(); },
            [](const swarm_msgs::ChainMessage& m, int) { return TopicQos::chain_from(m.sender()); },
            [](const swarm_msgs::ChainMessage& m, std::uint32_t robot) {
                return m.sender() == robot || m.receiver() == robot;
            }),
    };
    return table;
}

const TopicCodec* find_codec(const std::string& topic)
{
    // ROS 2 names a topic with a leading slash (/swarm/tick), and so do MCAP's channels.
    const std::string_view name = topic.starts_with('/') ? std::string_view(topic).substr(1) : topic;
    for (const auto& c : codecs())
        if (c.topic == name)
            return &c;
    return nullptr;
}

} // namespace swarm::monitor
