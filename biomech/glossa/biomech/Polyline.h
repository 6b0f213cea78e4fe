// The point of a wall polyline nearest a given point, its arc position, and the point at an arc position: the one search that
// the stop planner, the stop measurements and the probes share (contact projects along the wall's normal field instead, WallContact.cpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace glossa::biomech {

struct PolylinePoint {
    size_t segment = 0;       // w[segment] → w[segment + 1]
    double t = 0;             // fraction along it, in [0, 1]
    double distance2 = 1e18;  // squared distance to it, m²
};

// The first nearest point (ties go to the earlier segment); w needs ≥ 2 points.
inline PolylinePoint nearestOnPolyline(const std::vector<Eigen::Vector2d>& w, const Eigen::Vector2d& p) {
    PolylinePoint best;
    for (size_t i = 0; i + 1 < w.size(); ++i) {
        const Eigen::Vector2d d = w[i + 1] - w[i];
        const double t = std::clamp((p - w[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
        const double dist = (p - (w[i] + t * d)).squaredNorm();
        if (dist < best.distance2) best = {i, t, dist};
    }
    return best;
}

// Arc length from w's first point to the point of w nearest p (a place along a wall).
inline double arcPositionOnPolyline(const std::vector<Eigen::Vector2d>& w, const Eigen::Vector2d& p) {
    const PolylinePoint near = nearestOnPolyline(w, p);
    double arc = 0;
    for (size_t i = 0; i < near.segment; ++i) arc += (w[i + 1] - w[i]).norm();
    return arc + near.t * (w[near.segment + 1] - w[near.segment]).norm();
}

// The point of w at arc length `arc` from its first point (clamped to w's ends).
inline Eigen::Vector2d pointAtArcPosition(const std::vector<Eigen::Vector2d>& w, double arc) {
    for (size_t i = 0; i + 1 < w.size(); ++i) {
        const double len = (w[i + 1] - w[i]).norm();
        if (arc <= len || i + 2 == w.size()) return w[i] + std::clamp(arc / len, 0.0, 1.0) * (w[i + 1] - w[i]);
        arc -= len;
    }
    return w.front();
}

}  // namespace glossa::biomech
