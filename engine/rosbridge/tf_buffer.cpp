#include "rosbridge/tf_buffer.h"

#include <algorithm>

namespace augmap {

void TfBuffer::set(const std::string& parent, const std::string& child, double stamp,
                   const Pose2D& pose, bool is_static) {
    Link& link = m_links[child];
    if (link.parent != parent || link.is_static != is_static) {
        link = Link{};
        link.parent = parent;
        link.is_static = is_static;
    }
    if (is_static) {
        link.fixed = pose;
        return;
    }
    auto& h = link.history;
    if (h.empty() || stamp > h.back().first) {
        h.emplace_back(stamp, pose);
    } else {
        auto it = std::lower_bound(h.begin(), h.end(), stamp,
                                   [](const auto& e, double t) { return e.first < t; });
        if (it != h.end() && it->first == stamp)
            it->second = pose;
        else
            h.insert(it, {stamp, pose});
    }
    while (h.size() > 2 && h.front().first < h.back().first - m_history) h.pop_front();
}

TfBuffer::Result TfBuffer::lookup(const std::string& parent, const std::string& child,
                                  double stamp) const {
    Result r;
    Pose2D pose;  // child in the current frame
    std::string frame = child;
    for (int depth = 0; depth < 64; ++depth) {
        if (frame == parent) {
            r.status = Lookup::Ok;
            r.pose = pose;
            return r;
        }
        auto it = m_links.find(frame);
        if (it == m_links.end()) return r;  // NoChain
        const Link& link = it->second;
        Pose2D step;
        if (link.is_static) {
            step = link.fixed;
        } else {
            const auto& h = link.history;
            if (h.empty() || stamp > h.back().first) {
                r.status = Lookup::NotYet;
                return r;
            }
            if (stamp < h.front().first) {
                r.status = Lookup::TooOld;
                return r;
            }
            auto hi = std::lower_bound(h.begin(), h.end(), stamp,
                                       [](const auto& e, double t) { return e.first < t; });
            if (hi->first == stamp) {
                step = hi->second;
            } else {
                const auto lo = std::prev(hi);
                const double f = (stamp - lo->first) / (hi->first - lo->first);
                step = interpolate(lo->second, hi->second, f);
            }
        }
        // The first link is taken as it is (composing with the identity would round theta).
        pose = depth == 0 ? step : step.compose(pose);
        frame = link.parent;
    }
    return r;
}

}  // namespace augmap
