// swarm-keygen --config FILE [--set key=value ...] --out DIR: writes every robot's key
// (DIR/keys/robot-K.pem), the run's genesis (DIR/genesis.yaml) and a new run id (DIR/run-id)
// before any process starts (node/chain/genesis.hpp). The keys are derived from the scenario seed
// (chain::derive_robot_key), so the same config gives the same keys and the same block hashes: simulation keys, not
// secrets.
#include "config/command_line.hpp"

#include "common/file_error.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"
#include "node/chain_files/genesis_file.hpp"
#include "node/chain_files/key_file.hpp"
#include "node/robot/run_chain.hpp"
#include "run/claim.hpp"
#include "run/identity.hpp"
#include "run/layout.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr const char* usage =
    "usage: swarm-keygen [--config FILE] [--set key=value ...] --out DIR\n"
    "  writes DIR/keys/robot-K.pem, DIR/genesis.yaml and a new DIR/run-id; --config defaults to the shipped\n"
    "  config/default.yaml. Exit: 0 done, 1 error, 2 usage error.\n";

} // namespace

int main(int argc, char** argv)
{
    namespace chain = swarm::chain;
    namespace fs = std::filesystem;
    return swarm::run_tool("swarm-keygen", usage, [&] {
        const auto args = swarm::parse_command_line(argc, argv, {"--out"});
        const swarm::run::RunDir dir(args.required("--out"));
        const auto config = args.load();
        swarm::run::refuse_own_output(dir, {dir.run_id(), dir.genesis(), dir.keys()}, "swarm-keygen");

        const fs::path keys_dir = dir.keys();
        std::error_code ec;
        fs::create_directories(keys_dir, ec);
        if (ec)
            throw swarm::FileError(keys_dir.string() + ": cannot create: " + ec.message());

        const auto run = swarm::robot::run_chain(config);
        for (std::size_t k = 0; k < run.keys.size(); ++k)
            swarm::chain_files::write_key_file(dir.key(static_cast<swarm::RobotId>(k)).string(), run.keys[k]);
        const auto& genesis = run.genesis;
        const fs::path genesis_path = dir.genesis();
        swarm::chain_files::write_genesis_file(genesis_path.string(), genesis);

        const std::string id = swarm::run::new_run_id();
        swarm::run::write_run_id(dir, id);

        std::printf("swarm-keygen: %zu keys in %s, genesis %s (hash %s), run id %s\n", run.keys.size(),
                    keys_dir.c_str(), genesis_path.c_str(), chain::to_hex(chain::genesis_hash(genesis)).c_str(),
                    id.c_str());
        return 0;
    });
}
