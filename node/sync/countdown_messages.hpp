#pragma once
// The messages of the local trigger's countdown (node/sync/countdown.hpp carries them,
// node/trigger judges them; issue 14), signed by their senders (issue 23), with each kind's
// canonical content and size on a radio beside it.
#include "node/chain/encoding.hpp"
#include "node/chain/genesis.hpp"
#include "node/chain/keys.hpp"

#include <cstddef>
#include <optional>
#include <tuple>
#include <vector>

namespace swarm::sync {

/// A robot's signed word that its head holds a ready block (or, under ready_on: state, a ready
/// state), passed on as it was signed: nobody can say it for another (issue 23).
struct Holding {
    chain::Address holder{};
    chain::Signature signature{}; ///< by the holder, over holding_payload()
    friend bool operator==(const Holding&, const Holding&) = default;
};

/// What the sender knows of the shot at the fire, said to every neighbour at every step while
/// its head is S-GLBS-ready. A receiver takes it only from a member of its own R_sync.
struct Countdown {
    chain::FireId fire = 0;
    chain::Hash ready_block{};            ///< the ready block the sender's head holds (or the state's digest)
    std::vector<Holding> holders;         ///< robots known to hold it, the sender among them; sorted by holder
    std::optional<std::uint32_t> steps{}; ///< steps left to the shot, once the sender counts down
    chain::Address signer{};
    chain::Signature signature{}; ///< by the signer, over countdown_payload()
    friend bool operator==(const Countdown&, const Countdown&) = default;
};

using CountdownMessages = std::tuple<Countdown>;

/// What a holder signs: a domain tag, the chain id, the fire, the ready block and itself.
chain::Bytes holding_payload(std::uint32_t chain_id, chain::FireId fire, const chain::Hash& ready_block,
                             const chain::Address& holder);
/// What a countdown's signer signs: a domain tag, the chain id and every field but the two
/// signatures' (the holdings carry their own).
chain::Bytes countdown_payload(std::uint32_t chain_id, const Countdown& c);
/// Signs `c` as `key`'s: its own holding if it names itself, then the whole.
void sign(Countdown& c, std::uint32_t chain_id, const chain::KeyPair& key);
/// Whether the signer and every holder is a sealer of `genesis` whose signature checks.
bool verify(const Countdown& c, const chain::Genesis& genesis);

void write_content(chain::Encoder& out, const Countdown& m);
std::size_t wire_bytes(const Countdown& m);

} // namespace swarm::sync
