#include "node/chain/encoding.hpp"

namespace swarm::chain {

std::string_view to_string(DecodeError e)
{
    switch (e) {
    case DecodeError::truncated: return "truncated";
    case DecodeError::oversized: return "oversized";
    case DecodeError::trailing_bytes: return "trailing_bytes";
    case DecodeError::unknown_version: return "unknown_version";
    case DecodeError::unknown_tag: return "unknown_tag";
    case DecodeError::invalid_value: return "invalid_value";
    }
    return "unknown";
}

void Encoder::u32(std::uint32_t v)
{
    for (int shift = 24; shift >= 0; shift -= 8)
        m_out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void Encoder::u64(std::uint64_t v)
{
    for (int shift = 56; shift >= 0; shift -= 8)
        m_out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void Encoder::bytes(const Bytes& b)
{
    count(b.size());
    m_out.insert(m_out.end(), b.begin(), b.end());
}

bool Decoder::take(std::size_t n)
{
    if (m_error)
        return false;
    if (n > m_size - m_pos) {
        m_error = DecodeError::truncated;
        return false;
    }
    m_pos += n;
    return true;
}

std::uint8_t Decoder::u8() { return take(1) ? m_data[m_pos - 1] : 0; }

std::uint32_t Decoder::u32()
{
    if (!take(4))
        return 0;
    std::uint32_t v = 0;
    for (std::size_t i = m_pos - 4; i < m_pos; ++i)
        v = (v << 8) | m_data[i];
    return v;
}

std::uint64_t Decoder::u64()
{
    if (!take(8))
        return 0;
    std::uint64_t v = 0;
    for (std::size_t i = m_pos - 8; i < m_pos; ++i)
        v = (v << 8) | m_data[i];
    return v;
}

bool Decoder::boolean()
{
    const auto b = u8();
    if (b > 1)
        fail(DecodeError::invalid_value);
    return b == 1;
}

std::size_t Decoder::count(std::size_t max_count)
{
    const auto n = u32();
    if (n > max_count) {
        fail(DecodeError::oversized);
        return 0;
    }
    return n;
}

Bytes Decoder::bytes(std::size_t max_size)
{
    const auto n = count(max_size);
    if (!take(n))
        return {};
    return Bytes(m_data + m_pos - n, m_data + m_pos);
}

std::optional<DecodeError> Decoder::finish() const
{
    if (m_error)
        return m_error;
    if (m_pos != m_size)
        return DecodeError::trailing_bytes;
    return std::nullopt;
}

} // namespace swarm::chain
