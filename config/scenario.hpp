#pragma once
// The validated scenario: what every core is built from. Plain data, no yaml-cpp; produced only by
// config/loader (which checks every field), so cores may trust it. A new field also needs its row
// in config/fields.cpp's field table and its line in config/default.yaml.
#include "common/geometry.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace swarm {

enum class ClockMode { lockstep, realtime };
/// How an extinguisher decides that the S-GLBS is on (issue 14; docs/triggers.md).
enum class TriggerKind { paper, chain_paced, local };
/// Its name in a config (glbs.trigger) and in result.json.
constexpr std::string_view trigger_name(TriggerKind t)
{
    switch (t) {
    case TriggerKind::paper: return "paper";
    case TriggerKind::chain_paced: return "chain_paced";
    case TriggerKind::local: return "local";
    }
    return "unknown";
}
/// What an extinguisher waits on through a reorg (issue 23; docs/triggers.md "Ready on").
enum class ReadyOn { block, state };
constexpr std::string_view ready_on_name(ReadyOn r) { return r == ReadyOn::block ? "block" : "state"; }

struct ClockConfig {
    ClockMode mode = ClockMode::lockstep;
    double tick = 0.1;                ///< s of sim time per tick (ARGoS default)
    double duration = 300.0;          ///< s of sim time the run lasts
    double dead_robot_timeout = 10.0; ///< wall s without an acknowledgement before a robot is dead
    double startup_timeout = 60.0;    ///< wall s the world waits for every node to come up
    /// Robots without a shared clock (issue 14): each reads a local clock of its own, with a
    /// seeded offset in ±max_offset s and a rate error in ±max_rate_error ppm
    /// (node/robot/local_clock.hpp). Block timestamps and the trigger follow it; the world, its
    /// trace and the metrics keep world time.
    bool drift = false;
    double max_offset = 0.5;
    double max_rate_error = 100.0; ///< ppm
    friend bool operator==(const ClockConfig&, const ClockConfig&) = default;
};

struct ArenaConfig {
    double area = 7.0; ///< m², square
    double side() const { return std::sqrt(area); }
    friend bool operator==(const ArenaConfig&, const ArenaConfig&) = default;
};

struct SwarmConfig {
    double density = 3.0; ///< robots per m²
    int robots = 21;      ///< N = round(area × density), or set explicitly
    friend bool operator==(const SwarmConfig&, const SwarmConfig&) = default;
};

struct RobotConfig {
    double body_radius = 0.035;
    double wheel_base = 0.053;
    double cruise_speed = 0.10;
    double max_wheel_speed = 0.129; ///< e-puck motor limit; the world clamps commands to it
    double proximity_range = 0.10;
    std::array<double, 8> proximity_angles_deg{17, 50, 90, 150, 210, 270, 310, 343};
    /// Robot frame: x forward, y left, metres from the centre.
    std::array<Vec2, 3> ground_sensors{Vec2{0.03, -0.009}, Vec2{0.03, 0.0}, Vec2{0.03, 0.009}};
    friend bool operator==(const RobotConfig&, const RobotConfig&) = default;
};

struct RandomWalkConfig {
    double mean_leg = 4.0;        ///< s, mean of the exponential straight-leg length
    double max_turn = 0.8;        ///< s, turns last uniform [0, max_turn]
    double avoid_threshold = 0.1; ///< proximity reading above which a robot turns away
    friend bool operator==(const RandomWalkConfig&, const RandomWalkConfig&) = default;
};

/// Who can talk to whom (the link mask), and what the network between two linked robots does
/// to a chain message (node/net/delivery.hpp). The model's defaults are config/comm/geth.yaml's,
/// the profile that reproduces the paper (docs/network.md); `ideal` is one tick, no loss.
struct CommConfig {
    double range = 0.40;          ///< m (paper, Table 1)
    bool line_of_sight = true;    ///< other robots' bodies block a link
    std::string profile = "geth"; ///< the config/comm/ file the model values below came from
    double setup_delay = 1.0;     ///< s of unbroken contact before a link carries chain messages
    double latency = 0.25;        ///< s per message
    double jitter = 0.5;          ///< s, uniform in [0, jitter] on top of the latency
    /// s, and s of uniform jitter, for a message a node sends straight to its peer (the local
    /// trigger's countdown): geth's latency above is its fetcher's wait for blocks and
    /// transactions, which such a message does not go through (docs/network.md).
    double direct_latency = 0.0;
    double direct_jitter = 0.0;
    double bandwidth = 0.0; ///< bytes per s of sim time per directed link; 0 = unlimited
    double queue = 65536.0; ///< bytes that may wait on one link (with a bandwidth)
    double loss = 0.0;      ///< probability that a message is lost, in [0, 1)
    friend bool operator==(const CommConfig&, const CommConfig&) = default;
};

struct FireConfig {
    double diameter = 0.60; ///< m (paper, Table 1)
    /// s: the fire goes out once glbs.r_est robots at the patch turn their water on within this
    /// long of one another; 0, in one tick: the paper's synchronous shot (docs/triggers.md).
    double shot_window = 0.0;
    friend bool operator==(const FireConfig&, const FireConfig&) = default;
};

struct ChainConfig {
    double period = 2.0; ///< s of sim time between blocks (Clique period)
    /// s of sim time after which no robot seals (0: until the end). Lets an experiment or a test
    /// watch the swarm converge on one head after the last block.
    double seal_until = 0.0;
    friend bool operator==(const ChainConfig&, const ChainConfig&) = default;
};

