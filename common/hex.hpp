#pragma once
// Bytes as lowercase hex: hashes, addresses and signatures in logs, files and monitors.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace swarm {

inline std::string to_hex(const std::uint8_t* data, std::size_t size)
{
    static constexpr char digits[] = "0123456789abcdef";
    std::string s;
    s.reserve(2 * size);
    for (std::size_t i = 0; i < size; ++i) {
        s.push_back(digits[data[i] >> 4]);
        s.push_back(digits[data[i] & 0xF]);
    }
    return s;
}
template <std::size_t N> std::string to_hex(const std::array<std::uint8_t, N>& a) { return to_hex(a.data(), N); }

} // namespace swarm
