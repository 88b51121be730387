#include "world/dds/world_summary.hpp"

#include "common/whole_file.hpp"

#include "common/file_error.hpp"
#include "common/json.hpp"
#include "world/io/log_fields.hpp"

#include <fstream>
#include <stdexcept>

namespace swarm::world {

std::string summary_json(const RunSummary& s)
{
    namespace f = summary_fields;
    JsonWriter w;
    w.begin_object();
    w.key(f::ticks).value(s.ticks);
    w.key(f::acknowledged).array(s.acknowledged);
    w.key(f::dead).array(s.dead);
    w.key(f::died_at).array(s.died_at);
    if (!s.restarts.empty()) { // only then, so that a run without one keeps its bytes
        w.key(f::restarts).begin_array();
        for (const auto& r : s.restarts)
            w.begin_object().key(f::robot).value(r.robot).key(f::tick).value(r.tick).end_object();
        w.end_array();
    }
    w.key(f::invalid_actuations).value(s.invalid_actuations);
    // Six significant digits, as the file had when an ostream wrote it.
    w.key(f::wall_seconds).value(s.wall_seconds, 6);
    w.key(f::interrupted).value(s.interrupted);
    w.end_object();
    return w.str() + "\n";
}

void write_summary(const std::string& path, const RunSummary& summary)
{
    write_whole_file(path, summary_json(summary), "world summary");
}

} // namespace swarm::world
