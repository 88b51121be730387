// swarm-sim [--config FILE] [--set key=value ...] --run-dir DIR [--links FILE] [--stop-after-ready S]
// The whole swarm in one process, no DDS: the world core, every robot core, an in-memory bus.
// Writes the same files as a launch/swarm.sh run: config.yaml, trace.tsv, fire.jsonl,
// events/node-K.jsonl, heads.txt.
//
// --stop-after-ready S ends the run S s of sim time after t_s2 (the first tick some robot's head
// holds the ready block B of the best chain), or, when later, at the tick by which every member
// of that chain's R_async has held its switch block (t_a3) and R_est members of its R_sync have
// held B (t_s3); at clock.duration if that comes first. With S >= the largest Δt asked of
// swarm-metrics plus a margin for a ready block that a reorg replaces, every Δt's outcome is known
// by then (docs/metrics.md: nothing after the first shot counts); launch/sweep.sh passes
// max(Δt) + its margin. The metrics' final chain is the best head at the stop: a reorg that the
// full duration would have brought later is not seen. Without the option the run and its files
// are exactly those of the full duration.
#include "config/command_line.hpp"
#include "node/robot/run_chain.hpp"
#include "node/robot/event_log.hpp"
#include "run/layout.hpp"
#include "run/metrics/heads.hpp"
#include "world/io/fire_log.hpp"
#include "world/io/link_script_file.hpp"
#include "world/io/trace_writer.hpp"
#include "run/sim/in_process_swarm.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace {

struct File {
    explicit File(const std::string& path) : f(std::fopen(path.c_str(), "w"))
    {
        if (f == nullptr)
            throw std::runtime_error("cannot create " + path);
    }
    ~File() { std::fclose(f); }
    void line(const std::string& s)
    {
        std::fputs(s.c_str(), f);
        std::fputc('\n', f);
    }
    std::FILE* f;
};

/// The --stop-after-ready value in ticks (rounded up), or nothing when the option is absent.
std::optional<swarm::Tick> stop_after_ready_ticks(const std::string& text, double tick)
{
    if (text.empty())
        return std::nullopt;
    std::size_t used = 0;
    double seconds = -1.0;
    try {
        seconds = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(seconds) || seconds < 0.0 || seconds > 1e6)
        throw swarm::UsageError("--stop-after-ready: '" + text + "' is not a number of seconds in [0, 1e6]");
    // 1e-9: 40.0 s at 0.1 s/tick is 400 ticks, not 401.
    return static_cast<swarm::Tick>(std::ceil(seconds / tick - 1e-9));
}

/// What --stop-after-ready waits for, judged on the chain swarm-metrics will call final if the
/// run ends now (docs/metrics.md, "The final chain": the best of the robots' heads by the fork
/// choice): its ready block B held by some robot (t_s2), every member of its R_async having held
/// its switch block S (t_a3) and R_est members of its R_sync having held B (t_s3). Checked every
/// tick, since a reorg can change S, B and the lists.
class Outcome {
public:
    Outcome(const swarm::sim::InProcessSwarm& swarm, const swarm::GlbsConfig& glbs)
        : m_held(swarm.robot_count()), m_r_est(static_cast<std::size_t>(glbs.r_est))
    {
        for (swarm::RobotId id = 0; id < swarm.robot_count(); ++id)
            m_ids.emplace(swarm.robot(id).chain().address(), id);
    }

