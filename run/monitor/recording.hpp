#pragma once
// swarm-monitor's recordings: JSON lines. The first names the format and where the samples came
// from; then one line per sample, in the order they arrived:
//   {"swarm_recording":1,"run":"<run id, or * for every run of the domain>","domain":D}
//   {"t":<wall s since the recording began>,"topic":"swarm/tick","cdr":"<the sample's CDR, hex>"}
// The CDR is the sample as Fast DDS serializes it (with its encapsulation header), so a
// recording replays to any subscriber and decodes with the IDL alone.
#include "run/monitor/topic_codec.hpp"

#include <cstdio>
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
    std::string run;
    int domain = 0;
    std::vector<RecordedSample> samples;
};

/// Writes lines to a file it creates; every line is flushed, so a killed recorder loses none.
class RecordingWriter {
public:
    RecordingWriter(const std::string& path, const std::string& run, int domain);
    ~RecordingWriter();
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;
    void add(double t, const Sample& sample);
    std::uint64_t samples() const { return m_samples; }

private:
    void line(const std::string& text);
    std::string m_path;
    std::FILE* m_file = nullptr;
    std::uint64_t m_samples = 0;
};

/// Reads a recording; throws swarm::FileError "FILE:LINE: reason" on a line that is not one:
/// `t` outside [0, max_recording_s] or before the previous line's, or a "cdr" that is not exactly
/// the bytes of one sample of its topic.
Recording read_recording(const std::string& path);

} // namespace swarm::monitor
