// swarm-monitor foxglove without a socket: the Foxglove WebSocket protocol's server side (frames,
// advertise, what clients may subscribe to), and the swarm in Foxglove's schemas.
#include "common/json.hpp"
#include "run/monitor/foxglove_protocol.hpp"
#include "run/monitor/foxglove_scene.hpp"

#include <gtest/gtest.h>

namespace {

using namespace swarm;
using namespace swarm::monitor;

const std::vector<FoxgloveChannel> channels = {
    {1, "/swarm/tick", "cdr", "swarm_msgs::ClockTick", "omgidl", "module swarm_msgs {};"},
    {2, "/swarm/scene", "json", "foxglove.SceneUpdate", "jsonschema", "{}"}};

TEST(FoxgloveProtocol, AMessageFrameIsOpcodeOneSubscriptionAndLogTimeLittleEndianThenThePayload)
{
    const auto frame = message_data(0x01020304, 0x1122334455667788ULL, "cdr!");
    EXPECT_EQ(frame, std::string("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11"
                                 "cdr!",
                                 17));
}

TEST(FoxgloveProtocol, AdvertisesEveryChannelWithItsSchema)
{
    const auto v = parse_json(advertise(channels));
    EXPECT_EQ(v.find("op")->string, "advertise");
    const auto& list = v.find("channels")->array;
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0].find("id")->integer, 1);
    EXPECT_EQ(list[0].find("topic")->string, "/swarm/tick");
    EXPECT_EQ(list[0].find("schemaEncoding")->string, "omgidl");
    EXPECT_EQ(list[1].find("schemaName")->string, "foxglove.SceneUpdate");
    EXPECT_EQ(parse_json(server_info("swarm-monitor x", "x")).find("op")->string, "serverInfo");
}

TEST(FoxgloveProtocol, SubscriptionsFollowTheClientsAndRefuseWhatTheyCannotBe)
{
    FoxgloveSubscriptions s;
    EXPECT_EQ(
        s.on_text(7, R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":1},{"id":5,"channelId":2}]})", channels),
        std::nullopt);
    EXPECT_EQ(s.on_text(8, R"({"op":"subscribe","subscriptions":[{"id":3,"channelId":1}]})", channels), std::nullopt);
    EXPECT_EQ(s.of(1), (std::vector<std::pair<FoxgloveSubscriptions::Client, std::uint32_t>>{{7, 0}, {8, 3}}));
    EXPECT_EQ(s.on_text(7, R"({"op":"unsubscribe","subscriptionIds":[0]})", channels), std::nullopt);
    EXPECT_EQ(s.of(1).size(), 1u);
    EXPECT_EQ(s.of(2).size(), 1u);
    s.forget(8);
    EXPECT_TRUE(s.of(1).empty());
    EXPECT_EQ(s.on_text(7, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":9}]})", channels), "no channel 9");
    EXPECT_EQ(s.on_text(7, R"({"op":"advertise","channels":[]})", channels),
              "op advertise is not one this server offers");
    EXPECT_EQ(s.on_text(7, R"({"subscriptions":[]})", channels), "a message needs \"op\"");
    EXPECT_EQ(s.on_text(7, R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})", channels),
              "a subscription needs \"id\" and \"channelId\"");
    EXPECT_TRUE(s.on_text(7, "{", channels)->starts_with("not JSON"));
}

TEST(FoxgloveScene, DrawsRobotsByBehaviourWithIdsAndHeadingsTheFireTheWallsAndTheLinks)
{
    swarm_msgs::WorldState world;
    world.robots().resize(2);
    world.robots()[0].id(0);
    world.robots()[0].alive(true);
    world.robots()[0].behaviour(3); // extinguish
    world.robots()[0].pose().x(0.5);
    world.robots()[1].id(1);
    world.robots()[1].alive(false);
    world.robots()[1].pose().x(-0.5);
    world.fire().radius(0.3);
    world.fire().burning(true);
    swarm_msgs::Links links;
    links.adjacency().resize(2);
    links.adjacency()[0].robot_id(0);
    links.adjacency()[0].neighbours({1});
    links.adjacency()[1].robot_id(1);
    links.adjacency()[1].neighbours({0});
    const auto v = parse_json(scene_update(world, &links, {0.035, 1.0}, 2'500'000'000));
    const auto& e = v.find("entities")->array.at(0);
    EXPECT_EQ(e.find("frame_id")->string, "arena");
    EXPECT_EQ(e.find("timestamp")->find("sec")->integer, 2);
    EXPECT_EQ(e.find("timestamp")->find("nsec")->integer, 500'000'000);
    const auto& spheres = e.find("spheres")->array;
    ASSERT_EQ(spheres.size(), 2u);
    EXPECT_DOUBLE_EQ(spheres[0].find("pose")->find("position")->find("x")->number, 0.5);
    EXPECT_GT(spheres[0].find("color")->find("r")->number, 0.8) << "extinguishing is red";
    EXPECT_DOUBLE_EQ(spheres[1].find("color")->find("r")->number, 0.5) << "the dead are grey";
    EXPECT_EQ(e.find("texts")->array.at(1).find("text")->string, "1");
    EXPECT_EQ(e.find("arrows")->array.size(), 2u);
    EXPECT_LT(e.find("cylinders")->array.at(0).find("color")->find("r")->number, 0.2) << "a burning fire is dark";
    const auto& lines = e.find("lines")->array;
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0].find("points")->array.size(), 4u) << "the walls";
    EXPECT_EQ(lines[1].find("points")->array.size(), 2u) << "one link, once";
    // Without the arena's size (a run found by --domain) and before a link mask: no walls, no links.
    EXPECT_TRUE(
        parse_json(scene_update(world, nullptr, {}, 0)).find("entities")->array[0].find("lines")->array.empty());
}

TEST(FoxgloveScene, ChainHeadsAreOneHeightPerRobotForThePlotPanel)
{
    const auto v = parse_json(chain_heads(42, {{0, 5}, {2, 7}}, 3));
    EXPECT_EQ(v.find("tick")->integer, 42);
    const auto& h = v.find("heights")->array;
    ASSERT_EQ(h.size(), 3u);
    EXPECT_EQ(h[0].integer, 5);
    EXPECT_EQ(h[1].integer, -1) << "not heard yet";
    EXPECT_EQ(h[2].integer, 7);
}

} // namespace
