#include "run/identity.hpp"

#include "common/file_error.hpp"
#include "common/line_file.hpp"
#include "config/loader.hpp"

#include <algorithm>
#include <arpa/inet.h>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <random>
#include <stdexcept>

namespace swarm::run {

namespace {

constexpr std::size_t id_digits = 16;

bool is_run_id(const std::string& text)
{
    return text.size() == id_digits && std::all_of(text.begin(), text.end(), [](char c) {
               return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
           });
}

} // namespace

std::string new_run_id()
{
    std::random_device source; // /dev/urandom: an identity, never part of a run's behaviour
    const std::uint64_t bits = (static_cast<std::uint64_t>(source()) << 32) | source();
    static constexpr char hex[] = "0123456789abcdef";
    std::string id(id_digits, '0');
    for (std::size_t i = 0; i < id_digits; ++i)
        id[i] = hex[(bits >> (4 * (id_digits - 1 - i))) & 0xf];
    return id;
}

void write_run_id(const RunDir& dir, const std::string& id)
{
    LineFile file(dir.run_id().string(), "run id");
    file.line(id);
    file.close();
}

std::string read_run_id(const RunDir& dir)
{
    const std::string path = dir.run_id().string();
    std::ifstream in(path);
    if (!in)
        throw FileError(path + ": missing: swarm-keygen gives every run an id (launch/swarm.sh runs it)");
    std::string id;
    std::getline(in, id);
    if (!is_run_id(id))
        throw FileError(path + ": not a run id (" + std::to_string(id_digits) + " hex digits)");
    return id;
}

int max_domain(int robots)
{
    constexpr int port_base = 7400, domain_gain = 250, user_unicast_offset = 11, participant_gain = 2;
    const int highest_participant = dds::ParticipantIds(robots).highest();
    return (65535 - port_base - user_unicast_offset - participant_gain * highest_participant) / domain_gain;
}

int domain_of(const std::string& id, int robots)
{
    const auto domains = static_cast<std::uint64_t>(std::max(max_domain(robots), 1));
    return 1 + static_cast<int>(std::stoull(id, nullptr, 16) % domains);
}

dds::RunScope run_scope(const ScenarioConfig& config, const RunDir& dir)
{
    const std::string id = read_run_id(dir);
    const int robots = config.swarm.robots;
    if (config.dds.domain != DdsConfig::auto_domain && config.dds.domain > max_domain(robots))
        throw std::runtime_error(
            "dds.domain: " + std::to_string(config.dds.domain) + " is too high for " + std::to_string(robots) +
            " robots: Fast DDS's ports (7400 + 250 x domain + 11 + 2 x "
            "participant id, ids up to " +
            std::to_string(dds::ParticipantIds(robots).highest()) + ") pass 65535; the highest that fits is " +
            std::to_string(max_domain(robots)) + " (or dds.domain: auto)");
    const int domain = config.dds.domain == DdsConfig::auto_domain ? domain_of(id, robots) : config.dds.domain;
    dds::RunScope scope;
    scope.domain = domain;
    scope.id = id;
    scope.profile_file = dds_profile_path(config.dds.profile).string();
    scope.statistics = config.dds.statistics;
    if (config.dds.security)
        scope.security_dir = dir.security().string();
    scope.discovery_server = config.dds.discovery_server;
    return scope;
}

namespace {

std::string ipv4(std::string_view option, const std::string& text)
{
    in_addr address{};
    if (::inet_pton(AF_INET, text.c_str(), &address) != 1)
        throw UsageError(std::string(option) + ": '" + text + "' is not an IPv4 address");
    return text;
}

/// `--discovery-server ADDR[:PORT]`: PORT defaults to the server's port on this run's domain.
void parse_server(const std::string& text, dds::RunScope& scope)
{
    const auto colon = text.find(':');
    scope.server_address = ipv4("--discovery-server", text.substr(0, colon));
    if (colon == std::string::npos)
        return;
    const std::string port = text.substr(colon + 1);
    int value = 0;
    const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (error != std::errc{} || end != port.data() + port.size() || value < 1 || value > 65535)
        throw UsageError("--discovery-server: '" + port + "' is not a port in [1, 65535]");
    scope.server_port_given = value;
}

} // namespace

dds::RunScope run_scope(const ScenarioConfig& config, const RunDir& dir, const CommandLine& args)
{
    auto scope = run_scope(config, dir);
    const bool interface = args.options.contains("--interface"), peers = args.options.contains("--peers");
    const bool server = args.options.contains("--discovery-server");
    if (scope.discovery_server) {
        // The world's host needs only --interface (the server listens there); another host's
        // participants also need the server's address, instead of every host's.
        if (peers)
            throw UsageError("--peers is for dds.discovery: simple; under dds.discovery: server a host needs only "
                             "--interface ADDR and, away from the world's host, --discovery-server ADDR[:PORT]");
        if (server && !interface)
            throw UsageError("--discovery-server needs --interface ADDR (this host's address on the network the "
                             "server is on)");
        if (interface)
            scope.interface = ipv4("--interface", args.option("--interface"));
        if (server)
            parse_server(args.option("--discovery-server"), scope);
        return scope;
    }
    if (server)
        throw UsageError("--discovery-server needs dds.discovery: server (this run's is simple: give --peers)");
    if (interface != peers)
        throw UsageError("--interface and --peers go together (a swarm spread over hosts)");
    if (!interface)
        return scope;
    scope.interface = ipv4("--interface", args.option("--interface"));
    const std::string list = args.option("--peers");
    for (std::size_t start = 0; start <= list.size();) {
        const auto comma = std::min(list.find(',', start), list.size());
        scope.peers.push_back(ipv4("--peers", list.substr(start, comma - start)));
        start = comma + 1;
    }
    return scope;
}

} // namespace swarm::run
