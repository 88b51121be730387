#pragma once
// What hz and bw print of a topic, as `ros2 topic hz` and `ros2 topic bw` do: the rate and the
// spread of the time between samples, and the bytes per second with the sizes of the samples.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

namespace swarm::monitor {

struct RateStats {
    std::uint64_t samples = 0;
    double rate_hz = 0; ///< samples over the span
    /// Between consecutive samples (a window's first counts from the sample before it): absent
    /// with no period seen.
    std::optional<double> min_period_s, max_period_s, std_dev_period_s;
    std::uint64_t bytes = 0;
    double bytes_per_s = 0;
    std::size_t min_bytes = 0, max_bytes = 0;
    double mean_bytes = 0;
};

/// One topic's samples: a window since the last window() call, and the total.
class TopicRates {
public:
    /// A sample of `bytes` that arrived at `at_s` (any origin, never going back).
    void add(double at_s, std::size_t bytes);
    /// The window over `span_s`, then a new window.
    RateStats window(double span_s);
    RateStats total(double span_s) const;

private:
    struct Accumulator {
        std::uint64_t samples = 0, bytes = 0, periods = 0;
        double mean = 0, m2 = 0; // Welford's running mean and squared deviations of the periods
        double min_period = std::numeric_limits<double>::infinity(), max_period = 0;
        std::size_t min_bytes = std::numeric_limits<std::size_t>::max(), max_bytes = 0;
        void add(std::optional<double> period, std::size_t size);
        RateStats stats(double span_s) const;
    };
    Accumulator m_window, m_total;
    std::optional<double> m_last_at;
};

} // namespace swarm::monitor
