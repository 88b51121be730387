#pragma once
#include "common/line_file.hpp"
#include "common/robot_io.hpp"

#include <string>

namespace swarm::world {

/// The world trace: one tab-separated line per robot and tick (tick, robot, x, y, theta,
/// behaviour). Fixed-precision text, so two equal runs give byte-identical files. Whole lines,
/// written by flush() (the world calls it at the end of each tick); a failed write is a FileError.
class TraceWriter {
public:
    /// Throws FileError when the file cannot be created.
    explicit TraceWriter(const std::string& path);

    void write(Tick tick, RobotId id, const Pose& pose, Behaviour behaviour);
    void flush() { m_file.flush(); }
    void close() { m_file.close(); }

private:
    LineFile m_file;
};

} // namespace swarm::world
