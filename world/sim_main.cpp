// swarm-sim [--config FILE] [--set key=value ...] --run-dir DIR
// The whole swarm in one process, no DDS: the world core, every robot core, an in-memory bus.
// Writes the same files as a launch/swarm.sh run: config.yaml, trace.tsv, fire.jsonl,
// events/node-K.jsonl, heads.txt.
#include "config/command_line.hpp"
#include "node/chain_files/run_chain.hpp"
#include "node/robot/event_log.hpp"
#include "world/io/fire_log.hpp"
#include "world/io/link_script_file.hpp"
#include "world/io/trace_writer.hpp"
#include "world/sim/in_process_swarm.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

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

} // namespace

int main(int argc, char** argv)
{
    try {
        const auto args = swarm::parse_command_line(argc, argv, {"--run-dir", "--links"});
        const std::string run_dir = args.required("--run-dir");
        const std::string links_file = args.option("--links");
        const auto config = args.load();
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
        while (swarm.world().tick() < total) {
            swarm.step([&](swarm::Tick k, swarm::RobotId id, const swarm::Pose& p,
                           swarm::Behaviour b) { trace.write(k, id, p, b); },
                       [&](swarm::RobotId id, const std::string& line) { logs[id]->line(line); });
            if (const auto& water = swarm.world().last_water())
                fire_log.write(*water);
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        File heads(run_dir + "/heads.txt");
        const auto last = total == 0 ? 0 : total - 1;
        for (swarm::RobotId id = 0; id < swarm.robot_count(); ++id) {
            const auto& tree = swarm.robot(id).chain().tree();
            logs[id]->line(swarm::robot::final_line(last, tree));
            heads.line("robot " + std::to_string(id) + ": height " + std::to_string(tree.height()) + " head " +
                       swarm::chain::to_hex(tree.head_hash()).substr(0, 16));
        }
        std::fprintf(stderr, "swarm-sim: %d robots, %llu ticks in %.2f wall s\n", config.swarm.robots,
                     static_cast<unsigned long long>(total), wall);
        return 0;
    } catch (const swarm::UsageError& e) {
        std::fprintf(stderr, "swarm-sim: %s\nusage: swarm-sim [--config FILE] [--set key=value ...] --run-dir DIR [--links FILE]\n",
                     e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swarm-sim: %s\n", e.what());
        return 1;
    }
}
