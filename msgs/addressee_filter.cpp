#include "msgs/addressee_filter.hpp"

#include <fastdds/dds/topic/IContentFilter.hpp>

#include <array>
#include <charconv>
#include <cstring>
#include <string>

namespace swarm::dds {

namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

// Offsets follow msgs/Swarm.idl; test/unit/msgs/addressee_filter_test.cpp serializes each type
// and checks them, so that a reordered IDL fails there rather than on the wire.
constexpr std::array<AddresseeMember, 1> addressed_types{{
    {"swarm_msgs::ChainMessage", "receiver", 4}, // after sender
}};

constexpr std::size_t encapsulation_bytes = 4;

// Fast DDS's filter interfaces have no virtual destructor: an instance is only ever deleted by
// the factory that made it, as its own type.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
class AddresseeFilter final : public fdds::IContentFilter {
public:
    AddresseeFilter(std::size_t offset, std::uint32_t robot) : m_offset(offset), m_robot(robot) {}
    bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const override
    {
        return read_addressee(payload, m_offset) == m_robot;
    }

private:
    std::size_t m_offset;
    std::uint32_t m_robot;
};

class AddresseeFilterFactory final : public fdds::IContentFilterFactory {
public:
    ReturnCode_t create_content_filter(const char*, const char* type_name, const eprosima::fastdds::dds::TopicDataType*,
                                       const char* filter_expression, const ParameterSeq& filter_parameters,
                                       fdds::IContentFilter*& filter_instance) override
    {
        const AddresseeMember* member = addressee_member(type_name);
        // Fast DDS passes a null expression when only the parameters changed.
        if (member == nullptr || filter_parameters.length() != 1 ||
            (filter_expression != nullptr && filter_expression != member->member))
            return ReturnCode_t::RETCODE_BAD_PARAMETER;
        const char* text = filter_parameters[0];
        std::uint32_t robot = 0;
        const auto end = text + std::strlen(text);
        const auto [at, error] = std::from_chars(text, end, robot);
        if (error != std::errc{} || at != end)
            return ReturnCode_t::RETCODE_BAD_PARAMETER;
        delete static_cast<AddresseeFilter*>(filter_instance); // an update replaces the filter
        filter_instance = new AddresseeFilter(member->offset, robot);
        return ReturnCode_t::RETCODE_OK;
    }
    ReturnCode_t delete_content_filter(const char*, fdds::IContentFilter* filter_instance) override
    {
        delete static_cast<AddresseeFilter*>(filter_instance);
        return ReturnCode_t::RETCODE_OK;
    }
};
#pragma GCC diagnostic pop

} // namespace

const AddresseeMember* addressee_member(std::string_view type_name)
{
    for (const auto& t : addressed_types)
        if (t.type_name == type_name)
            return &t;
    return nullptr;
}

std::optional<std::uint32_t> read_addressee(const eprosima::fastrtps::rtps::SerializedPayload_t& payload,
                                            std::size_t offset)
{
    // Encapsulation: {0, 0} big-endian CDR, {0, 1} little-endian; anything else is not ours.
    if (payload.data == nullptr || payload.length < encapsulation_bytes + offset + 4 || payload.data[0] != 0 ||
        payload.data[1] > 1)
        return std::nullopt;
    const unsigned char* b = payload.data + encapsulation_bytes + offset;
    if (payload.data[1] == 1)
        return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
    return std::uint32_t{b[3]} | std::uint32_t{b[2]} << 8 | std::uint32_t{b[1]} << 16 | std::uint32_t{b[0]} << 24;
}

fdds::IContentFilterFactory& addressee_filter_factory()
{
    static AddresseeFilterFactory factory;
    return factory;
}

} // namespace swarm::dds
