// Fuzz target: the readers of a run's logs (run/metrics/run_logs): a robot's event log
// (parse_robot_events, parse_final_line, torn_line), and the same text as the world's fire log
// and summary. Invariants (run_logs.hpp):
// - nothing but LogError escapes a reader, and its message names the file ("node-3.jsonl:LINE:
//   reason", or "node-3.jsonl: reason" for what the whole log lacks), with LINE a line of it;
// - torn_line is 0 exactly for an empty text or one that ends in a newline, else the number of
//   the last line;
// - without declared_dead a torn log is refused, and an accepted log has its final line; being
//   declared dead only relaxes: a log accepted without it is accepted with it, the same, and with
//   it a torn last line is one warning;
// - the views are in the order of the log, each differing from the one before;
// - parse_final_line reads the final line as parse_robot_events does.
#include "fuzz_check.hpp"

#include "run/metrics/run_logs.hpp"

#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::fuzz {
namespace {

using namespace swarm::metrics;

const std::string log_name = "node-3.jsonl";

std::size_t line_count(std::string_view text)
{
    std::size_t n = 0;
    for (const char c : text)
        n += c == '\n';
    return n + (text.empty() || text.back() == '\n' ? 0 : 1);
}

// "NAME:LINE: reason" (LINE within the text) or "NAME: reason".
void check_message(const std::string& message, const std::string& name, std::string_view text)
{
    require(message.rfind(name + ":", 0) == 0, "a LogError names its file");
    const std::size_t at = name.size() + 1;
    if (message.compare(at, 1, " ") == 0) {
        require(message.size() > at + 1, "a LogError gives a reason");
        return;
    }
    const std::size_t end = message.find(": ", at);
    require(end != std::string::npos && end > at, "a LogError has FILE:LINE: reason");
    const std::string line = message.substr(at, end - at);
    require(line.find_first_not_of("0123456789") == std::string::npos, "FILE:LINE has a number for LINE");
    const auto n = std::stoull(line.substr(0, 9));
    require(n >= 1 && n <= line_count(text), "the line of a LogError is a line of the log");
}

template <class F> void only_log_errors(F read, const std::string& name, std::string_view text)
{
    try {
        read();
    } catch (const LogError& e) {
        check_message(e.what(), name, text);
    } catch (const std::exception& e) {
        require(false, std::string("only LogError escapes a log reader, got: ") + e.what());
    }
}

template <class View> void in_order_and_changing(const std::vector<View>& views, std::string_view what)
{
    for (std::size_t i = 1; i < views.size(); ++i)
        require(!(views[i] == views[i - 1]) && views[i].from >= views[i - 1].from, what);
}

bool same_final(const FinalHead& a, const FinalHead& b)
{
    if (a.height != b.height || a.head != b.head || a.td != b.td || a.address != b.address || a.genesis != b.genesis ||
        a.fire.has_value() != b.fire.has_value())
        return false;
    if (!a.fire)
        return true;
    const FinalFire& x = *a.fire;
    const FinalFire& y = *b.fire;
    return x.switch_block == y.switch_block && x.ready_block == y.ready_block && x.ready_ms == y.ready_ms &&
           x.trigger_ms == y.trigger_ms && x.r_async == y.r_async && x.r_sync == y.r_sync &&
           x.extinguishers == y.extinguishers && x.location == y.location;
}

bool same_record(const RobotRecord& a, const RobotRecord& b)
{
    return a.id == b.id && a.reports == b.reports && a.confirm == b.confirm && a.arrival == b.arrival &&
           a.switch_views == b.switch_views && a.ready_views == b.ready_views && a.shot_views == b.shot_views &&
           a.reverted == b.reverted && a.final.has_value() == b.final.has_value() &&
           (!a.final || same_final(*a.final, *b.final));
}

std::optional<RobotRecord> read_events(std::string_view text, bool dead, std::vector<std::string>& warnings)
{
    std::optional<RobotRecord> r;
    // With the tick checked against t_ms (clock.tick 100 ms), as swarm-metrics reads a run.
    only_log_errors([&] { r = parse_robot_events(text, 3, log_name, dead, &warnings, 100); }, log_name, text);
    return r;
}

} // namespace
} // namespace swarm::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace swarm::fuzz;
    const std::string_view text = as_text(data, size);

    const std::size_t torn = torn_line(text);
    require((torn == 0) == (text.empty() || text.back() == '\n'), "torn_line is 0 for whole lines only");
    require(torn == 0 || torn == line_count(text), "torn_line is the number of the last line");

    std::vector<std::string> live_warnings, dead_warnings;
    const auto live = read_events(text, false, live_warnings);
    const auto dead = read_events(text, true, dead_warnings);
    require(live_warnings.empty(), "a live robot's log gives no warnings");
    if (live) {
        require(torn == 0, "a torn log of a live robot is refused");
        require(live->final.has_value(), "an accepted log of a live robot has its final line");
        require(dead && same_record(*live, *dead), "declared dead, an accepted log reads the same");
    }
    if (dead) {
        require(dead_warnings.size() == (torn ? 1u : 0u), "a torn last line of a dead robot is one warning");
        in_order_and_changing(dead->switch_views, "switch views are in log order, each a change");
        in_order_and_changing(dead->ready_views, "ready views are in log order, each a change");
        in_order_and_changing(dead->shot_views, "shot views are in log order, each a change");
    }

    // Line by line, as swarm-metrics --heads reads the last line; the final line of the whole
    // lines (a torn last line is not one of the log's events).
    std::size_t line_no = 0;
    std::optional<FinalHead> last_final;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = text.substr(start, end - start);
        const bool whole = end < text.size();
        ++line_no;
        only_log_errors(
            [&] {
                const auto f = parse_final_line(line, log_name, line_no);
                if (f && whole)
                    last_final = f;
            },
            log_name, text);
        start = end + 1;
    }
    if (dead && dead->final) {
        require(last_final && same_final(*last_final, *dead->final),
                "parse_final_line reads the final line as parse_robot_events does");
    }

    only_log_errors([&] { (void)swarm::metrics::parse_fire_log(text, "fire.jsonl"); }, "fire.jsonl", text);
    only_log_errors([&] { (void)swarm::metrics::parse_world_summary(text, "world-summary.json"); },
                    "world-summary.json", text);
    return 0;
}
