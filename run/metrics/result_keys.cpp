#include "run/metrics/result_keys.hpp"

#include "common/json.hpp"
#include "node/robot/event_record.hpp"
#include "world/io/fire_record.hpp"

namespace swarm::metrics {

const std::vector<ResultKey>& result_keys()
{
    namespace k = result_key;
    static const std::vector<ResultKey> keys{
        {k::seed, "integer"},
        {k::robots, "integer"},
        {k::imposed_delay, "number or null"},
        {k::auto_delay, "boolean", false},
        {k::trigger, "string"},
        {k::final_chain, "object"},
        {k::milestones, "object"},
        {k::a_glbs_time, "number or null"},
        {k::navigation_time, "number or null"},
        {k::dissemination_time, "number or null"},
        {k::s_glbs_time, "number or null"},
        {k::success, "object"},
        {k::failure, "string or null"},
        {k::per_robot, "array"},
        {k::by_delay, "array"},
        {k::dead, "array", false},
        {k::restarts, "array", false},
        {k::warnings, "array", false},
        {k::incomplete, "array", false},
    };
    return keys;
}

std::string schema_json()
{
    JsonWriter w;
    w.begin_object().key("result.json").begin_array();
    for (const ResultKey& key : result_keys())
        w.begin_object()
            .key("key")
            .value(key.name)
            .key("type")
            .value(key.type)
            .key("always")
            .value(key.always)
            .end_object();
    w.end_array();
    // The lines of the JSON-lines files, from the records their writers and readers share.
    record::put_schema(w.key("events/node-K.jsonl"), record::describe<robot::EventRecord>());
    record::put_schema(w.key("fire.jsonl"), record::describe<world::FireLineRecord>());
    w.end_object();
    return w.str() + "\n";
}

} // namespace swarm::metrics
