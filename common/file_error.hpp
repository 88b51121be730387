#pragma once
// Every file edge fails with one type, so that a caller can tell a bad file from a bad config or
// a DDS failure; what() names the file.
#include <stdexcept>

namespace swarm {

/// A file that cannot be created, opened, read or written: a run's logs, trace and snapshots, a
/// link script, a genesis file (the config loader words its own as a ConfigError).
class FileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace swarm
