#include "node/robot/run_chain.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::robot {

namespace {

std::uint64_t to_ms(double seconds) { return static_cast<std::uint64_t>(std::llround(seconds * 1000.0)); }

} // namespace

chain::ContractParams contract_params(const ScenarioConfig& config)
{
    // The loader has checked r_est >= 1 and both deltas >= 0, so the casts keep the values.
    chain::ContractParams p;
    p.r_est = static_cast<std::uint32_t>(config.glbs.r_est);
    p.delta_r_sync = static_cast<std::uint32_t>(config.glbs.delta_r_sync);
    p.delta_r_async = static_cast<std::uint32_t>(config.glbs.delta_r_async);
    p.imposed_delay_ms = to_ms(config.glbs.imposed_delay);
    // A second report within the fire patch is the same fire (paper, Table 1: the patch's diameter).
    p.same_fire_radius_mm = static_cast<std::uint32_t>(std::llround(config.fire.diameter * 1000.0));
    p.witnesses = static_cast<std::uint32_t>(config.glbs.witnesses);
    switch (config.glbs.trigger) {
    case TriggerKind::paper: p.trigger = chain::Trigger::paper; break;
    case TriggerKind::chain_paced:
        p.trigger = chain::Trigger::chain_paced;
        p.trigger_blocks = static_cast<std::uint32_t>(config.glbs.trigger_blocks);
        break;
    case TriggerKind::local: p.trigger = chain::Trigger::local; break;
    }
    p.ready_on = config.glbs.ready_on == ReadyOn::state ? chain::ReadyOn::state : chain::ReadyOn::block;
    if (config.glbs.auto_delay)
        p.auto_delay = chain::DelayBounds{to_ms(config.glbs.delay_bounds[0]), to_ms(config.glbs.delay_bounds[1])};
    return p;
}

RunChain run_chain(const ScenarioConfig& config)
{
    RunChain run;
    std::vector<chain::PublicKey> public_keys;
    const auto robots = static_cast<std::uint32_t>(config.swarm.robots);
    for (std::uint32_t k = 0; k < robots; ++k) {
        auto key = chain::derive_robot_key(config.seed, k);
        if (!key)
            throw std::runtime_error("robot " + std::to_string(k) +
                                     ": cannot derive its key: " + std::string(chain::to_string(key.error())));
        public_keys.push_back(key->public_key());
        run.keys.push_back(std::move(key).value());
    }
    run.genesis =
        chain::make_genesis(chain_id, to_ms(config.chain.period), std::move(public_keys), contract_params(config));
    if (const auto e = chain::check(run.genesis))
        throw std::runtime_error("the config gives an invalid genesis: " + std::string(chain::to_string(*e)));
    return run;
}

} // namespace swarm::robot
