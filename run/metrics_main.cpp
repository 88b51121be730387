// swarm-metrics RUN [--delays A:B:STEP] [--quiet] [--partial]: the paper's metrics of one run
// directory into RUN/result.json, and a readable timeline on stdout. A failed experiment is a
// result (exit 0); unreadable input, logs that contradict each other (an impossible order of
// milestones) and an incomplete run (a node's final line, the world's summary missing; an
// interrupted run) are errors (exit 1, no result.json). --partial accepts an incomplete run and
// lists what was missing in result.json's "incomplete".
// swarm-metrics --heads RUN: writes RUN/heads.txt (each robot's final head, from its event log)
// and prints it; launch/swarm.sh calls it after every run, finished or not.
#include "common/whole_file.hpp"
#include "config/command_line.hpp"
#include "config/loader.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/robot/run_chain.hpp"
#include "run/layout.hpp"
#include "run/metrics/heads.hpp"
#include "run/metrics/metrics.hpp"
#include "run/metrics/result_keys.hpp"
#include "run/metrics/run_logs.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace {

using namespace swarm::metrics;

void line(const char* label, const Milestone& m, const char* what)
{
    if (!m.time) {
        std::printf("  %-7s     -    not reached (%s)\n", label, what);
        return;
    }
    std::printf("  %-7s %6.1f s  robot %d %s\n", label, *m.time, m.robot.value_or(-1), what);
}

void span(const char* label, const std::optional<double>& t)
{
    if (t)
        std::printf("  %-19s %6.1f s\n", label, *t);
    else
        std::printf("  %-19s      -\n", label);
}

/// The chain this run's nodes ran: a DDS run's genesis.yaml (swarm-keygen), or the one swarm-sim
/// makes in memory from the config.
RunGenesis run_genesis(const swarm::run::RunDir& dir, const swarm::ScenarioConfig& config)
{
    if (std::filesystem::exists(dir.genesis()))
        return {swarm::chain::to_hex(
                    swarm::chain::genesis_hash(swarm::chain_files::read_genesis_file(dir.genesis().string()))),
                dir.genesis().string()};
    return {swarm::chain::to_hex(swarm::chain::genesis_hash(swarm::robot::run_chain(config).genesis)),
            "made from " + dir.config().string() + ", as swarm-sim makes it"};
}

std::string format_seconds(double s)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", s);
    return text;
}

void print_timeline(const RunMetrics& m)
{
    const Milestones& ms = m.milestones;
    if (m.trigger == "paper" && m.auto_delay)
        std::printf("run: seed %llu, %d robots, imposed delay auto: %s\n", static_cast<unsigned long long>(m.seed),
                    m.robots,
                    m.imposed_delay ? (format_seconds(*m.imposed_delay) + " chosen by R_sync").c_str()
                                    : "none chosen (not ready)");
    else if (m.trigger == "paper")
        std::printf("run: seed %llu, %d robots, imposed delay %.1f s\n", static_cast<unsigned long long>(m.seed),
                    m.robots, m.imposed_delay.value_or(0.0));
    else
        std::printf("run: seed %llu, %d robots, %s trigger\n", static_cast<unsigned long long>(m.seed), m.robots,
                    m.trigger.c_str());
    const FinalChain& c = m.final_chain;
    std::printf("  final chain: height %llu, head %.16s, td %llu (robot %d; %d of %d robots end on it, %d agree "
                "on its switch and ready blocks)\n",
                static_cast<unsigned long long>(c.height), c.head.c_str(), static_cast<unsigned long long>(c.td),
                c.robot, c.holders, m.robots, c.agreeing);
    line("t_a1", ms.t_a1, "reports the fire");
    line("t_a2", ms.t_a2, "is the first to switch (A-GLBS on)");
    line("t_a3", ms.t_a3, "is the last of R_async to switch");
    line("t_s1", ms.t_s1, "sends the |R_sync|-th arrival confirmation");
    line("t_s2", ms.t_s2, "is the first to hold the S-GLBS-ready chain");
    line("t_s3", ms.t_s3, "is the R_est-th of R_sync to hold it");
    if (ms.trigger)
        std::printf("  %-7s %6.1f s  extinguishers shoot\n", "trigger", *ms.trigger);
    span("A-GLBS time", m.a_glbs_time);
    span("navigation time", m.navigation_time);
    span("dissemination time", m.dissemination_time);
    span("S-GLBS time", m.s_glbs_time);
    if (m.shooters > 0)
        std::printf("  shooters: %d, %s\n", m.shooters,
                    m.shot_spread ? ("the first R_est within " + format_seconds(*m.shot_spread)).c_str()
                                  : "fewer than R_est");
    std::printf("  success: criterion %s / ground truth %s\n", m.criterion ? "yes" : "no",
                !m.ground_truth ? "unknown" : (*m.ground_truth ? "yes" : "no"));
    if (m.shot_on_final_chain && !*m.shot_on_final_chain)
        std::printf("  note: the fire went out on a ready block of a fork that lost later\n");
    if (m.failure != Failure::none)
        std::printf("  failure: %.*s\n", static_cast<int>(failure_name(m.failure).size()),
                    failure_name(m.failure).data());
}

