#pragma once
// A run's identity: a random id per launch, kept in the run directory (RunDir::run_id()) and
// outside the config, the chain and every log, so that a rerun of the same config and seed is
// byte-identical while its DDS traffic stays apart from any other run's (docs/decisions.md
// "Run identity").
#include "config/command_line.hpp"
#include "config/scenario.hpp"
#include "msgs/participant_ids.hpp"
#include "msgs/run_scope.hpp"
#include "run/layout.hpp"

#include <string>

namespace swarm::run {

/// 16 lowercase hex digits from the operating system's random source: distinct per launch,
/// even for two launches of one config and seed.
std::string new_run_id();
/// Writes `id` to dir.run_id(); a failed write throws swarm::FileError.
void write_run_id(const RunDir& dir, const std::string& id);
/// The run's id, or a swarm::FileError naming the file when it is missing or not an id.
std::string read_run_id(const RunDir& dir);
/// The highest DDS domain whose ports fit in 16 bits for a run of `robots`. Fast DDS's highest
/// port is its user unicast one, 7400 + 250 × domain + 11 + 2 × participant id, and a run's
/// participant ids go up to dds::ParticipantIds::highest(), 2 × robots + 8: 232
/// up to 27 robots, 229 for 168, 227 for 336.
int max_domain(int robots);
/// The DDS domain an `auto` domain stands for: one of [1, max_domain(robots)] named by the id (0
/// stays free for tools that assume the default domain).
int domain_of(const std::string& id, int robots);
/// The DDS scope of the run in `dir`: its id, and dds.domain or, for `auto`, domain_of(id, N).
/// Throws std::runtime_error naming dds.domain for a domain above max_domain(N).
dds::RunScope run_scope(const ScenarioConfig& config, const RunDir& dir);
/// The same, placed on this host by `--interface ADDR` and `--peers A,B,...` (a swarm spread
/// over hosts; both IPv4 addresses, the peers every host of the run) when they are given;
/// throws UsageError for one without the other or an address that is not IPv4.
dds::RunScope run_scope(const ScenarioConfig& config, const RunDir& dir, const CommandLine& args);

} // namespace swarm::run
