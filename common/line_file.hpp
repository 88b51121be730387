#pragma once
// A text file written a line at a time: the event logs, the fire log and the trace. Lines collect
// in a buffer of whole lines; flush() hands them to the kernel in one write, so a process killed
// at any time (kill -9) leaves only whole lines behind, up to its last flush. The writers flush
// at the end of each tick (issue 10). Every write is checked: a failed one (a full disk) throws
// FileError naming the file.
//
// SWARM_LOG_FLUSH=0 (a build-time switch, for test/bench/flush_bench.sh only) makes flush() a
// no-op until 4 KiB of lines are pending, as stdio's block buffering did before.
#include "common/file_error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <string_view>
#include <unistd.h>
#include <utility>

#ifndef SWARM_LOG_FLUSH
#define SWARM_LOG_FLUSH 1
#endif

namespace swarm {

/// Writes all of `text` to `fd` (again after a signal interrupts it); 0, or the errno of the
/// failure (ENOSPC when the kernel takes nothing).
inline int write_all(int fd, std::string_view text)
{
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return n < 0 ? errno : ENOSPC;
        done += static_cast<std::size_t>(n);
    }
    return 0;
}

/// An open file and the bytes not yet written to it. write_pending() hands them to the kernel in
/// one checked write; the destructor writes what is pending, best effort, and closes (close()
/// says whether it reached the file). The line files and the block store both write this way.
class PendingFile {
public:
    /// Opens `path` with `flags` (mode 0644); throws FileError "<verb> <name>: <reason>".
    /// `name` is "<what> <path>", for errors.
    PendingFile(const std::string& path, int flags, std::string_view verb, std::string name)
        : m_fd(::open(path.c_str(), flags | O_CLOEXEC, 0644)), m_name(std::move(name))
    {
        if (m_fd < 0)
            throw FileError(std::string(verb) + " " + m_name + ": " + std::strerror(errno));
    }
    ~PendingFile()
    {
        if (m_fd < 0)
            return;
        try {
            write_pending();
        } catch (const FileError&) {
            // A destructor cannot report it; close() does.
        }
        ::close(m_fd);
    }
    PendingFile(const PendingFile&) = delete;
    PendingFile& operator=(const PendingFile&) = delete;

    void add(std::string_view bytes) { m_pending.append(bytes); }
    std::size_t pending_bytes() const { return m_pending.size(); }
    /// Throws FileError "cannot write <name>: <reason>".
    void write_pending()
    {
        const int error = write_all(m_fd, m_pending);
        m_pending.clear(); // a failure is reported once; the caller ends the process
        if (error != 0)
            throw FileError("cannot write " + m_name + ": " + std::strerror(error));
    }
    /// Everything pending, then the file is closed; throws FileError when either fails.
    void close()
    {
        if (m_fd < 0)
            return;
        write_pending();
        const int fd = m_fd;
        m_fd = -1;
        if (::close(fd) != 0)
            throw FileError("cannot write " + m_name + ": " + std::strerror(errno));
    }
    int fd() const { return m_fd; }
    const std::string& name() const { return m_name; }

private:
    int m_fd;
    std::string m_name;
    std::string m_pending;
};

class LineFile {
public:
    /// Creates or replaces `path`; throws FileError "cannot create <what> <path>: <reason>".
    LineFile(const std::string& path, std::string_view what)
        : m_file(path, O_WRONLY | O_CREAT | O_TRUNC, "cannot create", std::string(what) + " " + path)
    {
    }
    /// Opens `path` (created if missing) to go on after the lines it has: a restarted node's
    /// event log (issue 10), never truncated. Only a last line without its newline, which no
    /// whole-line write leaves (a disk that filled up may), is cut: it is no line, and the next
    /// one would run into it. torn_bytes() says how many bytes that was. Throws FileError
    /// "cannot open <what> <path>: <reason>".
    struct Append {};
    LineFile(const std::string& path, std::string_view what, Append)
        : m_file(path, O_RDWR | O_CREAT | O_APPEND, "cannot open", std::string(what) + " " + path)
    {
        const int fd = m_file.fd();
        const off_t size = ::lseek(fd, 0, SEEK_END);
        off_t keep = size;
        char block[4096];
        while (keep > 0) { // back to just after the last newline
            const off_t from = keep > static_cast<off_t>(sizeof block) ? keep - static_cast<off_t>(sizeof block) : 0;
            const ssize_t n = ::pread(fd, block, static_cast<std::size_t>(keep - from), from);
            if (n != keep - from)
                fail_open(n < 0 ? errno : EIO);
            const std::string_view read(block, static_cast<std::size_t>(n));
            const std::size_t newline = read.rfind('\n');
            if (newline != std::string_view::npos) {
                keep = from + static_cast<off_t>(newline) + 1;
                break;
            }
            keep = from;
        }
        if (size < 0 || (keep != size && ::ftruncate(fd, keep) != 0))
            fail_open(errno);
        m_torn = static_cast<std::size_t>(size - keep);
    }

    /// `text` and a newline, pending until the next flush().
    void line(std::string_view text)
    {
        m_file.add(text);
        m_file.add("\n");
    }

    /// The pending lines, in one write; throws FileError "cannot write <what> <path>: <reason>".
    void flush()
    {
        if (SWARM_LOG_FLUSH || m_file.pending_bytes() >= 4096)
            m_file.write_pending();
    }

    /// Everything pending, then the file is closed; throws FileError when either fails.
    void close() { m_file.close(); }

    const std::string& name() const { return m_file.name(); }
    /// Bytes of a torn last line the Append constructor cut.
    std::size_t torn_bytes() const { return m_torn; }

private:
    [[noreturn]] void fail_open(int error) { throw FileError("cannot open " + name() + ": " + std::strerror(error)); }

    PendingFile m_file;
    std::size_t m_torn = 0;
};

} // namespace swarm
