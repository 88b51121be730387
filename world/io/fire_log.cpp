#include "world/io/fire_log.hpp"

#include "common/json.hpp"
#include "world/io/log_fields.hpp"

namespace swarm::world {

namespace {

void write_line(std::FILE* file, const JsonWriter& w)
{
    std::fputs(w.str().c_str(), file);
    std::fputc('\n', file);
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
    namespace f = fire_fields;
    JsonWriter water;
    water.begin_object().key(f::tick).value(e.tick);
    water.key(f::water_on).array(e.started).key(f::at_patch).array(e.at_patch).end_object();
    write_line(m_file, water);
    if (e.put_out) {
        JsonWriter out;
        out.begin_object().key(f::tick).value(e.tick).key(f::fire_out).value(true);
        out.key(f::shooters).array(e.at_patch).end_object();
        write_line(m_file, out);
    }
}

} // namespace swarm::world
