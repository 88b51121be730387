#pragma once
#include "common/file_error.hpp"
#include "common/robot_io.hpp"

#include <cstdio>
#include <string>

namespace swarm::world {

/// The world trace: one tab-separated line per robot and tick (tick, robot, x, y, theta,
/// behaviour). Fixed-precision text, so two equal runs give byte-identical files.
class TraceWriter {
public:
    /// Throws FileError when the file cannot be created.
    explicit TraceWriter(const std::string& path);
    ~TraceWriter();
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;

    void write(Tick tick, RobotId id, const Pose& pose, Behaviour behaviour);

private:
    std::FILE* m_file;
};

} // namespace swarm::world