    /// After tick `tick`: true when all three milestones are reached on the current best chain.
    bool update(const swarm::sim::InProcessSwarm& swarm, swarm::Tick tick)
    {
        std::optional<swarm::RobotId> best;
        for (swarm::RobotId id = 0; id < swarm.robot_count(); ++id) {
            const auto& tree = swarm.robot(id).chain().tree();
            const auto blocks = swarm::robot::head_glbs_blocks(tree);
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
        const auto blocks = swarm::robot::head_glbs_blocks(tree);
        const auto fire = tree.head_state().contract().fire(0);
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
    /// The first tick some robot held the best chain's ready block (t_s2), when it has one.
    std::optional<swarm::Tick> ready_tick() const { return m_ready_tick; }

private:
    /// DESIGN.md "Fork choice": the highest total difficulty, then the lower height, then the lower hash.
    static bool better(const swarm::chain::BlockTree& a, const swarm::chain::BlockTree& b)
    {
        if (a.total_difficulty() != b.total_difficulty())
            return a.total_difficulty() > b.total_difficulty();
        if (a.height() != b.height())
            return a.height() < b.height();
        return a.head_hash() < b.head_hash();
    }
    bool held(const swarm::chain::Address& robot, const swarm::chain::Hash& block) const
    {
        const auto it = m_ids.find(robot);
        return it != m_ids.end() && m_held[it->second].count(block) != 0;
    }

    std::map<swarm::chain::Address, swarm::RobotId> m_ids;
    std::vector<std::set<swarm::chain::Hash>> m_held; ///< every switch and ready block each robot's head named
    std::map<swarm::chain::Hash, swarm::Tick> m_first_held;
    std::optional<swarm::Tick> m_ready_tick;
    std::size_t m_r_est;
};

} // namespace

int main(int argc, char** argv)
{
    try {
        const auto args = swarm::parse_command_line(argc, argv, {"--run-dir", "--links", "--stop-after-ready"});
        const swarm::run::RunDir dir(args.required("--run-dir"));
        const std::string links_file = args.option("--links");
        const auto config = args.load();
        const auto stop_after = stop_after_ready_ticks(args.option("--stop-after-ready"), config.clock.tick);
        std::filesystem::create_directories(dir.events());
        std::ofstream(dir.config()) << swarm::to_yaml(config);

        auto identity = swarm::robot::run_chain(config);
        std::optional<swarm::world::LinkScript> script;
        if (!links_file.empty())
            script = swarm::world::read_link_script(links_file, static_cast<std::size_t>(config.swarm.robots));
        swarm::sim::InProcessSwarm swarm(config, identity.genesis, std::move(identity.keys), std::move(script));
        swarm::world::TraceWriter trace(dir.trace().string());
        swarm::world::FireLog fire_log(dir.fire_log().string());
        std::vector<std::unique_ptr<File>> logs;
        for (swarm::RobotId id = 0; id < swarm.robot_count(); ++id)
            logs.push_back(std::make_unique<File>(dir.event_log(id).string()));

        const auto start = std::chrono::steady_clock::now();
        const auto total = config.total_ticks();
        Outcome outcome(swarm, config.glbs); // only used with --stop-after-ready
        std::optional<swarm::Tick> ready_tick;
        while (swarm.world().tick() < total) {
            swarm.step([&](swarm::Tick k, swarm::RobotId id, const swarm::Pose& p,
                           swarm::Behaviour b) { trace.write(k, id, p, b); },
                       [&](swarm::RobotId id, const std::string& line) { logs[id]->line(line); });
            if (const auto& water = swarm.world().last_water())
                fire_log.write(*water);
            if (!stop_after)
                continue;
            const swarm::Tick done = swarm.world().tick(); // ticks 0 .. done-1 have run
            const bool settled = outcome.update(swarm, done - 1);
            ready_tick = outcome.ready_tick();
            if (settled && done > *ready_tick + *stop_after)
                break; // the last tick run is ready_tick + stop_after: S s after t_s2, or t_a3/t_s3 if later
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        const auto ran = swarm.world().tick(); // == total unless stopped after readiness
        const auto last = ran == 0 ? 0 : ran - 1;
        for (swarm::RobotId id = 0; id < swarm.robot_count(); ++id)
            logs[id]->line(swarm::robot::final_line(last, swarm.robot(id).chain()));
        logs.clear(); // closed: heads.txt is read from them, as after a DDS run
        swarm::metrics::write_heads(dir, swarm::metrics::heads_text(dir, config.swarm.robots));
        std::fprintf(stderr, "swarm-sim: %d robots, %llu ticks in %.2f wall s\n", config.swarm.robots,
                     static_cast<unsigned long long>(ran), wall);
        if (ran < total)
            std::fprintf(stderr, "swarm-sim: stopped at tick %llu of %llu: t_a3 and t_s3 reached, %s s after the first S-GLBS-ready head (tick %llu)\n",
                         static_cast<unsigned long long>(ran), static_cast<unsigned long long>(total),
                         args.option("--stop-after-ready").c_str(), static_cast<unsigned long long>(*ready_tick));
        return 0;
    } catch (const swarm::UsageError& e) {
        std::fprintf(stderr, "swarm-sim: %s\nusage: swarm-sim [--config FILE] [--set key=value ...] --run-dir DIR [--links FILE] [--stop-after-ready S]\n",
                     e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swarm-sim: %s\n", e.what());
        return 1;
    }
}
