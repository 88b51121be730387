#pragma once
// The world's file edge fails with one type, so that a caller can tell a bad file from a bad
// config or a DDS failure; what() names the file.
#include <stdexcept>

namespace swarm::world {

/// A world file that cannot be created, opened or read (the trace, the fire log, a link script).
class FileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace swarm::world
