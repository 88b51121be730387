#include "run/monitor/foxglove_scene.hpp"

#include "common/json.hpp"
#include "common/robot_io.hpp"

#include <cmath>

namespace swarm::monitor {

namespace {

struct Colour {
    double r, g, b, a = 1.0;
};

Colour colour_of(bool alive, std::uint8_t behaviour)
{
    if (!alive)
        return {0.50, 0.50, 0.50};
    switch (static_cast<Behaviour>(behaviour)) {
    case Behaviour::detect_fire: return {0.12, 0.47, 0.71};
    case Behaviour::navigate_to_fire: return {1.00, 0.50, 0.05};
    case Behaviour::at_fire: return {0.58, 0.40, 0.74};
    case Behaviour::extinguish: return {0.84, 0.15, 0.16};
    case Behaviour::done: return {0.17, 0.63, 0.17};
    }
    return {0, 0, 0};
}

void xyz(JsonWriter& w, const char* key, double x, double y, double z)
{
    w.key(key).begin_object().key("x").value(x).key("y").value(y).key("z").value(z).end_object();
}

void colour(JsonWriter& w, const Colour& c)
{
    w.key("color").begin_object().key("r").value(c.r).key("g").value(c.g).key("b").value(c.b);
    w.key("a").value(c.a).end_object();
}

/// At (x, y, z), turned by `yaw` about z.
void pose(JsonWriter& w, double x, double y, double z, double yaw = 0)
{
    w.key("pose").begin_object();
    xyz(w, "position", x, y, z);
    w.key("orientation").begin_object().key("x").value(0.0).key("y").value(0.0).key("z").value(std::sin(yaw / 2));
    w.key("w").value(std::cos(yaw / 2)).end_object().end_object();
}

void line(JsonWriter& w, int type, double thickness, const Colour& c,
          const std::vector<std::pair<double, double>>& points)
{
    w.begin_object().key("type").value(type);
    pose(w, 0, 0, 0);
    w.key("thickness").value(thickness).key("scale_invariant").value(false).key("points").begin_array();
    for (const auto& [x, y] : points) {
        w.begin_object().key("x").value(x).key("y").value(y).key("z").value(0.0).end_object();
    }
    w.end_array();
    colour(w, c);
    w.key("colors").begin_array().end_array().key("indices").begin_array().end_array().end_object();
}

constexpr int line_loop = 1, line_list = 2; // foxglove.LinePrimitive's types

} // namespace

std::string scene_update(const swarm_msgs::WorldState& world, const swarm_msgs::Links* links, const SceneShape& shape,
                         std::uint64_t ns)
{
    const double r = shape.body_radius;
    JsonWriter w;
    w.begin_object().key("deletions").begin_array().end_array().key("entities").begin_array().begin_object();
    w.key("timestamp").begin_object().key("sec").value(ns / 1'000'000'000).key("nsec").value(ns % 1'000'000'000);
    w.end_object();
    w.key("frame_id").value("arena").key("id").value("swarm");
    w.key("lifetime").begin_object().key("sec").value(0).key("nsec").value(0).end_object();
    w.key("frame_locked").value(false).key("metadata").begin_array().end_array();

    w.key("spheres").begin_array();
    for (const auto& robot : world.robots()) {
        w.begin_object();
        pose(w, robot.pose().x(), robot.pose().y(), r);
        xyz(w, "size", 2 * r, 2 * r, 2 * r);
        colour(w, colour_of(robot.alive(), robot.behaviour()));
        w.end_object();
    }
    w.end_array();

    w.key("arrows").begin_array(); // headings
    for (const auto& robot : world.robots()) {
        w.begin_object();
        pose(w, robot.pose().x(), robot.pose().y(), 2 * r, robot.pose().theta());
        w.key("shaft_length").value(1.5 * r).key("shaft_diameter").value(0.3 * r);
        w.key("head_length").value(0.8 * r).key("head_diameter").value(0.8 * r);
        colour(w, {0.1, 0.1, 0.1});
        w.end_object();
    }
    w.end_array();

    w.key("texts").begin_array();
    for (const auto& robot : world.robots()) {
        w.begin_object();
        pose(w, robot.pose().x() + r, robot.pose().y() + r, 3 * r);
        w.key("billboard").value(true).key("font_size").value(14.0).key("scale_invariant").value(true);
        colour(w, {0.2, 0.2, 0.2});
        w.key("text").value(std::to_string(robot.id())).end_object();
    }
    w.end_array();

    const auto& fire = world.fire();
    w.key("cylinders").begin_array().begin_object();
    pose(w, fire.x(), fire.y(), 0.002);
    xyz(w, "size", 2 * fire.radius(), 2 * fire.radius(), 0.004);
    w.key("bottom_scale").value(1.0).key("top_scale").value(1.0);
    colour(w, fire.burning() ? Colour{0.13, 0.13, 0.13} : Colour{0.73, 0.73, 0.73});
    w.end_object().end_array();

    w.key("lines").begin_array();
    if (shape.half_side) {
        const double h = *shape.half_side;
        line(w, line_loop, 0.01, {0.2, 0.2, 0.2}, {{-h, -h}, {h, -h}, {h, h}, {-h, h}});
    }
    if (links != nullptr) {
        std::map<std::uint32_t, std::pair<double, double>> at;
        for (const auto& robot : world.robots())
            at[robot.id()] = {robot.pose().x(), robot.pose().y()};
        std::vector<std::pair<double, double>> points;
        for (const auto& robot : links->adjacency())
            for (const auto n : robot.neighbours())
                if (robot.robot_id() < n && at.contains(robot.robot_id()) && at.contains(n)) {
                    points.push_back(at[robot.robot_id()]);
                    points.push_back(at[n]);
                }
        line(w, line_list, 0.004, {0.09, 0.75, 0.81, 0.6}, points);
    }
    w.end_array();
    for (const char* empty : {"cubes", "triangles", "models"})
        w.key(empty).begin_array().end_array();
    w.end_object().end_array().end_object();
    return w.str();
}

std::string chain_heads(std::uint64_t tick, const std::map<std::uint32_t, std::uint64_t>& heights, std::size_t robots)
{
    JsonWriter w;
    w.begin_object().key("tick").value(tick).key("heights").begin_array();
    for (std::uint32_t id = 0; id < robots; ++id) {
        const auto it = heights.find(id);
        w.value(it == heights.end() ? std::int64_t{-1} : static_cast<std::int64_t>(it->second));
    }
    w.end_array().end_object();
    return w.str();
}

// Enough of Foxglove's own schemas for a client to list the fields; the panels go by the name.
const char* const scene_update_schema =
    R"({"title":"foxglove.SceneUpdate","type":"object","properties":{"deletions":{"type":"array"},"entities":{"type":"array"}}})";
const char* const chain_heads_schema =
    R"({"title":"swarm.ChainHeads","type":"object","properties":{"tick":{"type":"integer"},"heights":{"type":"array","items":{"type":"integer"}}}})";

} // namespace swarm::monitor
