// The addressee filter a chain inbox announces: it reads the receiver straight from a sample's
// CDR bytes (so the offset it assumes must be where fastddsgen puts the member), lets through
// exactly the samples addressed to its robot, and refuses expressions it does not know.
#include "msgs/addressee_filter.hpp"

#include "SwarmPubSubTypes.h"

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/topic/IContentFilter.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace swarm::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

constexpr const char* chain_type = "swarm_msgs::ChainMessage";

/// A chain message to `receiver` with enough in it that its members are not all zero.
swarm_msgs::ChainMessage message_to(std::uint32_t sender, std::uint32_t receiver)
{
    swarm_msgs::ChainMessage m;
    m.sender(sender);
    m.receiver(receiver);
    m.tick(123456789);
    m.seq(42);
    m.kind(1);
    m.blocks().resize(2);
    m.blocks()[0].header().number(7);
    m.max_blocks(0xFFFFFFFFu);
    return m;
}

SerializedPayload_t serialize(swarm_msgs::ChainMessage m)
{
    swarm_msgs::ChainMessagePubSubType type;
    SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
    EXPECT_TRUE(type.serialize(&m, &payload));
    return payload;
}

/// The same sample in the other byte order: its encapsulation says so, and the receiver's
/// bytes are swapped (the rest does not matter to the filter).
SerializedPayload_t byte_swapped(const SerializedPayload_t& in, std::size_t offset)
{
    SerializedPayload_t out(in.max_size);
    out.length = in.length;
    std::copy(in.data, in.data + in.length, out.data);
    out.data[1] ^= 1;
    std::reverse(out.data + 4 + offset, out.data + 4 + offset + 4);
    return out;
}

struct Made {
    ReturnCode_t code;
    fdds::IContentFilter* filter;
};

Made make(const char* type, const char* expression, std::vector<const char*> parameters)
{
    fdds::LoanableSequence<const char*> params(
        static_cast<fdds::LoanableSequence<const char*>::size_type>(parameters.size()));
    params.length(static_cast<fdds::LoanableSequence<const char*>::size_type>(parameters.size()));
    for (std::size_t i = 0; i < parameters.size(); ++i)
        params[static_cast<fdds::LoanableSequence<const char*>::size_type>(i)] = parameters[i];
    fdds::IContentFilter* filter = nullptr;
    const auto code = addressee_filter_factory().create_content_filter(addressee_filter_class, type, nullptr,
                                                                       expression, params, filter);
    return {code, filter};
}

bool passes(const fdds::IContentFilter& filter, const SerializedPayload_t& payload)
{
    return filter.evaluate(payload, fdds::IContentFilter::FilterSampleInfo{}, eprosima::fastrtps::rtps::GUID_t{});
}

TEST(AddresseeFilter, ReadsTheReceiverWhereFastddsgenSerializesIt)
{
    const auto* member = addressee_member(chain_type);
    ASSERT_NE(member, nullptr);
    EXPECT_EQ(member->member, "receiver");
    for (const std::uint32_t receiver : {0u, 1u, 41u, 167u, 0x01020304u, 0xFFFFFFFFu}) {
        SCOPED_TRACE(receiver);
        const auto payload = serialize(message_to(receiver ^ 5u, receiver));
        EXPECT_EQ(read_addressee(payload, member->offset), receiver);
        EXPECT_EQ(read_addressee(byte_swapped(payload, member->offset), member->offset), receiver) << "big-endian";
    }
}

TEST(AddresseeFilter, OnlyChainMessagesAreAddressed)
{
    EXPECT_EQ(addressee_member("swarm_msgs::Sensors"), nullptr);
    EXPECT_EQ(addressee_member("ChainMessage"), nullptr);
}

TEST(AddresseeFilter, PassesExactlyTheSamplesAddressedToItsRobot)
{
    const auto made = make(chain_type, "receiver", {"7"});
    ASSERT_EQ(made.code, ReturnCode_t::RETCODE_OK);
    ASSERT_NE(made.filter, nullptr);
    EXPECT_TRUE(passes(*made.filter, serialize(message_to(3, 7))));
    EXPECT_FALSE(passes(*made.filter, serialize(message_to(7, 3)))) << "sent by 7, not to it";
    EXPECT_FALSE(passes(*made.filter, serialize(message_to(7, 8))));
    EXPECT_FALSE(passes(*made.filter, serialize(message_to(7, 7 + (1u << 16)))));
    EXPECT_EQ(addressee_filter_factory().delete_content_filter(addressee_filter_class, made.filter),
              ReturnCode_t::RETCODE_OK);
}

TEST(AddresseeFilter, AnUpdateOfTheParameterReaddressesTheFilter)
{
    auto made = make(chain_type, "receiver", {"7"});
    ASSERT_EQ(made.code, ReturnCode_t::RETCODE_OK);
    fdds::LoanableSequence<const char*> params(1);
    params.length(1);
    params[0] = "9";
    // Fast DDS passes no expression when only the parameters change, and the old instance.
    ASSERT_EQ(addressee_filter_factory().create_content_filter(addressee_filter_class, chain_type, nullptr, nullptr,
                                                               params, made.filter),
              ReturnCode_t::RETCODE_OK);
    EXPECT_TRUE(passes(*made.filter, serialize(message_to(3, 9))));
    EXPECT_FALSE(passes(*made.filter, serialize(message_to(3, 7))));
    addressee_filter_factory().delete_content_filter(addressee_filter_class, made.filter);
}

TEST(AddresseeFilter, RefusesWhatItCannotFilter)
{
    EXPECT_EQ(make(chain_type, "sender", {"7"}).code, ReturnCode_t::RETCODE_BAD_PARAMETER) << "another member";
    EXPECT_EQ(make(chain_type, "receiver = %0", {"7"}).code, ReturnCode_t::RETCODE_BAD_PARAMETER) << "SQL";
    EXPECT_EQ(make("swarm_msgs::Sensors", "robot_id", {"7"}).code, ReturnCode_t::RETCODE_BAD_PARAMETER);
    for (const char* bad : {"", "x7", "7x", "-1", "4294967296", " 7"})
        EXPECT_EQ(make(chain_type, "receiver", {bad}).code, ReturnCode_t::RETCODE_BAD_PARAMETER) << '"' << bad << '"';
    EXPECT_EQ(make(chain_type, "receiver", {}).code, ReturnCode_t::RETCODE_BAD_PARAMETER);
    EXPECT_EQ(make(chain_type, "receiver", {"7", "8"}).code, ReturnCode_t::RETCODE_BAD_PARAMETER);
}

TEST(AddresseeFilter, APayloadThatIsNotPlainCdrOrTooShortIsNotAddressedToAnyone)
{
    const auto* member = addressee_member(chain_type);
    ASSERT_NE(member, nullptr);
    auto payload = serialize(message_to(3, 7));
    auto parameter_list = byte_swapped(payload, member->offset);
    parameter_list.data[1] = 3; // PL_CDR_LE: a mutable type's encoding, not ours
    EXPECT_EQ(read_addressee(parameter_list, member->offset), std::nullopt);
    payload.length = static_cast<std::uint32_t>(4 + member->offset + 3);
    EXPECT_EQ(read_addressee(payload, member->offset), std::nullopt);
    SerializedPayload_t empty;
    EXPECT_EQ(read_addressee(empty, member->offset), std::nullopt);
}

} // namespace
} // namespace swarm::dds
