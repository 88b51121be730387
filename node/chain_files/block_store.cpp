#include "node/chain_files/block_store.hpp"

#include "common/file_error.hpp"
#include "common/hex.hpp"
#include "common/line_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>

namespace swarm::chain_files {
namespace {

constexpr std::array<std::uint32_t, 256> crc32c_table()
{
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int bit = 0; bit < 8; ++bit)
            c = (c & 1u) != 0 ? 0x82f63b78u ^ (c >> 1) : c >> 1; // the Castagnoli polynomial, reflected
        table[i] = c;
    }
    return table;
}

constexpr auto crc_table = crc32c_table();

void put_u32(std::string& out, std::uint32_t v)
{
    for (int shift = 24; shift >= 0; shift -= 8)
        out.push_back(static_cast<char>((v >> shift) & 0xffu));
}

std::uint32_t get_u32(std::string_view bytes, std::size_t at)
{
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i)
        v = (v << 8) | static_cast<std::uint8_t>(bytes[at + i]);
    return v;
}

[[noreturn]] void fail(const std::string& name, const std::string& reason)
{
    throw FileError("block store " + name + ": " + reason);
}

/// A record at `at`: its payload, or why the bytes from `at` on are no record.
struct Record {
    std::string_view payload;
    std::string problem; ///< empty: a whole record with a valid checksum
    std::size_t size = 0;
};

Record record_at(std::string_view bytes, std::size_t at)
{
    Record r;
    const std::size_t left = bytes.size() - at;
    if (left < block_store_record_overhead) {
        r.problem = "a short record header (" + std::to_string(left) + " of 8 bytes)";
        return r;
    }
    const std::uint32_t length = get_u32(bytes, at);
    if (length == 0 || length > chain::max_block_size) {
        r.problem = "a record length of " + std::to_string(length) + " bytes";
        return r;
    }
    r.size = block_store_record_overhead + length;
    if (left < r.size) {
        r.problem = "a short record (" + std::to_string(left - block_store_record_overhead) + " of " +
                    std::to_string(length) + " bytes)";
        return r;
    }
    r.payload = bytes.substr(at + block_store_record_overhead, length);
    if (crc32c(r.payload) != get_u32(bytes, at + 4))
        r.problem = "a bad checksum";
    return r;
}

