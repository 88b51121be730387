#pragma once
// The field names of the event log (events/node-K.jsonl), and the values the metrics look for.
// The node writes them and the metrics (run/metrics/run_logs.cpp) read them: one spelling, so
// the two cannot drift apart.
#include <string_view>

namespace swarm::robot::fields {

// Every line.
inline constexpr std::string_view tick = "tick";

// An event line; each field but the first four only when it happened.
inline constexpr std::string_view t_ms = "t_ms";
inline constexpr std::string_view in = "in";
inline constexpr std::string_view out = "out";
inline constexpr std::string_view head = "head"; ///< head moves: [{hash, height, reorg}]
inline constexpr std::string_view hash = "hash";
inline constexpr std::string_view height = "height";
inline constexpr std::string_view reorg = "reorg";
inline constexpr std::string_view sealed = "sealed";
inline constexpr std::string_view tx = "tx"; ///< own transactions sent: [{nonce, call}]
inline constexpr std::string_view nonce = "nonce";
inline constexpr std::string_view call = "call";
inline constexpr std::string_view dropped = "dropped"; ///< [{from, reason, detail}]
inline constexpr std::string_view from = "from";
inline constexpr std::string_view reason = "reason";
inline constexpr std::string_view detail = "detail";
inline constexpr std::string_view reverted = "reverted"; ///< [{nonce, call, reason}]
inline constexpr std::string_view net = "net";           ///< {lost, cut, overflow}
inline constexpr std::string_view lost = "lost";
inline constexpr std::string_view cut = "cut";
inline constexpr std::string_view overflow = "overflow";
inline constexpr std::string_view request = "request";
inline constexpr std::string_view report_at = "report_at";
inline constexpr std::string_view location = "location"; // the final line's fire: where it was reported
inline constexpr std::string_view glbs = "glbs";
inline constexpr std::string_view glbs_lost = "glbs_lost";
inline constexpr std::string_view switch_block = "switch_block";
inline constexpr std::string_view ready_block = "ready_block";
inline constexpr std::string_view ready_ms = "ready_ms";
inline constexpr std::string_view trigger_ms = "trigger_ms";
/// glbs.ready_on: state only: the ready state the robot waits on, when it changed (its digest, or
/// null), with state_ms, R_sync's last arrival time in it: Δt counts from it.
inline constexpr std::string_view ready_state = "ready_state";
inline constexpr std::string_view state_ms = "state_ms";
/// With a held state: the timestamp of the ready block that first brought it (node/trigger:
/// where a robot that learns the state after its shot time waits from).
inline constexpr std::string_view state_block_ms = "state_block_ms";
/// glbs.imposed_delay: auto only (issue 27): with a held state, the Δt its R_sync chose; with the
/// robot's first arrival, the Δt it proposed.
inline constexpr std::string_view state_delay_ms = "state_delay_ms";
inline constexpr std::string_view delay_proposal_ms = "delay_proposal_ms";
/// The local trigger's countdowns it would not take: {outsider, too_low} (node/trigger).
inline constexpr std::string_view countdown_refused = "countdown_refused";
inline constexpr std::string_view outsider = "outsider";
inline constexpr std::string_view too_low = "too_low";
inline constexpr std::string_view behaviour = "behaviour";
inline constexpr std::string_view water = "water";

// Lines only a DDS node writes (node/dds/adapter_lines.cpp): what only a wire can do.
inline constexpr std::string_view barrier_gave_up_on = "barrier_gave_up_on"; ///< [sender, ...]
inline constexpr std::string_view wire_dropped = "wire_dropped";             ///< {reason, count}
inline constexpr std::string_view count = "count";
/// A restarted node's first line (issue 10): {tick, restart: {reloaded_blocks, height, head}}.
inline constexpr std::string_view restart = "restart";
inline constexpr std::string_view reloaded_blocks = "reloaded_blocks";

// The final line: {tick, final: {height, head, td, address, genesis, fire}}; fire is null or
// holds switch_block, ready_block, ready_ms, trigger_ms and the three address lists. genesis is
// the chain's genesis hash: a log copied in from another run's chain is refused by it.
inline constexpr std::string_view final_head = "final";
inline constexpr std::string_view genesis = "genesis";
inline constexpr std::string_view td = "td";
inline constexpr std::string_view address = "address";
inline constexpr std::string_view fire = "fire";
inline constexpr std::string_view r_async = "r_async";
inline constexpr std::string_view r_sync = "r_sync";
inline constexpr std::string_view extinguishers = "extinguishers";
inline constexpr std::string_view byzantine = "byzantine";       ///< a Byzantine robot's deeds
inline constexpr std::string_view equivocation = "equivocation"; ///< two blocks of one sealer at one height
inline constexpr std::string_view sealer = "sealer";
inline constexpr std::string_view pool_refused = "pool_refused"; ///< transactions the pool refused, by reason

} // namespace swarm::robot::fields

// The values the metrics match on: the calls (in request, tx and reverted) and the GLBS facts
// (in glbs and glbs_lost).
namespace swarm::robot::values {

inline constexpr std::string_view report_fire = "report_fire";
inline constexpr std::string_view confirm_fire = "confirm_fire";
inline constexpr std::string_view confirm_arrival = "confirm_arrival";
/// An arrival that waits for neighbours' attestations (glbs.witnesses > 1): asked for, not sent.
inline constexpr std::string_view ask_attestations = "ask_attestations";

inline constexpr std::string_view fire_known = "fire_known";
inline constexpr std::string_view confirmed = "confirmed";
inline constexpr std::string_view async_switched = "async_switched";
inline constexpr std::string_view in_r_async = "in_r_async";
inline constexpr std::string_view arrived = "arrived";
inline constexpr std::string_view sync_ready = "sync_ready";
inline constexpr std::string_view in_r_sync = "in_r_sync";
inline constexpr std::string_view extinguisher = "extinguisher";

} // namespace swarm::robot::values

// The Byzantine deeds the metrics match on (in byzantine; node/byzantine/adversary.cpp).
namespace swarm::robot::deeds {
inline constexpr std::string_view false_fire = "false_fire"; ///< a made-up report
} // namespace swarm::robot::deeds
