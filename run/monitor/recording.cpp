#include "run/monitor/recording.hpp"

#include "run/monitor/mcap_recording.hpp"

#include "common/file_error.hpp"
#include "common/hex.hpp"
#include "common/json.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

namespace swarm::monitor {

namespace {

bool from_hex(const std::string& text, Bytes& out)
{
    if (text.size() % 2 != 0)
        return false;
    const auto nibble = [](char c) -> int {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        return -1;
    };
    out.clear();
    for (std::size_t i = 0; i < text.size(); i += 2) {
        const int hi = nibble(text[i]), lo = nibble(text[i + 1]);
        if (hi < 0 || lo < 0)
            return false;
        out.push_back(static_cast<std::uint8_t>(hi << 4 | lo));
    }
    return true;
}

std::string text_of(double seconds)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", seconds);
    return buf;
}

} // namespace

std::unique_ptr<RecordingSink> create_recording(const std::string& path, const std::string& run, int domain)
{
    if (path.size() > 5 && path.ends_with(".mcap"))
        return std::make_unique<McapRecordingWriter>(path, run, domain);
    return std::make_unique<RecordingWriter>(path, run, domain);
}

RecordingWriter::RecordingWriter(const std::string& path, const std::string& run, int domain) : m_path(path)
{
    m_file = std::fopen(path.c_str(), "wx");
    if (m_file == nullptr)
        throw FileError("cannot create " + path + ": " + std::strerror(errno) +
                        (errno == EEXIST ? " (a recording is never overwritten)" : ""));
    JsonWriter w;
    w.begin_object().key("swarm_recording").value(recording_version).key("run").value(run);
    w.key("domain").value(domain).end_object();
    line(w.str());
}

RecordingWriter::~RecordingWriter()
{
    if (m_file != nullptr)
        std::fclose(m_file);
}

void RecordingWriter::line(const std::string& text)
{
    if (std::fputs(text.c_str(), m_file) < 0 || std::fputc('\n', m_file) < 0 || std::fflush(m_file) != 0)
        throw FileError("cannot write " + m_path + ": " + std::strerror(errno));
}

void RecordingWriter::add(double t, const Sample& sample)
{
    JsonWriter w;
    w.begin_object().key("t").value(t, 9).key("topic").value(sample.codec->topic);
    w.key("cdr").value(to_hex(sample.cdr.data(), sample.cdr.size())).end_object();
    line(w.str());
    ++m_samples;
}

Recording read_recording(const std::string& path)
{
    if (is_mcap(path))
        return read_mcap(path);
    std::ifstream in(path);
    if (!in)
        throw FileError("cannot read " + path);
    Recording recording;
    recording.format = "jsonl";
    std::string text;
    int number = 0;
    const auto fail = [&](const std::string& reason) {
        throw FileError(path + ":" + std::to_string(number) + ": " + reason);
    };
    while (std::getline(in, text)) {
        ++number;
        JsonValue v;
        try {
            v = parse_json(text);
        } catch (const JsonError& e) {
            fail(std::string("not JSON: ") + e.what());
        }
        if (number == 1) {
            const JsonValue* version = v.find("swarm_recording");
            const JsonValue* run = v.find("run");
            const JsonValue* domain = v.find("domain");
            if (version == nullptr || version->kind != JsonValue::Kind::integer ||
                version->integer != recording_version)
                fail("not a swarm-monitor recording of version " + std::to_string(recording_version));
            if (run == nullptr || run->kind != JsonValue::Kind::string || domain == nullptr ||
                domain->kind != JsonValue::Kind::integer)
                fail("the header needs \"run\" (a string) and \"domain\" (an integer)");
            recording.run = run->string;
            recording.domain = static_cast<int>(domain->integer);
            continue;
        }
        const JsonValue* t = v.find("t");
        const JsonValue* topic = v.find("topic");
        const JsonValue* cdr = v.find("cdr");
        if (t == nullptr || (t->kind != JsonValue::Kind::number && t->kind != JsonValue::Kind::integer) ||
            topic == nullptr || topic->kind != JsonValue::Kind::string || cdr == nullptr ||
            cdr->kind != JsonValue::Kind::string)
            fail("a sample needs \"t\" (a number), \"topic\" and \"cdr\" (strings)");
        RecordedSample s;
        s.t = t->number;
        // t paces the replay: a sample far in the future would hold it for that long.
        if (!std::isfinite(s.t) || s.t < 0 || s.t > max_recording_s)
            fail("\"t\" " + text_of(s.t) + " is not a time within a recording (0 to " + text_of(max_recording_s) +
                 " s)");
        if (!recording.samples.empty() && s.t < recording.samples.back().t)
            fail("\"t\" " + text_of(s.t) + " is before the previous sample's " + text_of(recording.samples.back().t) +
                 ": a recording keeps the order samples arrived in");
        s.codec = find_codec(topic->string);
        if (s.codec == nullptr)
            fail("no topic " + topic->string + " in a swarm run");
        if (!from_hex(cdr->string, s.cdr) || !s.codec->json(s.cdr))
            fail("\"cdr\" is not a sample of " + topic->string);
        recording.samples.push_back(std::move(s));
    }
    if (number == 0)
        fail("empty: not a recording");
    return recording;
}

} // namespace swarm::monitor
