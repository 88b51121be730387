#include "run/sim/sim_run.hpp"

#include "common/line_file.hpp"
#include "config/loader.hpp"
#include "node/chain/fork_choice.hpp"
#include "node/robot/event_log.hpp"
#include "node/robot/run_chain.hpp"
#include "run/metrics/heads.hpp"
#include "world/io/arena_file.hpp"
#include "world/io/fire_log.hpp"
#include "world/io/trace_writer.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace swarm::sim {

namespace {

bool better(const chain::BlockTree& a, const chain::BlockTree& b)
{
    using Rank = chain::HeadRank<chain::Hash>;
    return chain::better_head(Rank{a.total_difficulty(), a.height(), a.head_hash()},
                              Rank{b.total_difficulty(), b.height(), b.head_hash()});
}

} // namespace

Outcome::Outcome(const InProcessSwarm& swarm, const GlbsConfig& glbs)
    : m_held(swarm.robot_count()), m_r_est(static_cast<std::size_t>(glbs.r_est))
{
    for (RobotId id = 0; id < swarm.robot_count(); ++id)
        m_ids.emplace(swarm.robot(id).chain().address(), id);
}

bool Outcome::update(const InProcessSwarm& swarm, Tick tick)
{
    std::optional<RobotId> best;
    for (RobotId id = 0; id < swarm.robot_count(); ++id) {
        const auto& tree = swarm.robot(id).chain().tree();
        const auto blocks = robot::head_glbs_blocks(tree);
        if (blocks.switch_block)
            m_held[id].insert(*blocks.switch_block);
        if (blocks.ready_block) {
            m_held[id].insert(*blocks.ready_block);
            m_first_held.emplace(*blocks.ready_block, tick); // keeps the first tick
        }
        if (!best || better(tree, swarm.robot(*best).chain().tree()))
            best = id;
    }
    m_ready_tick.reset();
    if (!best)
        return false;
    const auto& tree = swarm.robot(*best).chain().tree();
    const auto blocks = robot::head_glbs_blocks(tree);
    const auto fire = tree.head_state().contract().counted_fire();
    if (!fire || !blocks.switch_block || !blocks.ready_block)
        return false;
    m_ready_tick = m_first_held.at(*blocks.ready_block);
    for (const auto& member : fire->r_async)
        if (!held(member, *blocks.switch_block))
            return false;
    std::size_t holders = 0;
    for (const auto& member : fire->r_sync)
        holders += held(member, *blocks.ready_block) ? 1 : 0;
    return holders >= m_r_est;
}

bool Outcome::held(const chain::Address& robot, const chain::Hash& block) const
{
    const auto it = m_ids.find(robot);
    return it != m_ids.end() && m_held[it->second].count(block) != 0;
}

SimResult run_sim(const ScenarioConfig& config, const run::RunDir& dir, const SimOptions& options)
{
    std::filesystem::create_directories(dir.events());
    write_config_file(dir.config().string(), config);

    auto identity = robot::run_chain(config);
    InProcessSwarm swarm(config, identity.genesis, std::move(identity.keys), options.links);
    world::write_arena(dir.arena().string(), swarm.world());
    world::TraceWriter trace(dir.trace().string());
    world::FireLog fire_log(dir.fire_log().string());
    std::vector<std::unique_ptr<LineFile>> logs;
    for (RobotId id = 0; id < swarm.robot_count(); ++id)
        logs.push_back(std::make_unique<LineFile>(dir.event_log(id).string(), "event log"));

    const auto start = std::chrono::steady_clock::now();
    const auto total = config.total_ticks();
    Outcome outcome(swarm, config.glbs); // only used with stop_after_ready
    SimResult result;
    while (swarm.world().tick() < total) {
        swarm.step([&](Tick k, RobotId id, const Pose& p, Behaviour b) { trace.write(k, id, p, b); },
                   [&](RobotId id, const std::string& line) { logs[id]->line(line); });
        if (const auto& water = swarm.world().last_water())
            fire_log.write(*water);
        // Whole lines, one write per file and tick, as the DDS programs do (issue 10).
        trace.flush();
        fire_log.flush();
        for (auto& log : logs)
            log->flush();
        if (options.after_tick)
            options.after_tick(swarm.world().tick());
        if (!options.stop_after_ready)
            continue;
        const Tick done = swarm.world().tick(); // ticks 0 .. done-1 have run
        const bool settled = outcome.update(swarm, done - 1);
        result.ready_tick = outcome.ready_tick();
        if (settled && done > *result.ready_tick + *options.stop_after_ready)
            break; // the last tick run is ready_tick + stop_after: S s after t_s2, or t_a3/t_s3 if later
    }
    result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    result.ticks = swarm.world().tick();
    const auto last = result.ticks == 0 ? 0 : result.ticks - 1;
    for (RobotId id = 0; id < swarm.robot_count(); ++id)
        logs[id]->line(robot::final_line(last, swarm.robot(id).chain()));
    for (auto& log : logs)
        log->close(); // a failed write is a FileError; heads.txt is read from them, as after a DDS run
    logs.clear();
    trace.close();
    fire_log.close();
    metrics::write_heads(dir, metrics::heads_text(dir, config.swarm.robots));
    return result;
}

} // namespace swarm::sim
