#pragma once
// swarm-monitor bag-info FILE: what a recording holds, laid out as `ros2 bag info` lays out a bag,
// so that a ROS 2 user reads it at a glance, plus the run it came from.
#include "run/monitor/recording.hpp"

#include <cstdint>
#include <string>

namespace swarm::monitor {

/// The report of `recording`, read from `file` of `file_bytes` bytes.
std::string bag_info(const std::string& file, std::uint64_t file_bytes, const Recording& recording);

} // namespace swarm::monitor
