#include "run/monitor/rates.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::monitor {

void TopicRates::Accumulator::add(std::optional<double> period, std::size_t size)
{
    ++samples;
    bytes += size;
    min_bytes = std::min(min_bytes, size);
    max_bytes = std::max(max_bytes, size);
    if (!period)
        return;
    ++periods;
    const double delta = *period - mean;
    mean += delta / static_cast<double>(periods);
    m2 += delta * (*period - mean);
    min_period = std::min(min_period, *period);
    max_period = std::max(max_period, *period);
}

RateStats TopicRates::Accumulator::stats(double span_s) const
{
    RateStats s;
    s.samples = samples;
    s.bytes = bytes;
    if (span_s > 0) {
        s.rate_hz = static_cast<double>(samples) / span_s;
        s.bytes_per_s = static_cast<double>(bytes) / span_s;
    }
    if (periods > 0) {
        s.min_period_s = min_period;
        s.max_period_s = max_period;
        s.std_dev_period_s = std::sqrt(m2 / static_cast<double>(periods)); // of the periods seen, as ros2 topic hz
    }
    if (samples > 0) {
        s.min_bytes = min_bytes;
        s.max_bytes = max_bytes;
        s.mean_bytes = static_cast<double>(bytes) / static_cast<double>(samples);
    }
    return s;
}

void TopicRates::add(double at_s, std::size_t bytes)
{
    const std::optional<double> period = m_last_at ? std::optional<double>(at_s - *m_last_at) : std::nullopt;
    m_last_at = at_s;
    m_window.add(period, bytes);
    m_total.add(period, bytes);
}

RateStats TopicRates::window(double span_s)
{
    const RateStats s = m_window.stats(span_s);
    m_window = {};
    return s;
}

RateStats TopicRates::total(double span_s) const { return m_total.stats(span_s); }

} // namespace swarm::monitor
