#include "world/io/trace_writer.hpp"

#include <cstdio>

namespace swarm::world {

TraceWriter::TraceWriter(const std::string& path) : m_file(path, "trace file")
{
    m_file.line("tick\trobot\tx\ty\ttheta\tbehaviour");
}

void TraceWriter::write(Tick tick, RobotId id, const Pose& pose, Behaviour behaviour)
{
    char text[256];
    const int n = std::snprintf(text, sizeof text, "%llu\t%u\t%.6f\t%.6f\t%.6f\t%.*s",
                                static_cast<unsigned long long>(tick), id, pose.x, pose.y, pose.theta,
                                static_cast<int>(to_string(behaviour).size()), to_string(behaviour).data());
    if (n < 0 || static_cast<std::size_t>(n) >= sizeof text)
        throw FileError("a trace line does not fit in " + std::to_string(sizeof text) + " bytes: " + m_file.name());
    m_file.line(std::string_view(text, static_cast<std::size_t>(n)));
}

} // namespace swarm::world
