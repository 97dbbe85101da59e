#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace augmap::test {

// A ring corridor (20 m x 12 m, 2 m wide), a short-range LIDAR and odometry that overstates
// distance by 3 %: along the bare corridors the walls say nothing about progress, so scan
// matching alone drifts around the ring. Pillars mark the first corridor, so the return there
// can be recognised; `overlap` metres of it are driven again at the end (a negative overlap
// stops the drive that far short of the start, on the way down the west corridor). A scenario
// document (parseScenario, or a file for the app).
inline nlohmann::json ringScenarioJson(double overlap = 7.0) {
    nlohmann::json pillars = nlohmann::json::array();
    const double xs[] = {2.6, 4.1, 4.9, 6.8, 8.0};
    int id = 0;
    for (double x : xs) {
        pillars.push_back({{"id", "p" + std::to_string(id++)},
                           {"box", {{"center", {x, 0.15}}, {"size", {0.3, 0.3}}}},
                           {"z", {0, 2}}});
        pillars.push_back({{"id", "p" + std::to_string(id++)},
                           {"box", {{"center", {x + 0.7, 1.85}}, {"size", {0.3, 0.3}}}},
                           {"z", {0, 2}}});
    }
    return {{"name", "ring"},
            {"seed", 3u},
            {"world",
             {{"interior", {{{0, 0}, {20, 0}, {20, 12}, {0, 12}}}},
              {"walls",
               {{{"id", "outer"}, {"points", {{0, 0}, {20, 0}, {20, 12}, {0, 12}, {0, 0}}}},
                {{"id", "inner"}, {"points", {{2, 2}, {18, 2}, {18, 10}, {2, 10}, {2, 2}}}}}},
              {"obstacles", pillars}}},
            {"lidar",
             {{"fov_deg", 180},
              {"beams", 181},
              {"range_min", 0.05},
              {"range_max", 4.0},
              {"noise_sigma", 0.01},
              {"rate_hz", 5}}},
            {"odometry",
             {{"rate_hz", 20},
              {"translation_noise", 0.02},
              {"rotation_noise", 0.02},
              {"rotation_per_translation_noise", 0.01},
              {"translation_bias", 0.03},
              {"rotation_bias", 0.01},
              {"heading_drift", 0.002}}},
            {"imu", {{"enabled", false}}},
            {"tour",
             {{"start", {{"x", 1.0}, {"y", 1.0}, {"theta_deg", 0}}},
              {"waypoints",
               overlap >= 0
                   ? nlohmann::json{{19, 1}, {19, 11}, {1, 11}, {1, 1}, {1.0 + overlap, 1}}
                   : nlohmann::json{{19, 1}, {19, 11}, {1, 11}, {1, 1.0 - overlap}}},
              {"max_linear_speed", 0.6},
              {"max_angular_speed_deg", 60}}}};
}

}  // namespace augmap::test
