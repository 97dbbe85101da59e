#include "rosbridge/ros_messages.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace augmap::ros {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& problem) {
    throw MessageError(field + " " + problem);
}

const json& member(const json& obj, const std::string& field, const char* key) {
    if (!obj.is_object()) fail(field.empty() ? "the message" : field, "is not an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(field.empty() ? key : field + "." + key, "is missing");
    return *it;
}

const json* optionalMember(const json& obj, const char* key) {
    if (!obj.is_object()) return nullptr;
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

std::string join(const std::string& field, const char* key) {
    return field.empty() ? std::string(key) : field + "." + key;
}

// A number; null reads as NaN (rosbridge writes NaN and infinities as null).
double number(const json& v, const std::string& field) {
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number()) fail(field, "is not a number");
    return v.get<double>();
}

double numberAt(const json& obj, const std::string& field, const char* key) {
    return number(member(obj, field, key), join(field, key));
}

double optionalNumber(const json& obj, const char* key, double fallback) {
    const json* v = optionalMember(obj, key);
    return v && v->is_number() ? v->get<double>() : fallback;
}

std::int64_t integer(const json& v, const std::string& field, std::int64_t lo, std::int64_t hi) {
    if (!v.is_number()) fail(field, "is not a number");
    if (v.is_number_float()) {
        const double d = v.get<double>();
        if (!(d >= static_cast<double>(lo) && d <= static_cast<double>(hi)) || std::floor(d) != d)
            fail(field,
                 "is not a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
        return static_cast<std::int64_t>(d);
    }
    if (v.is_number_unsigned()) {
        const auto u = v.get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(hi)) fail(field, "is larger than " + std::to_string(hi));
        return static_cast<std::int64_t>(u);
    }
    const auto i = v.get<std::int64_t>();
    if (i < lo || i > hi)
        fail(field, "is not in " + std::to_string(lo) + ".." + std::to_string(hi));
    return i;
}

// Yaw of a quaternion (x, y, z, w); exact inverse of yawQuaternion for planar rotations.
double yawOf(const json& q, const std::string& field) {
    if (!q.is_object()) fail(field, "is not an object");
    // Members left out read as the identity's (a hand-written {"w": 1} is fine).
    const double x = optionalNumber(q, "x", 0.0), y = optionalNumber(q, "y", 0.0);
    const double z = optionalNumber(q, "z", 0.0), w = optionalNumber(q, "w", 1.0);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(w))
        fail(field, "is not a finite quaternion");
    if (x == 0.0 && y == 0.0) {
        if (z == 0.0 && w == 0.0) return 0.0;  // a default-constructed ROS 1 quaternion
        return normalizeAngle(2.0 * std::atan2(z, w));
    }
    return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

Json quaternionJson(double yaw) {
    return Json{{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2.0)}, {"w", std::cos(yaw / 2.0)}};
}

Json vector3Json(double x, double y, double z) {
    return Json{{"x", x}, {"y", y}, {"z", z}};
}

Json zeros(std::size_t n) {
    return Json(std::vector<double>(n, 0.0));
}

// Little-endian floats as a CBOR typed array (binary with a tag as its subtype).
Json typedFloats(const std::vector<float>& v) {
    std::vector<std::uint8_t> bytes(v.size() * sizeof(float));
    if (!v.empty()) std::memcpy(bytes.data(), v.data(), bytes.size());  // x86 / arm: little-endian
    return Json::binary(std::move(bytes), kCborTagFloat32LE);
}

template <class T>
std::vector<T> fromBytes(const std::vector<std::uint8_t>& b) {
    std::vector<T> out(b.size() / sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), b.data(), out.size() * sizeof(T));
    return out;
}

// A float array: JSON numbers / nulls, or a CBOR float32 / float64 typed array.
std::vector<float> floats(const json& v, const std::string& field) {
    if (v.is_binary()) {
        const auto& b = v.get_binary();
        if (b.has_subtype() && b.subtype() == kCborTagFloat32LE && b.size() % 4 == 0)
            return fromBytes<float>(b);
        if (b.has_subtype() && b.subtype() == kCborTagFloat64LE && b.size() % 8 == 0) {
            std::vector<float> out;
            for (double d : fromBytes<double>(b)) out.push_back(static_cast<float>(d));
            return out;
        }
        fail(field, "is a binary value that is not a float32 or float64 typed array");
    }
    if (!v.is_array()) fail(field, "is not an array");
    std::vector<float> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        out.push_back(static_cast<float>(number(v[i], field + "[" + std::to_string(i) + "]")));
    return out;
}

