#include "run/sim/sim_run.hpp"

#include "config/loader.hpp"
#include "node/chain/fork_choice.hpp"
#include "run/identity.hpp"
#include "run/metrics/heads.hpp"
#include "world/io/arena_file.hpp"

#include <chrono>
#include <filesystem>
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
    std::filesystem::create_directories(dir.root());
    write_config_file(dir.config().string(), config);
    // Its own id, as a launch has: it stamps the block stores (node/chain_files/block_store.hpp).
    const std::string run_id = run::new_run_id();
    run::write_run_id(dir, run_id);

    InProcessSwarm swarm(config, dir, run_id, options.links);
    world::write_arena(dir.arena().string(), swarm.world());

    const auto start = std::chrono::steady_clock::now();
    Outcome outcome(swarm, config.glbs); // only used with stop_after_ready
    SimResult result;
    while (swarm.step()) {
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
    swarm.finish(); // heads.txt is read from the event logs, as after a DDS run
    metrics::write_heads(dir, metrics::heads_text(dir, config.swarm.robots));
    return result;
}

} // namespace swarm::sim
