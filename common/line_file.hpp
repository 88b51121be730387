#pragma once
// A text file written a line at a time: the event logs and the fire log. Lines go through stdio's
// buffer, so a run pays one write per buffer, not per line.
#include "common/file_error.hpp"

#include <cstdio>
#include <string>
#include <string_view>

namespace swarm {

class LineFile {
public:
    /// Creates or replaces `path`; throws FileError "cannot create <what> <path>".
    LineFile(const std::string& path, std::string_view what) : m_file(std::fopen(path.c_str(), "w"))
    {
        if (m_file == nullptr)
            throw FileError("cannot create " + std::string(what) + " " + path);
    }
    ~LineFile() { std::fclose(m_file); }
    LineFile(const LineFile&) = delete;
    LineFile& operator=(const LineFile&) = delete;

    /// `text` and a newline.
    void line(std::string_view text)
    {
        std::fwrite(text.data(), 1, text.size(), m_file);
        std::fputc('\n', m_file);
    }

private:
    std::FILE* m_file;
};

} // namespace swarm