std::string frameOf(const json& msg, const std::string& field) {
    const json* header = optionalMember(msg, "header");
    if (!header) return {};
    const json* f = optionalMember(*header, "frame_id");
    if (!f) return {};
    if (!f->is_string()) fail(join(field, "header.frame_id"), "is not a string");
    return frameName(f->get<std::string>());
}

double stampOf(const json& msg, const std::string& field) {
    const json& header = member(msg, field, "header");
    return readTime(member(header, join(field, "header"), "stamp"), join(field, "header.stamp"));
}

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
template <class T>
void putRaw(std::vector<std::uint8_t>& out, T v) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.insert(out.end(), b, b + sizeof(T));
}

std::pair<std::int64_t, std::int64_t> splitTime(double stamp) {
    if (!std::isfinite(stamp)) return {0, 0};
    auto secs = static_cast<std::int64_t>(std::floor(stamp));
    auto nsecs = static_cast<std::int64_t>(std::llround((stamp - static_cast<double>(secs)) * 1e9));
    if (nsecs >= 1'000'000'000) {
        ++secs;
        nsecs -= 1'000'000'000;
    }
    return {secs, nsecs};
}

}  // namespace

std::string typeName(std::string_view package, std::string_view type, Style style) {
    std::string out(package);
    out += style == Style::Ros2 ? "/msg/" : "/";
    out += type;
    return out;
}

bool isType(std::string_view type, std::string_view package, std::string_view name) {
    return type == typeName(package, name, Style::Ros1) ||
           type == typeName(package, name, Style::Ros2);
}

Json timeJson(double stamp, Style style) {
    const auto [secs, nsecs] = splitTime(stamp);
    if (style == Style::Ros2) return Json{{"sec", secs}, {"nanosec", nsecs}};
    return Json{{"secs", secs}, {"nsecs", nsecs}};
}

double readTime(const json& t, const std::string& field) {
    if (t.is_number()) return t.get<double>();
    if (!t.is_object()) fail(field, "is not a time ({secs, nsecs} or {sec, nanosec})");
    const bool ros2 = t.contains("sec");
    const std::int64_t s = integer(member(t, field, ros2 ? "sec" : "secs"),
                                   join(field, ros2 ? "sec" : "secs"), -(1LL << 40), 1LL << 40);
    const std::int64_t ns = integer(member(t, field, ros2 ? "nanosec" : "nsecs"),
                                    join(field, ros2 ? "nanosec" : "nsecs"), 0, 999'999'999);
    return static_cast<double>(s) + static_cast<double>(ns) * 1e-9;
}

std::optional<Style> styleOf(const json& msg) {
    const json* header = optionalMember(msg, "header");
    if (!header) {
        // A TFMessage: the first transform's header.
        const json* tfs = optionalMember(msg, "transforms");
        if (tfs && tfs->is_array() && !tfs->empty()) return styleOf((*tfs)[0]);
        return std::nullopt;
    }
    const json* stamp = optionalMember(*header, "stamp");
    if (!stamp || !stamp->is_object()) return std::nullopt;
    if (stamp->contains("sec")) return Style::Ros2;
    if (stamp->contains("secs")) return Style::Ros1;
    return std::nullopt;
}

Json headerJson(double stamp, std::uint32_t seq, std::string_view frame, Style style) {
    Json h = Json::object();
    if (style == Style::Ros1) h["seq"] = seq;
    h["stamp"] = timeJson(stamp, style);
    h["frame_id"] = std::string(frame);
    return h;
}

