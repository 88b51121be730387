#include "run/monitor/bag_info.hpp"

#include <cstdio>
#include <ctime>
#include <map>

namespace swarm::monitor {

namespace {

std::string format(const char* fmt, auto... args)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

std::string size_text(std::uint64_t bytes)
{
    if (bytes < 1024)
        return format("%llu B", static_cast<unsigned long long>(bytes));
    if (bytes < 1024 * 1024)
        return format("%.1f KiB", static_cast<double>(bytes) / 1024);
    return format("%.1f MiB", static_cast<double>(bytes) / (1024 * 1024));
}

/// As ros2 bag info prints a time: the UTC date and time, then s since the epoch.
std::string time_text(std::uint64_t ns)
{
    const auto s = static_cast<std::time_t>(ns / 1'000'000'000);
    std::tm utc{};
    gmtime_r(&s, &utc);
    char date[64];
    std::strftime(date, sizeof date, "%b %e %Y %H:%M:%S", &utc);
    return format("%s.%03llu UTC (%llu.%09llu)", date, static_cast<unsigned long long>(ns / 1'000'000 % 1000),
                  static_cast<unsigned long long>(ns / 1'000'000'000),
                  static_cast<unsigned long long>(ns % 1'000'000'000));
}

} // namespace

std::string bag_info(const std::string& file, std::uint64_t file_bytes, const Recording& recording)
{
    std::map<const TopicCodec*, std::uint64_t> counts;
    for (const auto& s : recording.samples)
        ++counts[s.codec];
    const double first = recording.samples.empty() ? 0 : recording.samples.front().t;
    const double last = recording.samples.empty() ? 0 : recording.samples.back().t;
    std::string out;
    const auto row = [&](const char* name, const std::string& value) {
        out += format("%-19s%s\n", name, value.c_str());
    };
    row("Files:", file);
    row("Bag size:", size_text(file_bytes));
    row("Storage id:", recording.format == "mcap" ? "mcap" : "swarm-monitor JSON lines");
    row("Duration:", format("%.3fs", last - first));
    if (recording.start_ns) {
        const auto at = [&](double t) { return *recording.start_ns + static_cast<std::uint64_t>(t * 1e9 + 0.5); };
        row("Start:", time_text(at(first)));
        row("End:", time_text(at(last)));
    }
    row("Messages:", std::to_string(recording.samples.size()));
    row("Run:", (recording.run == "*" ? std::string("every run of the domain") : recording.run) + " (domain " +
                    std::to_string(recording.domain) + ")");
    const char* label = "Topic information:";
    for (const auto& codec : codecs()) {
        const auto it = counts.find(&codec);
        if (it == counts.end())
            continue;
        row(label, format("Topic: /%s | Type: %s | Count: %llu | Serialization Format: cdr", codec.topic.c_str(),
                          codec.type.c_str(), static_cast<unsigned long long>(it->second)));
        label = "";
    }
    if (counts.empty())
        row(label, "none");
    return out;
}

} // namespace swarm::monitor
