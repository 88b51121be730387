// The one translation unit that compiles the MCAP library (MCAP_IMPLEMENTATION).
#define MCAP_IMPLEMENTATION
#include "run/monitor/mcap_recording.hpp"

#include "common/file_error.hpp"
#include "swarm_idl_text.hpp"

#include <mcap/reader.hpp>
#include <mcap/writer.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>

namespace swarm::monitor {

namespace {

constexpr const char* run_metadata = "swarm_run";
constexpr double ns_per_s = 1e9;

/// MCAP's FileWriter opens with "wb": a recording must never replace a file that is there.
class ExclusiveFile final : public mcap::IWritable {
public:
    explicit ExclusiveFile(const std::string& path) : m_path(path), m_file(std::fopen(path.c_str(), "wxb"))
    {
        if (m_file == nullptr)
            throw FileError("cannot create " + path + ": " + std::strerror(errno) +
                            (errno == EEXIST ? " (a recording is never overwritten)" : ""));
    }
    ~ExclusiveFile() override { std::fclose(m_file); }
    ExclusiveFile(const ExclusiveFile&) = delete;
    ExclusiveFile& operator=(const ExclusiveFile&) = delete;
    void end() override { flush(); }
    void flush() override
    {
        if (std::fflush(m_file) != 0)
            fail();
    }
    std::uint64_t size() const override { return m_size; }

protected:
    void handleWrite(const std::byte* data, std::uint64_t size) override
    {
        if (std::fwrite(data, 1, size, m_file) != size)
            fail();
        m_size += size;
    }

private:
    [[noreturn]] void fail() const { throw FileError("cannot write " + m_path + ": " + std::strerror(errno)); }
    std::string m_path;
    std::FILE* m_file;
    std::uint64_t m_size = 0;
};

std::uint64_t wall_ns()
{
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
            .count());
}

} // namespace

bool is_mcap(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    char magic[sizeof mcap::Magic] = {};
    return in.read(magic, sizeof magic) && std::memcmp(magic, mcap::Magic, sizeof magic) == 0;
}

struct McapRecordingWriter::Impl {
    explicit Impl(const std::string& path_) : path(path_), file(path_) {}
    void check(const mcap::Status& status) const
    {
        if (!status.ok())
            throw FileError("cannot write " + path + ": " + status.message);
    }
    mcap::ChannelId channel_of(const TopicCodec& codec)
    {
        if (const auto it = channels.find(codec.topic); it != channels.end())
            return it->second;
        mcap::Schema schema(codec.type, "omgidl", std::string_view(msgs::swarm_idl));
        writer.addSchema(schema);
        mcap::Channel channel("/" + codec.topic, "cdr", schema.id);
        writer.addChannel(channel);
        return channels.emplace(codec.topic, channel.id).first->second;
    }
    std::string path;
    ExclusiveFile file;
    mcap::McapWriter writer;
    std::map<std::string, mcap::ChannelId> channels; ///< by topic
    std::map<mcap::ChannelId, std::uint32_t> sequence;
    std::uint64_t start_ns = wall_ns();
    std::uint64_t samples = 0;
};

McapRecordingWriter::McapRecordingWriter(const std::string& path, const std::string& run, int domain)
    : m_impl(std::make_unique<Impl>(path))
{
    mcap::McapWriterOptions options("");
    options.compression = mcap::Compression::None;
    m_impl->writer.open(m_impl->file, options);
    mcap::Metadata metadata;
    metadata.name = run_metadata;
    metadata.metadata = {{"run", run},
                         {"domain", std::to_string(domain)},
                         {"start_ns", std::to_string(m_impl->start_ns)},
                         {"recorder", "swarm-monitor"}};
    m_impl->check(m_impl->writer.write(metadata));
}

McapRecordingWriter::~McapRecordingWriter()
{
    try {
        m_impl->writer.close(); // the summary: chunk indexes, statistics
    } catch (const FileError&) {
        // The data written so far stays readable without its summary.
    }
}

void McapRecordingWriter::add(double t, const Sample& sample)
{
    mcap::Message message;
    message.channelId = m_impl->channel_of(*sample.codec);
    message.sequence = m_impl->sequence[message.channelId]++;
    message.logTime = m_impl->start_ns + static_cast<std::uint64_t>(std::llround(t * ns_per_s));
    message.publishTime = message.logTime;
    message.data = reinterpret_cast<const std::byte*>(sample.cdr.data());
    message.dataSize = sample.cdr.size();
    m_impl->check(m_impl->writer.write(message));
    ++m_impl->samples;
}

void McapRecordingWriter::chunk()
{
    m_impl->writer.closeLastChunk();
    m_impl->file.flush();
}

std::uint64_t McapRecordingWriter::samples() const { return m_impl->samples; }

Recording read_mcap(const std::string& path)
{
    const auto fail = [&](const std::string& reason) { throw FileError(path + ": " + reason); };
    mcap::McapReader reader;
    if (const auto status = reader.open(path); !status.ok())
        fail(status.message);
    if (const auto status = reader.readSummary(mcap::ReadSummaryMethod::AllowFallbackScan); !status.ok())
        fail(status.message);
    Recording recording;
    recording.format = "mcap";
    for (const auto& [name, index] : reader.metadataIndexes()) {
        if (name != run_metadata)
            continue;
        mcap::RecordReader records(*reader.dataSource(), index.offset, index.offset + index.length);
        const auto record = records.next();
        mcap::Metadata metadata;
        if (!record || !mcap::McapReader::ParseMetadata(*record, &metadata).ok())
            fail("its " + std::string(run_metadata) + " metadata is not a metadata record");
        recording.run = metadata.metadata["run"];
        try {
            recording.domain = std::stoi(metadata.metadata["domain"]);
            recording.start_ns = std::stoull(metadata.metadata["start_ns"]);
        } catch (const std::exception&) {
            fail("its " + std::string(run_metadata) + " metadata needs an integer domain and start_ns");
        }
    }
    std::string problem;
    const auto on_problem = [&](const mcap::Status& status) {
        if (problem.empty())
            problem = status.message;
    };
    std::uint64_t number = 0;
    for (const auto& view : reader.readMessages(on_problem)) {
        ++number;
        const std::string where = "message " + std::to_string(number) + " (" + view.channel->topic + ")";
        const std::string& topic = view.channel->topic;
        RecordedSample s;
        s.codec = find_codec(topic);
        if (s.codec == nullptr)
            fail(where + ": no topic " + topic + " in a swarm run");
        if (view.channel->messageEncoding != "cdr")
            fail(where + ": message encoding " + view.channel->messageEncoding + ", not cdr");
        const auto* data = reinterpret_cast<const std::uint8_t*>(view.message.data);
        s.cdr.assign(data, data + view.message.dataSize);
        if (!s.codec->json(s.cdr))
            fail(where + ": not a sample of " + s.codec->topic);
        if (!recording.start_ns)
            recording.start_ns = view.message.logTime;
        if (view.message.logTime < *recording.start_ns)
            fail(where + ": logged before the recording began");
        s.t = static_cast<double>(view.message.logTime - *recording.start_ns) / ns_per_s;
        if (s.t > max_recording_s)
            fail(where + ": logged more than " + std::to_string(static_cast<long long>(max_recording_s)) +
                 " s after the recording began");
        if (!recording.samples.empty() && s.t < recording.samples.back().t)
            fail(where + ": logged before the message before it: a recording keeps the order samples arrived in");
        recording.samples.push_back(std::move(s));
    }
    if (!problem.empty())
        fail(problem);
    return recording;
}

} // namespace swarm::monitor
