// The wire types' TypeObjects are registered once per process, by the participant, and never
// by a message's constructor: fastddsgen's generated constructors re-registered every type of
// the IDL, which was the largest share of a node's CPU at 84 robot processes (docs/decisions.md).
// Each test runs in a process of its own (gtest_discover_tests), so the factory starts empty.
#include "SwarmPubSubTypes.h"
#include "SwarmTypeObject.h"

#include <fastrtps/types/TypeObjectFactory.h>

#include <gtest/gtest.h>

namespace {

const eprosima::fastrtps::types::TypeObject* registered(const char* name)
{
    return eprosima::fastrtps::types::TypeObjectFactory::get_instance()->get_type_object(name, true);
}

TEST(TypeRegistration, BuildingMessagesRegistersNoType)
{
    swarm_msgs::ChainMessage chain;
    chain.blocks().resize(3);
    chain.blocks()[0].transactions().resize(2);
    const swarm_msgs::Sensors sensors;
    const swarm_msgs::ClockTick tick;
    EXPECT_EQ(registered("swarm_msgs::ChainMessage"), nullptr);
    EXPECT_EQ(registered("swarm_msgs::Sensors"), nullptr);
    EXPECT_EQ(registered("swarm_msgs::ClockTick"), nullptr);
    registerSwarmTypes(); // what a participant does, once: the check above can see a registration
    EXPECT_NE(registered("swarm_msgs::ChainMessage"), nullptr);
    EXPECT_NE(registered("swarm_msgs::Sensors"), nullptr);
}

} // namespace
