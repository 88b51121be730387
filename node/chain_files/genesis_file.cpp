#include "node/chain_files/genesis_file.hpp"

#include "common/whole_file.hpp"

#include "config/yaml_read.hpp"
#include "node/chain/hash.hpp"

#include <algorithm>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <charconv>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace swarm::chain_files {
namespace {

// A genesis of max_sealers sealers is about 150 KiB of YAML.
constexpr std::size_t max_genesis_file_size = 4 * 1024 * 1024;

constexpr std::string_view top_keys[] = {"chain_id", "period_ms", "sealers", "contract"};
constexpr std::string_view sealer_keys[] = {"address", "public_key"};
constexpr std::string_view contract_keys[] = {
    "r_est",     "delta_r_sync", "delta_r_async",  "imposed_delay_ms", "same_fire_radius_mm",
    "witnesses", "trigger",      "trigger_blocks", "ready_on",         "delay_bounds_ms"};
/// Keys a genesis may leave out: a parameter at the paper's value is not written.
constexpr std::string_view optional_keys[] = {"witnesses", "trigger", "trigger_blocks", "ready_on", "delay_bounds_ms"};
constexpr std::pair<std::string_view, chain::Trigger> trigger_names[] = {
    {"paper", chain::Trigger::paper}, {"chain_paced", chain::Trigger::chain_paced}, {"local", chain::Trigger::local}};

std::string_view trigger_name(chain::Trigger t)
{
    for (const auto& [name, trigger] : trigger_names)
        if (trigger == t)
            return name;
    return "unknown";
}

// Keeps a message on one line, whatever the YAML text held. Unlike the config loader's
// yaml::one_line, a line break becomes a space (and a tab stays): genesis messages have always
// read so.
std::string one_line(std::string_view text)
{
    std::string out;
    for (const char ch : text)
        out += (ch == '\n' || ch == '\r') ? ' ' : ch;
    return out;
}

class Reader {
public:
    explicit Reader(std::string name) : m_name(std::move(name)) {}

    [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& reason) const
    {
        std::string msg = m_name;
        // A node that is not in the file (a missing key) has no line.
        if (const auto line = yaml::line_of(at))
            msg += ":" + std::to_string(*line);
        msg += ": " + path + ": " + reason;
        throw GenesisFileError(one_line(msg));
    }

    // `node` is a map whose keys are exactly `keys` (each once); `path` is "" for the top level.
    template <std::size_t N>
    void expect_keys(const YAML::Node& node, const std::string& path, const std::string_view (&keys)[N]) const
    {
        if (!node.IsMap())
            fail(node, path.empty() ? "(top level)" : path, "expected a map, got " + describe(node));
        std::set<std::string> seen;
        for (const auto& kv : node) {
            const std::string key = kv.first.Scalar();
            bool known = false;
            for (const auto k : keys)
                known = known || k == key;
            if (!known)
                fail(kv.first, join(path, key), "unknown key (expected " + list(keys) + ")");
            if (!seen.insert(key).second)
                fail(kv.first, join(path, key), "duplicate key");
        }
        for (const auto k : keys)
            if (!seen.count(std::string(k)) &&
                std::find(std::begin(optional_keys), std::end(optional_keys), k) == std::end(optional_keys))
                fail(node, join(path, std::string(k)), "missing (every genesis key is required)");
    }

    std::uint64_t unsigned_value(const YAML::Node& node, const std::string& path, std::uint64_t max) const
    {
        if (!node.IsScalar() || yaml::is_quoted(node))
            fail(node, path, "expected an integer in [0, " + std::to_string(max) + "], got " + describe(node));
        const std::string& s = node.Scalar();
        std::uint64_t v = 0;
        // Stricter than yaml::parse_integer: no '+' (swarm-keygen writes bare digits), and too many
        // digits is out of range even with junk after them.
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec == std::errc::result_out_of_range || (ec == std::errc{} && v > max))
            fail(node, path, "must be in [0, " + std::to_string(max) + "], got " + s);
        if (ec != std::errc{} || end != s.data() + s.size())
            fail(node, path, "expected an integer in [0, " + std::to_string(max) + "], got \"" + s + "\"");
        return v;
    }

    std::uint32_t u32_value(const YAML::Node& node, const std::string& path) const
    {
        return static_cast<std::uint32_t>(unsigned_value(node, path, std::numeric_limits<std::uint32_t>::max()));
    }

