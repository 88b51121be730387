#include "run_helpers.hpp"

#include "common/json.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace swarm::systest {

namespace fs = std::filesystem;

std::string runs_root(const std::string& test_name)
{
    const fs::path root = fs::path(SWARM_BUILD_DIR) / "test-runs" / test_name;
    fs::remove_all(root);
    fs::create_directories(root);
    return root.string();
}

int random_domain()
{
    std::random_device rd; // tests only: cores never use a non-seeded source
    return static_cast<int>(rd() % 200) + 10;
}

namespace {

/// fork + exec of argv (argv[0] a path) with extra environment; `own_group` puts the child in a
/// process group of its own, as a terminal does with a job (so Ctrl-C can be sent to it all).
pid_t spawn(std::vector<std::string> args, const std::vector<std::pair<std::string, std::string>>& env, bool own_group,
            const std::string& output = {})
{
    const pid_t pid = fork();
    if (pid < 0)
        throw std::runtime_error("fork failed");
    if (pid == 0) {
        if (own_group)
            setpgid(0, 0);
        if (!output.empty()) {
            const int fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd < 0)
                _exit(126);
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        for (const auto& [k, v] : env)
            setenv(k.c_str(), v.c_str(), 1);
        std::vector<char*> argv;
        for (auto& a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    if (own_group)
        setpgid(pid, pid);
    return pid;
}

/// Starts a command (argv[0] is a path) as a child of the test.
pid_t start_command(const std::vector<std::string>& argv) { return spawn(argv, {}, false); }

/// Waits for a started command; its exit status, or 128 + the signal that ended it.
int wait_command(pid_t pid)
{
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

} // namespace

pid_t start_in_namespaces_of(pid_t target, const std::vector<std::string>& argv, const std::string& output)
{
    std::vector<std::string> args = {"/usr/bin/nsenter", "--target", std::to_string(target), "--net", "--mount", "--"};
    args.insert(args.end(), argv.begin(), argv.end());
    return spawn(args, {}, false, output);
}

int wait_for_exit(pid_t pid, double timeout_s)
{
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
        int status = 0;
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid)
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (done < 0 || std::chrono::steady_clock::now() >= deadline)
            return -1;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
}

bool wait_for_text(const std::string& path, const std::string& text, double timeout_s)
{
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
        if (read_file(path).find(text) != std::string::npos)
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

pid_t start_swarm(const std::string& runs, const std::string& name, const std::vector<std::string>& sets,
                  const std::vector<std::string>& extra)
{
    std::vector<std::string> args = {std::string(SWARM_SOURCE_DIR) + "/test/system/in_netns.sh",
                                     std::string(SWARM_SOURCE_DIR) + "/launch/swarm.sh",
                                     "--runs",
                                     runs,
                                     "--name",
                                     name};
    for (const auto& s : sets) {
        args.push_back("--set");
        args.push_back(s);
    }
    args.insert(args.end(), extra.begin(), extra.end());
    const std::string shm_report = runs + "/" + name + ".shm";
    return spawn(args, {{"SWARM_BUILD_DIR", SWARM_BUILD_DIR}, {"SWARM_SHM_REPORT", shm_report}}, true);
}

SwarmRun wait_swarm(pid_t pid, const std::string& runs, const std::string& name)
{
    int status = 0;
    waitpid(pid, &status, 0);
    SwarmRun run;
    run.dir = runs + "/" + name;
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    run.shm_left = read_file(runs + "/" + name + ".shm");
    return run;
}

SwarmRun run_swarm(const std::string& runs, const std::string& name, const std::vector<std::string>& sets,
                   const std::vector<std::string>& extra)
{
    return wait_swarm(start_swarm(runs, name, sets, extra), runs, name);
}

int run_sim(const std::string& runs, const std::string& name, const std::vector<std::string>& sets,
            const std::vector<std::string>& extra)
{
    std::vector<std::string> args = {std::string(SWARM_BUILD_DIR) + "/run/swarm-sim", "--run-dir", runs + "/" + name,
                                     "--config", std::string(SWARM_SOURCE_DIR) + "/config/default.yaml"};
    for (const auto& s : sets) {
        args.push_back("--set");
        args.push_back(s);
    }
    args.insert(args.end(), extra.begin(), extra.end());
    return wait_command(start_command(args));
}

int run_script_in_netns(const std::string& script)
{
    return wait_command(start_command({std::string(SWARM_SOURCE_DIR) + "/test/system/in_netns.sh", "/usr/bin/env",
                                       "SWARM_BUILD_DIR=" + std::string(SWARM_BUILD_DIR), "bash", "-c", script}));
}

std::string write_file(const std::string& path, const std::string& content)
{
    std::ofstream(path) << content;
    return path;
}

std::vector<std::string> read_lines(const std::string& path)
{
    std::ifstream in(path);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line))
        lines.push_back(line);
    return lines;
}

std::string read_file(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool wait_for_file_lines(const std::string& path, std::size_t lines, double timeout_s)
{
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
        std::ifstream in(path);
        std::size_t n = 0;
        std::string line;
        while (std::getline(in, line))
            ++n;
        if (n >= lines)
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

std::vector<TraceRow> read_trace(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    std::getline(in, line); // header
    std::vector<TraceRow> rows;
    while (std::getline(in, line)) {
        std::istringstream ss(line);
        TraceRow r{};
        ss >> r.tick >> r.robot >> r.x >> r.y >> r.theta >> r.behaviour;
        rows.push_back(r);
    }
    return rows;
}

std::map<std::string, pid_t> read_pids(const std::string& run_dir)
{
    std::ifstream in(run_dir + "/pids");
    std::map<std::string, pid_t> pids;
    std::string kind, id;
    pid_t pid = 0;
    while (in >> kind >> id >> pid)
        pids[kind == "node" ? "node-" + id : kind] = pid;
    return pids;
}

std::vector<double> summary_values(const std::string& json, std::string_view key)
{
    swarm::JsonValue summary;
    try {
        summary = swarm::parse_json(json);
    } catch (const swarm::JsonError& e) {
        throw std::runtime_error(std::string("world summary is not JSON: ") + e.what() + " in " + json);
    }
    const swarm::JsonValue* value = summary.find(key);
    if (value == nullptr)
        throw std::runtime_error("no key " + std::string(key) + " in " + json);
    const auto as_number = [&](const swarm::JsonValue& v) {
        if (v.kind != swarm::JsonValue::Kind::integer && v.kind != swarm::JsonValue::Kind::number)
            throw std::runtime_error(std::string(key) + " is not a number or a list of numbers in " + json);
        return v.number;
    };
    if (value->kind != swarm::JsonValue::Kind::array)
        return {as_number(*value)};
    std::vector<double> out;
    for (const auto& item : value->array)
        out.push_back(as_number(item));
    return out;
}

} // namespace swarm::systest
