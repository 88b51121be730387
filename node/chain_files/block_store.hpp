#pragma once
// A node's block store (issue 10): every block its block tree accepted, in the order it accepted
// them, so that a node restarted after a crash reloads its chain instead of fetching it all again.
// An edge of swarm::chain, like the key and genesis files: file I/O lives here, errors are
// exceptions (FileError "... block store PATH: reason").
//
// Format (integers big-endian):
//   header  "SWBLOCKS", format version u32 (2), genesis hash (32 bytes),
//           run id (16 ASCII hex digits, run/identity.hpp)                            60 bytes
//   record  payload length u32, CRC-32C of the payload u32, payload                8 + length bytes
// The payload is the chain's canonical encoding of the block (node/chain/block.hpp encode()), the
// bytes its hash and seal cover. Records are only ever appended, each in one write(2) with the
// others of its tick, before any of them leaves the node (docs/decisions.md, "A chain that
// survives a restart").
//
// Reading stops at the first record that is short (the file ends inside it), announces a length
// of 0 or above max_block_size, or fails its checksum: a torn tail, left by a process killed or a
// machine stopped while appending. It is ignored, and cut off when the store is opened to append
// again. A record that passes its checksum but does not decode, a damaged record followed by
// whole ones (not a tail: a damaged file), a wrong magic or version, another chain's genesis and
// another run's id are errors: the store is not silently replaced. The run id is there because
// two runs of one config and seed share their genesis: a store copied from the other one would
// pass every check of its blocks and spread a chain sealed at other times (issue 24).
#include "common/line_file.hpp"
#include "node/chain/block.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::chain_files {

inline constexpr std::string_view block_store_magic = "SWBLOCKS";
inline constexpr std::uint32_t block_store_version = 2;
inline constexpr std::size_t block_store_run_id_size = 16;
inline constexpr std::size_t block_store_header_size = 8 + 4 + 32 + block_store_run_id_size;
inline constexpr std::size_t block_store_record_overhead = 4 + 4;

/// CRC-32C (Castagnoli, reflected, as iSCSI, ext4 and LevelDB use it): "123456789" → 0xe3069283.
std::uint32_t crc32c(std::string_view data);

/// Whose blocks a store holds: the chain's genesis_hash() and the run's id.
struct StoreOwner {
    chain::Hash genesis{};
    std::string run_id; ///< block_store_run_id_size characters
};

/// The header of a new store of `owner`; throws std::invalid_argument for a run id of another size.
std::string block_store_header(const StoreOwner& owner);
/// One record, as the file holds it.
std::string block_store_record(const chain::Block& block);

/// What a block store holds.
struct StoredChain {
    std::vector<chain::Block> blocks; ///< in the order the node accepted them (parents first)
    std::size_t valid_bytes = 0;      ///< the header and the whole records (0: no file, or no whole header)
    std::size_t torn_bytes = 0;       ///< bytes after them that are no record, ignored
    std::string torn_reason;          ///< why, when torn_bytes > 0: "a short record", ...
};

/// Parses a store's bytes (pure); `name` is the file, for errors. Throws FileError "block store
/// NAME: reason" for bytes that are not a block store of `owner`, or are damaged other than by
/// a torn tail. Empty bytes are an empty store.
StoredChain parse_block_store(std::string_view bytes, const StoreOwner& owner, const std::string& name);

/// Reads `path` without changing it; a missing file is an empty store. Throws FileError.
StoredChain read_block_store(const std::string& path, const StoreOwner& owner);

/// A block store open for appending. Blocks are pending until flush(), which hands them to the
/// kernel in one write; every write is checked (FileError "cannot write block store PATH: reason").
/// What is pending when the store goes is written, best effort: close() says whether it was.
class BlockStore {
public:
    /// Opens `path` (created if missing) keeping its first `keep` bytes, what read_block_store()
    /// found valid, and cutting the rest (a torn tail); `keep` 0 starts a new store: header only.
    /// Throws FileError "cannot create block store PATH: reason".
    BlockStore(const std::string& path, const StoreOwner& owner, std::size_t keep = 0);
    /// `block`'s record, pending until the next flush().
    void append(const chain::Block& block);
    /// The pending records, in one write.
    void flush();
    /// Everything pending, then the file is closed; throws FileError when either fails.
    void close();

    std::size_t appended() const { return m_appended; }

private:
    PendingFile m_file;
    std::size_t m_appended = 0; ///< records appended since the store was opened
};

} // namespace swarm::chain_files
