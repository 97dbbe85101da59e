#include "sim/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "core/json_fields.h"

namespace augmap {

using nlohmann::json;

ScenarioError::ScenarioError(std::string file, std::string field, const std::string& message,
                             int line)
    : InputError(file.empty() ? std::string("scenario") : std::move(file), message, line,
                 std::move(field)) {}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;

namespace jf = json_fields;

// A JSON value with where it is, read with the typed JSON reader (core/json_fields.h): the
// scenario's shorthands (optional fields with defaults and ranges, [a, b] pairs, polygons).
class Node {
public:
    Node(const json& j, jf::Where where) : m_j(j), m_where(std::move(where)) {}

    [[noreturn]] void fail(const std::string& message, const std::string& key = {}) const {
        jf::fail(key.empty() ? m_where : m_where / key, message);
    }
    bool has(const char* key) const { return m_j.is_object() && m_j.contains(key); }

    // Rejects keys outside `allowed` (catches typos such as "z_max" for "z").
    void expectObject(std::initializer_list<std::string_view> allowed) const {
        jf::object(m_j, m_where, allowed);
    }
    Node child(const char* key) const { return {jf::member(m_j, m_where, key), m_where / key}; }
    std::optional<Node> optional(const char* key) const {
        if (!has(key)) return std::nullopt;
        return child(key);
    }
    std::vector<Node> items() const {
        const json& a = jf::array(m_j, m_where);
        std::vector<Node> out;
        for (std::size_t i = 0; i < a.size(); ++i) out.emplace_back(a[i], m_where[i]);
        return out;
    }

