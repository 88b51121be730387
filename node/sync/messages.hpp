#pragma once
// What chain nodes say to each other (README, "Topics": swarm/chain): one message from one robot
// to one linked neighbour, carrying a message of one of the protocols of node/sync. Each protocol
// lists its kinds in its own header; the payload is their union, in this order (the wire kinds of
// msgs/Swarm.idl are the codec's, node/dds/chain_convert.cpp). Domain values: the DDS adapter
// converts them to and from swarm_msgs::ChainMessage, the in-process bus carries them as they are.
#include "common/robot_io.hpp"
#include "node/sync/attestation_messages.hpp"
#include "node/sync/chain_sync_messages.hpp"
#include "node/sync/countdown_messages.hpp"

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <variant>

namespace swarm::sync {

namespace detail {
template <typename... Lists> struct Union;
template <typename... A> struct Union<std::tuple<A...>> {
    using type = std::variant<A...>;
};
template <typename... A, typename... B, typename... Rest> struct Union<std::tuple<A...>, std::tuple<B...>, Rest...> {
    using type = typename Union<std::tuple<A..., B...>, Rest...>::type;
};
template <typename P, typename List> struct Lists;
template <typename P, typename... Kinds> struct Lists<P, std::tuple<Kinds...>> {
    static constexpr bool value = (std::is_same_v<P, Kinds> || ...);
};
} // namespace detail

using Payload = detail::Union<ChainSyncMessages, AttestationMessages, CountdownMessages>::type;

/// Whether message kind P is one of a protocol's `List`.
template <typename P, typename List> inline constexpr bool is_kind_of = detail::Lists<P, List>::value;

/// One message from one robot to one linked neighbour, sent during `tick`. `seq` counts the
/// sender's messages across all destinations; receivers process in (sender, seq) order.
struct ChainMessage {
    RobotId sender = 0;
    RobotId receiver = 0;
    Tick tick = 0;
    std::uint32_t seq = 0;
    Payload payload;
    friend bool operator==(const ChainMessage&, const ChainMessage&) = default;
};

/// A payload's canonical bytes, to order messages that agree on everything else: two payloads
/// have the same bytes only when they are equal.
chain::Bytes content(const Payload& payload);
/// A payload's bytes on a radio, without the message's header (node/net's comm model).
std::size_t wire_bytes(const Payload& payload);

} // namespace swarm::sync
