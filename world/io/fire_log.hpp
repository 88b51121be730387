#pragma once
// RUN/fire.jsonl, the world's ground truth about the fire: a line for each tick in which some
// robot turned its water on, and one when the fire went out. swarm-world and swarm-sim both
// write it, byte for byte the same.
#include "common/file_error.hpp"
#include "world/core/fire_patch.hpp"

#include <cstdio>
#include <string>

namespace swarm::world {

class FireLog {
public:
    /// Throws FileError when the file cannot be created.
    explicit FireLog(const std::string& path);
    ~FireLog();
    FireLog(const FireLog&) = delete;
    FireLog& operator=(const FireLog&) = delete;

    void write(const WaterEvent& event);

private:
    std::FILE* m_file;
};

} // namespace swarm::world
