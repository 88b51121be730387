#include "world/io/fire_log.hpp"

#include "common/json.hpp"
#include "world/io/log_fields.hpp"

namespace swarm::world {

void FireLog::write(const WaterEvent& e)
{
    namespace f = fire_fields;
    JsonWriter water;
    water.begin_object().key(f::tick).value(e.tick);
    water.key(f::water_on).array(e.started).key(f::at_patch).array(e.at_patch).end_object();
    m_file.line(water.str());
    if (e.put_out) {
        JsonWriter out;
        out.begin_object().key(f::tick).value(e.tick).key(f::fire_out).value(true);
        out.key(f::shooters).array(e.shooters).end_object();
        m_file.line(out.str());
    }
}

} // namespace swarm::world
