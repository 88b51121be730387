#pragma once
// The run directory: where every program of a run reads and writes its files. The one place that
// names them; programs get a RunDir from --run-dir (or --out, or RUN) and ask it for paths.
//
//   config.yaml               the effective config (swarm.sh via swarm-world --write-config, swarm-sim)
//   run-id                    this launch's id, which keeps its DDS traffic apart (swarm-keygen)
//   keys/robot-K.pem          robot K's key (swarm-keygen; swarm-node reads it)
//   genesis.yaml              the genesis (swarm-keygen; swarm-node reads it)
//   events/node-K.jsonl       robot K's event log (swarm-node, swarm-sim; swarm-metrics reads it)
//   events/node-K.stats.json  robot K's traffic figures (swarm-node)
//   chain/node-K.blocks       every block robot K's tree accepted, checksummed (swarm-node; read
//                             back by a restarted swarm-node, node/chain_files/block_store.hpp)
//   trace.tsv                 every robot's pose and behaviour per tick (swarm-world, swarm-sim)
//   fire.jsonl                the fire's ground truth (swarm-world, swarm-sim)
//   arena.json                the walls and the fire patch, for pictures (swarm-world, swarm-sim)
//   picture.html, frames/, timeline.png
//                             the run drawn: a page with a time slider, PNGs at the milestones,
//                             the milestones and every head height over time (launch/picture.py,
//                             run by launch/swarm.sh and swarm-sim)
//   security/                 under dds.security: the run's CA (ca.pem), signed governance
//                             (governance.p7s), and per identity (robot-K, world, monitor) its
//                             certificate NAME.pem, key NAME.key and signed permissions
//                             NAME.permissions.p7s (launch/security.sh, run by launch/swarm.sh)
//   world-summary.json        ticks, acknowledgements, the dead (swarm-world)
//   heads.txt                 each robot's final head (swarm-sim, swarm-metrics --heads)
//   result.json               the GLBS milestones (swarm-metrics)
//   up/node-K                 exists once robot K's node has found the world: its clock and its
//                             sensors (swarm-node; launch/swarm.sh's start-up waves wait on it)
//   logs/, pids               the processes' output and PIDs (launch/swarm.sh, which alone starts them)
//
// Header-only. Only run/ (the programs, the in-process runner, the metrics) includes it; the
// libraries in world/ and node/ take paths (test/layering.sh checks it).
#include "common/robot_io.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace swarm::run {

class RunDir {
public:
    explicit RunDir(std::filesystem::path root) : m_root(std::move(root)) {}

    const std::filesystem::path& root() const { return m_root; }

    std::filesystem::path config() const { return m_root / "config.yaml"; }
    std::filesystem::path run_id() const { return m_root / "run-id"; }
    std::filesystem::path keys() const { return m_root / "keys"; }
    std::filesystem::path key(RobotId id) const { return keys() / ("robot-" + std::to_string(id) + ".pem"); }
    std::filesystem::path genesis() const { return m_root / "genesis.yaml"; }
    std::filesystem::path events() const { return m_root / "events"; }
    std::filesystem::path event_log(RobotId id) const { return events() / (node(id) + ".jsonl"); }
    std::filesystem::path stats(RobotId id) const { return events() / (node(id) + ".stats.json"); }
    std::filesystem::path chain() const { return m_root / "chain"; }
    std::filesystem::path block_store(RobotId id) const { return chain() / (node(id) + ".blocks"); }
    std::filesystem::path trace() const { return m_root / "trace.tsv"; }
    std::filesystem::path fire_log() const { return m_root / "fire.jsonl"; }
    std::filesystem::path arena() const { return m_root / "arena.json"; }
    std::filesystem::path security() const { return m_root / "security"; }
    std::filesystem::path world_summary() const { return m_root / "world-summary.json"; }
    std::filesystem::path heads() const { return m_root / "heads.txt"; }
    std::filesystem::path result() const { return m_root / "result.json"; }
    std::filesystem::path up() const { return m_root / "up"; }
    std::filesystem::path found_world(RobotId id) const { return up() / node(id); }
    std::filesystem::path logs() const { return m_root / "logs"; }
    std::filesystem::path pids() const { return m_root / "pids"; }

    /// Every entry of the root that some program of a run writes (the list above): what --force
    /// may replace, and nothing else.
    std::vector<std::filesystem::path> written() const
    {
        std::vector<std::filesystem::path> out{config(), run_id(),   keys(),  genesis(),  events(),        chain(),
                                               trace(),  fire_log(), arena(), security(), world_summary(), heads(),
                                               result(), up(),       logs(),  pids()};
        for (const char* picture : {"picture.html", "frames", "timeline.png"})
            out.push_back(m_root / picture);
        return out;
    }
    /// A run's directory: its config.yaml beside a run id or event logs (launch/swarm.sh --force
    /// asks the same).
    bool is_a_run() const
    {
        return std::filesystem::exists(config()) &&
               (std::filesystem::exists(run_id()) || std::filesystem::exists(events()));
    }
    /// True iff a run has written here (any entry of written() exists).
    bool holds_a_run() const
    {
        for (const auto& p : written())
            if (std::filesystem::exists(std::filesystem::symlink_status(p)))
                return true;
        return false;
    }

private:
    static std::string node(RobotId id) { return "node-" + std::to_string(id); }

    std::filesystem::path m_root;
};

} // namespace swarm::run
