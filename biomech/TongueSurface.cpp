#include "glossa/biomech/TongueSurface.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace glossa::biomech {

std::map<int, std::vector<int>> boundaryNeighbours(const Mesh& mesh) {
    std::map<std::pair<int, int>, int> count;
    for (const auto& q : mesh.quads)
        for (int k = 0; k < 4; ++k) ++count[std::minmax(q[k], q[(k + 1) % 4])];
    std::map<int, std::vector<int>> next;
    for (const auto& [e, n] : count)
        if (n == 1) {
            next[e.first].push_back(e.second);
            next[e.second].push_back(e.first);
        }
    return next;
}

namespace {

// The boundary nodes below the root (most posterior): the root's other boundary neighbour, and
// on while each next node is at least 1 mm lower (the face towards the pharynx); lowest first,
// without the root.
std::vector<int> posteriorBase(const Mesh& mesh, std::map<int, std::vector<int>>& next,
                               const std::vector<int>& contour) {
    std::vector<int> down{contour[0]};
    int prev = contour[1];
    for (;;) {
        const auto& nb = next[down.back()];
        const int cand = nb[0] == prev ? nb[1] : nb[0];
        if (mesh.nodes_m[cand].y() > mesh.nodes_m[down.back()].y() - 0.001) break;
        prev = down.back();
        down.push_back(cand);
    }
    return {down.rbegin(), down.rend() - 1};
}

}  // namespace

TongueSurface findTongueSurface(const Mesh& mesh) {
    const auto& X = mesh.nodes_m;
    auto next = boundaryNeighbours(mesh);
    if (next.empty()) throw std::invalid_argument("mesh has no boundary");
    int root = next.begin()->first, tip = root, top = root;
    for (const auto& [n, nb] : next) {
        if (X[n].x() < X[root].x()) root = n;
        if (X[n].x() > X[tip].x()) tip = n;
        if (X[n].y() > X[top].y()) top = n;
    }
    // Walk the boundary loop from the root both ways; keep the way that meets the top node.
    for (int first : next[root]) {
        std::vector<int> path{root, first};
        bool met_top = (first == top);
        while (path.back() != tip) {
            const auto& nb = next[path.back()];
            const int candidate = (nb[0] == path[path.size() - 2]) ? nb[1] : nb[0];
            if (candidate == root || path.size() > next.size()) break;
            path.push_back(candidate);
            met_top |= (candidate == top);
        }
        if (path.back() == tip && met_top) {
            TongueSurface s;
            s.contour = path;
            auto nearestArc = [&](double arc_m) {  // contour node nearest an arc length behind the tip
                double acc = 0;
                int best = tip;
                double best_d = 1e9;
                for (size_t i = path.size() - 1; i > 0; --i) {
                    if (std::abs(acc - arc_m) < best_d) {
                        best_d = std::abs(acc - arc_m);
                        best = path[i];
                    }
                    acc += (X[path[i]] - X[path[i - 1]]).norm();
                }
                return best;
            };
            s.landmarks = {tip, nearestArc(0.020), nearestArc(0.040), root};
            s.tract = posteriorBase(mesh, next, path);
            s.tract.insert(s.tract.end(), path.begin(), path.end());
            return s;
        }
    }
    throw std::invalid_argument("cannot find the tongue's upper contour from root to tip");
}

}  // namespace glossa::biomech
