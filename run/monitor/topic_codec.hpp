#pragma once
// What swarm-monitor knows of each topic of a run: its type, where its samples live (the run's
// partition, or the partition of the robot a sample belongs to), how a sample reads as JSON, and
// how its CDR bytes are kept and published again. One table (codecs()) serves every verb.
#include "SwarmPubSubTypes.h"
#include "msgs/participant.hpp"
#include "msgs/sample_json.hpp"
#include "msgs/topics.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarm::monitor {

using Bytes = std::vector<std::uint8_t>;

/// One sample as the monitor sees it: its CDR bytes, as serialize() makes them.
struct Sample {
    const struct TopicCodec* codec = nullptr;
    Bytes cdr;
    double at_s = 0; ///< when it reached the monitor: wall s on the monitor's own clock (hz, bw)
};

/// A subscription that lives as long as this handle.
class Subscription {
public:
    virtual ~Subscription() = default;
    virtual int matched() const = 0;
    /// A reader that joined a running swarm and hears nothing of a topic written every tick is
    /// created anew (dds::Reader::renew_if_silent); the chain topic is not written every tick.
    virtual void renew_if_silent(double silence_s) = 0;
};

/// Publishes samples of one topic again (swarm-monitor replay), one writer per partition.
class Republisher {
public:
    virtual ~Republisher() = default;
    /// Creates the writer a sample will go out on, so that readers can match it before the
    /// first sample; false when the bytes are not a sample of the topic.
    virtual bool prepare(const Bytes& cdr) = 0;
    /// False when the bytes are not a sample of the topic, or DDS refused it.
    virtual bool publish(const Bytes& cdr) = 0;
    /// The fewest readers matched by any of its writers (0 before its first sample).
    virtual int matched() const = 0;
    virtual void flush(double timeout_s) = 0;
};

struct TopicCodec {
    std::string topic;
    std::string type;
    /// Whether a sample is about, from or to `robot` (echo --robot); empty for a topic whose
    /// samples are the whole swarm's (the clock, the link mask, the world state).
    std::function<bool(const Bytes&, std::uint32_t robot)> involves;
    /// Whether a run has a writer of the topic per robot (else one: the world's).
    bool per_robot = false;
    /// The sample as one JSON object (msgs/sample_json.hpp), or nothing when the bytes are not one.
    std::function<std::optional<std::string>(const Bytes&)> json;
    std::function<std::unique_ptr<Subscription>(dds::Participant&, int robots, std::function<void(Sample&&)>)>
        subscribe;
    std::function<std::unique_ptr<Republisher>(dds::Participant&, int robots)> republisher;
};

/// Every topic of a run, in the order of msgs/topics.hpp.
const std::vector<TopicCodec>& codecs();
/// The codec of `topic` (with or without a leading slash), or nullptr.
const TopicCodec* find_codec(const std::string& topic);

namespace detail {

/// One type object per message type. Constructing one computes the type's maximum serialized
/// size, which fastddsgen's code for nested unbounded sequences does element by element (100 of
/// each): for a ChainMessage, hundreds of millions of steps, done per sample it cost the
/// monitor's receive thread more than real time at 84 robots. Fast DDS itself serializes through
/// one shared object from several threads; these do the same.
template <class PubSub> PubSub& type_support()
{
    static PubSub type;
    return type;
}

template <class PubSub, class Msg> Bytes serialize(const Msg& msg)
{
    auto& type = type_support<PubSub>();
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<Msg*>(&msg))());
    if (!type.serialize(const_cast<Msg*>(&msg), &payload))
        return {};
    return Bytes(payload.data, payload.data + payload.length);
}

template <class PubSub, class Msg> bool deserialize(const Bytes& cdr, Msg& msg)
{
    auto& type = type_support<PubSub>();
    eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
    std::copy(cdr.begin(), cdr.end(), payload.data);
    payload.length = static_cast<std::uint32_t>(cdr.size());
    try {
        if (!type.deserialize(&payload, &msg))
            return false;
    } catch (const std::exception&) {
        return false; // fastcdr throws on a short buffer
    }
    // Only the bytes serialize() makes of what they decode to: a decoder stops where the type
    // ends, so a prefix that decodes with megabytes of anything after it was a sample too.
    return serialize<PubSub>(msg) == cdr;
}

} // namespace detail

} // namespace swarm::monitor
