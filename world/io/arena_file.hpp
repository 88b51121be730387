#pragma once
// RUN/arena.json, what a picture of the run needs besides the trace: the square arena's walls
// and the fire patch, which the seed places. swarm-world and swarm-sim both write it.
//   {"half_side":1.3229,"fire":{"x":-0.85,"y":-0.83,"radius":0.25}}
#include "world/core/world.hpp"

#include <string>

namespace swarm::world {

/// Throws FileError when the file cannot be written.
void write_arena(const std::string& path, const World& world);

} // namespace swarm::world
