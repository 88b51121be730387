#pragma once
// What every fuzz target shares: an invariant that does not hold is a crash that says which one
// (libFuzzer then saves the input as crash-<sha1>), and the fuzz input as a byte string.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace swarm::fuzz {

/// Aborts with "invariant broken: WHAT" when `ok` is false.
inline void require(bool ok, std::string_view what)
{
    if (ok)
        return;
    std::fprintf(stderr, "invariant broken: %.*s\n", static_cast<int>(what.size()), what.data());
    std::abort();
}

/// The fuzz input as text (any bytes, NULs included).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size)
{
    return {reinterpret_cast<const char*>(data), size};
}

} // namespace swarm::fuzz
