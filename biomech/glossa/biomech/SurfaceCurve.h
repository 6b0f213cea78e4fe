// SurfaceCurve: the tongue's surface between its nodes — the centripetal Catmull–Rom curve through
// the surface nodes (Yuksel, Schaefer & Keyser 2011: α = ½, no cusps or self-intersections
// within an edge). The mesh's surface edges are 5–18 mm chords of a curved tongue: straight
// chords would widen the tract by up to ≈ 1 mm mid-edge, and the curve bulges by as much beyond
// them. One curve for everything that reads the surface: the area function (synth::VocalTract),
// the figures, and wall contact with `--contact curve` (WallContact), which then stops the
// surface that shapes the sound.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace glossa::biomech {

// Curve points per edge, the edge's first node included (the curve is sampled at its nodes and at
// 1/4, 1/2, 3/4 of each edge's knot interval).
constexpr int kCurvePointsPerEdge = 4;

// The point at fraction k/per_edge of the knot interval P1 → P2 of a centripetal Catmull–Rom
// segment (Barry–Goldman pyramid, Yuksel et al. 2011, Eq. 2 with knots tᵢ₊₁ = tᵢ + |Pᵢ₊₁ − Pᵢ|^½).
// A template so that contact can differentiate it (Eigen's AutoDiff); P0 and P3 are the
// neighbours, mirrored at an open end (edgeControls).
template <class T>
Eigen::Matrix<T, 2, 1> catmullRomPoint(const std::array<Eigen::Matrix<T, 2, 1>, 4>& P, int k, int per_edge) {
    using std::sqrt;
    auto knot = [](const Eigen::Matrix<T, 2, 1>& a, const Eigen::Matrix<T, 2, 1>& b) {
        const Eigen::Matrix<T, 2, 1> d = b - a;
        return T(sqrt(sqrt(d.x() * d.x() + d.y() * d.y())));
    };
    const T t1 = knot(P[0], P[1]), t2 = t1 + knot(P[1], P[2]), t3 = t2 + knot(P[2], P[3]);
    const T t = t1 + (t2 - t1) * double(k) / double(per_edge);
    const Eigen::Matrix<T, 2, 1> A1 = ((t1 - t) * P[0] + t * P[1]) / t1,
                                 A2 = ((t2 - t) * P[1] + (t - t1) * P[2]) / (t2 - t1),
                                 A3 = ((t3 - t) * P[2] + (t - t2) * P[3]) / (t3 - t2);
    const Eigen::Matrix<T, 2, 1> B1 = ((t2 - t) * A1 + t * A2) / t2, B2 = ((t3 - t) * A2 + (t - t1) * A3) / (t3 - t1);
    return ((t2 - t) * B1 + (t - t1) * B2) / (t2 - t1);
}

// The control points of edge i (points i → i + 1) of a curve through n ≥ 2 points, as indices
// into the points; −1 marks an end's mirror point (P0 = 2·P1 − P2 before the first, P3 = 2·P2 − P1
// after the last).
inline std::array<int, 4> edgeControls(int i, int n) { return {i > 0 ? i - 1 : -1, i, i + 1, i + 2 < n ? i + 2 : -1}; }

// The four control points of an edge from a point lookup (mirrors filled in).
template <class T, class Lookup>
std::array<Eigen::Matrix<T, 2, 1>, 4> edgePoints(const std::array<int, 4>& c, Lookup point) {
    std::array<Eigen::Matrix<T, 2, 1>, 4> P;
    P[1] = point(c[1]);
    P[2] = point(c[2]);
    P[0] = c[0] >= 0 ? point(c[0]) : Eigen::Matrix<T, 2, 1>(T(2) * P[1] - P[2]);
    P[3] = c[3] >= 0 ? point(c[3]) : Eigen::Matrix<T, 2, 1>(T(2) * P[2] - P[1]);
    return P;
}

// The curve through the points: per_edge points per edge (its first node included) and the last
// point.
std::vector<Eigen::Vector2d> refinedSurface(const std::vector<Eigen::Vector2d>& points,
                                            int per_edge = kCurvePointsPerEdge);

}  // namespace glossa::biomech
