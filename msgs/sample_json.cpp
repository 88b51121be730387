#include "msgs/sample_json.hpp"

#include "common/hex.hpp"
#include "common/json.hpp"
#include "common/robot_io.hpp"

#include <cstdint>

namespace swarm::dds {

namespace {

/// A behaviour by the name `chain` and the logs use; a value no behaviour has stays its number.
void write_behaviour(JsonWriter& w, std::uint8_t value)
{
    const auto b = static_cast<Behaviour>(value);
    if (value <= static_cast<std::uint8_t>(Behaviour::done))
        w.value(to_string(b));
    else
        w.value(static_cast<int>(value));
}

void write(JsonWriter& w, const swarm_msgs::Pose2D& p)
{
    w.begin_object().key("x").value(p.x()).key("y").value(p.y()).key("theta").value(p.theta()).end_object();
}

void write(JsonWriter& w, const std::vector<swarm_msgs::ChainCount>& counts)
{
    w.begin_array();
    for (const auto& c : counts)
        w.begin_object()
            .key("sender")
            .value(c.sender())
            .key("receiver")
            .value(c.receiver())
            .key("count")
            .value(c.count())
            .end_object();
    w.end_array();
}

void write(JsonWriter& w, const swarm_msgs::AttestationMsg& a)
{
    w.begin_object().key("fire").value(a.fire()).key("subject").value(to_hex(a.subject()));
    w.key("attester").value(to_hex(a.attester())).key("time_ms").value(static_cast<std::uint64_t>(a.time_ms()));
    w.key("x_mm").value(a.x_mm()).key("y_mm").value(a.y_mm()).key("signature").value(to_hex(a.signature()));
    w.end_object();
}

void write(JsonWriter& w, const std::vector<swarm_msgs::AttestationMsg>& attestations)
{
    w.begin_array();
    for (const auto& a : attestations)
        write(w, a);
    w.end_array();
}

void write(JsonWriter& w, const swarm_msgs::TransactionMsg& t)
{
    w.begin_object()
        .key("from")
        .value(to_hex(t.from()))
        .key("nonce")
        .value(static_cast<std::uint64_t>(t.nonce()))
        .key("call")
        .value(static_cast<int>(t.call()))
        .key("x_mm")
        .value(t.x_mm())
        .key("y_mm")
        .value(t.y_mm())
        .key("fire")
        .value(t.fire())
        .key("signature")
        .value(to_hex(t.signature()))
        .key("attestations");
    write(w, t.attestations());
    w.key("at_ms").value(static_cast<std::int64_t>(t.at_ms()));
    w.key("delay_ms").value(static_cast<std::int64_t>(t.delay_ms()));
    w.end_object();
}

void write(JsonWriter& w, const std::vector<swarm_msgs::TransactionMsg>& transactions)
{
    w.begin_array();
    for (const auto& t : transactions)
        write(w, t);
    w.end_array();
}

void write(JsonWriter& w, const swarm_msgs::BlockMsg& b)
{
    const auto& h = b.header();
    w.begin_object().key("header").begin_object();
    w.key("parent").value(to_hex(h.parent()));
    w.key("number").value(static_cast<std::uint64_t>(h.number()));
    w.key("timestamp_ms").value(static_cast<std::uint64_t>(h.timestamp_ms()));
    w.key("sealer").value(to_hex(h.sealer()));
    w.key("difficulty").value(h.difficulty());
    w.key("tx_root").value(to_hex(h.tx_root()));
    w.key("state_root").value(to_hex(h.state_root()));
    w.end_object();
    w.key("transactions");
    write(w, b.transactions());
    w.key("seal").value(to_hex(b.seal())).end_object();
}

} // namespace

std::string to_json(const swarm_msgs::ClockTick& msg)
{
    JsonWriter w;
    w.begin_object().key("tick").value(static_cast<std::uint64_t>(msg.tick()));
    w.key("sim_time").value(msg.sim_time()).key("final_tick").value(msg.final_tick());
    w.key("chain_counts");
    write(w, msg.chain_counts());
    w.key("alive").begin_array();
    for (const bool a : msg.alive())
        w.value(a);
    w.end_array().end_object();
    return w.str();
}

std::string to_json(const swarm_msgs::Sensors& msg)
{
    JsonWriter w;
    w.begin_object().key("robot_id").value(msg.robot_id()).key("tick").value(static_cast<std::uint64_t>(msg.tick()));
    w.key("pose");
    write(w, msg.pose());
    w.key("proximity").array(msg.proximity()).key("ground").array(msg.ground());
    w.key("neighbours").begin_array();
    for (const auto& n : msg.neighbours())
        w.begin_object()
            .key("id")
            .value(n.id())
            .key("range")
            .value(n.range())
            .key("bearing")
            .value(n.bearing())
            .end_object();
    w.end_array().end_object();
    return w.str();
}

std::string to_json(const swarm_msgs::Links& msg)
{
    JsonWriter w;
    w.begin_object().key("tick").value(static_cast<std::uint64_t>(msg.tick())).key("adjacency").begin_array();
    for (const auto& a : msg.adjacency())
        w.begin_object().key("robot_id").value(a.robot_id()).key("neighbours").array(a.neighbours()).end_object();
    w.end_array().end_object();
    return w.str();
}

std::string to_json(const swarm_msgs::Actuation& msg)
{
    JsonWriter w;
    w.begin_object().key("robot_id").value(msg.robot_id()).key("tick").value(static_cast<std::int64_t>(msg.tick()));
    w.key("left_speed").value(msg.left_speed()).key("right_speed").value(msg.right_speed());
    w.key("water").value(msg.water()).key("behaviour");
    write_behaviour(w, msg.behaviour());
    w.key("chain_sent");
    write(w, msg.chain_sent());
    w.key("rejoin").value(msg.rejoin()).end_object();
    return w.str();
}

std::string to_json(const swarm_msgs::WorldState& msg)
{
    JsonWriter w;
    w.begin_object().key("tick").value(static_cast<std::uint64_t>(msg.tick())).key("sim_time").value(msg.sim_time());
    w.key("robots").begin_array();
    for (const auto& r : msg.robots()) {
        w.begin_object().key("id").value(r.id()).key("pose");
        write(w, r.pose());
        w.key("behaviour");
        write_behaviour(w, r.behaviour());
        w.key("alive").value(r.alive()).end_object();
    }
    const auto& f = msg.fire();
    w.end_array().key("fire").begin_object();
    w.key("x").value(f.x()).key("y").value(f.y()).key("radius").value(f.radius()).key("burning").value(f.burning());
    w.end_object().end_object();
    return w.str();
}

std::string to_json(const swarm_msgs::ChainMessage& msg)
{
    JsonWriter w;
    w.begin_object().key("sender").value(msg.sender()).key("receiver").value(msg.receiver());
    w.key("tick").value(static_cast<std::uint64_t>(msg.tick())).key("seq").value(msg.seq());
    w.key("kind").value(static_cast<int>(msg.kind()));
    const auto& s = msg.status();
    w.key("status").begin_object().key("head").value(to_hex(s.head()));
    w.key("height").value(static_cast<std::uint64_t>(s.height()));
    w.key("total_difficulty").value(static_cast<std::uint64_t>(s.total_difficulty())).end_object();
    w.key("blocks").begin_array();
    for (const auto& b : msg.blocks())
        write(w, b);
    w.end_array().key("transactions");
    write(w, msg.transactions());
    w.key("locator").begin_array();
    for (const auto& h : msg.locator())
        w.value(to_hex(h.value()));
    w.end_array().key("max_blocks").value(msg.max_blocks());
    w.key("attestation_requests").begin_array();
    for (const auto& r : msg.attestation_requests())
        w.begin_object().key("fire").value(r.fire()).key("subject").value(to_hex(r.subject())).end_object();
    w.end_array().key("attestations");
    write(w, msg.attestations());
    w.key("countdowns").begin_array();
    for (const auto& c : msg.countdowns()) {
        w.begin_object().key("fire").value(c.fire()).key("ready_block").value(to_hex(c.ready_block()));
        w.key("holders").begin_array();
        for (const auto& h : c.holders())
            w.begin_object()
                .key("holder")
                .value(to_hex(h.holder()))
                .key("signature")
                .value(to_hex(h.signature()))
                .end_object();
        w.end_array().key("steps").value(c.steps());
        w.key("signer").value(to_hex(c.signer())).key("signature").value(to_hex(c.signature())).end_object();
    }
    w.end_array();
    w.end_object();
    return w.str();
}

} // namespace swarm::dds
