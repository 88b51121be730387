// Chain messages packed into a robot-state sample (msgs/chain_bundle.hpp, dds.chain: world): what
// is packed unpacks to the same messages in the same order, and bytes that are not a bundle are
// refused rather than read.
#include "msgs/chain_bundle.hpp"

#include <gtest/gtest.h>

namespace swarm::dds {
namespace {

swarm_msgs::ChainMessage message(std::uint32_t sender, std::uint32_t seq, std::size_t blocks)
{
    swarm_msgs::ChainMessage m;
    m.sender(sender);
    m.receiver(sender + 1);
    m.tick(1000 + seq);
    m.seq(seq);
    m.kind(4);
    m.blocks().resize(blocks);
    for (std::size_t i = 0; i < blocks; ++i)
        m.blocks()[i].header().number(i + 1);
    return m;
}

TEST(ChainBundle, PackedMessagesUnpackToTheSameMessagesInOrder)
{
    const std::vector<swarm_msgs::ChainMessage> messages{message(3, 0, 0), message(3, 1, 5), message(3, 2, 1)};
    const auto bytes = pack(messages);
    const auto back = unpack(bytes);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, messages);
    EXPECT_TRUE(pack({}).empty()) << "no messages, no bytes";
    EXPECT_EQ(unpack({}), std::vector<swarm_msgs::ChainMessage>{});
}

TEST(ChainBundle, BytesThatAreNoBundleAreRefused)
{
    auto bytes = pack({message(1, 0, 2)});
    auto truncated = bytes;
    truncated.resize(bytes.size() - 3);
    EXPECT_FALSE(unpack(truncated)) << "cut short";
    auto longer = bytes;
    longer.push_back(0);
    EXPECT_FALSE(unpack(longer)) << "a byte after the last message";
    std::vector<std::uint8_t> forged{0xff, 0xff, 0xff, 0x7f}; // two billion messages, none there
    EXPECT_FALSE(unpack(forged));
}

} // namespace
} // namespace swarm::dds
