// Robots packed into one swarm-node process share the participant's type objects: their
// writers key samples concurrently, and each sample must carry its own robot's key.
#include "msgs/keyed_type.hpp"

#include "SwarmPubSubTypes.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace swarm::dds {
namespace {

using Handle = eprosima::fastrtps::rtps::InstanceHandle_t;

Handle key_alone(std::uint32_t robot)
{
    swarm_msgs::ActuationPubSubType type;
    swarm_msgs::Actuation a;
    a.robot_id(robot);
    Handle h;
    type.getKey(&a, &h);
    return h;
}

/// How many of `rounds` keys per thread came out as another robot's, with one thread per robot
/// keying its own samples on one shared type object.
template <class Type> int wrong_keys(int robots, int rounds)
{
    Type shared;
    std::atomic<int> wrong{0};
    std::vector<std::thread> threads;
    for (int r = 0; r < robots; ++r)
        threads.emplace_back([&, r] {
            const auto robot = static_cast<std::uint32_t>(r);
            const Handle own = key_alone(robot);
            swarm_msgs::Actuation a;
            a.robot_id(robot);
            for (int i = 0; i < rounds; ++i) {
                Handle h;
                shared.getKey(&a, &h);
                if (h != own)
                    ++wrong;
            }
        });
    for (auto& t : threads)
        t.join();
    return wrong.load();
}

TEST(KeyLocked, RobotsKeyingSamplesAtOnceOnOneTypeObjectEachGetTheirOwnKey)
{
    EXPECT_NE(key_alone(1), key_alone(2)) << "distinct robots have distinct instances";
    EXPECT_EQ(wrong_keys<KeyLocked<swarm_msgs::ActuationPubSubType>>(3, 200'000), 0);
}

} // namespace
} // namespace swarm::dds
