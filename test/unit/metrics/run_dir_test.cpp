// Whole run directories, written by hand (config.yaml through the config loader, events/node-K.jsonl
// in the event log's format, fire.jsonl), read the way swarm-metrics reads them. The run has a
// fork: an abandoned chain switched, and was even ready, before the chain that won.
#include "config/loader.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/robot/run_chain.hpp"
#include "run/metrics/metrics.hpp"
#include "run/metrics/run_logs.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace swarm::metrics {
namespace {

namespace fs = std::filesystem;

constexpr int robots = 8;

std::string address(int k) { return std::string(39, 'a') + static_cast<char>('0' + k); }
std::string block(char digit) { return std::string(64, digit); }
std::string quoted(const std::string& s) { return "\"" + s + "\""; }

const std::string abandoned_switch = block('1');
const std::string abandoned_ready = block('2');
const std::string switch_s = block('5');
const std::string ready_b = block('b');
const std::string final_head = block('f');

std::string address_list(const std::vector<int>& ids)
{
    std::string out = "[";
    for (std::size_t i = 0; i < ids.size(); ++i)
        out += (i ? "," : "") + quoted(address(ids[i]));
    return out + "]";
}

struct Final {
    std::string head = final_head;
    int height = 35;
    int td = 80;
    std::string fire; // the "fire" value, JSON
};

// The final chain's fire: R_async 0-6 (robot 7 was in the abandoned fork's R_async only), R_sync
// in arrival order 0 1 2 3 4 6 (robot 5 sealed the ready block but never arrived).
std::string final_fire()
{
    return "{\"switch_block\":" + quoted(switch_s) + ",\"ready_block\":" + quoted(ready_b) +
           ",\"ready_ms\":60000,\"trigger_ms\":70000,\"r_async\":" + address_list({0, 1, 2, 3, 4, 5, 6}) +
           ",\"r_sync\":" + address_list({0, 1, 2, 3, 4, 6}) + ",\"extinguishers\":" + address_list({0, 1, 2, 3}) + "}";
}

// The abandoned fork's fire, for a run in which it wins after all.
std::string abandoned_fire()
{
    return "{\"switch_block\":" + quoted(abandoned_switch) + ",\"ready_block\":" + quoted(abandoned_ready) +
           ",\"ready_ms\":28000,\"trigger_ms\":38000,\"r_async\":" + address_list({0, 1, 2, 3, 4, 5, 7}) +
           ",\"r_sync\":" + address_list({7, 0, 1, 2, 3, 4}) + ",\"extinguishers\":" + address_list({7, 0, 1, 2}) + "}";
}

class ForkedRun {
public:
    ForkedRun()
    {
        char name[] = "/tmp/metrics-run-XXXXXX";
        if (!mkdtemp(name))
            throw std::runtime_error("mkdtemp failed");
        m_dir = name;
        fs::create_directories(m_dir / "events");

        // t_a1: robot 0 reports at 10.0 s; the others confirm.
        add(0, 100, "\"request\":[\"report_fire\"]");
        for (int k = 1; k < robots; ++k)
            add(k, 110 + k, "\"request\":[\"confirm_fire\"]");
        // The abandoned fork switches first (20.0 s), with robot 7 in its R_async ...
        for (int k : {0, 1, 2, 3, 4, 7})
            add(k, 200 + k,
                "\"glbs\":[\"async_switched\",\"in_r_async\"],\"switch_block\":" + quoted(abandoned_switch));
        // ... robots navigate on it and confirm their arrivals; robot 7 seals a ready block at 28.0 s.
        add(7, 250, "\"request\":[\"confirm_arrival\"]");
        for (int k = 0; k < 5; ++k)
            add(k, 251 + k, "\"request\":[\"confirm_arrival\"]");
        add(7, 280,
            "\"glbs\":[\"sync_ready\",\"in_r_sync\",\"extinguisher\"],\"ready_block\":" + quoted(abandoned_ready) +
                ",\"ready_ms\":28000,\"trigger_ms\":38000");
        // A reorg onto the chain that wins: its switch block S, no ready block yet.
        for (int k = 0; k < robots; ++k) {
            std::string fields = "\"head\":[{\"hash\":" + quoted(block('3')) + ",\"height\":15,\"reorg\":true}]," +
                                 "\"switch_block\":" + quoted(switch_s);
            if (k == 5 || k == 6)
                fields += ",\"glbs\":[\"async_switched\",\"in_r_async\"]";
            if (k == 7)
                fields += ",\"glbs_lost\":[\"in_r_async\",\"sync_ready\",\"in_r_sync\",\"extinguisher\"],"
                          "\"ready_block\":null";
            add(k, 300 + k, fields);
        }
        // Robot 6, in the final R_async only, arrives last (t_s1 58.9 s); robot 5 seals the ready
        // block B at 60.0 s (t_s2) and the others get it, members 0-3 first (t_s3 60.4 s).
        add(6, 589, "\"request\":[\"confirm_arrival\"]");
        add(5, 600,
            "\"glbs\":[\"sync_ready\"],\"ready_block\":" + quoted(ready_b) +
                ",\"ready_ms\":60000,\"trigger_ms\":70000");
        for (int k : {0, 1, 2, 3, 4, 6, 7}) {
            std::string facts = k < 4 ? "\"sync_ready\",\"in_r_sync\",\"extinguisher\""
                                      : (k == 7 ? "\"sync_ready\"" : "\"sync_ready\",\"in_r_sync\"");
            add(k, k == 7 ? 610 : 601 + (k == 6 ? 5 : k),
                "\"glbs\":[" + facts + "],\"ready_block\":" + quoted(ready_b) +
                    ",\"ready_ms\":60000,\"trigger_ms\":70000");
        }
        for (int k = 0; k < 4; ++k)
            add(k, 700, "\"water\":\"on\",\"behaviour\":\"extinguish\"");
        for (int k = 0; k < robots; ++k)
            m_final[k].fire = final_fire();

        ScenarioConfig config;
        config.seed = 10;
        config.swarm.robots = robots;
        config.clock.duration = 80.0;
        config.glbs.ready_on = ReadyOn::block; // the paper's: these logs name ready blocks, no held states
        write("config.yaml", to_yaml(config));
        // The chain swarm-sim makes of this config: swarm-metrics refuses a log of another.
        m_chain = robot::run_chain(config).genesis;
        m_genesis = chain::to_hex(chain::genesis_hash(m_chain));
        write("fire.jsonl", "{\"tick\":700,\"water_on\":[0,1,2,3],\"at_patch\":[0,1,2,3,4,6]}\n"
                            "{\"tick\":700,\"fire_out\":true,\"shooters\":[0,1,2,3]}\n");
    }
    ~ForkedRun()
    {
        std::error_code ignored;
        fs::remove_all(m_dir, ignored);
    }

