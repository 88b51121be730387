#pragma once
// swarm-monitor's recordings in MCAP (mcap.dev), which Foxglove, `mcap info` and ROS 2's bag tools
// open with no conversion:
// - one channel per topic, named as in ROS 2 with a leading slash (`/swarm/tick`); a robot's
//   topic stays one channel for the whole swarm, each sample saying its robot, so that a swarm of
//   168 robots is 6 channels, and Foxglove picks one robot by a filter (`/swarm/sensors{robot_id==3}`);
// - each sample a message in encoding `cdr`, its bytes as Fast DDS serializes them, at the wall
//   time it arrived (log and publish time: the DDS samples carry no time of their own);
// - each channel's schema the type's name (`swarm_msgs::ClockTick`) in encoding `omgidl`, whose
//   text is msgs/Swarm.idl;
// - a metadata record `swarm_run`: the run's id, its domain and the wall time the recording began;
// - indexed chunks, so that readers seek. They are not compressed (third_party/mcap/README.md).
#include "run/monitor/recording.hpp"

#include <memory>
#include <string>

namespace swarm::monitor {

/// Whether the file begins with MCAP's magic bytes.
bool is_mcap(const std::string& path);

/// Writes an MCAP recording into a file it creates; a recording is never overwritten. Every
/// chunk() closes the chunk it writes into, so a killed recorder loses only what came after.
class McapRecordingWriter final : public RecordingSink {
public:
    McapRecordingWriter(const std::string& path, const std::string& run, int domain);
    ~McapRecordingWriter() override;
    void add(double t, const Sample& sample) override;
    void chunk() override;
    std::uint64_t samples() const override;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Reads an MCAP recording; throws swarm::FileError "FILE: reason" on one that is not: a channel
/// that is no topic of a swarm run, or a message that is not exactly one sample of its topic.
/// `t` of a sample is its log time since the recording began (the first message's, when the file
/// has no swarm_run metadata).
Recording read_mcap(const std::string& path);

} // namespace swarm::monitor