    template <std::size_t N>
    std::array<std::uint8_t, N> hex_value(const YAML::Node& node, const std::string& path) const
    {
        const std::string what = "expected " + std::to_string(2 * N) + " hex digits";
        if (!node.IsScalar())
            fail(node, path, what + ", got " + describe(node));
        const std::string& s = node.Scalar();
        if (s.size() != 2 * N)
            fail(node, path, what + ", got " + std::to_string(s.size()) + " characters");
        std::array<std::uint8_t, N> out{};
        for (std::size_t i = 0; i < N; ++i) {
            const int hi = nibble(s[2 * i]);
            const int lo = nibble(s[2 * i + 1]);
            if (hi < 0 || lo < 0)
                fail(node, path, what + ", got \"" + s + "\"");
            out[i] = static_cast<std::uint8_t>(hi * 16 + lo);
        }
        return out;
    }

private:
    static int nibble(char c)
    {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        return -1;
    }
    static std::string join(const std::string& path, const std::string& key)
    {
        return path.empty() ? key : path + "." + key;
    }
    template <std::size_t N> static std::string list(const std::string_view (&keys)[N])
    {
        std::string out;
        for (const auto k : keys)
            out += (out.empty() ? "" : ", ") + std::string(k);
        return out;
    }
    static std::string describe(const YAML::Node& n)
    {
        if (!n.IsDefined() || n.IsNull())
            return "nothing";
        if (n.IsMap())
            return "a map";
        if (n.IsSequence())
            return "a list";
        return "\"" + n.Scalar() + "\"";
    }

    std::string m_name;
};

} // namespace

std::string genesis_to_yaml(const chain::Genesis& g)
{
    std::ostringstream out;
    out << "# swarmswitch genesis, written by swarm-keygen. Every node of the run loads this file: a node\n"
           "# with a different one follows a different chain.\n";
    out << "chain_id: " << g.chain_id << "\n";
    out << "period_ms: " << g.period_ms << "              # Clique period, ms of sim time\n";
    out << "sealers:                     # sorted by address; address = first 20 bytes of SHA-256(public_key)\n";
    // Quoted: an unquoted hex string such as 12e4... would be read as a number.
    for (const auto& s : g.sealers)
        out << "  - address: \"" << chain::to_hex(s.address) << "\"\n"
            << "    public_key: \"" << chain::to_hex(s.key) << "\"\n";
    const auto& c = g.contract;
    out << "contract:\n";
    out << "  r_est: " << c.r_est << "\n";
    out << "  delta_r_sync: " << c.delta_r_sync << "\n";
    out << "  delta_r_async: " << c.delta_r_async << "\n";
    out << "  imposed_delay_ms: " << c.imposed_delay_ms << "\n";
    out << "  same_fire_radius_mm: " << c.same_fire_radius_mm << "\n";
    // Written only where they are not the paper's protocol.
    if (c.witnesses != 1)
        out << "  witnesses: " << c.witnesses << "\n";
    if (c.trigger != chain::Trigger::paper)
        out << "  trigger: " << trigger_name(c.trigger) << "\n";
    if (c.trigger == chain::Trigger::chain_paced)
        out << "  trigger_blocks: " << c.trigger_blocks << "\n";
    if (c.ready_on == chain::ReadyOn::state)
        out << "  ready_on: state\n";
    if (c.auto_delay) // imposed_delay: auto: R_sync proposes Δt, within these bounds
        out << "  delay_bounds_ms: [" << c.auto_delay->min_ms << ", " << c.auto_delay->max_ms << "]\n";
    return out.str();
}

