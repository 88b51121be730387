#pragma once
// RUN/fire.jsonl, the world's ground truth about the fire: a line for each tick in which some
// robot turned its water on, and one when the fire went out. swarm-world and swarm-sim both
// write it, byte for byte the same.
#include "common/line_file.hpp"
#include "world/core/fire_patch.hpp"

#include <string>

namespace swarm::world {

class FireLog {
public:
    /// Throws FileError when the file cannot be created.
    explicit FireLog(const std::string& path) : m_file(path, "fire log") {}

    void write(const WaterEvent& event);
    /// The lines of this tick reach the file (one write); throws FileError when it fails.
    void flush() { m_file.flush(); }
    void close() { m_file.close(); }

private:
    LineFile m_file;
};

} // namespace swarm::world