struct GlbsConfig {
    int r_est = 4;
    int delta_r_sync = 2;
    int delta_r_async = 1;
    double imposed_delay = 10.0; ///< Δt, s
    /// imposed_delay: auto (issue 27): R_sync's arrivals propose Δt from the chain lags each robot
    /// saw, and the upper median of their proposals, clamped to delay_bounds, is the fire's Δt
    /// (node/trigger/chain_lag.hpp, chain::chosen_delay_ms()); imposed_delay is then unused.
    bool auto_delay = false;
    std::array<double, 2> delay_bounds{2.0, 120.0}; ///< s: [min, max] of an auto Δt
    /// Robots that must report a fire from their own sighting before it counts (issue 13's
    /// defence against a false report); 1: the paper's protocol.
    int witnesses = 1;
    /// paper: the ready block's timestamp + Δt on the robot's clock; chain_paced: its head
    /// trigger_blocks past the ready block; local: a countdown agreed at the fire.
    TriggerKind trigger = TriggerKind::paper;
    int trigger_blocks = 1; ///< chain_paced: k
    /// block: the head's ready block, as the paper (a reorg that replaces it starts the wait over);
    /// state: the ready decision (fire, R_sync, extinguishers) whatever block carries it, timed
    /// from R_sync's last arrival, which every arrival says.
    ReadyOn ready_on = ReadyOn::state; // docs/results/ready-state
    int r_sync() const { return r_est + delta_r_sync; }
    int r_async() const { return r_sync() + delta_r_async; }
    friend bool operator==(const GlbsConfig&, const GlbsConfig&) = default;
};

struct DdsConfig {
    /// `auto` in a config: each run takes the domain its run id names (run/identity.hpp), so
    /// that two runs on one host do not even discover each other.
    static constexpr int auto_domain = -1;
    int domain = auto_domain;
    /// The transports and discovery QoS: config/dds/NAME.xml (dds_profile_path()). `default` is
    /// loopback, shared memory plus UDP; `udp` puts every byte on UDP, where a capture sees it.
    std::string profile = "default";
    /// Fast DDS's statistics topics (_fastdds_statistics_*), which Fast DDS Monitor reads.
    bool statistics = false;
    /// DDS Security (`on`): every participant authenticates with the run's certificates, is held
    /// to its signed permissions and encrypts (launch/security.sh makes them; docs/security.md).
    bool security = false;
    /// How participants find each other: `simple`, each announces itself to every other (N²
    /// messages), or `server`, each to the world's participant, which is the run's discovery
    /// server (Fast DDS's server-client discovery; msgs/participant.cpp).
    bool discovery_server = false;
    /// How chain messages travel: `peers`, on swarm/chain from each node's writer to every other
    /// robot's inbox (N² matched endpoints), or `world`, inside the robot-state samples: a node's
    /// outbox in its actuation, the world handing each robot what was sent to it with its next
    /// sensors (2N endpoints, lockstep only; issue 25).
    bool chain_via_world = false;
    friend bool operator==(const DdsConfig&, const DdsConfig&) = default;
};

/// What a Byzantine robot does wrong (issue 13): the same process, a faulty mind
/// (node/byzantine/adversary.hpp says how each one lies).
enum class ByzantineKind : std::uint8_t {
    forged_seal,     ///< blocks sealed in another robot's name, the seal its own signature
    out_of_turn,     ///< seals a block every tick, whatever Clique's schedule and its recent-signer rule say
    spam,            ///< a flood of valid transactions every tick
    withhold,        ///< never sends a block, neither its own nor anyone's
    equivocate,      ///< two blocks at each height it seals, each sent to half of its neighbours
    false_fire,      ///< reports a fire where there is none
    false_arrival,   ///< claims arrival at the fire as soon as it is in R_async, wherever it is, and never goes
    false_countdown, ///< local trigger: says, signed, that the shot is now, from its first countdown on
    false_delay,     ///< glbs.imposed_delay: auto: its arrival proposes a Δt of 0
};

inline constexpr ByzantineKind byzantine_kinds[] = {
    ByzantineKind::forged_seal,   ByzantineKind::out_of_turn,     ByzantineKind::spam,
    ByzantineKind::withhold,      ByzantineKind::equivocate,      ByzantineKind::false_fire,
    ByzantineKind::false_arrival, ByzantineKind::false_countdown, ByzantineKind::false_delay};

/// The kind's name in a config and in the event log.
inline std::string_view to_string(ByzantineKind k)
{
    switch (k) {
    case ByzantineKind::forged_seal: return "forged_seal";
    case ByzantineKind::out_of_turn: return "out_of_turn";
    case ByzantineKind::spam: return "spam";
    case ByzantineKind::withhold: return "withhold";
    case ByzantineKind::equivocate: return "equivocate";
    case ByzantineKind::false_fire: return "false_fire";
    case ByzantineKind::false_arrival: return "false_arrival";
    case ByzantineKind::false_countdown: return "false_countdown";
    case ByzantineKind::false_delay: return "false_delay";
    }
    return "?";
}

struct ByzantineRobot {
    int robot = 0;
    ByzantineKind kind = ByzantineKind::forged_seal;
    friend bool operator==(const ByzantineRobot&, const ByzantineRobot&) = default;
};

struct ScenarioConfig {
    std::uint64_t seed = 1;
    ClockConfig clock;
    ArenaConfig arena;
    SwarmConfig swarm;
    RobotConfig robot;
    RandomWalkConfig random_walk;
    CommConfig comm;
    FireConfig fire;
    ChainConfig chain;
    GlbsConfig glbs;
    DdsConfig dds;
    /// Robots with a faulty mind, each with one kind (a robot may be listed more than once).
    std::vector<ByzantineRobot> byzantine;

    std::uint64_t total_ticks() const { return static_cast<std::uint64_t>(std::llround(clock.duration / clock.tick)); }

    friend bool operator==(const ScenarioConfig&, const ScenarioConfig&) = default;
};

} // namespace swarm