Json occupancyGridJson(const OccupancyGrid& grid, double stamp, std::uint32_t seq,
                       std::string_view frame, Style style, bool typed_data) {
    const GridInfo& g = grid.info();
    Json msg = Json::object();
    msg["header"] = headerJson(stamp, seq, frame, style);
    msg["info"] = Json{{"map_load_time", timeJson(stamp, style)},
                       {"resolution", g.resolution},
                       {"width", g.width},
                       {"height", g.height},
                       {"origin",
                        {{"position", vector3Json(g.origin_x, g.origin_y, 0.0)},
                         {"orientation", quaternionJson(0.0)}}}};
    if (typed_data) {
        std::vector<std::uint8_t> bytes(grid.data().size());
        if (!bytes.empty()) std::memcpy(bytes.data(), grid.data().data(), bytes.size());
        msg["data"] = Json::binary(std::move(bytes), kCborTagInt8);
    }
    return msg;
}

std::string publishGridJsonText(std::string_view topic, const OccupancyGrid& grid, double stamp,
                                std::uint32_t seq, std::string_view frame, Style style) {
    const Json msg = occupancyGridJson(grid, stamp, seq, frame, style, false);
    std::string out = "{\"op\":\"publish\",\"topic\":" + Json(std::string(topic)).dump() +
                      ",\"msg\":{\"header\":" + msg["header"].dump() +
                      ",\"info\":" + msg["info"].dump() + ",\"data\":[";
    const auto& data = grid.data();
    out.reserve(out.size() + data.size() * 3 + 4);
    char buf[8];
    for (std::size_t i = 0; i < data.size(); ++i) {
        if (i) out += ',';
        const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<int>(data[i]));
        out.append(buf, r.ptr);
    }
    out += "]}}";
    return out;
}

std::vector<std::uint8_t> serializeOccupancyGridRos1(const OccupancyGrid& grid, double stamp,
                                                     std::uint32_t seq, std::string_view frame) {
    const GridInfo& g = grid.info();
    const auto [secs, nsecs] = splitTime(stamp);
    std::vector<std::uint8_t> out;
    out.reserve(grid.data().size() + 128 + frame.size());
    putU32(out, seq);
    putU32(out, static_cast<std::uint32_t>(secs));
    putU32(out, static_cast<std::uint32_t>(nsecs));
    putU32(out, static_cast<std::uint32_t>(frame.size()));
    out.insert(out.end(), frame.begin(), frame.end());
    putU32(out, static_cast<std::uint32_t>(secs));  // map_load_time
    putU32(out, static_cast<std::uint32_t>(nsecs));
    putRaw(out, static_cast<float>(g.resolution));
    putU32(out, static_cast<std::uint32_t>(g.width));
    putU32(out, static_cast<std::uint32_t>(g.height));
    for (double v : {g.origin_x, g.origin_y, 0.0, 0.0, 0.0, 0.0, 1.0}) putRaw(out, v);
    putU32(out, static_cast<std::uint32_t>(grid.data().size()));
    const auto* d = reinterpret_cast<const std::uint8_t*>(grid.data().data());
    out.insert(out.end(), d, d + grid.data().size());
    return out;
}

