#include "world/io/fire_log.hpp"

#include <sstream>

namespace swarm::world {

namespace {

std::string ids(const std::vector<RobotId>& v)
{
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
        s += (i ? "," : "") + std::to_string(v[i]);
    return s + "]";
}

} // namespace

FireLog::FireLog(const std::string& path) : m_file(std::fopen(path.c_str(), "w"))
{
    if (m_file == nullptr)
        throw FileError("cannot create fire log " + path);
}

FireLog::~FireLog() { std::fclose(m_file); }

void FireLog::write(const WaterEvent& e)
{
    std::fprintf(m_file, "{\"tick\":%llu,\"water_on\":%s,\"at_patch\":%s}\n", static_cast<unsigned long long>(e.tick),
                 ids(e.started).c_str(), ids(e.at_patch).c_str());
    if (e.put_out)
        std::fprintf(m_file, "{\"tick\":%llu,\"fire_out\":true,\"shooters\":%s}\n",
                     static_cast<unsigned long long>(e.tick), ids(e.at_patch).c_str());
}

} // namespace swarm::world