    /// Appends fields to robot k's line of `tick`.
    void add(int k, int tick, const std::string& fields)
    {
        std::string& line = m_lines[k][tick];
        line += (line.empty() ? "" : ",") + fields;
    }
    Final& final_of(int k) { return m_final[k]; }
    const std::string& genesis() const { return m_genesis; }
    /// swarm-keygen's genesis.yaml, which makes the run a DDS run.
    void write_genesis() { write("genesis.yaml", chain_files::genesis_to_yaml(m_chain)); }
    std::map<int, std::string>& lines_of(int k) { return m_lines[k]; }

    /// Writes the event logs (robot `without_final`: none) and reads the run as swarm-metrics does.
    std::string dir(int without_final = -1)
    {
        for (int k = 0; k < robots; ++k) {
            std::string text;
            for (const auto& [tick, fields] : m_lines[k])
                text += "{\"tick\":" + std::to_string(tick) + "," + fields + "}\n";
            const Final& f = m_final[k];
            if (k != without_final)
                text += "{\"tick\":799,\"final\":{\"height\":" + std::to_string(f.height) +
                        ",\"head\":" + quoted(f.head) + ",\"td\":" + std::to_string(f.td) +
                        ",\"address\":" + quoted(address(k)) + ",\"genesis\":" + "\"" + m_genesis + "\"" +
                        ",\"fire\":" + f.fire + "}}\n";
            write("events/node-" + std::to_string(k) + ".jsonl", text);
        }
        return m_dir.string();
    }
    RunMetrics metrics(int without_final = -1)
    {
        const std::string run = dir(without_final);
        const ScenarioConfig config = load_config((fs::path(run) / "config.yaml").string());
        std::vector<std::string> warnings;
        RunInput in = read_run(run, config, warnings);
        in.delays = {0.3, 10.0};
        return compute_metrics(in);
    }
    void write(const std::string& name, const std::string& text) { std::ofstream(m_dir / name) << text; }
    const fs::path& path() const { return m_dir; }

private:
    fs::path m_dir;
    std::map<int, std::map<int, std::string>> m_lines;
    std::map<int, Final> m_final;
    chain::Genesis m_chain;
    std::string m_genesis; ///< its hash, hex
};

TEST(RunDir, MilestonesFollowTheChainThatWon)
{
    ForkedRun run;
    const RunMetrics m = run.metrics();
    const Milestones& ms = m.milestones;
    EXPECT_DOUBLE_EQ(*ms.t_a1.time, 10.0);
    EXPECT_DOUBLE_EQ(*ms.t_a2.time, 30.0) << "the abandoned fork switched at 20.0 s";
    EXPECT_EQ(*ms.t_a2.robot, 0);
    EXPECT_DOUBLE_EQ(*ms.t_a3.time, 30.6);
    EXPECT_EQ(*ms.t_a3.robot, 6);
    EXPECT_DOUBLE_EQ(*ms.t_s1.time, 58.9);
    EXPECT_EQ(*ms.t_s1.robot, 6);
    EXPECT_DOUBLE_EQ(*ms.t_s2.time, 60.0) << "the abandoned fork was ready at 28.0 s, before t_s1";
    EXPECT_EQ(*ms.t_s2.robot, 5);
    EXPECT_DOUBLE_EQ(*ms.t_s3.time, 60.4);
    EXPECT_EQ(*ms.t_s3.robot, 3);
    EXPECT_DOUBLE_EQ(*ms.trigger, 70.0);
    EXPECT_NEAR(*m.dissemination_time, 1.1, 1e-9);
    EXPECT_TRUE(m.criterion);
    EXPECT_TRUE(*m.ground_truth);
    EXPECT_EQ(m.failure, Failure::none);
    EXPECT_EQ(m.final_chain.head, final_head);
    EXPECT_EQ(m.final_chain.holders, robots);
    EXPECT_TRUE(*m.shot_on_final_chain);
    ASSERT_EQ(m.by_delay.size(), 2u);
    EXPECT_FALSE(m.by_delay[0].ground_truth);
    EXPECT_TRUE(m.by_delay[1].ground_truth) << "the replay agrees with fire.jsonl at the run's Δt";
}

TEST(RunDir, AnAbandonedForksMembersAreNotMembers)
{
    ForkedRun run;
    const RunMetrics m = run.metrics();
    int async_members = 0, sync_members = 0, extinguishers = 0;
    for (const RobotTimes& t : m.robot_times) {
        async_members += t.in_r_async;
        sync_members += t.in_r_sync;
        extinguishers += t.extinguisher;
    }
    EXPECT_EQ(async_members, 7);
    EXPECT_EQ(sync_members, 6);
    EXPECT_EQ(extinguishers, 4);
    const RobotTimes& seven = m.robot_times[7];
    EXPECT_FALSE(seven.in_r_async) << "in R_async on the abandoned fork only";
    EXPECT_FALSE(seven.in_r_sync);
    EXPECT_FALSE(seven.extinguisher);
    EXPECT_DOUBLE_EQ(*seven.async_switched, 30.7) << "holds S from the reorg on";
    EXPECT_DOUBLE_EQ(*seven.sync_ready, 61.0);
    EXPECT_TRUE(m.robot_times[6].in_r_async);
    EXPECT_FALSE(m.robot_times[5].in_r_sync) << "sealed the ready block, never arrived";
    EXPECT_EQ(*m.robot_times[7].address, address(7));
}

TEST(RunDir, TheFinalChainIsChosenByTotalDifficultyThenHeightThenHash)
{
    ForkedRun run;
    // Robot 7 ends on the abandoned fork, with less total difficulty: it does not count.
    run.final_of(7) = Final{block('e'), 35, 79, abandoned_fire()};
    EXPECT_EQ(run.metrics().final_chain.head, final_head);
    // The same td and a lower hash ('e' < 'f'): that fork won after all.
    run.final_of(7).td = 80;
    RunMetrics m = run.metrics();
    EXPECT_EQ(m.final_chain.head, block('e'));
    EXPECT_EQ(m.final_chain.robot, 7);
    EXPECT_DOUBLE_EQ(*m.milestones.t_a2.time, 20.0);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s2.time, 28.0);
    EXPECT_DOUBLE_EQ(*m.milestones.t_s1.time, 25.5);
    EXPECT_TRUE(m.robot_times[7].in_r_async);
    EXPECT_FALSE(m.robot_times[6].in_r_async);
    EXPECT_FALSE(m.milestones.t_a3.time.has_value()) << "robot 5 never held that switch block";
    EXPECT_EQ(m.failure, Failure::async_not_switched);
    // A greater height loses the tie.
    run.final_of(7).height = 36;
    EXPECT_EQ(run.metrics().final_chain.head, final_head);
}