GridIn readOccupancyGrid(const json& msg, const std::vector<std::int8_t>* data) {
    const json& info = member(msg, "", "info");
    const double resolution = numberAt(info, "info", "resolution");
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        fail("info.resolution", "is not a positive number");
    const auto width = static_cast<int>(
        integer(member(info, "info", "width"), "info.width", 0, std::numeric_limits<int>::max()));
    const auto height = static_cast<int>(
        integer(member(info, "info", "height"), "info.height", 0, std::numeric_limits<int>::max()));
    const json& origin = member(info, "info", "origin");
    const json& position = member(origin, "info.origin", "position");
    GridInfo gi;
    gi.resolution = resolution;
    gi.width = width;
    gi.height = height;
    gi.origin_x = numberAt(position, "info.origin.position", "x");
    gi.origin_y = numberAt(position, "info.origin.position", "y");
    if (!std::isfinite(gi.origin_x) || !std::isfinite(gi.origin_y))
        fail("info.origin.position", "is not finite");
    GridIn in;
    if (const json* q = optionalMember(origin, "orientation"))
        in.yaw = yawOf(*q, "info.origin.orientation");
    in.frame_id = frameOf(msg, "");
    // The grid's own limits (resolution 1e-6..1e6 m, 2^24 cells a side, origin within 2^30
    // cells), as a MessageError: the OccupancyGrid constructor would throw invalid_argument,
    // which no link catches.
    if (const std::string e = gi.geometryError(); !e.empty()) fail("info", e);
    const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (static_cast<double>(width) * height > 1e9) fail("info", "describes more than 1e9 cells");
    std::vector<std::int8_t> values;
    if (data) {
        values = *data;
    } else {
        const json& d = member(msg, "", "data");
        if (d.is_binary()) {
            const auto& b = d.get_binary();
            if (b.has_subtype() && b.subtype() != kCborTagInt8 && b.subtype() != kCborTagUint8)
                fail("data", "is a typed array that is not int8");
            values.resize(b.size());
            if (!b.empty()) std::memcpy(values.data(), b.data(), b.size());
        } else {
            if (!d.is_array()) fail("data", "is not an array");
            values.reserve(d.size());
            for (std::size_t i = 0; i < d.size(); ++i)
                values.push_back(static_cast<std::int8_t>(
                    integer(d[i], "data[" + std::to_string(i) + "]", -128, 127)));
        }
    }
    if (values.size() != cells)
        fail("data", "has " + std::to_string(values.size()) + " values for " +
                         std::to_string(width) + " x " + std::to_string(height) + " cells");
    in.grid = OccupancyGrid(gi, 0);
    in.grid.mutableData() = std::move(values);
    in.grid.markAllDirty();
    return in;
}

Json laserScanJson(const LaserScan& scan, std::uint32_t seq, std::string_view frame, Style style,
                   bool typed) {
    Json msg = Json::object();
    msg["header"] = headerJson(scan.stamp, seq, frame, style);
    const double n = scan.ranges.empty() ? 0.0 : static_cast<double>(scan.ranges.size() - 1);
    msg["angle_min"] = scan.angle_min;
    msg["angle_max"] = scan.angle_min + n * scan.angle_increment;
    msg["angle_increment"] = scan.angle_increment;
    msg["time_increment"] = 0.0;
    msg["scan_time"] = 0.0;
    msg["range_min"] = scan.range_min;
    msg["range_max"] = scan.range_max;
    if (typed) {
        msg["ranges"] = typedFloats(scan.ranges);
        msg["intensities"] = typedFloats({});
    } else {
        msg["ranges"] = scan.ranges;  // NaN / inf dump as null
        msg["intensities"] = Json::array();
    }
    return msg;
}

LaserScan readLaserScan(const json& msg, std::string* frame_id) {
    LaserScan s;
    s.stamp = stampOf(msg, "");
    s.angle_min = numberAt(msg, "", "angle_min");
    s.angle_increment = numberAt(msg, "", "angle_increment");
    s.range_min = static_cast<float>(numberAt(msg, "", "range_min"));
    s.range_max = static_cast<float>(numberAt(msg, "", "range_max"));
    if (!std::isfinite(s.angle_min) || !std::isfinite(s.angle_increment))
        fail("angle_min / angle_increment", "are not finite");
    if (!std::isfinite(s.range_max) || !(s.range_max > 0.0f))
        fail("range_max", "is not a positive number");
    if (!std::isfinite(s.range_min)) s.range_min = 0.0f;
    s.ranges = floats(member(msg, "", "ranges"), "ranges");
    if (s.ranges.empty()) fail("ranges", "is empty");
    if (frame_id) *frame_id = frameOf(msg, "");
    return s;
}

Json odometryJson(const Odometry& odom, std::uint32_t seq, std::string_view parent,
                  std::string_view child, Style style) {
    Json msg = Json::object();
    msg["header"] = headerJson(odom.stamp, seq, parent, style);
    msg["child_frame_id"] = std::string(child);
    msg["pose"] = Json{{"pose",
                        {{"position", vector3Json(odom.pose.x, odom.pose.y, 0.0)},
                         {"orientation", quaternionJson(odom.pose.theta)}}},
                       {"covariance", zeros(36)}};
    msg["twist"] = Json{{"twist",
                         {{"linear", vector3Json(odom.linear_velocity, 0.0, 0.0)},
                          {"angular", vector3Json(0.0, 0.0, odom.angular_velocity)}}},
                        {"covariance", zeros(36)}};
    return msg;
}

