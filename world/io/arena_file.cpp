#include "world/io/arena_file.hpp"

#include "common/json.hpp"
#include "common/line_file.hpp"

namespace swarm::world {

void write_arena(const std::string& path, const World& world)
{
    JsonWriter w;
    w.begin_object().key("half_side").value(world.arena_half_side()).key("fire").begin_object();
    w.key("x").value(world.fire().centre.x()).key("y").value(world.fire().centre.y());
    w.key("radius").value(world.fire().radius).end_object().end_object();
    LineFile file(path, "arena file");
    file.line(w.str());
    file.close();
}

} // namespace swarm::world
