#pragma once
// Claiming a run directory before a program writes a run into it (issue 24): a run's results
// are never overwritten by accident, and --force replaces only what a run wrote there.
#include "config/command_line.hpp"
#include "run/layout.hpp"

#include <filesystem>
#include <initializer_list>
#include <string>

namespace swarm::run {

/// A program that adds its own files to a run refuses (UsageError, exit 2) a run that holds them
/// already: a second world emptied a finished run's trace, a second keygen replaced its keys. An
/// output is a file with something in it, or a directory; an empty file or a device (a test's
/// /dev/full) is none.
inline void refuse_own_output(const RunDir& dir, std::initializer_list<std::filesystem::path> outputs,
                              const std::string& program)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    for (const auto& p : outputs)
        if (fs::is_directory(p, ec) || (fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0))
            throw UsageError(dir.root().string() + " holds " + p.filename().string() + " already: " + program +
                             " has run there; a new run needs a new directory");
}

/// Ready for a new run: `dir` holds nothing a run writes. Otherwise a UsageError (exit 2),
/// unless `force`: then the entries a run writes (RunDir::written) are removed and anything else
/// stays; a directory that is no run's (RunDir::is_a_run) is refused even so.
inline void claim(const RunDir& dir, bool force)
{
    if (!dir.holds_a_run())
        return;
    const std::string root = dir.root().string();
    if (!force)
        throw UsageError(root + " holds a run already: --force replaces it");
    if (!dir.is_a_run())
        throw UsageError(root + " is not a run directory (no config.yaml beside a run-id or events/): not replaced");
    for (const auto& entry : dir.written())
        std::filesystem::remove_all(entry);
}

} // namespace swarm::run
