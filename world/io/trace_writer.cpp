#include "world/io/trace_writer.hpp"

namespace swarm::world {

TraceWriter::TraceWriter(const std::string& path) : m_file(std::fopen(path.c_str(), "w"))
{
    if (m_file == nullptr)
        throw FileError("cannot create trace file " + path);
    std::fputs("tick\trobot\tx\ty\ttheta\tbehaviour\n", m_file);
}

TraceWriter::~TraceWriter() { std::fclose(m_file); }

void TraceWriter::write(Tick tick, RobotId id, const Pose& pose, Behaviour behaviour)
{
    std::fprintf(m_file, "%llu\t%u\t%.6f\t%.6f\t%.6f\t%.*s\n", static_cast<unsigned long long>(tick), id, pose.x,
                 pose.y, pose.theta, static_cast<int>(to_string(behaviour).size()), to_string(behaviour).data());
}

} // namespace swarm::world