TEST(RunDir, AFinalChainWithoutAReadyBlockIsSyncNotReadyWhateverAForkHad)
{
    ForkedRun run;
    for (int k = 0; k < robots; ++k)
        run.final_of(k).fire = "{\"switch_block\":" + quoted(switch_s) +
                               ",\"ready_block\":null,\"ready_ms\":null,\"trigger_ms\":null,\"r_async\":" +
                               address_list({0, 1, 2, 3, 4, 5, 6}) + ",\"r_sync\":[],\"extinguishers\":[]}";
    const RunMetrics m = run.metrics();
    EXPECT_EQ(m.failure, Failure::sync_not_ready);
    EXPECT_FALSE(m.milestones.t_s2.time.has_value());
    EXPECT_DOUBLE_EQ(*m.milestones.t_a3.time, 30.6);
}

TEST(RunDir, ARobotDeclaredDeadMayLackItsFinalLine)
{
    ForkedRun run;
    const std::string dir = run.dir(7);
    const ScenarioConfig config = load_config(dir + "/config.yaml");
    std::vector<std::string> warnings;
    try {
        (void)read_run(dir, config, warnings);
        FAIL() << "a live robot's log without a final line";
    } catch (const LogError& e) {
        EXPECT_NE(std::string(e.what()).find("node-7.jsonl: no final line"), std::string::npos) << e.what();
    }
    run.write("world-summary.json",
              "{\"ticks\":800,\"acknowledged\":[800,800,800,800,800,800,800,650],\"dead\":[7],"
              "\"died_at\":[650],\"invalid_actuations\":0,\"wall_seconds\":9.0,\"interrupted\":false}\n");
    const RunInput in = read_run(dir, config, warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("node-7.jsonl: no final line (robot 7 was declared dead)"), std::string::npos);
    const RunMetrics m = compute_metrics(in);
    EXPECT_EQ(m.failure, Failure::none) << "robot 7 is in none of the final chain's lists";
    EXPECT_FALSE(m.robot_times[7].address.has_value());
}