    double asNumber(double lo = -kInf, double hi = kInf) const {
        return jf::number(m_j, m_where, lo, hi);
    }
    double number(const char* key, double fallback, double lo = -kInf, double hi = kInf) const {
        return has(key) ? child(key).asNumber(lo, hi) : fallback;
    }
    double required(const char* key, double lo = -kInf, double hi = kInf) const {
        return child(key).asNumber(lo, hi);
    }
    // An angle given in degrees, returned in radians.
    double degrees(const char* key, double fallback_rad, double lo = -kInf,
                   double hi = kInf) const {
        return has(key) ? child(key).asNumber(lo, hi) * kDeg : fallback_rad;
    }
    int integer(const char* key, int fallback, int lo, int hi) const {
        if (!has(key)) return fallback;
        return static_cast<int>(jf::integer(m_j.at(key), m_where / key, lo, hi));
    }
    std::string string(const char* key, const std::string& fallback) const {
        return has(key) ? jf::string(m_j.at(key), m_where / key) : fallback;
    }
    bool boolean(const char* key, bool fallback) const {
        return has(key) ? jf::boolean(m_j.at(key), m_where / key) : fallback;
    }
    std::uint64_t unsignedInteger(const char* key, std::uint64_t fallback) const {
        return has(key) ? jf::unsignedInteger(m_j.at(key), m_where / key) : fallback;
    }
    // [a, b] with a <= b (lo..hi bound each).
    Eigen::Vector2d pair(double lo = -kInf, double hi = kInf) const {
        const std::vector<Node> v = items();
        if (v.size() != 2) fail("expected two numbers [a, b]");
        return {v[0].asNumber(lo, hi), v[1].asNumber(lo, hi)};
    }
    Polygon2d polygon(std::size_t min_points) const {
        Polygon2d p;
        for (const Node& n : items()) p.push_back(n.pair());
        if (p.size() < min_points)
            fail("expected at least " + std::to_string(min_points) + " points [x, y]");
        return p;
    }

private:
    const json& m_j;
    jf::Where m_where;
};

Material parseMaterial(const Node& n) {
    const std::string m = n.string("material", "opaque");
    if (m == "opaque") return Material::Opaque;
    if (m == "glass") return Material::Glass;
    n.fail("expected \"opaque\" or \"glass\"", "material");
}

// Height range "z": [z_min, z_max].
void parseHeights(const Node& n, Obstacle& o, std::optional<Eigen::Vector2d> fallback) {
    const Eigen::Vector2d z = fallback && !n.has("z") ? *fallback : n.child("z").pair(0.0, 1000.0);
    if (z.y() <= z.x()) n.fail("expected [z_min, z_max] with z_min < z_max", "z");
    o.z_min = z.x();
    o.z_max = z.y();
}

// Optional "seen_rotation_deg" / "seen_offset": the LIDAR sees the geometry turned about its
// centroid and shifted (a wall that maps skewed).
void parseSeenGeometry(const Node& n, Obstacle& o) {
    if (!n.has("seen_rotation_deg") && !n.has("seen_offset")) return;
    const double rot = n.degrees("seen_rotation_deg", 0.0, -180.0, 180.0);
    const Eigen::Vector2d shift =
        n.has("seen_offset") ? n.child("seen_offset").pair() : Eigen::Vector2d::Zero();
    o.seen_footprint = transformPolygon(o.footprint, polygonCentroid(o.footprint), rot, shift);
}

void addChecked(World& world, Obstacle o, const Node& n) {
    try {
        world.add(std::move(o));
    } catch (const std::invalid_argument& e) {
        n.fail(e.what(), "id");
    }
}

void parseWall(const Node& n, World& world) {
    n.expectObject({"id", "from", "to", "points", "thickness", "z", "material", "seen_rotation_deg",
                    "seen_offset"});
    Polygon2d line;
    if (n.has("points")) {
        if (n.has("from") || n.has("to")) n.fail("give either \"points\" or \"from\"/\"to\"");
        line = n.child("points").polygon(2);
    } else {
        line = {n.child("from").pair(), n.child("to").pair()};
    }
    const double thickness = n.number("thickness", 0.15, 0.005, 5.0);
    const std::string id = n.string("id", "");
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        Eigen::Vector2d a = line[i], b = line[i + 1];
        const double len = (b - a).norm();
        if (len < 1e-6) n.fail("wall segment of zero length", n.has("points") ? "points" : "to");
        // Extend by half the thickness at both ends so that corners close.
        const Eigen::Vector2d ext = (b - a) / len * (0.5 * thickness);
        Obstacle o;
        o.id = line.size() > 2 ? id + "." + std::to_string(i) : id;
        if (id.empty()) o.id.clear();
        o.is_wall = true;
        o.footprint = wallPolygon(a - ext, b + ext, thickness);
        parseHeights(n, o, Eigen::Vector2d(0.0, 2.5));
        o.material = parseMaterial(n);
        parseSeenGeometry(n, o);
        addChecked(world, std::move(o), n);
    }
}

void parseObstacle(const Node& n, World& world) {
    n.expectObject(
        {"id", "box", "polygon", "z", "material", "movable", "seen_rotation_deg", "seen_offset"});
    Obstacle o;
    o.id = n.string("id", "");
    if (n.has("box") == n.has("polygon")) n.fail("give exactly one of \"box\" or \"polygon\"");
    if (n.has("box")) {
        const Node b = n.child("box");
        b.expectObject({"center", "size", "yaw_deg"});
        const Eigen::Vector2d size = b.child("size").pair(0.005, 1000.0);
        o.footprint = boxPolygon(b.child("center").pair(), size, b.degrees("yaw_deg", 0.0));
    } else {
        o.footprint = n.child("polygon").polygon(3);
    }
    parseHeights(n, o, std::nullopt);
    o.material = parseMaterial(n);
    o.movable = n.boolean("movable", false);
    parseSeenGeometry(n, o);
    addChecked(world, std::move(o), n);
}

World parseWorld(const Node& n) {
    n.expectObject({"walls", "obstacles", "interior"});
    World w;
    if (auto walls = n.optional("walls"))
        for (const Node& item : walls->items()) parseWall(item, w);
    if (auto obstacles = n.optional("obstacles"))
        for (const Node& item : obstacles->items()) parseObstacle(item, w);
    if (auto interior = n.optional("interior"))
        for (const Node& item : interior->items()) w.addInterior(item.polygon(3));
    if (w.obstacles().empty()) n.fail("the world has no walls or obstacles");
    return w;
}

