#include "run/run_config.hpp"

#include "config/loader.hpp"

#include <filesystem>

namespace swarm::run {

ScenarioConfig join_run_config(const CommandLine& args, const RunDir& dir)
{
    const std::string path = dir.config().string();
    if (!std::filesystem::exists(dir.config()))
        throw ConfigError(path + ": missing: a run's processes read its config snapshot (swarm-world "
                                 "--write-config writes it; launch/swarm.sh does)");
    const ScenarioConfig snapshot = load_config(path);
    if (args.config_path.empty() && args.overrides.empty())
        return snapshot;
    // A --set alone applies to the snapshot: it contradicts the run only where it changes it.
    const auto given = load_config(args.config_path.empty() ? path : args.config_path, args.overrides);
    const auto differences = config_differences(snapshot, given);
    if (!differences.empty()) {
        std::string message = "the given --config/--set contradict the run's " + path + ":";
        for (const auto& d : differences)
            message += " " + d + ";";
        message.pop_back();
        throw ConfigError(message);
    }
    return snapshot;
}

} // namespace swarm::run
