#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace augmap {

using Polygon2d = std::vector<Eigen::Vector2d>;

// What a surface does to a LIDAR beam.
enum class Material {
    Opaque,  // reflects: the LIDAR sees it
    Glass,   // transparent: beams pass through, yet the robot cannot
};

// A solid in the world: a closed polygon (a wall is a thin rectangle) extruded over
// [z_min, z_max] metres above the floor.
struct Obstacle {
    std::string id;
    bool is_wall = false;  // built from a wall entry (informational: display, statistics)
    Polygon2d footprint;   // true geometry, vertices in order (either orientation)
    // Geometry the LIDAR sees when it differs from the truth (e.g. a wall that maps skewed).
    std::optional<Polygon2d> seen_footprint;
    double z_min = 0.0;
    double z_max = 2.5;
    Material material = Material::Opaque;
    bool movable = false;  // furniture that comes and goes (chairs): not in the navigation map

    // True when a LIDAR scanning the horizontal plane at `height` sees this obstacle.
    bool visibleAt(double height) const {
        return material != Material::Glass && z_min <= height && height <= z_max;
    }
    // True when it blocks a robot of the given height (anything starting below its top).
    bool blocksRobot(double robot_height) const { return z_min < robot_height && z_max > 0.0; }
    // The geometry the LIDAR sees.
    const Polygon2d& seenFootprint() const { return seen_footprint ? *seen_footprint : footprint; }
};

// One edge of a visible polygon, for ray casting.
struct Segment2d {
    Eigen::Vector2d a;
    Eigen::Vector2d b;
};

// An axis-aligned box [min, max].
struct Bounds2d {
    Eigen::Vector2d min{0.0, 0.0};
    Eigen::Vector2d max{0.0, 0.0};
    bool valid() const { return max.x() > min.x() && max.y() > min.y(); }
};

// The simulated world: obstacles, and the free interior of the building (the area a
// navigation map should know as free; everything outside it is unknown).
class World {
public:
    // Adds an obstacle; its id must be unique when not empty (throws std::invalid_argument).
    void add(Obstacle o);
    const std::vector<Obstacle>& obstacles() const { return m_obstacles; }
    // The obstacle with this id, or nullptr.
    const Obstacle* find(const std::string& id) const;

    // Moves a movable obstacle so that its centroid lands at `to`, rotated by `rotate` rad
    // about it (true and seen geometry alike). Throws std::invalid_argument for an unknown id.
    void moveObstacle(const std::string& id, const Eigen::Vector2d& to, double rotate = 0.0);
    // Removes an obstacle from the world (a chair carried out). Throws for an unknown id.
    void removeObstacle(const std::string& id);

    // Interior polygons (free space of the building); empty means "bounding box of the walls".
    void addInterior(Polygon2d p) { m_interior.push_back(std::move(p)); }
    const std::vector<Polygon2d>& interior() const { return m_interior; }

    // Edges of every obstacle the LIDAR sees in the plane at `height` (seen geometry).
    std::vector<Segment2d> visibleSegments(double height) const;
    // Bounding box of all obstacles and interior polygons.
    Bounds2d bounds() const;
    // Incremented on every change, so sensors can cache derived geometry.
    std::uint64_t revision() const { return m_revision; }

private:
    // The obstacle with this id; throws std::invalid_argument when there is none.
    std::vector<Obstacle>::iterator locate(const std::string& id);

    std::vector<Obstacle> m_obstacles;
    std::vector<Polygon2d> m_interior;
    std::uint64_t m_revision = 0;
};

// A wall from `a` to `b` of the given thickness, as a rectangle centred on the segment.
Polygon2d wallPolygon(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness);
// A box of size (sx, sy) centred at `center`, rotated by `yaw` rad.
Polygon2d boxPolygon(const Eigen::Vector2d& center, const Eigen::Vector2d& size, double yaw);
// Area centroid of a simple polygon (vertex mean when degenerate).
Eigen::Vector2d polygonCentroid(const Polygon2d& p);
// The polygon rotated by `angle` rad about `pivot`, then shifted by `shift`.
Polygon2d transformPolygon(const Polygon2d& p, const Eigen::Vector2d& pivot, double angle,
                           const Eigen::Vector2d& shift);
// Distance along the ray origin + t * dir (dir unit length) to the first segment it hits
// within (0, max_range], or nullopt.
std::optional<double> castRay(const std::vector<Segment2d>& segments, const Eigen::Vector2d& origin,
                              const Eigen::Vector2d& dir, double max_range);
// True when point p lies inside the polygon (even-odd rule).
bool pointInPolygon(const Polygon2d& poly, const Eigen::Vector2d& p);

}  // namespace augmap
