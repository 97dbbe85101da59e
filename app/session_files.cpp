#include "session_files.h"

namespace augmap {

void writeSessionFile(const std::filesystem::path& file, Session session, const SourceSpec& spec,
                      double stamp, const nlohmann::json& view_settings) {
    session.settings = {{"source", sourceSpecToJson(spec)}, {"stamp", stamp}};
    if (!view_settings.empty()) session.settings["view"] = view_settings;
    saveSession(file, session);
}

SessionFile readSessionFile(const std::filesystem::path& file, const SourceSpec& base) {
    SessionFile f;
    f.session = loadSession(file);
    const nlohmann::json& settings = f.session.settings;
    try {
        if (!settings.contains("source"))
            throw IoError(file, "settings.source is missing: the session does not say what to map");
        f.spec = base;
        f.spec.resume.reset();
        sourceSpecFromJson(settings.at("source"), f.spec);
        const auto& traj = f.session.trajectory;
        f.stamp = settings.value("stamp", traj.empty() ? 0.0 : traj.back().stamp);
        f.view_settings = settings.value("view", nlohmann::json::object());
        if (!f.view_settings.is_object()) throw IoError(file, "settings.view must be an object");
        // Files written before keepout had its own field kept it in settings.keepout.
        if (f.session.keepout.empty() && settings.contains("keepout")) {
            f.session.keepout = EditLayer(f.session.edits.resolution());
            for (const auto& c : settings.at("keepout"))
                f.session.keepout.set({c.at(0).get<std::int64_t>(), c.at(1).get<std::int64_t>()},
                                      c.at(2).get<int>());
        }
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError(file, std::string("settings: ") + e.what());
    }
    auto resume = std::make_shared<ResumeState>();
    resume->robot_map = f.session.robot_map;
    resume->trajectory = f.session.trajectory;
    resume->stamp = f.stamp;
    f.spec.resume = std::move(resume);
    return f;
}

}  // namespace augmap