Odometry readOdometry(const json& msg) {
    Odometry o;
    o.stamp = stampOf(msg, "");
    const json& pose = member(member(msg, "", "pose"), "pose", "pose");
    const json& p = member(pose, "pose.pose", "position");
    o.pose.x = numberAt(p, "pose.pose.position", "x");
    o.pose.y = numberAt(p, "pose.pose.position", "y");
    if (!std::isfinite(o.pose.x) || !std::isfinite(o.pose.y))
        fail("pose.pose.position", "is not finite");
    o.pose.theta = yawOf(member(pose, "pose.pose", "orientation"), "pose.pose.orientation");
    if (const json* twist = optionalMember(msg, "twist")) {
        if (const json* t = optionalMember(*twist, "twist")) {
            if (const json* lin = optionalMember(*t, "linear"))
                o.linear_velocity = optionalNumber(*lin, "x", 0.0);
            if (const json* ang = optionalMember(*t, "angular"))
                o.angular_velocity = optionalNumber(*ang, "z", 0.0);
        }
    }
    return o;
}

Json imuJson(const Imu& imu, std::uint32_t seq, std::string_view frame, Style style) {
    Json cov = zeros(9);
    cov[0] = -1.0;
    Json msg = Json::object();
    msg["header"] = headerJson(imu.stamp, seq, frame, style);
    msg["orientation"] = quaternionJson(0.0);
    msg["orientation_covariance"] = cov;
    msg["angular_velocity"] = vector3Json(0.0, 0.0, imu.yaw_rate);
    msg["angular_velocity_covariance"] = zeros(9);
    msg["linear_acceleration"] = vector3Json(0.0, 0.0, 0.0);
    msg["linear_acceleration_covariance"] = cov;
    return msg;
}

Imu readImu(const json& msg) {
    Imu i;
    i.stamp = stampOf(msg, "");
    i.yaw_rate = numberAt(member(msg, "", "angular_velocity"), "angular_velocity", "z");
    if (!std::isfinite(i.yaw_rate)) fail("angular_velocity.z", "is not finite");
    return i;
}

Json tfMessageJson(const std::vector<Transform>& transforms, Style style) {
    Json list = Json::array();
    for (const Transform& t : transforms) {
        Json e = Json::object();
        e["header"] = headerJson(t.stamp, 0, t.parent, style);
        e["child_frame_id"] = t.child;
        e["transform"] = Json{{"translation", vector3Json(t.pose.x, t.pose.y, 0.0)},
                              {"rotation", quaternionJson(t.pose.theta)}};
        list.push_back(std::move(e));
    }
    return Json{{"transforms", std::move(list)}};
}

std::vector<Transform> readTfMessage(const json& msg) {
    const json& list = member(msg, "", "transforms");
    if (!list.is_array()) fail("transforms", "is not an array");
    std::vector<Transform> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string f = "transforms[" + std::to_string(i) + "]";
        const json& e = list[i];
        Transform t;
        t.stamp = stampOf(e, f);
        t.parent = frameOf(e, f);
        const json& child = member(e, f, "child_frame_id");
        if (!child.is_string()) fail(f + ".child_frame_id", "is not a string");
        t.child = frameName(child.get<std::string>());
        const json& tr = member(e, f, "transform");
        const json& tl = member(tr, f + ".transform", "translation");
        t.pose.x = numberAt(tl, f + ".transform.translation", "x");
        t.pose.y = numberAt(tl, f + ".transform.translation", "y");
        if (!std::isfinite(t.pose.x) || !std::isfinite(t.pose.y))
            fail(f + ".transform.translation", "is not finite");
        t.pose.theta = yawOf(member(tr, f + ".transform", "rotation"), f + ".transform.rotation");
        if (t.parent.empty() || t.child.empty()) fail(f, "has an empty frame name");
        out.push_back(std::move(t));
    }
    return out;
}

std::string frameName(std::string_view name) {
    while (!name.empty() && name.front() == '/') name.remove_prefix(1);
    return std::string(name);
}

}  // namespace augmap::ros
