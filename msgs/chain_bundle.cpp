#include "msgs/chain_bundle.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

namespace swarm::dds {

std::vector<std::uint8_t> pack(const std::vector<swarm_msgs::ChainMessage>& messages)
{
    if (messages.empty())
        return {};
    std::size_t size = 4;
    for (const auto& m : messages)
        size += swarm_msgs::ChainMessage::getCdrSerializedSize(m, size);
    std::vector<std::uint8_t> bytes(size);
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
    cdr << static_cast<std::uint32_t>(messages.size());
    for (const auto& m : messages)
        m.serialize(cdr);
    bytes.resize(cdr.getSerializedDataLength());
    return bytes;
}

std::optional<std::vector<swarm_msgs::ChainMessage>> unpack(const std::vector<std::uint8_t>& bytes)
{
    std::vector<swarm_msgs::ChainMessage> out;
    if (bytes.empty())
        return out;
    std::vector<std::uint8_t> copy(bytes); // FastBuffer takes a mutable buffer
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(copy.data()), copy.size());
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
    try {
        std::uint32_t count = 0;
        cdr >> count;
        // One at a time: a forged count fails when the bytes run out, having reserved nothing.
        for (std::uint32_t i = 0; i < count; ++i)
            out.emplace_back().deserialize(cdr);
    } catch (const eprosima::fastcdr::exception::Exception&) {
        return std::nullopt;
    }
    if (cdr.getSerializedDataLength() != bytes.size())
        return std::nullopt; // trailing bytes: not what pack() wrote
    return out;
}

} // namespace swarm::dds
