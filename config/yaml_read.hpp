#pragma once
// Strict YAML reading, shared by the config loader (config/loader.cpp) and the chain's genesis
// file (node/chain_files/genesis_file.cpp): the whole file, the line a node is on, and scalars
// parsed from their exact text. yaml-cpp's own conversions are too lenient for a config (as<int>
// reads "0x10", as<bool> reads "yes"); each caller words its own errors from these answers.
#include "common/file_error.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace swarm::yaml {

/// Keeps a message on one line, whatever the YAML text held: "\n" and "\r" are spelt out, a tab
/// is a space.
std::string one_line(std::string_view text);

/// The 1-based line `node` starts on; nothing for a node that is not in the text (a missing key).
std::optional<int> line_of(const YAML::Node& node);

/// Quoted and block scalars (yaml-cpp tags them "!") are strings, never numbers or booleans.
inline bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

/// The whole of the file at `path`. Throws FileError "PATH: cannot open: REASON",
/// "PATH: cannot read" or "PATH: larger than N bytes".
std::string read_text_file(const std::string& path, std::size_t max_size = std::numeric_limits<std::size_t>::max());

enum class Parse { ok, not_a_number, out_of_range };

/// A finite decimal number, the whole text (one leading '+' allowed); "inf" and "nan" are out
/// of range.
Parse parse_double(std::string_view text, double& out);

/// A decimal integer, the whole text (one leading '+' allowed).
template <class Int> Parse parse_integer(std::string_view text, Int& out)
{
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    if (text.empty() || text.front() == '+')
        return Parse::not_a_number;
    const char* end = text.data() + text.size();
    auto res = std::from_chars(text.data(), end, out, 10);
    if (res.ec == std::errc::result_out_of_range && res.ptr == end)
        return Parse::out_of_range;
    if (res.ec != std::errc{} || res.ptr != end)
        return Parse::not_a_number;
    return Parse::ok;
}

} // namespace swarm::yaml
