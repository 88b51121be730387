#pragma once
// Topic names are a public interface (README "Topics"): monitors and recorders rely on them.
namespace swarm::topics {
inline constexpr const char* tick = "swarm/tick";
inline constexpr const char* sensors = "swarm/sensors";
inline constexpr const char* links = "swarm/links";
inline constexpr const char* actuation = "swarm/actuation";
inline constexpr const char* world = "swarm/world";
inline constexpr const char* chain = "swarm/chain";
} // namespace swarm::topics
