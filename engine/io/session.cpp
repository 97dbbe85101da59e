#include "io/session.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "grid_fields.h"  // internal to engine/io
#include "io/atomic_file.h"
#include "merge/merge_rule.h"

namespace augmap {

namespace fs = std::filesystem;
using nlohmann::json;
namespace jf = json_fields;

namespace {

constexpr const char* kFormatTag = "augmap-session";
constexpr const char* kGridEncoding = "zlib+base64";
constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64Encode(const unsigned char* data, std::size_t n) {
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    for (std::size_t i = 0; i < n; i += 3) {
        const std::uint32_t b0 = data[i];
        const std::uint32_t b1 = i + 1 < n ? data[i + 1] : 0u;
        const std::uint32_t b2 = i + 2 < n ? data[i + 2] : 0u;
        const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
        out += kBase64[(v >> 18) & 63];
        out += kBase64[(v >> 12) & 63];
        out += i + 1 < n ? kBase64[(v >> 6) & 63] : '=';
        out += i + 2 < n ? kBase64[v & 63] : '=';
    }
    return out;
}

// Decodes strict base64 (padding required, no white space); false on any bad character.
bool base64Decode(std::string_view s, std::string& out) {
    std::array<int, 256> value{};
    value.fill(-1);
    for (int i = 0; i < 64; ++i) value[static_cast<unsigned char>(kBase64[i])] = i;
    if (s.size() % 4 != 0) return false;
    out.clear();
    out.reserve(s.size() / 4 * 3);
    for (std::size_t i = 0; i < s.size(); i += 4) {
        int v[4];
        int pad = 0;
        for (int k = 0; k < 4; ++k) {
            const char c = s[i + static_cast<std::size_t>(k)];
            if (c == '=' && i + 4 == s.size() && k >= 2) {
                v[k] = 0;
                ++pad;
                continue;
            }
            if (pad) return false;  // data after padding
            v[k] = value[static_cast<unsigned char>(c)];
            if (v[k] < 0) return false;
        }
        const auto triple =
            (static_cast<std::uint32_t>(v[0]) << 18) | (static_cast<std::uint32_t>(v[1]) << 12) |
            (static_cast<std::uint32_t>(v[2]) << 6) | static_cast<std::uint32_t>(v[3]);
        out += static_cast<char>((triple >> 16) & 0xff);
        if (pad < 2) out += static_cast<char>((triple >> 8) & 0xff);
        if (pad < 1) out += static_cast<char>(triple & 0xff);
    }
    return true;
}

std::uint32_t crcOf(const std::vector<std::int8_t>& data) {
    uLong crc = crc32(0L, Z_NULL, 0);
    const auto* p = reinterpret_cast<const Bytef*>(data.data());
    std::size_t left = data.size();
    while (left > 0) {  // crc32 takes a uInt length
        const auto n = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
        crc = crc32(crc, p, n);
        p += n;
        left -= n;
    }
    return static_cast<std::uint32_t>(crc);
}

json gridJson(const OccupancyGrid& g) {
    const GridInfo& info = g.info();
    const auto& data = g.data();
    uLongf packed_size = compressBound(static_cast<uLong>(data.size()));
    std::vector<unsigned char> packed(packed_size);
    if (compress2(packed.data(), &packed_size, reinterpret_cast<const Bytef*>(data.data()),
                  static_cast<uLong>(data.size()), 6) != Z_OK)
        throw std::runtime_error("session: zlib compression failed");
    return {{"resolution", info.resolution}, {"origin_x", info.origin_x},
            {"origin_y", info.origin_y},     {"width", info.width},
            {"height", info.height},         {"encoding", kGridEncoding},
            {"crc32", crcOf(data)},          {"data", base64Encode(packed.data(), packed_size)}};
}

OccupancyGrid gridFromJson(const json& j, const jf::Where& where) {
    GridInfo info;
    info.resolution = jf::positive(jf::member(j, where, "resolution"), where / "resolution");
    info.origin_x = jf::number(jf::member(j, where, "origin_x"), where / "origin_x");
    info.origin_y = jf::number(jf::member(j, where, "origin_y"), where / "origin_y");
    jf::gridSize(j, where, info.width, info.height);
    jf::geometry(info, where);
    const std::uint64_t cells = info.cellCount();
    const std::string& encoding = jf::string(jf::member(j, where, "encoding"), where / "encoding");
    if (encoding != kGridEncoding)
        jf::fail(where / "encoding", "'" + encoding + "' is not " + kGridEncoding);
    const auto crc =
        static_cast<std::uint32_t>(jf::integer(jf::member(j, where, "crc32"), where / "crc32", 0,
                                               std::numeric_limits<std::uint32_t>::max()));
    std::string packed;
    if (!base64Decode(jf::string(jf::member(j, where, "data"), where / "data"), packed))
        jf::fail(where / "data", "is not valid base64");

    OccupancyGrid grid(info, kUnknown);
    auto& data = grid.mutableData();
    uLongf size = static_cast<uLongf>(data.size());
    const int rc = uncompress(reinterpret_cast<Bytef*>(data.data()), &size,
                              reinterpret_cast<const Bytef*>(packed.data()),
                              static_cast<uLong>(packed.size()));
    if (rc == Z_BUF_ERROR)
        jf::fail(where / "data", "holds more than width x height = " + std::to_string(cells) +
                                     " cells (or is truncated)");
    if (rc != Z_OK) jf::fail(where / "data", "is not valid zlib data (corrupt or truncated)");
    if (size != data.size())
        jf::fail(where / "data", "holds " + std::to_string(size) +
                                     " cells, not width x height = " + std::to_string(cells));
    if (crcOf(data) != crc) jf::fail(where / "data", "fails its crc32 check (corrupt)");
    for (std::size_t i = 0; i < data.size(); ++i) {
        if (!isValidOccupancy(data[i])) {
            const CellIndex c = info.cellAt(i);
            jf::fail(where / "data", "cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                                         ") has value " + std::to_string(data[i]) +
                                         ", outside -1..100");
        }
    }
    grid.markAllDirty();
    return grid;
}

void checkSession(const Session& s) {
    for (std::size_t i = 0; i < s.robot_map.data().size(); ++i)
        if (!isValidOccupancy(s.robot_map.data()[i]))
            throw std::invalid_argument("session: robot map value " +
                                        std::to_string(s.robot_map.data()[i]) + " at index " +
                                        std::to_string(i) + " is outside -1..100");
    if (!s.robot_map.empty() &&
        std::abs(s.edits.resolution() - s.robot_map.info().resolution) > 1e-12)
        throw std::invalid_argument("session: edit layer resolution differs from the map's");
    if (std::abs(s.keepout.resolution() - s.edits.resolution()) > 1e-12 && !s.keepout.empty())
        throw std::invalid_argument("session: keepout resolution differs from the edit layer's");
    for (const TimedPose& p : s.trajectory)
        if (!std::isfinite(p.stamp) || !std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) ||
            !std::isfinite(p.pose.theta))
            throw std::invalid_argument("session: trajectory holds a non-finite pose");
}

}  // namespace