constexpr const char* usage =
    "usage: swarm-metrics RUN [--delays A:B:STEP] [--quiet] [--partial]\n"
    "       swarm-metrics --heads RUN\n"
    "       swarm-metrics --schema\n"
    "  RUN/result.json and a timeline on stdout (--heads: RUN/heads.txt; --schema: result.json's\n"
    "  top-level keys and the fields of the event and fire logs' lines); --partial: accept an\n"
    "  incomplete run, listing what is missing; --delays: the\n"
    "  imposed delays, 0 <= A <= B, STEP > 0, at most 10000 values (default 2:30:0.1).\n"
    "  Exit: 0 a result (a failed experiment too), 1 unreadable or contradictory logs,\n"
    "  2 usage error.\n";

} // namespace

int main(int argc, char** argv)
{
    std::string run;
    std::vector<double> delays = default_delays();
    bool quiet = false;
    bool heads = false;
    bool partial = false;
    const int parsed = swarm::run_tool("swarm-metrics", usage, [&] {
        const auto args =
            swarm::parse_command_line(argc, argv,
                                      swarm::CommandLineSpec{.options = {"--delays"},
                                                             .flags = {"--quiet", "--heads", "--partial", "--schema"},
                                                             .max_positionals = 1,
                                                             .scenario = false});
        if (args.flag("--schema")) {
            if (!args.positionals.empty() || args.flags.size() > 1 || !args.options.empty())
                throw swarm::UsageError("--schema takes nothing else");
            std::fputs(schema_json().c_str(), stdout);
            return 0;
        }
        if (args.positionals.empty())
            throw swarm::UsageError("RUN is required");
        run = args.positionals.front();
        quiet = args.flag("--quiet");
        heads = args.flag("--heads");
        partial = args.flag("--partial");
        if (args.options.contains("--delays")) {
            try {
                delays = parse_delays(args.option("--delays"));
            } catch (const std::invalid_argument& e) {
                throw swarm::UsageError(e.what());
            }
        }
        return -1;
    });
    if (parsed != -1)
        return parsed;

    try {
        const swarm::run::RunDir dir(run);
        const swarm::ScenarioConfig config = swarm::load_config(dir.config().string());
        if (heads) {
            const std::string text = heads_text(dir, config.swarm.robots);
            write_heads(dir, text);
            std::cout << text;
            return 0;
        }
        // A run that cannot be measured has no result.json, not the one of an earlier attempt.
        std::error_code ignored;
        std::filesystem::remove(dir.result(), ignored);
        std::vector<std::string> warnings;
        Completeness check;
        RunInput in;
        try {
            in = read_run(run, config, warnings, check, partial);
        } catch (const IncompleteRun& e) {
            throw IncompleteRun(run + ": " + e.what());
        }
        check_genesis(in, run, run_genesis(dir, config));
        in.delays = delays;
        for (const std::string& w : warnings)
            std::cerr << "swarm-metrics: warning: " << w << "\n";
        for (const std::string& m : check.missing)
            std::cerr << "swarm-metrics: warning: incomplete (--partial): " << m << "\n";

        RunMetrics metrics;
        try {
            metrics = compute_metrics(in);
        } catch (const InconsistentRun& e) {
            // Not a result: the logs contradict each other; result.json is not written.
            throw InconsistentRun(run + ": " + e.what());
        }
        swarm::write_whole_file(dir.result().string(), to_json(metrics, check, warnings, partial), "result");
        if (!quiet) {
            print_timeline(metrics);
            for (const int k : check.dead)
                std::printf("  robot %d was declared dead by the world\n", k);
            for (const auto& r : metrics.restarts)
                std::printf("  robot %d was restarted at %.1f s (tick %llu), reloading %llu blocks\n", r.robot, r.t,
                            static_cast<unsigned long long>(r.tick),
                            static_cast<unsigned long long>(r.reloaded_blocks));
        }
    } catch (const std::exception& e) {
        std::cerr << "swarm-metrics: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
