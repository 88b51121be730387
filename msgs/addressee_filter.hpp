#pragma once
// Chain messages go to the one robot they are addressed to, on a fixed set of endpoints: each
// node has one chain writer and one chain reader for the whole run, and its reader's content
// filter names its robot. Fast DDS evaluates a reader's filter on the writer's side once it
// knows the filter's class, so a message crosses the wire to its addressee alone.
//
// Before, a node created a writer to each neighbour when it first met it, in that neighbour's
// partition. Each new writer was announced to every participant of the run: at 168 robot
// processes the announcements took the machine (docs/decisions.md). Fast DDS's SQL filter
// deserialises every sample into a DynamicData per reader; this filter reads one
// 32-bit member straight from the CDR bytes.
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace swarm::dds {

/// The filter class name readers announce; a writer's participant must know it to filter.
inline constexpr const char* addressee_filter_class = "SWARM_ADDRESSEE";

/// A type whose samples are addressed to one robot: the member that names it, an unsigned long,
/// and where that member's 4 bytes start in the CDR body (after the 4-byte encapsulation).
struct AddresseeMember {
    std::string_view type_name;
    std::string_view member;
    std::size_t offset;
};

/// The addressee member of `type_name`, or nullptr for a type that is not addressed.
const AddresseeMember* addressee_member(std::string_view type_name);

/// The unsigned long at `offset` of a serialized sample's body, in the sample's byte order;
/// nullopt when the payload is too short or not plain CDR.
std::optional<std::uint32_t> read_addressee(const eprosima::fastrtps::rtps::SerializedPayload_t& payload,
                                            std::size_t offset);

/// The one factory of addressee filters: expression = the member's name, one parameter = the
/// robot id. Every participant registers it (msgs/participant.cpp).
eprosima::fastdds::dds::IContentFilterFactory& addressee_filter_factory();

} // namespace swarm::dds
