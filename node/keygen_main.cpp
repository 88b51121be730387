// swarm-keygen --config FILE [--set key=value ...] --out DIR: writes every robot's key
// (DIR/keys/robot-K.pem) and the run's genesis (DIR/genesis.yaml) before any process starts
// (DESIGN.md "Genesis"). The keys are derived from the scenario seed (chain::derive_robot_key), so
// the same config gives the same keys and the same block hashes: simulation keys, not secrets.
#include "config/loader.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/chain_files/key_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// The swarm's only chain; the id still goes into every transaction signature (transaction.hpp).
constexpr std::uint32_t k_chain_id = 1;

void usage()
{
    std::fprintf(stderr, "usage: swarm-keygen --config FILE [--set key=value ...] --out DIR\n");
}

std::uint64_t to_ms(double seconds) { return static_cast<std::uint64_t>(std::llround(seconds * 1000.0)); }

swarm::chain::ContractParams contract_params(const swarm::ScenarioConfig& config)
{
    // The loader has checked r_est >= 1 and both deltas >= 0, so the casts keep the values.
    swarm::chain::ContractParams p;
    p.r_est = static_cast<std::uint32_t>(config.glbs.r_est);
    p.delta_r_sync = static_cast<std::uint32_t>(config.glbs.delta_r_sync);
    p.delta_r_async = static_cast<std::uint32_t>(config.glbs.delta_r_async);
    p.imposed_delay_ms = to_ms(config.glbs.imposed_delay);
    // A second report within the fire patch is the same fire (paper, Table 1: the patch's diameter).
    p.same_fire_radius_mm = static_cast<std::uint32_t>(std::llround(config.fire.diameter * 1000.0));
    return p;
}

} // namespace

int main(int argc, char** argv)
{
    namespace chain = swarm::chain;
    namespace fs = std::filesystem;
    try {
        std::string config_path;
        std::string out_dir;
        std::vector<swarm::ConfigOverride> overrides;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            const bool has_value = i + 1 < argc;
            if (arg == "--config" && has_value)
                config_path = argv[++i];
            else if (arg == "--set" && has_value)
                overrides.push_back(swarm::parse_override(argv[++i]));
            else if (arg == "--out" && has_value)
                out_dir = argv[++i];
            else {
                usage();
                return 2;
            }
        }
        if (config_path.empty() || out_dir.empty()) {
            usage();
            return 2;
        }
        const auto config = swarm::load_config(config_path, overrides);

        const fs::path keys_dir = fs::path(out_dir) / "keys";
        std::error_code ec;
        fs::create_directories(keys_dir, ec);
        if (ec)
            throw std::runtime_error(keys_dir.string() + ": cannot create: " + ec.message());

        std::vector<chain::PublicKey> public_keys;
        const auto robots = static_cast<std::uint32_t>(config.swarm.robots);
        for (std::uint32_t k = 0; k < robots; ++k) {
            const auto key = chain::derive_robot_key(config.seed, k);
            if (!key)
                throw std::runtime_error("robot " + std::to_string(k) +
                                         ": cannot derive its key: " + std::string(chain::to_string(key.error())));
            swarm::chain_files::write_key_file((keys_dir / ("robot-" + std::to_string(k) + ".pem")).string(), *key);
            public_keys.push_back(key->public_key());
        }

        const auto genesis =
            chain::make_genesis(k_chain_id, to_ms(config.chain.period), std::move(public_keys), contract_params(config));
        if (const auto e = chain::check(genesis))
            throw std::runtime_error(config_path + ": the config gives an invalid genesis: " +
                                     std::string(chain::to_string(*e)));
        const fs::path genesis_path = fs::path(out_dir) / "genesis.yaml";
        swarm::chain_files::write_genesis_file(genesis_path.string(), genesis);

        std::printf("swarm-keygen: %u keys in %s, genesis %s (hash %s)\n", robots, keys_dir.c_str(),
                    genesis_path.c_str(), chain::to_hex(chain::genesis_hash(genesis)).c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swarm-keygen: %s\n", e.what());
        return 1;
    }
}