chain::Genesis genesis_from_yaml(const std::string& text, const std::string& name)
{
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw GenesisFileError(one_line(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg));
    }
    const Reader r(name);
    r.expect_keys(root, "", top_keys);

    chain::Genesis g;
    g.chain_id = r.u32_value(root["chain_id"], "chain_id");
    g.period_ms = r.unsigned_value(root["period_ms"], "period_ms", std::numeric_limits<std::uint64_t>::max());
    if (g.period_ms == 0)
        r.fail(root["period_ms"], "period_ms", "must be > 0 (EIP-225: blocks are at least one period apart)");

    const YAML::Node sealers = root["sealers"];
    if (!sealers.IsSequence())
        r.fail(sealers, "sealers", "expected a list of {address, public_key}");
    if (sealers.size() == 0)
        r.fail(sealers, "sealers", "empty: nobody could seal a block");
    if (sealers.size() > chain::max_sealers)
        r.fail(sealers, "sealers", "more than " + std::to_string(chain::max_sealers) + " sealers");
    for (std::size_t i = 0; i < sealers.size(); ++i) {
        const YAML::Node s = sealers[i];
        const std::string path = "sealers[" + std::to_string(i) + "]";
        r.expect_keys(s, path, sealer_keys);
        chain::Sealer sealer;
        sealer.address = r.hex_value<20>(s["address"], path + ".address");
        sealer.key = r.hex_value<32>(s["public_key"], path + ".public_key");
        if (sealer.address != chain::address_of(sealer.key))
            r.fail(s["address"], path + ".address",
                   "is not the address of public_key (expected " + chain::to_hex(chain::address_of(sealer.key)) + ")");
        // EIP-225: the in-turn order is the address order, so the file must state it, not leave
        // it to whoever reads the file.
        if (!g.sealers.empty() && !(g.sealers.back().address < sealer.address))
            r.fail(s["address"], path + ".address", "sealers must be sorted by address, without duplicates");
        g.sealers.push_back(sealer);
    }

    const YAML::Node contract = root["contract"];
    r.expect_keys(contract, "contract", contract_keys);
    auto& c = g.contract;
    c.r_est = r.u32_value(contract["r_est"], "contract.r_est");
    if (c.r_est == 0)
        r.fail(contract["r_est"], "contract.r_est", "must be >= 1");
    c.delta_r_sync = r.u32_value(contract["delta_r_sync"], "contract.delta_r_sync");
    c.delta_r_async = r.u32_value(contract["delta_r_async"], "contract.delta_r_async");
    c.imposed_delay_ms = r.unsigned_value(contract["imposed_delay_ms"], "contract.imposed_delay_ms",
                                          std::numeric_limits<std::uint64_t>::max());
    c.same_fire_radius_mm = r.u32_value(contract["same_fire_radius_mm"], "contract.same_fire_radius_mm");
    if (contract["witnesses"]) {
        c.witnesses = r.u32_value(contract["witnesses"], "contract.witnesses");
        if (c.witnesses == 0)
            r.fail(contract["witnesses"], "contract.witnesses", "must be >= 1");
    }
    if (const YAML::Node t = contract["trigger"]) {
        const std::string given = t.IsScalar() ? t.Scalar() : "";
        bool known = false;
        for (const auto& [n, trigger] : trigger_names)
            if (n == given) {
                c.trigger = trigger;
                known = true;
            }
        if (!known)
            r.fail(t, "contract.trigger", "expected paper, chain_paced or local");
    }
    if (const YAML::Node k = contract["trigger_blocks"]) {
        if (c.trigger != chain::Trigger::chain_paced)
            r.fail(k, "contract.trigger_blocks", "only a chain_paced trigger counts blocks");
        c.trigger_blocks = r.u32_value(k, "contract.trigger_blocks");
        if (c.trigger_blocks == 0)
            r.fail(k, "contract.trigger_blocks", "must be >= 1");
    }
    if (const YAML::Node o = contract["ready_on"]) {
        const std::string given = o.IsScalar() ? o.Scalar() : "";
        if (given != "block" && given != "state")
            r.fail(o, "contract.ready_on", "expected block or state");
        c.ready_on = given == "state" ? chain::ReadyOn::state : chain::ReadyOn::block;
    }
    if (const YAML::Node b = contract["delay_bounds_ms"]) {
        if (!b.IsSequence() || b.size() != 2)
            r.fail(b, "contract.delay_bounds_ms", "expected [least, largest] in ms");
        constexpr auto most = std::numeric_limits<std::uint64_t>::max();
        const chain::DelayBounds bounds{r.unsigned_value(b[0], "contract.delay_bounds_ms[0]", most),
                                        r.unsigned_value(b[1], "contract.delay_bounds_ms[1]", most)};
        if (bounds.min_ms > bounds.max_ms)
            r.fail(b, "contract.delay_bounds_ms", "the least Δt must not exceed the largest");
        if (c.trigger != chain::Trigger::paper || c.ready_on != chain::ReadyOn::state)
            r.fail(b, "contract.delay_bounds_ms",
                   "a Δt that R_sync proposes needs the paper's trigger and ready_on: state");
        c.auto_delay = bounds;
    }

    // Every rule of chain::check() has been reported above with its key and line; this is the
    // guard that the two never drift apart.
    if (const auto e = chain::check(g))
        r.fail(root, "(top level)", "invalid genesis: " + std::string(chain::to_string(*e)));
    return g;
}

void write_genesis_file(const std::string& path, const chain::Genesis& genesis)
{
    write_whole_file(path, genesis_to_yaml(genesis), "genesis");
}

chain::Genesis read_genesis_file(const std::string& path)
{
    return genesis_from_yaml(yaml::read_text_file(path, max_genesis_file_size), path);
}

} // namespace swarm::chain_files
