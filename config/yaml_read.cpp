#include "config/yaml_read.hpp"

#include <array>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace swarm::yaml {

std::string one_line(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        if (ch == '\n')
            out += "\\n";
        else if (ch == '\r')
            out += "\\r";
        else if (ch == '\t')
            out += ' ';
        else
            out += ch;
    }
    return out;
}

std::optional<int> line_of(const YAML::Node& node)
{
    // A missing key's node is not defined, and asking it for its mark throws.
    if (!node.IsDefined())
        return std::nullopt;
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0)
        return std::nullopt;
    return mark.line + 1; // yaml-cpp counts lines from 0
}

std::string read_text_file(const std::string& path, std::size_t max_size)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw FileError(path + ": cannot open: is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw FileError(path + ": cannot open: " + std::generic_category().message(err));
    }
    std::string text;
    std::array<char, 65536> buf{};
    while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
        text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_size)
            throw FileError(path + ": larger than " + std::to_string(max_size) + " bytes");
    }
    if (in.bad())
        throw FileError(path + ": cannot read");
    return text;
}

Parse parse_double(std::string_view text, double& out)
{
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    if (text.empty() || text.front() == '+' || text.front() == ' ')
        return Parse::not_a_number;
    const char* end = text.data() + text.size();
    auto res = std::from_chars(text.data(), end, out, std::chars_format::general);
    if (res.ptr != end)
        return Parse::not_a_number;
    if (res.ec == std::errc::result_out_of_range)
        return Parse::out_of_range;
    if (res.ec != std::errc{})
        return Parse::not_a_number;
    return std::isfinite(out) ? Parse::ok : Parse::out_of_range; // "inf", "nan"
}

} // namespace swarm::yaml
