#include "world/io/fire_log.hpp"

#include "world/io/fire_record.hpp"

namespace swarm::world {

namespace {

std::vector<record::RobotNumber> robots(const std::vector<RobotId>& ids)
{
    std::vector<record::RobotNumber> out;
    for (const RobotId id : ids)
        out.push_back({id});
    return out;
}

} // namespace

void FireLog::write(const WaterEvent& e)
{
    FireLineRecord water;
    water.tick = e.tick;
    water.water_on = robots(e.started);
    water.at_patch = robots(e.at_patch);
    m_file.line(record::encode(water));
    if (e.put_out) {
        FireLineRecord out;
        out.tick = water.tick;
        out.fire_out = true;
        out.shooters = robots(e.shooters);
        m_file.line(record::encode(out));
    }
}

} // namespace swarm::world