// The tool: an impossible order is an error naming the run and both milestones, and no result.
TEST(RunDir, SwarmMetricsRefusesAnImpossibleOrder)
{
    ForkedRun run;
    const std::string good = run.dir();
    const std::string command = std::string(SWARM_METRICS_BIN) + " " + good + " --quiet 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0);
    ASSERT_TRUE(fs::exists(run.path() / "result.json"));

    // Robot 6's arrival request moves to 65.0 s: after the ready block that holds it.
    run.lines_of(6).erase(589);
    run.add(6, 650, "\"request\":[\"confirm_arrival\"]");
    run.dir();
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe))
        output += buf;
    const int status = pclose(pipe);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1) << output;
    EXPECT_NE(output.find(good + ": impossible order: t_s2 = 60.0 s (robot 5) is before t_s1 = 65.0 s (robot 6)"),
              std::string::npos)
        << output;
    EXPECT_FALSE(fs::exists(run.path() / "result.json")) << "no result for a run that contradicts itself";
}

// ---- Complete or refused (issue 10) ----

std::string summary_json(int ticks, const std::string& dead, bool interrupted)
{
    return "{\"ticks\":" + std::to_string(ticks) + ",\"acknowledged\":[],\"dead\":" + dead +
           ",\"died_at\":[],\"invalid_actuations\":0,\"wall_seconds\":9.0,\"interrupted\":" +
           (interrupted ? "true" : "false") + "}\n";
}

std::string incomplete_error(const std::string& dir, bool partial = false)
{
    const ScenarioConfig config = load_config(dir + "/config.yaml");
    std::vector<std::string> warnings;
    Completeness check;
    try {
        (void)read_run(dir, config, warnings, check, partial);
    } catch (const IncompleteRun& e) {
        return e.what();
    }
    return "";
}

struct Tool {
    int status = -1;
    std::string output;
};

Tool swarm_metrics(const std::string& args)
{
    const std::string command = std::string(SWARM_METRICS_BIN) + " " + args + " 2>&1";
    Tool t;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe)
        return t;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe))
        t.output += buf;
    const int status = pclose(pipe);
    t.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return t;
}