Pose2D parsePose(const Node& n) {
    n.expectObject({"x", "y", "theta_deg"});
    return {n.required("x"), n.required("y"), normalizeAngle(n.degrees("theta_deg", 0.0))};
}

LidarConfig parseLidar(const Node& n) {
    n.expectObject({"height", "fov_deg", "beams", "range_min", "range_max", "noise_sigma",
                    "outlier_probability", "rate_hz", "offset"});
    LidarConfig c;
    c.height = n.number("height", c.height, 0.0, 100.0);
    c.fov = n.degrees("fov_deg", c.fov, 1.0, 360.0);
    c.beams = n.integer("beams", c.beams, 1, 100000);
    c.range_min = n.number("range_min", c.range_min, 0.0, 1000.0);
    c.range_max = n.number("range_max", c.range_max, 0.1, 1000.0);
    if (c.range_max <= c.range_min) n.fail("must exceed range_min", "range_max");
    c.noise_sigma = n.number("noise_sigma", c.noise_sigma, 0.0, 10.0);
    c.outlier_probability = n.number("outlier_probability", c.outlier_probability, 0.0, 1.0);
    c.rate_hz = n.number("rate_hz", c.rate_hz, 0.1, 1000.0);
    if (auto off = n.optional("offset")) c.offset = parsePose(*off);
    return c;
}

OdometryConfig parseOdometry(const Node& n) {
    n.expectObject({"rate_hz", "translation_noise", "rotation_noise",
                    "rotation_per_translation_noise", "translation_bias", "rotation_bias",
                    "heading_drift"});
    OdometryConfig c;
    c.rate_hz = n.number("rate_hz", c.rate_hz, 0.1, 1000.0);
    c.translation_noise = n.number("translation_noise", c.translation_noise, 0.0, 1.0);
    c.rotation_noise = n.number("rotation_noise", c.rotation_noise, 0.0, 1.0);
    c.rotation_per_translation_noise =
        n.number("rotation_per_translation_noise", c.rotation_per_translation_noise, 0.0, 1.0);
    c.translation_bias = n.number("translation_bias", c.translation_bias, -0.5, 0.5);
    c.rotation_bias = n.number("rotation_bias", c.rotation_bias, -0.5, 0.5);
    c.heading_drift = n.number("heading_drift", c.heading_drift, -1.0, 1.0);
    return c;
}

ImuConfig parseImu(const Node& n) {
    n.expectObject({"enabled", "rate_hz", "noise_sigma", "bias"});
    ImuConfig c;
    c.enabled = n.boolean("enabled", c.enabled);
    c.rate_hz = n.number("rate_hz", c.rate_hz, 0.1, 10000.0);
    c.noise_sigma = n.number("noise_sigma", c.noise_sigma, 0.0, 10.0);
    c.bias = n.number("bias", c.bias, -10.0, 10.0);
    return c;
}

TourConfig parseTour(const Node& n) {
    n.expectObject({"start", "waypoints", "max_linear_speed", "max_angular_speed_deg",
                    "waypoint_tolerance", "max_duration"});
    TourConfig c;
    c.start = parsePose(n.child("start"));
    c.waypoints = n.child("waypoints").polygon(1);
    c.max_linear_speed = n.number("max_linear_speed", c.max_linear_speed, 0.01, 10.0);
    c.max_angular_speed = n.degrees("max_angular_speed_deg", c.max_angular_speed, 1.0, 720.0);
    c.waypoint_tolerance = n.number("waypoint_tolerance", c.waypoint_tolerance, 0.001, 5.0);
    c.max_duration = n.number("max_duration", c.max_duration, 1.0, 1e6);
    return c;
}

