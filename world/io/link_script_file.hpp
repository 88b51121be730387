#pragma once
// Reads a scripted link mask (world/core/link_script.hpp) from a text file:
//
//   # ticks: groups of mutually linked robots, separated by '|'; "all" is every robot
//   0-399: all
//   400-899: 0 1 2 | 3 4 5 6 7
//   900-: all
#include "common/file_error.hpp"
#include "world/core/link_script.hpp"

#include <string>

namespace swarm::world {

/// Throws FileError "FILE:LINE: reason" for a line it cannot read, or a robot id not
/// below `robots`; FileError "FILE: cannot open" for a file it cannot open.
LinkScript read_link_script(const std::string& path, std::size_t robots);
LinkScript parse_link_script(const std::string& text, const std::string& name, std::size_t robots);

} // namespace swarm::world
