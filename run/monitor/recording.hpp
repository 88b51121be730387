#pragma once
// swarm-monitor's recordings, in two formats: MCAP (FILE.mcap, run/monitor/mcap_recording.hpp),
// which robotics tools open, and JSON lines (any other name). The JSON lines' first names the
// format and where the samples came from; then one line per sample, in the order they arrived:
//   {"swarm_recording":1,"run":"<run id, or * for every run of the domain>","domain":D}
//   {"t":<wall s since the recording began>,"topic":"swarm/tick","cdr":"<the sample's CDR, hex>"}
// The CDR is the sample as Fast DDS serializes it (with its encapsulation header), so a
// recording replays to any subscriber and decodes with the IDL alone.
#include "run/monitor/topic_codec.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarm::monitor {

inline constexpr int recording_version = 1;
/// The latest `t` a recording holds: swarm-monitor record's longest --seconds (and where a
/// recording without one stops), far beyond any run's, near enough that a replay paced by a
/// damaged `t` ends.
inline constexpr double max_recording_s = 1e6;

struct RecordedSample {
    double t = 0;
    const TopicCodec* codec = nullptr;
    Bytes cdr;
};

struct Recording {
    std::string format; ///< "mcap" or "jsonl"
    std::string run;
    int domain = 0;
    /// When the recording began, ns since the Unix epoch (MCAP only: JSON lines keep no wall time).
    std::optional<std::uint64_t> start_ns;
    std::vector<RecordedSample> samples;
};

/// Where swarm-monitor record writes, whichever the format.
class RecordingSink {
public:
    RecordingSink() = default;
    virtual ~RecordingSink() = default;
    RecordingSink(const RecordingSink&) = delete;
    RecordingSink& operator=(const RecordingSink&) = delete;
    /// A sample that arrived `t` wall s after the recording began.
    virtual void add(double t, const Sample& sample) = 0;
    /// Puts what was added so far where a killed recorder keeps it; called about once a second.
    virtual void chunk() = 0;
    virtual std::uint64_t samples() const = 0;
};

/// A new recording at `path`: MCAP when its name ends in .mcap, else JSON lines.
std::unique_ptr<RecordingSink> create_recording(const std::string& path, const std::string& run, int domain);

/// Writes lines to a file it creates; every line is flushed, so a killed recorder loses none.
class RecordingWriter final : public RecordingSink {
public:
    RecordingWriter(const std::string& path, const std::string& run, int domain);
    ~RecordingWriter() override;
    void add(double t, const Sample& sample) override;
    void chunk() override {}
    std::uint64_t samples() const override { return m_samples; }

private:
    void line(const std::string& text);
    std::string m_path;
    std::FILE* m_file = nullptr;
    std::uint64_t m_samples = 0;
};

/// Reads a recording of either format (MCAP by its magic bytes). JSON lines: throws
/// swarm::FileError "FILE:LINE: reason" on a line that is not one:
/// `t` outside [0, max_recording_s] or before the previous line's, or a "cdr" that is not exactly
/// the bytes of one sample of its topic.
Recording read_recording(const std::string& path);

} // namespace swarm::monitor
