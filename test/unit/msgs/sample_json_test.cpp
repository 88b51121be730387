// swarm-monitor echo's JSON: every field of a sample, under its IDL name, and valid JSON.
#include "common/json.hpp"
#include "msgs/sample_json.hpp"

#include <gtest/gtest.h>

namespace {

using swarm::parse_json;
using swarm::dds::to_json;

TEST(SampleJson, AChainMessageDecodesItsBlocksTransactionsAndHashesAsHex)
{
    swarm_msgs::ChainMessage m;
    m.sender(2);
    m.receiver(5);
    m.tick(77);
    m.seq(9);
    m.kind(1);
    swarm_msgs::BlockMsg block;
    block.header().number(12);
    block.header().parent()[0] = 0xab;
    block.header().parent()[31] = 0x01;
    swarm_msgs::TransactionMsg tx;
    tx.call(0);
    tx.x_mm(-1500);
    tx.nonce(3);
    block.transactions().push_back(tx);
    m.blocks().push_back(block);

    const auto v = parse_json(to_json(m));
    EXPECT_EQ(v.find("sender")->integer, 2);
    EXPECT_EQ(v.find("receiver")->integer, 5);
    EXPECT_EQ(v.find("kind")->integer, 1);
    const auto& b = v.find("blocks")->array.at(0);
    const std::string parent = b.find("header")->find("parent")->string;
    ASSERT_EQ(parent.size(), 64u);
    EXPECT_EQ(parent.substr(0, 2), "ab");
    EXPECT_EQ(parent.substr(62), "01");
    EXPECT_EQ(b.find("header")->find("number")->integer, 12);
    EXPECT_EQ(b.find("seal")->string.size(), 128u);
    const auto& t = b.find("transactions")->array.at(0);
    EXPECT_EQ(t.find("x_mm")->integer, -1500);
    EXPECT_EQ(t.find("nonce")->integer, 3);
    EXPECT_EQ(t.find("from")->string.size(), 40u);
    EXPECT_EQ(v.find("status")->find("head")->string.size(), 64u);
}

TEST(SampleJson, EveryStateTopicKeepsItsFields)
{
    swarm_msgs::Sensors s;
    s.robot_id(4);
    s.proximity()[7] = 0.25;
    swarm_msgs::RabNeighbour n;
    n.id(1);
    n.range(0.3);
    s.neighbours().push_back(n);
    const auto sensors = parse_json(to_json(s));
    EXPECT_EQ(sensors.find("proximity")->array.size(), 8u);
    EXPECT_DOUBLE_EQ(sensors.find("proximity")->array[7].number, 0.25);
    EXPECT_DOUBLE_EQ(sensors.find("neighbours")->array.at(0).find("range")->number, 0.3);

    swarm_msgs::WorldState w;
    w.robots().resize(3);
    w.fire().burning(true);
    const auto world = parse_json(to_json(w));
    EXPECT_EQ(world.find("robots")->array.size(), 3u);
    EXPECT_TRUE(world.find("fire")->find("burning")->boolean);

    swarm_msgs::Actuation a;
    a.tick(-1);
    a.behaviour(2);
    EXPECT_EQ(parse_json(to_json(a)).find("tick")->integer, -1);
    EXPECT_EQ(parse_json(to_json(a)).find("behaviour")->string, "at_fire")
        << "a behaviour by its name, as chain shows it";
    a.behaviour(200);
    EXPECT_EQ(parse_json(to_json(a)).find("behaviour")->integer, 200) << "a value no behaviour has stays a number";
    w.robots()[1].behaviour(3);
    EXPECT_EQ(parse_json(to_json(w)).find("robots")->array[1].find("behaviour")->string, "extinguish");

    swarm_msgs::ClockTick c;
    c.alive({true, false});
    EXPECT_EQ(parse_json(to_json(c)).find("alive")->array.size(), 2u);

    swarm_msgs::Links l;
    l.adjacency().resize(2);
    l.adjacency()[1].neighbours({0});
    EXPECT_EQ(parse_json(to_json(l)).find("adjacency")->array[1].find("neighbours")->array[0].integer, 0);
}

} // namespace
