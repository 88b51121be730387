#pragma once
// The canonical binary encoding of everything the chain hashes, signs or sends: big-endian
// fixed-width integers, length-prefixed byte strings and lists with hard upper bounds, no
// padding, no optional fields. One value has exactly one encoding, so hashes are stable.
#include "node/chain/types.hpp"

#include <cstdint>
#include <optional>
#include <string_view>

namespace swarm::chain {

/// Why a decoder refused its input.
enum class DecodeError {
    truncated,       ///< the input ended inside a value
    oversized,       ///< a length or count above its bound
    trailing_bytes,  ///< bytes left after the value
    unknown_version, ///< a format version this code does not know
    unknown_tag,     ///< a variant tag this code does not know
    invalid_value,   ///< a field outside its domain (e.g. a bool byte of 2)
};
std::string_view to_string(DecodeError e);

class Encoder {
public:
    void u8(std::uint8_t v) { m_out.push_back(v); }
    void u32(std::uint32_t v);
    void u64(std::uint64_t v);
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void boolean(bool v) { u8(v ? 1 : 0); }
    template <std::size_t N> void fixed(const std::array<std::uint8_t, N>& a)
    {
        m_out.insert(m_out.end(), a.begin(), a.end());
    }
    /// u32 length, then the bytes.
    void bytes(const Bytes& b);
    /// u32 count; the caller then encodes each element.
    void count(std::size_t n) { u32(static_cast<std::uint32_t>(n)); }

    const Bytes& data() const { return m_out; }
    Bytes take() { return std::move(m_out); }

private:
    Bytes m_out;
};

/// Reads what Encoder wrote. Every read is bounds-checked; after the first error every further
/// read fails too and error() names the first one, so decoders can read a whole record and check once.
class Decoder {
public:
    Decoder(const std::uint8_t* data, std::size_t size) : m_data(data), m_size(size) {}
    explicit Decoder(const Bytes& b) : Decoder(b.data(), b.size()) {}
    /// A decoder keeps a pointer to its input: a temporary would dangle.
    explicit Decoder(Bytes&&) = delete;

    std::uint8_t u8();
    std::uint32_t u32();
    std::uint64_t u64();
    std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
    bool boolean();
    template <std::size_t N> std::array<std::uint8_t, N> fixed()
    {
        std::array<std::uint8_t, N> a{};
        if (take(N))
            std::copy(m_data + m_pos - N, m_data + m_pos, a.begin());
        return a;
    }
    Bytes bytes(std::size_t max_size);
    /// A list count, refused above max_count.
    std::size_t count(std::size_t max_count);

    /// Marks a semantic error found by the caller (e.g. an unknown tag); the first error wins.
    void fail(DecodeError e)
    {
        if (!m_error)
            m_error = e;
    }
    /// The first error, or trailing_bytes if the whole input was not consumed.
    std::optional<DecodeError> finish() const;
    std::optional<DecodeError> error() const { return m_error; }
    bool ok() const { return !m_error; }
    std::size_t remaining() const { return m_size - m_pos; }

private:
    bool take(std::size_t n);

    const std::uint8_t* m_data;
    std::size_t m_size;
    std::size_t m_pos = 0;
    std::optional<DecodeError> m_error;
};

} // namespace swarm::chain
