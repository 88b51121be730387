#pragma once
// What chain nodes say to each other (README, "Topics": swarm/chain). Domain values: the DDS
// adapter converts them to and from swarm_msgs::ChainMessage, the in-process bus carries them as
// they are.
#include "common/robot_io.hpp"
#include "node/chain/block.hpp"

#include <optional>
#include <variant>
#include <vector>

namespace swarm::sync {

using chain::Block;
using chain::Bytes;
using chain::Hash;
using chain::Transaction;

/// A beacon: what the sender's chain looks like.
struct Status {
    Hash head{};
    chain::BlockNumber height = 0;
    std::uint64_t total_difficulty = 0;
    friend bool operator==(const Status&, const Status&) = default;
};
/// A block the sender sealed or accepted and relays.
struct NewBlock {
    Block block;
    friend bool operator==(const NewBlock&, const NewBlock&) = default;
};
/// A transaction the sender created or accepted into its pool and relays.
struct NewTransaction {
    Transaction tx;
    friend bool operator==(const NewTransaction&, const NewTransaction&) = default;
};
/// Catch-up: "send me your canonical blocks after the first of these you know" (newest first,
/// ending with genesis, geth-style locator), at most `max_blocks`.
struct GetBlocks {
    std::vector<Hash> locator;
    std::uint32_t max_blocks = 0;
    friend bool operator==(const GetBlocks&, const GetBlocks&) = default;
};
/// The answer: consecutive canonical blocks, oldest first.
struct Blocks {
    std::vector<Block> blocks;
    friend bool operator==(const Blocks&, const Blocks&) = default;
};

/// "Attest that you see me" (issue 13's defence against a false arrival): sent by a robot that
/// reached `fire` to its neighbours. `subject` is the sender's address, which the answer signs.
struct AttestationRequest {
    chain::FireId fire = 0;
    chain::Address subject{};
    friend bool operator==(const AttestationRequest&, const AttestationRequest&) = default;
};
/// The answer of a neighbour whose range-and-bearing sensor sees the requester.
struct AttestationAnswer {
    chain::Attestation attestation;
    friend bool operator==(const AttestationAnswer&, const AttestationAnswer&) = default;
};

/// A robot's signed word that its head holds a ready block (or, under ready_on: state, a ready
/// state), passed on as it was signed: nobody can say it for another (issue 23).
struct Holding {
    chain::Address holder{};
    chain::Signature signature{}; ///< by the holder, over holding_payload()
    friend bool operator==(const Holding&, const Holding&) = default;
};

/// Issue 14's local trigger (node/trigger/trigger.hpp): what the sender knows of the shot at the
/// fire, said to every neighbour at every step while its head is S-GLBS-ready. Signed by its
/// sender (issue 23): a receiver takes it only from a member of its own R_sync.
struct Countdown {
    chain::FireId fire = 0;
    Hash ready_block{};                   ///< the ready block the sender's head holds (or the state's digest)
    std::vector<Holding> holders;         ///< robots known to hold it, the sender among them; sorted by holder
    std::optional<std::uint32_t> steps{}; ///< steps left to the shot, once the sender counts down
    chain::Address signer{};
    chain::Signature signature{}; ///< by the signer, over countdown_payload()
    friend bool operator==(const Countdown&, const Countdown&) = default;
};

/// What a holder signs: a domain tag, the chain id, the fire, the ready block and itself.
Bytes holding_payload(std::uint32_t chain_id, chain::FireId fire, const Hash& ready_block,
                      const chain::Address& holder);
/// What a countdown's signer signs: a domain tag, the chain id and every field but the two
/// signatures' (the holdings carry their own).
Bytes countdown_payload(std::uint32_t chain_id, const Countdown& c);
/// Signs `c` as `key`'s: its own holding if it names itself, then the whole.
void sign(Countdown& c, std::uint32_t chain_id, const chain::KeyPair& key);
/// Whether the signer and every holder is a sealer of `genesis` whose signature checks.
bool verify(const Countdown& c, const chain::Genesis& genesis);

using Payload =
    std::variant<Status, NewBlock, NewTransaction, GetBlocks, Blocks, AttestationRequest, AttestationAnswer, Countdown>;

/// One message from one robot to one linked neighbour, sent during `tick`. `seq` counts the
/// sender's messages across all destinations; receivers process in (sender, seq) order.
struct ChainMessage {
    RobotId sender = 0;
    RobotId receiver = 0;
    Tick tick = 0;
    std::uint32_t seq = 0;
    Payload payload;
    friend bool operator==(const ChainMessage&, const ChainMessage&) = default;
};

} // namespace swarm::sync
