#include "session_files.h"

#include <cstdint>
#include <limits>

#include "core/json_fields.h"
#include "io/io_error.h"

namespace augmap {

void writeSessionFile(const std::filesystem::path& file, Session session, const SourceSpec& spec,
                      double stamp, const nlohmann::json& view_settings) {
    session.settings = {{"source", sourceSpecToJson(spec)}, {"stamp", stamp}};
    if (!view_settings.empty()) session.settings["view"] = view_settings;
    saveSession(file, session);
}

SessionFile readSessionFile(const std::filesystem::path& file, const SourceSpec& base) {
    namespace jf = json_fields;
    SessionFile f;
    f.session = loadSession(file);
    const nlohmann::json& settings = f.session.settings;
    // The settings, read with the engine's typed JSON reader: a bad field is an IoError naming
    // the file and the field ("/settings/source/kind").
    const jf::Source source{file.string(), &IoError::raise};
    const jf::Where sw = jf::Where{source, ""} / "settings";
    const nlohmann::json* spec = jf::find(settings, sw, "source");
    if (!spec) jf::fail(sw / "source", "is missing: the session does not say what to map");
    f.spec = base;
    f.spec.resume.reset();
    sourceSpecFromJson(*spec, f.spec, sw / "source");
    const auto& traj = f.session.trajectory;
    const nlohmann::json* stamp = jf::find(settings, sw, "stamp");
    f.stamp = stamp ? jf::number(*stamp, sw / "stamp") : traj.empty() ? 0.0 : traj.back().stamp;
    const nlohmann::json* view = jf::find(settings, sw, "view");
    f.view_settings = view ? jf::object(*view, sw / "view") : nlohmann::json::object();
    // Files written before keepout had its own field kept it in settings.keepout: [x, y, value].
    if (const nlohmann::json* keepout = jf::find(settings, sw, "keepout");
        keepout && f.session.keepout.empty()) {
        constexpr auto kMin = std::numeric_limits<std::int64_t>::min();
        constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
        const jf::Where kw = sw / "keepout";
        const nlohmann::json& cells = jf::array(*keepout, kw);
        f.session.keepout = EditLayer(f.session.edits.resolution());
        for (std::size_t i = 0; i < cells.size(); ++i) {
            const nlohmann::json& c = jf::array(cells[i], kw[i]);
            if (c.size() != 3) jf::fail(kw[i], "must be [x, y, value]");
            f.session.keepout.set(
                {jf::integer(c[0], kw[i][0], kMin, kMax), jf::integer(c[1], kw[i][1], kMin, kMax)},
                static_cast<int>(jf::integer(c[2], kw[i][2], -100, 100)));
        }
    }
    auto resume = std::make_shared<ResumeState>();
    resume->robot_map = f.session.robot_map;
    resume->trajectory = f.session.trajectory;
    resume->stamp = f.stamp;
    f.spec.resume = std::move(resume);
    return f;
}

}  // namespace augmap
