#pragma once
// A file written whole (issue 24): a config snapshot, a genesis, a key, the world's summary,
// heads.txt, result.json. The text goes to PATH.tmp, which is then renamed over PATH, so a reader
// sees the old file or the new one, and a failed write (a full disk) leaves neither half a file
// nor an empty one. Header-only, as line_file.hpp.
#include "common/file_error.hpp"
#include "common/line_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace swarm {

/// Writes `text` as the whole of `path` (created with `mode`). Throws FileError naming the file,
/// what it is (`what`, e.g. "world summary") and the system's reason.
inline void write_whole_file(const std::string& path, std::string_view text, std::string_view what, mode_t mode = 0644)
{
    const std::string tmp = path + ".tmp";
    const auto fail = [&](int err) {
        ::unlink(tmp.c_str());
        throw FileError("cannot write " + std::string(what) + " " + path + ": " + std::strerror(err));
    };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode);
    if (fd < 0)
        fail(errno);
    // A file left from before keeps its old mode through O_TRUNC: a private key must not.
    int err = ::fchmod(fd, mode) == 0 ? 0 : errno;
    if (err == 0)
        err = write_all(fd, text);
    if (::close(fd) != 0 && err == 0)
        err = errno;
    if (err != 0)
        fail(err);
    if (::rename(tmp.c_str(), path.c_str()) != 0)
        fail(errno);
}

} // namespace swarm