std::string sessionToJson(const Session& s) {
    checkSession(s);
    std::vector<std::array<std::int64_t, 3>> cells;
    cells.reserve(s.edits.size());
    for (const auto& [w, v] : s.edits.cells()) cells.push_back({w.x, w.y, v});
    std::sort(cells.begin(), cells.end());
    std::vector<std::array<std::int64_t, 2>> keepout;
    for (const auto& [w, v] : s.keepout.cells()) keepout.push_back({w.x, w.y});
    std::sort(keepout.begin(), keepout.end());
    json traj = json::array();
    for (const TimedPose& p : s.trajectory)
        traj.push_back({p.stamp, p.pose.x, p.pose.y, p.pose.theta});
    const json doc = {{"format", kFormatTag},
                      {"version", kSessionFormatVersion},
                      {"robot_map", gridJson(s.robot_map)},
                      {"edits", {{"resolution", s.edits.resolution()}, {"cells", cells}}},
                      {"trajectory", std::move(traj)},
                      {"keepout", {{"cells", keepout}}},
                      {"settings", s.settings}};
    return doc.dump() + "\n";
}

Session sessionFromJson(std::string_view text, const fs::path& source) {
    const jf::Source src{source.string(), &IoError::raise};
    const json doc = jf::parse(text, src);
    const jf::Where root{src, ""};
    jf::object(doc, root);
    const auto format = doc.find("format");
    if (format == doc.end() || !format->is_string() || *format != kFormatTag)
        jf::fail(root, "is not an augmap session (format must be \"augmap-session\")");
    const std::int64_t version = jf::integer(jf::member(doc, root, "version"), root / "version", 1,
                                             std::numeric_limits<int>::max());
    if (version > kSessionFormatVersion)
        jf::fail(root / "version", std::to_string(version) +
                                       " is newer than this augmap reads (up to " +
                                       std::to_string(kSessionFormatVersion) + ")");
    Session s;
    s.robot_map = gridFromJson(jf::member(doc, root, "robot_map"), root / "robot_map");

    const jf::Where ew = root / "edits";
    const json& edits = jf::member(doc, root, "edits");
    const double res = jf::positive(jf::member(edits, ew, "resolution"), ew / "resolution");
    if (!s.robot_map.empty() && std::abs(res - s.robot_map.info().resolution) > 1e-12)
        jf::fail(ew / "resolution", "differs from /robot_map/resolution");
    s.edits = EditLayer(res);
    const jf::Where cw = ew / "cells";
    const json& cells = jf::array(jf::member(edits, ew, "cells"), cw);
    // Any world-lattice cell may hold an edit: placing one on a grid saturates (GridInfo), so
    // even cells no grid can reach are kept, never cast out of range.
    constexpr auto kMin = std::numeric_limits<std::int64_t>::min();
    constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const jf::Where at = cw[i];
        const json& c = jf::array(cells[i], at);
        if (c.size() != 3) jf::fail(at, "must be [x, y, value]");
        const WorldCell wc{jf::integer(c[0], at[0], kMin, kMax),
                           jf::integer(c[1], at[1], kMin, kMax)};
        const auto v = jf::integer(c[2], at[2], -100, 100);
        if (v != kEditOccupied && v != kEditFree && v != kEditUnknown)
            jf::fail(at[2], "must be 100, -100 or -1 (forced unknown)");
        if (s.edits.get(wc) != kEditNone) jf::fail(at, "repeats an earlier cell");
        s.edits.set(wc, static_cast<int>(v));
    }

    s.keepout = EditLayer(res);
    if (const auto k = doc.find("keepout"); k != doc.end()) {
        const jf::Where kw = root / "keepout" / "cells";
        const json& zone =
            jf::array(jf::member(jf::object(*k, root / "keepout"), root / "keepout", "cells"), kw);
        for (std::size_t i = 0; i < zone.size(); ++i) {
            const json& c = jf::array(zone[i], kw[i]);
            if (c.size() != 2) jf::fail(kw[i], "must be [x, y]");
            s.keepout.set(
                {jf::integer(c[0], kw[i][0], kMin, kMax), jf::integer(c[1], kw[i][1], kMin, kMax)},
                kEditOccupied);
        }
    }

    const jf::Where tw = root / "trajectory";
    const json& traj = jf::array(jf::member(doc, root, "trajectory"), tw);
    s.trajectory.reserve(traj.size());
    for (std::size_t i = 0; i < traj.size(); ++i) {
        const jf::Where at = tw[i];
        const json& p = jf::array(traj[i], at);
        if (p.size() != 4) jf::fail(at, "must be [t, x, y, theta]");
        s.trajectory.push_back(
            {jf::number(p[0], at[0]),
             {jf::number(p[1], at[1]), jf::number(p[2], at[2]), jf::number(p[3], at[3])}});
    }

    s.settings = jf::object(jf::member(doc, root, "settings"), root / "settings");
    return s;
}

void saveSession(const fs::path& file, const Session& session) {
    writeFileAtomic(file, sessionToJson(session));
}

Session loadSession(const fs::path& file) {
    return sessionFromJson(readFileBytes(file), file);
}

}  // namespace augmap
