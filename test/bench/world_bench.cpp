// CPU cost of one world tick as the DDS adapter will drive it: step(), then sense() for every
// robot and links(). Swarms at the paper's top density (6 robots/m², Table 1): 21, 42, 168 robots.
// Every robot cruises straight, so most of them end up pressed against a wall or a neighbour,
// which is the expensive case for collision resolution.
#include "world/core/world.hpp"

#include <cstdio>
#include <ctime>
#include <vector>

namespace {

double cpu_seconds()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Result {
    double step_ms = 0.0;
    double sense_ms = 0.0;
    double links_per_robot = 0.0;
    double checksum = 0.0;
};

Result run(int robots, int ticks)
{
    swarm::ScenarioConfig config;
    config.swarm.density = 6.0;
    config.swarm.robots = robots;
    config.arena.area = robots / config.swarm.density;
    swarm::world::World world(config);

    const std::vector<swarm::Actuation> cruise(world.robot_count(),
                                               swarm::Actuation{config.robot.cruise_speed, config.robot.cruise_speed});
    Result result;
    double step_s = 0.0;
    double sense_s = 0.0;
    std::size_t links = 0;
    for (int t = 0; t < ticks; ++t) {
        const double t0 = cpu_seconds();
        world.step(cruise);
        const double t1 = cpu_seconds();
        for (swarm::RobotId id = 0; id < world.robot_count(); ++id) {
            const swarm::SensorReadings readings = world.sense(id);
            result.checksum +=
                readings.proximity[0] + readings.ground[1] + static_cast<double>(readings.neighbours.size());
        }
        const swarm::world::LinkMask& mask = world.links();
        for (swarm::RobotId id = 0; id < mask.size(); ++id)
            links += mask.neighbours(id).size();
        sense_s += cpu_seconds() - t1;
        step_s += t1 - t0;
    }
    result.step_ms = 1e3 * step_s / ticks;
    result.sense_ms = 1e3 * sense_s / ticks;
    result.links_per_robot = static_cast<double>(links) / (static_cast<double>(ticks) * robots);
    return result;
}

} // namespace

int main()
{
    constexpr int ticks = 1000;
    std::printf("%8s %10s %12s %12s %12s %14s\n", "robots", "area_m2", "step_ms", "sense_ms", "total_ms",
                "links/robot");
    for (const int robots : {21, 42, 168}) {
        const Result r = run(robots, ticks);
        std::printf("%8d %10.2f %12.4f %12.4f %12.4f %14.2f\n", robots, robots / 6.0, r.step_ms, r.sense_ms,
                    r.step_ms + r.sense_ms, r.links_per_robot);
        if (r.checksum < 0)
            return 1; // keeps the sensing from being optimised away
    }
    return 0;
}
