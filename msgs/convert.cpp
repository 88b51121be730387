#include "msgs/convert.hpp"

#include <cmath>

namespace swarm::dds {

swarm_msgs::Sensors to_msg(RobotId id, const SensorReadings& readings)
{
    swarm_msgs::Sensors msg;
    msg.robot_id(id);
    msg.tick(readings.tick);
    msg.pose().x(readings.pose.x);
    msg.pose().y(readings.pose.y);
    msg.pose().theta(readings.pose.theta);
    for (std::size_t i = 0; i < proximity_sensor_count; ++i)
        msg.proximity()[i] = readings.proximity[i];
    for (std::size_t i = 0; i < ground_sensor_count; ++i)
        msg.ground()[i] = readings.ground[i];
    msg.neighbours().reserve(readings.neighbours.size());
    for (const auto& n : readings.neighbours) {
        swarm_msgs::RabNeighbour m;
        m.id(n.id);
        m.range(n.range);
        m.bearing(n.bearing);
        msg.neighbours().push_back(m);
    }
    return msg;
}

SensorReadings from_msg(const swarm_msgs::Sensors& msg)
{
    SensorReadings r;
    r.tick = msg.tick();
    r.pose = Pose{msg.pose().x(), msg.pose().y(), msg.pose().theta()};
    for (std::size_t i = 0; i < proximity_sensor_count; ++i)
        r.proximity[i] = msg.proximity()[i];
    for (std::size_t i = 0; i < ground_sensor_count; ++i)
        r.ground[i] = msg.ground()[i];
    r.neighbours.reserve(msg.neighbours().size());
    for (const auto& n : msg.neighbours())
        r.neighbours.push_back(RabReading{n.id(), n.range(), n.bearing()});
    return r;
}

swarm_msgs::Actuation to_msg(RobotId id, std::int64_t tick, const Actuation& actuation,
                             const std::map<RobotId, std::uint32_t>& chain_sent)
{
    swarm_msgs::Actuation msg;
    msg.robot_id(id);
    msg.tick(tick);
    msg.left_speed(actuation.left_speed);
    msg.right_speed(actuation.right_speed);
    msg.water(actuation.water);
    msg.behaviour(static_cast<std::uint8_t>(actuation.behaviour));
    for (const auto& [receiver, count] : chain_sent) {
        swarm_msgs::ChainCount c;
        c.sender(id);
        c.receiver(receiver);
        c.count(count);
        msg.chain_sent().push_back(c);
    }
    return msg;
}

std::optional<Actuation> from_msg(const swarm_msgs::Actuation& msg)
{
    if (!std::isfinite(msg.left_speed()) || !std::isfinite(msg.right_speed()))
        return std::nullopt;
    if (msg.behaviour() > static_cast<std::uint8_t>(Behaviour::done))
        return std::nullopt;
    Actuation a;
    a.left_speed = msg.left_speed();
    a.right_speed = msg.right_speed();
    a.water = msg.water();
    a.behaviour = static_cast<Behaviour>(msg.behaviour());
    return a;
}

} // namespace swarm::dds
