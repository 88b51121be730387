#pragma once
// A robot's side of a tick, written once for both transports (the in-process bus of swarm-sim
// and DDS): the robot steps on what the transport brought, the tick's event lines are written
// whole, then the blocks its tree accepted in the tick reach the block store, before any of them
// can leave the robot. A transport only carries what goes in and out.
#include "common/line_file.hpp"
#include "node/chain_files/block_store.hpp"
#include "node/robot/robot_node.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace swarm::node {

/// A robot's files (run/layout.hpp names them).
struct RobotFiles {
    std::string event_log;         ///< JSON lines (node/robot/event_log.hpp)
    std::string block_store;       ///< every block its tree accepted (node/chain_files/block_store.hpp)
    chain_files::StoreOwner owner; ///< whose blocks the store holds
    /// A restarted robot's (issue 10): both files go on after what they hold, the store after
    /// these bytes (read_block_store's valid_bytes), with the robot's restored chain in it.
    std::optional<std::size_t> restart_store_bytes;
};

class RobotDriver {
public:
    /// Creates (or replaces) the files, or for a restart opens them to append; throws FileError.
    RobotDriver(robot::RobotNode& robot, const RobotFiles& files);

    /// One tick: the lines `before` (what the transport has to say first), the robot's step on
    /// `readings` and `arrived`, the lines `after`; the tick's lines in one write; then the
    /// blocks accepted in it in the store, in one write (after the lines that name them, so
    /// that a log never misses what its restored chain holds). Returns what goes out.
    robot::RobotStep tick(const SensorReadings& readings, std::vector<sync::ChainMessage> arrived,
                          const std::vector<std::string>& before = {}, const std::vector<std::string>& after = {});

    /// The run is over, its last tick `last`: the final line, and both files closed (throws
    /// FileError when either did not reach the disk).
    void finish(Tick last);

    const LineFile& log() const { return m_log; }

private:
    void write(const std::string& line);

    robot::RobotNode& m_robot;
    LineFile m_log;
    chain_files::BlockStore m_store;
    std::size_t m_stored; ///< blocks of the tree's accepted() in the store
};

} // namespace swarm::node
