#pragma once

#include <deque>
#include <map>
#include <optional>
#include <string>

#include "core/pose2d.h"

namespace augmap {

// A small planar tf buffer: a tree of frames, each linked to its parent by a static transform
// or by a history of stamped ones, looked up at a time by interpolating the stamped links
// (ROS's tf2 for 2D mapping, without ROS).
class TfBuffer {
public:
    // Stamped links keep `history_seconds` of sensor time behind their newest entry.
    explicit TfBuffer(double history_seconds = 30.0) : m_history(history_seconds) {}

    // Sets `child` in `parent`: for all time (static) or at `stamp`. A frame has one parent; a
    // new parent replaces the old link. Stamps older than the link's newest are inserted in order.
    void set(const std::string& parent, const std::string& child, double stamp, const Pose2D& pose,
             bool is_static);
    // Forgets the link of `child` to its parent.
    void erase(const std::string& child) { m_links.erase(child); }
    // True if `child` has a link to a parent (static or stamped) of either kind.
    bool hasLink(const std::string& child) const { return m_links.count(child) > 0; }

    enum class Lookup { Ok, NotYet, TooOld, NoChain };
    struct Result {
        Lookup status = Lookup::NoChain;
        Pose2D pose;  // `child` in `parent` when status is Ok
    };
    // The pose of `child` in `parent` at `stamp`, composing the links from child up to parent.
    // NotYet: a stamped link on the way has nothing at or after `stamp` yet; TooOld: `stamp` is
    // before what a link keeps; NoChain: parent is not an ancestor of child.
    Result lookup(const std::string& parent, const std::string& child, double stamp) const;

private:
    struct Link {
        std::string parent;
        bool is_static = false;
        Pose2D fixed;
        std::deque<std::pair<double, Pose2D>> history;  // by stamp
    };
    double m_history;
    std::map<std::string, Link> m_links;  // by child frame
};

}  // namespace augmap
