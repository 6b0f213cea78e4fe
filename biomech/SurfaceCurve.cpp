#include "glossa/biomech/SurfaceCurve.h"

namespace glossa::biomech {

std::vector<Eigen::Vector2d> refinedSurface(const std::vector<Eigen::Vector2d>& p, int per_edge) {
    std::vector<Eigen::Vector2d> out;
    const int n = static_cast<int>(p.size());
    if (n == 0) return out;
    for (int i = 0; i + 1 < n; ++i) {
        const auto P = edgePoints<double>(edgeControls(i, n), [&](int j) { return p[j]; });
        for (int k = 0; k < per_edge; ++k) out.push_back(catmullRomPoint(P, k, per_edge));
    }
    out.push_back(p.back());
    return out;
}

}  // namespace glossa::biomech
