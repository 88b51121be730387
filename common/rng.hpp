#pragma once
// Seeded, platform-independent random numbers for the pure cores.
// std::uniform_real_distribution & co. are implementation-defined, so a run would
// not be a function of (config, seed) across standard libraries; these are.
#include <cmath>
#include <cstdint>

namespace swarm {

class Rng {
public:
    /// A generator for one purpose (stream) of one run (seed): streams never overlap in practice.
    explicit Rng(std::uint64_t seed, std::uint64_t stream = 0) noexcept
    {
        std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
        for (auto& s : m_state)
            s = splitmix64(x);
    }

    /// xoshiro256** (Blackman & Vigna).
    std::uint64_t next_u64() noexcept
    {
        const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9;
        const std::uint64_t t = m_state[1] << 17;
        m_state[2] ^= m_state[0];
        m_state[3] ^= m_state[1];
        m_state[1] ^= m_state[2];
        m_state[0] ^= m_state[3];
        m_state[2] ^= t;
        m_state[3] = rotl(m_state[3], 45);
        return result;
    }

    /// Uniform in [0, 1) with 53 random bits.
    double uniform01() noexcept { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

    double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform01(); }

    /// Uniform integer in [0, n), n > 0 (the modulo bias is below n / 2^64: negligible here).
    std::uint64_t below(std::uint64_t n) noexcept { return next_u64() % n; }

    double exponential(double mean) noexcept { return -mean * std::log1p(-uniform01()); }

    bool coin() noexcept { return (next_u64() >> 63) != 0; }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
    static std::uint64_t splitmix64(std::uint64_t& x) noexcept
    {
        std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    std::uint64_t m_state[4]{};
};

/// Named streams, so that adding a consumer of randomness never shifts another's sequence.
namespace rng_stream {
inline constexpr std::uint64_t placement = 1;
inline constexpr std::uint64_t fire = 2;
inline constexpr std::uint64_t controller_base = 1000; ///< + robot id
inline constexpr std::uint64_t sealer_base = 100000;   ///< + robot id
inline constexpr std::uint64_t clock_base = 200000;    ///< + robot id
inline constexpr std::uint64_t link_base = 1000000;    ///< + receiver × link_stride + sender
inline constexpr std::uint64_t link_stride = 1000000;
} // namespace rng_stream

} // namespace swarm