void parseEvent(const Node& n, Scenario& s) {
    const std::string type = n.string("type", "");
    if (type == "slip") {
        n.expectObject({"type", "t0", "t1", "angular_velocity_deg"});
        SlipEvent e;
        e.t0 = n.required("t0", 0.0);
        e.t1 = n.required("t1", 0.0);
        if (e.t1 <= e.t0) n.fail("must be later than t0", "t1");
        e.angular_velocity = n.child("angular_velocity_deg").asNumber(-720.0, 720.0) * kDeg;
        s.slips.push_back(e);
        return;
    }
    if (type != "move" && type != "remove")
        n.fail("expected \"slip\", \"move\" or \"remove\"", "type");
    if (type == "move")
        n.expectObject({"type", "t", "obstacle", "to", "rotate_deg"});
    else
        n.expectObject({"type", "t", "obstacle"});
    MoveEvent e;
    e.t = n.required("t", 0.0);
    e.obstacle = n.string("obstacle", "");
    const Obstacle* o = s.world.find(e.obstacle);
    if (!o) n.fail("no obstacle with this id in the world", "obstacle");
    if (!o->movable) n.fail("obstacle is not movable (set \"movable\": true)", "obstacle");
    e.remove = type == "remove";
    if (!e.remove) {
        e.to = n.child("to").pair();
        e.rotate = n.degrees("rotate_deg", 0.0);
    }
    s.moves.push_back(e);
}

}  // namespace

Scenario parseScenario(const json& doc, const std::string& file) {
    const jf::Source source{file.empty() ? std::string("scenario") : file,
                            &jf::raiseAs<ScenarioError>};
    const Node root(doc, {source, ""});
    root.expectObject({"name", "description", "seed", "robot", "ground_truth", "world", "lidar",
                       "odometry", "imu", "tour", "events"});
    Scenario s;
    s.file = file;
    s.name = root.string("name", std::filesystem::path(file).stem().string());
    s.description = root.string("description", "");
    s.seed = root.unsignedInteger("seed", s.seed);
    if (auto robot = root.optional("robot")) {
        robot->expectObject({"height"});
        s.robot_height = robot->number("height", s.robot_height, 0.01, 100.0);
    }
    if (auto gt = root.optional("ground_truth")) {
        gt->expectObject({"resolution"});
        s.ground_truth_resolution = gt->number("resolution", s.ground_truth_resolution, 0.005, 5.0);
    }
    s.world = parseWorld(root.child("world"));
    if (auto n = root.optional("lidar")) s.lidar = parseLidar(*n);
    if (auto n = root.optional("odometry")) s.odometry = parseOdometry(*n);
    if (auto n = root.optional("imu")) s.imu = parseImu(*n);
    s.tour = parseTour(root.child("tour"));
    if (auto events = root.optional("events"))
        for (const Node& e : events->items()) parseEvent(e, s);
    return s;
}

Scenario loadScenario(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ScenarioError(path, "", "cannot open scenario file");
    std::ostringstream text;
    text << in.rdbuf();
    // Syntax errors (with their line) and numbers out of range (1e400) name the file.
    return parseScenario(jf::parse(text.str(), {path, &jf::raiseAs<ScenarioError>}), path);
}

std::string findScenario(const std::string& nameOrPath,
                         const std::vector<std::string>& searchDirs) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_regular_file(nameOrPath, ec)) return nameOrPath;
    const bool bare = fs::path(nameOrPath).extension() != ".json";
    std::string searched;
    for (const std::string& dir : searchDirs) {
        const fs::path candidate = fs::path(dir) / (bare ? nameOrPath + ".json" : nameOrPath);
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
        searched += (searched.empty() ? "" : ", ") + dir;
    }
    throw ScenarioError(
        nameOrPath, "",
        "no such scenario (searched: " + (searched.empty() ? "nothing" : searched) + ")");
}

std::vector<std::string> listScenarios(const std::vector<std::string>& searchDirs) {
    namespace fs = std::filesystem;
    std::set<std::string> names;
    for (const std::string& dir : searchDirs) {
        std::error_code ec;
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
            if (it->path().extension() == ".json" && it->is_regular_file(ec))
                names.insert(it->path().stem().string());
    }
    return {names.begin(), names.end()};
}

}  // namespace augmap