/// A foreign header's run id as text: its bytes, or their hex when they are not printable.
std::string printable(std::string_view bytes)
{
    if (std::all_of(bytes.begin(), bytes.end(), [](char c) { return c >= 0x20 && c < 0x7f; }))
        return std::string(bytes);
    return "0x" + to_hex(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

} // namespace

std::uint32_t crc32c(std::string_view data)
{
    std::uint32_t c = 0xffffffffu;
    for (const char ch : data)
        c = crc_table[(c ^ static_cast<std::uint8_t>(ch)) & 0xffu] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

std::string block_store_header(const StoreOwner& owner)
{
    if (owner.run_id.size() != block_store_run_id_size)
        throw std::invalid_argument("a block store's run id has " + std::to_string(block_store_run_id_size) +
                                    " characters, not " + std::to_string(owner.run_id.size()));
    std::string out(block_store_magic);
    put_u32(out, block_store_version);
    out.append(owner.genesis.begin(), owner.genesis.end());
    out += owner.run_id;
    return out;
}

std::string block_store_record(const chain::Block& block)
{
    const chain::Bytes payload = chain::encode(block);
    std::string out;
    out.reserve(block_store_record_overhead + payload.size());
    put_u32(out, static_cast<std::uint32_t>(payload.size()));
    const std::string_view bytes(reinterpret_cast<const char*>(payload.data()), payload.size());
    put_u32(out, crc32c(bytes));
    out.append(bytes);
    return out;
}

StoredChain parse_block_store(std::string_view bytes, const StoreOwner& owner, const std::string& name)
{
    StoredChain out;
    const std::string header = block_store_header(owner);
    constexpr std::size_t genesis_at = block_store_magic.size() + 4;
    constexpr std::size_t run_id_at = genesis_at + 32;
    const std::string_view magic = block_store_magic;
    if (bytes.substr(0, magic.size()) != magic.substr(0, std::min(bytes.size(), magic.size())))
        fail(name, "not a block store (its first bytes are not \"" + std::string(magic) + "\")");
    if (bytes.size() >= magic.size() + 4 && get_u32(bytes, magic.size()) != block_store_version)
        fail(name, "format version " + std::to_string(get_u32(bytes, magic.size())) + ", this program reads " +
                       std::to_string(block_store_version));
    if (bytes.size() >= header.size() && bytes.substr(0, run_id_at) != std::string_view(header).substr(0, run_id_at)) {
        chain::Hash theirs{};
        std::memcpy(theirs.data(), bytes.data() + genesis_at, theirs.size());
        fail(name, "the chain of another genesis (" + chain::to_hex(theirs) + ", this run's is " +
                       chain::to_hex(owner.genesis) + ")");
    }
    if (bytes.size() >= header.size() && bytes.substr(0, header.size()) != header)
        fail(name, "the store of another run (run id " + printable(bytes.substr(run_id_at, block_store_run_id_size)) +
                       ", this run's is " + owner.run_id + "): a node restarts only from its own run's store");
    if (bytes.size() < header.size()) {
        // Killed while creating the file: a prefix of the header, nothing stored yet.
        if (bytes != std::string_view(header).substr(0, bytes.size()))
            fail(name, "a damaged header (" + std::to_string(bytes.size()) + " bytes)");
        out.torn_bytes = bytes.size();
        if (!bytes.empty())
            out.torn_reason =
                "a short header (" + std::to_string(bytes.size()) + " of " + std::to_string(header.size()) + " bytes)";
        return out;
    }
    std::size_t at = header.size();
    while (at < bytes.size()) {
        const Record r = record_at(bytes, at);
        if (!r.problem.empty()) {
            // A torn append leaves only its own record damaged, at the very end. Whole records with
            // valid checksums after a damaged one are a damaged file instead: refused, so that
            // no block after the damage is silently dropped.
            if (r.size != 0 && at + r.size < bytes.size() && record_at(bytes, at + r.size).problem.empty())
                fail(name, "record " + std::to_string(out.blocks.size() + 1) + " at byte " + std::to_string(at) +
                               " is damaged (" + r.problem + ") and whole records follow it: not a torn tail");
            out.torn_bytes = bytes.size() - at;
            out.torn_reason = r.problem;
            break;
        }
        const chain::Bytes payload(r.payload.begin(), r.payload.end());
        auto block = chain::decode_block(payload);
        if (!block)
            fail(name, "record " + std::to_string(out.blocks.size() + 1) + " at byte " + std::to_string(at) +
                           " passes its checksum but does not decode (" + std::string(chain::to_string(block.error())) +
                           ")");
        out.blocks.push_back(std::move(block).value());
        at += r.size;
    }
    out.valid_bytes = at;
    return out;
}

StoredChain read_block_store(const std::string& path, const StoreOwner& owner)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return {};
    if (std::filesystem::is_directory(path, ec))
        throw FileError("cannot read block store " + path + ": is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw FileError("cannot read block store " + path + ": " + std::strerror(errno));
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad())
        throw FileError("cannot read block store " + path + ": " + std::strerror(errno));
    return parse_block_store(bytes, owner, path);
}

BlockStore::BlockStore(const std::string& path, const StoreOwner& owner, std::size_t keep)
    : m_file(path, O_WRONLY | O_CREAT | O_APPEND, "cannot create", "block store " + path)
{
    const int fd = m_file.fd();
    // One writer per store: a second node of the same robot must not interleave its records.
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        throw FileError("cannot open " + m_file.name() + ": " +
                        (err == EWOULDBLOCK ? std::string("another process holds it (a node of this robot still runs)")
                                            : std::string(std::strerror(err))));
    }
    // Cut what is no record (a torn tail), or everything for a new store (a regular file: not
    // /dev/full, say).
    struct stat st {};
    const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    if (regular && ::ftruncate(fd, static_cast<off_t>(keep)) != 0)
        throw FileError("cannot create " + m_file.name() + ": " + std::strerror(errno));
    if (keep == 0) {
        m_file.add(block_store_header(owner));
        m_file.write_pending();
    }
}

void BlockStore::append(const chain::Block& block)
{
    m_file.add(block_store_record(block));
    ++m_appended;
}

void BlockStore::flush() { m_file.write_pending(); }

void BlockStore::close() { m_file.close(); }

} // namespace swarm::chain_files