std::string text_of(const fs::path& path)
{
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(RunDir, ADdsRunWithoutItsWorldSummaryOrANodesFinalLineIsRefusedNamingEach)
{
    ForkedRun run;
    const std::string dir = run.dir(7);
    run.write_genesis();                  // a DDS run
    run.write("events/node-6.jsonl", ""); // killed before its first line
    const std::string e = incomplete_error(dir);
    EXPECT_TRUE(has(e, "incomplete run (swarm-metrics --partial accepts it)")) << e;
    EXPECT_TRUE(has(e, dir + "/world-summary.json: missing (a DDS run")) << e;
    EXPECT_TRUE(has(e, dir + "/events/node-6.jsonl: no final line (robot 6 did not finish")) << e;
    EXPECT_TRUE(has(e, dir + "/events/node-7.jsonl: no final line (robot 7 did not finish")) << e;
}

TEST(RunDir, AnInterruptedRunAndARunWhoseWorldNeverStartedAreIncomplete)
{
    ForkedRun run;
    const std::string dir = run.dir();
    run.write("world-summary.json", summary_json(412, "[]", true));
    EXPECT_TRUE(has(incomplete_error(dir), "world-summary.json: interrupted after 412 ticks"));
    run.write("world-summary.json", summary_json(0, "[]", false));
    EXPECT_TRUE(has(incomplete_error(dir), "world-summary.json: the world never started (ticks 0)"));
    run.write("world-summary.json", "");
    EXPECT_TRUE(has(incomplete_error(dir), "world-summary.json: empty (the world could not write its summary)"))
        << "a full disk's empty file is an incomplete run, not a parse error (issue 24)";
    run.write("world-summary.json", summary_json(800, "[]", false));
    EXPECT_EQ(incomplete_error(dir), "") << "complete";
}

TEST(RunDir, AMissingEventLogOrATornLineOfALiveRobotIsIncomplete)
{
    ForkedRun run;
    const std::string dir = run.dir();
    fs::remove(run.path() / "events/node-2.jsonl");
    std::ofstream(run.path() / "events/node-4.jsonl", std::ios::app) << "{\"tick\":800,\"gl";
    const std::string e = incomplete_error(dir);
    EXPECT_TRUE(has(e, dir + "/events/node-2.jsonl: missing")) << e;
    EXPECT_TRUE(has(e, dir + "/events/node-4.jsonl:") && has(e, ": a torn last line (no newline: robot 4 was not "
                                                                "declared dead)"))
        << e;
}

TEST(RunDir, ADirectoryWhereAnEventLogShouldBeIsAnErrorEvenWithPartial)
{
    ForkedRun run;
    const std::string dir = run.dir();
    fs::remove(run.path() / "events/node-3.jsonl");
    fs::create_directory(run.path() / "events/node-3.jsonl");
    const ScenarioConfig config = load_config(dir + "/config.yaml");
    for (const bool partial : {false, true}) {
        std::vector<std::string> warnings;
        Completeness check;
        try {
            (void)read_run(dir, config, warnings, check, partial);
            ADD_FAILURE() << "accepted with partial " << partial;
        } catch (const IncompleteRun& e) {
            ADD_FAILURE() << "an incomplete run, not an unreadable one: " << e.what();
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("events/node-3.jsonl: is a directory, not a file"), std::string::npos)
                << e.what();
        }
    }
}

TEST(RunDir, PartialAcceptsAnIncompleteRunAndListsWhatWasMissing)
{
    ForkedRun run;
    const std::string dir = run.dir(7);
    run.write("world-summary.json", summary_json(412, "[]", true));
    const ScenarioConfig config = load_config(dir + "/config.yaml");
    std::vector<std::string> warnings;
    Completeness check;
    RunInput in = read_run(dir, config, warnings, check, true);
    ASSERT_EQ(check.missing.size(), 2u);
    in.delays = {10.0};
    const RunMetrics m = compute_metrics(in);
    EXPECT_FALSE(m.robot_times[7].address.has_value()) << "counted as a robot that did not finish";
    const std::string json = to_json(m, check, warnings, true);
    EXPECT_TRUE(has(json, "\"incomplete\":[\"" + dir + "/world-summary.json: interrupted after 412 ticks")) << json;
}

