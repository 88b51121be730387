#pragma once
// One line of fire.jsonl as a typed record (common/record.hpp): the robots that turned their
// water on in a tick and those of them at the patch, or the tick the fire went out and who put
// it out. The world writes it (fire_log.cpp), the metrics read it (run/metrics/run_logs.cpp).
#include "common/record.hpp"
#include "world/io/log_fields.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::world {

struct FireLineRecord {
    static constexpr const char* where = "a fire line";
    std::uint64_t tick = 0;
    std::optional<std::vector<record::RobotNumber>> water_on;
    std::optional<std::vector<record::RobotNumber>> at_patch;
    std::optional<bool> fire_out;
    std::optional<std::vector<record::RobotNumber>> shooters;
    template <class Self, class Io> static void fields(Self& s, Io& io)
    {
        namespace f = fire_fields;
        io.required(f::tick, s.tick);
        io.optional(f::water_on, s.water_on);
        io.optional(f::at_patch, s.at_patch);
        io.optional(f::fire_out, s.fire_out);
        io.optional(f::shooters, s.shooters);
    }
    friend bool operator==(const FireLineRecord&, const FireLineRecord&) = default;
};

} // namespace swarm::world
