// swarm-sim [--config FILE] [--set key=value ...] --run-dir DIR [--links FILE] [--stop-after-ready S]
// The whole swarm in one process, no DDS: the world core, every robot core, an in-memory bus.
// Writes the same files as a launch/swarm.sh run: config.yaml, trace.tsv, fire.jsonl,
// events/node-K.jsonl, heads.txt.
//
// --stop-after-ready S ends the run S s of sim time after the first tick in which some robot's
// head holds an S-GLBS-ready block (t_s2), or, when later, at the tick that completes the last
// robot of R_async switching (t_a3) and the R_est-th robot of R_sync holding a ready head (t_s3);
// at clock.duration if that comes first. With S >= the largest Δt asked of swarm-metrics plus a
// margin for a ready block that a reorg replaces, every Δt's outcome is known by then
// (docs/metrics.md: nothing after the first shot counts); launch/sweep.sh passes max(Δt) + its
// margin. A metric taken from the final chain can still differ from the full run's when the chain
// reorganises after the stop. Without the option the run and its files are exactly those of the
// full duration.
#include "config/command_line.hpp"
#include "node/chain_files/run_chain.hpp"
#include "node/robot/event_log.hpp"
#include "world/io/fire_log.hpp"
#include "world/io/link_script_file.hpp"
#include "world/io/trace_writer.hpp"
#include "world/sim/in_process_swarm.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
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

/// What --stop-after-ready waits for, from each robot's own head as the event logs record it:
/// the first ready head (t_s2), every member of R_async switched (t_a3) and R_est members of
/// R_sync holding a ready head (t_s3). A robot counts once it has been seen so.
class Outcome {
public:
    Outcome(std::size_t robots, const swarm::GlbsConfig& glbs)
        : m_switched(robots, false), m_ready(robots, false),
          m_r_async(static_cast<std::size_t>(glbs.r_async())),
          m_r_est(static_cast<std::size_t>(glbs.r_est))
    {
    }

    /// Looks at every head after a tick; true once all three are reached.
    bool update(const swarm::sim::InProcessSwarm& swarm)
    {
        for (swarm::RobotId id = 0; id < swarm.robot_count(); ++id) {
            if (m_switched[id] && m_ready[id])
                continue;
            const auto& chain = swarm.robot(id).chain();
            const auto view = swarm::robot::glbs_view(chain.tree().head_state(), chain.address());
            m_any_ready = m_any_ready || view.sync_ready;
            if (!m_switched[id] && view.in_r_async && view.async_switched) {
                m_switched[id] = true;
                ++m_switched_count;
            }
            if (!m_ready[id] && view.in_r_sync && view.sync_ready) {
                m_ready[id] = true;
                ++m_ready_count;
            }
        }
        return ready() && m_switched_count >= m_r_async && m_ready_count >= m_r_est;
    }
    bool ready() const { return m_any_ready; }

private:
    std::vector<bool> m_switched, m_ready;
    std::size_t m_r_async, m_r_est;
    std::size_t m_switched_count = 0, m_ready_count = 0;
    bool m_any_ready = false;
};

} // namespace

int main(int argc, char** argv)
{
    try {
        const auto args = swarm::parse_command_line(argc, argv, {"--run-dir", "--links", "--stop-after-ready"});
        const std::string run_dir = args.required("--run-dir");
        const std::string links_file = args.option("--links");
        const auto config = args.load();
        const auto stop_after = stop_after_ready_ticks(args.option("--stop-after-ready"), config.clock.tick);
        std::filesystem::create_directories(run_dir + "/events");
        std::ofstream(run_dir + "/config.yaml") << swarm::to_yaml(config);

        auto identity = swarm::chain_files::run_chain(config);
        std::optional<swarm::world::LinkScript> script;
        if (!links_file.empty())
            script = swarm::world::read_link_script(links_file, static_cast<std::size_t>(config.swarm.robots));
        swarm::sim::InProcessSwarm swarm(config, identity.genesis, std::move(identity.keys), std::move(script));
        swarm::world::TraceWriter trace(run_dir + "/trace.tsv");
        swarm::world::FireLog fire_log(run_dir + "/fire.jsonl");
        std::vector<std::unique_ptr<File>> logs;
        for (int id = 0; id < config.swarm.robots; ++id)
            logs.push_back(std::make_unique<File>(run_dir + "/events/node-" + std::to_string(id) + ".jsonl"));

        const auto start = std::chrono::steady_clock::now();
        const auto total = config.total_ticks();
        std::optional<swarm::Tick> ready_tick; // the first tick some head is ready (only with --stop-after-ready)
        bool settled = false;                  // t_a3 and t_s3 reached too
        Outcome outcome(static_cast<std::size_t>(config.swarm.robots), config.glbs);
        while (swarm.world().tick() < total) {
            swarm.step([&](swarm::Tick k, swarm::RobotId id, const swarm::Pose& p,
                           swarm::Behaviour b) { trace.write(k, id, p, b); },
                       [&](swarm::RobotId id, const std::string& line) { logs[id]->line(line); });
            if (const auto& water = swarm.world().last_water())
                fire_log.write(*water);
            if (!stop_after)
                continue;
            const swarm::Tick done = swarm.world().tick(); // ticks 0 .. done-1 have run
            if (!settled)
                settled = outcome.update(swarm);
            if (!ready_tick && outcome.ready())
                ready_tick = done - 1;
            if (settled && done > *ready_tick + *stop_after)
                break; // the last tick run is ready_tick + stop_after: S s after t_s2, or t_a3/t_s3 if later
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        File heads(run_dir + "/heads.txt");
        const auto ran = swarm.world().tick(); // == total unless stopped after readiness
        const auto last = ran == 0 ? 0 : ran - 1;
        for (swarm::RobotId id = 0; id < swarm.robot_count(); ++id) {
            const auto& tree = swarm.robot(id).chain().tree();
            logs[id]->line(swarm::robot::final_line(last, swarm.robot(id).chain()));
            heads.line("robot " + std::to_string(id) + ": height " + std::to_string(tree.height()) + " head " +
                       swarm::chain::to_hex(tree.head_hash()).substr(0, 16));
        }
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