TEST(RunDir, SwarmMetricsRefusesAnIncompleteRunSayingWhatIsMissingAndPartialAcceptsIt)
{
    ForkedRun run;
    const std::string dir = run.dir(7);
    const Tool refused = swarm_metrics(dir + " --quiet");
    EXPECT_EQ(refused.status, 1) << refused.output;
    EXPECT_TRUE(has(refused.output, "swarm-metrics: " + dir + ": incomplete run")) << refused.output;
    EXPECT_TRUE(has(refused.output, "node-7.jsonl: no final line")) << refused.output;
    EXPECT_FALSE(fs::exists(run.path() / "result.json"));

    const Tool partial = swarm_metrics(dir + " --quiet --partial");
    EXPECT_EQ(partial.status, 0) << partial.output;
    const std::string json = text_of(run.path() / "result.json");
    EXPECT_TRUE(has(json, "\"incomplete\":[\"" + dir + "/events/node-7.jsonl: no final line")) << json;
}

TEST(RunDir, ADeadRobotsTornLogIsAResultThatNamesTheRobot)
{
    ForkedRun run;
    const std::string dir = run.dir(7);
    run.write_genesis(); // a DDS run
    run.write("world-summary.json", summary_json(800, "[7]", false));
    std::ofstream(run.path() / "events/node-7.jsonl", std::ios::app) << "{\"tick\":650,\"glbs\":[\"fire_kn";
    const Tool t = swarm_metrics(dir);
    EXPECT_EQ(t.status, 0) << t.output;
    EXPECT_TRUE(has(t.output, "robot 7 was declared dead by the world")) << t.output;
    EXPECT_TRUE(has(t.output, "node-7.jsonl:7: a torn last line, ignored (robot 7 was declared dead)")) << t.output;
    const std::string json = text_of(run.path() / "result.json");
    EXPECT_TRUE(has(json, "\"dead\":[7]")) << json;
    EXPECT_TRUE(has(json, "a torn last line, ignored (robot 7 was declared dead)")) << json;
    EXPECT_FALSE(has(json, "\"incomplete\"")) << "nothing is missing: a dead robot is a result";
}

TEST(RunDir, ALogOfAnotherRunsChainIsRefusedNamingIt)
{
    for (const bool dds : {false, true}) {
        SCOPED_TRACE(dds ? "a DDS run (genesis.yaml)" : "a swarm-sim run (the config's chain)");
        ForkedRun run;
        const std::string dir = run.dir();
        if (dds) {
            run.write_genesis();
            run.write("world-summary.json", summary_json(800, "[]", false));
        }
        ASSERT_EQ(swarm_metrics(dir + " --quiet").status, 0);
        const std::string other(64, '7');
        std::string log = text_of(run.path() / "events/node-3.jsonl");
        log.replace(log.find(run.genesis()), other.size(), other);
        run.write("events/node-3.jsonl", log);
        const Tool t = swarm_metrics(dir + " --quiet");
        EXPECT_EQ(t.status, 1);
        EXPECT_TRUE(has(t.output, "node-3.jsonl: its final line names genesis " + other + ", and this run's ("))
            << t.output;
        EXPECT_TRUE(has(t.output, ") is " + run.genesis() + ": a log of another run's chain")) << t.output;
    }
}

TEST(RunDir, ARestartIsInTheResult)
{
    ForkedRun run;
    run.lines_of(2)[450] =
        "\"restart\":{\"reloaded_blocks\":12,\"height\":12,\"head\":\"" + std::string(64, '4') + "\"}";
    const std::string dir = run.dir();
    const Tool t = swarm_metrics(dir);
    ASSERT_EQ(t.status, 0) << t.output;
    EXPECT_TRUE(has(t.output, "robot 2 was restarted at 45.0 s (tick 450), reloading 12 blocks")) << t.output;
    EXPECT_TRUE(has(text_of(run.path() / "result.json"),
                    "\"restarts\":[{\"robot\":2,\"tick\":450,\"t\":45,\"reloaded_blocks\":12}]"));
}

TEST(RunDir, ACompleteRunsResultHasNoDeadWarningsOrIncompleteKeys)
{
    ForkedRun run;
    const std::string dir = run.dir();
    run.write_genesis(); // a DDS run
    run.write("world-summary.json", summary_json(800, "[]", false));
    ASSERT_EQ(swarm_metrics(dir + " --quiet").status, 0);
    const std::string json = text_of(run.path() / "result.json");
    EXPECT_FALSE(has(json, "\"dead\"") || has(json, "\"warnings\"") || has(json, "\"incomplete\"")) << json;
    EXPECT_TRUE(json.ends_with("}]}\n")) << "by_delay stays the last key";
}

} // namespace
} // namespace swarm::metrics
