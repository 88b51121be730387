#pragma once
// Who is which DDS participant in a run: no DDS here, so that the run's domain rules can use it.
#include <cstdint>

namespace swarm::dds {

/// The participant ids of a run of `robots`, defined here alone. Fixed ids give fixed ports, so
/// that unicast discovery finds every peer by probing the ids 0 .. probed() on each host.
class ParticipantIds {
public:
    explicit ParticipantIds(int robots) : m_robots(robots) {}
    [[nodiscard]] int world() const { return 0; }
    /// A node process, by its first robot: robot k's own process is k + 1.
    [[nodiscard]] int node(std::uint32_t first_robot) const { return static_cast<int>(first_robot) + 1; }
    /// The tools that join a run, each above every node's id so that the swarm's probes find it.
    [[nodiscard]] int injector() const { return m_robots + 2; }
    [[nodiscard]] int monitor() const { return m_robots + 3; }
    [[nodiscard]] int intruder() const { return m_robots + 4; }
    /// The highest id every participant probes.
    [[nodiscard]] int probed() const { return m_robots + 8; }
    /// A restarted node's: one its killed process did not hold, above the probed ids (it probes
    /// them, and they learn of it from its announcements).
    [[nodiscard]] int restarted_node(std::uint32_t first_robot) const
    {
        return probed() + 1 + static_cast<int>(first_robot);
    }
    /// The highest id of the run, the last robot's restarted node (2 × robots + 8): a domain's
    /// ports must hold it.
    [[nodiscard]] int highest() const { return probed() + m_robots; }
    /// The world and the node processes, one per robot at most.
    [[nodiscard]] int run_participants() const { return m_robots + 1; }
    /// Those and a tool that joins them (the monitor, the injector, the intruder).
    [[nodiscard]] int with_a_tool() const { return run_participants() + 1; }

private:
    int m_robots;
};

} // namespace swarm::dds
