#include "world/dds/world_msgs.hpp"

namespace swarm::world {

swarm_msgs::Links links_msg(Tick tick, const LinkMask& links)
{
    swarm_msgs::Links msg;
    msg.tick(tick);
    msg.adjacency().resize(links.size());
    for (RobotId id = 0; id < links.size(); ++id) {
        msg.adjacency()[id].robot_id(id);
        msg.adjacency()[id].neighbours(links.neighbours(id));
    }
    return msg;
}

swarm_msgs::WorldState world_state_msg(const World& world, const std::vector<Behaviour>& behaviour)
{
    swarm_msgs::WorldState msg;
    msg.tick(world.tick());
    msg.sim_time(world.sim_time());
    msg.robots().resize(world.robot_count());
    for (RobotId id = 0; id < world.robot_count(); ++id) {
        auto& r = msg.robots()[id];
        const auto& p = world.pose(id);
        r.id(id);
        r.pose().x(p.x);
        r.pose().y(p.y);
        r.pose().theta(p.theta);
        r.behaviour(static_cast<std::uint8_t>(behaviour.at(id)));
        r.alive(world.alive(id));
    }
    const auto& fire = world.fire();
    msg.fire().x(fire.centre.x());
    msg.fire().y(fire.centre.y());
    msg.fire().radius(fire.radius);
    msg.fire().burning(fire.burning);
    return msg;
}

swarm_msgs::ClockTick tick_msg(const World& world, const std::vector<swarm_msgs::ChainCount>& chain_counts,
                               bool final_tick)
{
    swarm_msgs::ClockTick msg;
    msg.tick(world.tick());
    msg.sim_time(world.sim_time());
    msg.final_tick(final_tick);
    msg.chain_counts(chain_counts);
    std::vector<bool> alive(world.robot_count());
    for (RobotId id = 0; id < world.robot_count(); ++id)
        alive[id] = world.alive(id);
    msg.alive(alive);
    return msg;
}

} // namespace swarm::world
