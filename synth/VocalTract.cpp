#include "glossa/synth/VocalTract.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "glossa/biomech/TongueSurface.h"

namespace glossa::synth {

namespace {

acoustics::Point2 pt(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

// The tongue's boundary nodes below its root node (most posterior): the root's other boundary
// neighbour, and on while each next node is at least 1 mm lower (the face towards the pharynx).
std::vector<int> posteriorBase(const biomech::Mesh& mesh, const biomech::TongueSurface& s) {
    auto next = biomech::boundaryNeighbours(mesh);
    std::vector<int> down{s.contour[0]};
    int prev = s.contour[1];
    for (;;) {
        const auto& nb = next[down.back()];
        const int cand = nb[0] == prev ? nb[1] : nb[0];
        if (mesh.nodes_m[cand].y() > mesh.nodes_m[down.back()].y() - 0.001) break;
        prev = down.back();
        down.push_back(cand);
    }
    return {down.rbegin(), down.rend() - 1};  // lowest first, without the root
}

}  // namespace

// Centripetal Catmull–Rom through p (Yuksel et al. 2011: no cusps or self-intersections).
std::vector<Eigen::Vector2d> refinedSurface(const std::vector<Eigen::Vector2d>& p, int per_edge) {
    std::vector<Eigen::Vector2d> out;
    const int n = static_cast<int>(p.size());
    if (n == 0) return out;
    for (int i = 0; i + 1 < n; ++i) {
        const Eigen::Vector2d P0 = i > 0 ? p[i - 1] : 2 * p[i] - p[i + 1];
        const Eigen::Vector2d P3 = i + 2 < n ? p[i + 2] : 2 * p[i + 1] - p[i];
        const Eigen::Vector2d &P1 = p[i], &P2 = p[i + 1];
        const double t1 = std::sqrt((P1 - P0).norm()), t2 = t1 + std::sqrt((P2 - P1).norm()),
                     t3 = t2 + std::sqrt((P3 - P2).norm());
        for (int k = 0; k < per_edge; ++k) {
            const double t = t1 + (t2 - t1) * k / per_edge;
            const Eigen::Vector2d A1 = ((t1 - t) * P0 + t * P1) / t1, A2 = ((t2 - t) * P1 + (t - t1) * P2) / (t2 - t1),
                                  A3 = ((t3 - t) * P2 + (t - t2) * P3) / (t3 - t2);
            const Eigen::Vector2d B1 = ((t2 - t) * A1 + t * A2) / t2, B2 = ((t3 - t) * A2 + (t - t1) * A3) / (t3 - t1);
            out.push_back(((t2 - t) * B1 + (t - t1) * B2) / (t2 - t1));
        }
    }
    out.push_back(p.back());
    return out;
}

VocalTract::VocalTract(const biomech::TongueModel& model) {
    const biomech::SpeakerAnatomy& a = model.anatomy;
    if (a.grid.size() < 2) throw std::invalid_argument("the tongue model has no area-function grid");
    for (const auto& g : a.grid) grid_.lines.push_back({pt(g.inner_m), pt(g.outer_m), g.alpha, g.beta});
    grid_.area_scale = a.grid_area_scale;
    grid_.larynx_length_m = a.larynx_law.length_m;
    grid_.larynx_alpha = a.larynx_law.alpha;
    grid_.larynx_beta = a.larynx_law.beta;
    glottis_inner_ = pt(a.glottis_front_m);
    glottis_outer_ = pt(a.glottis_rear_m);
    for (auto it = a.laryngopharynx_m.rbegin(); it != a.laryngopharynx_m.rend(); ++it) below_tongue_.push_back(pt(*it));
    beyond_tip_ = {pt(a.lower_incisor_tip_m)};
    // The posterior wall from the glottis up: the contact wall may reach below the glottis
    // (tools/make_tongue_model.py places the glottis above the GIPSA wall's lower end).
    outer_ = {pt(a.glottis_rear_m)};
    auto it = a.upper_wall_m.rbegin();
    while (it != a.upper_wall_m.rend() && it->y() <= a.glottis_rear_m.y()) ++it;
    for (; it != a.upper_wall_m.rend(); ++it) outer_.push_back(pt(*it));
    const biomech::TongueSurface s = biomech::findTongueSurface(model.mesh);
    tongue_ = posteriorBase(model.mesh, s);
    tongue_.insert(tongue_.end(), s.contour.begin(), s.contour.end());
}

acoustics::MidSagittalOutline VocalTract::outline(const std::vector<Eigen::Vector2d>& x) const {
    acoustics::MidSagittalOutline o;
    o.glottis_inner = glottis_inner_;
    o.glottis_outer = glottis_outer_;
    o.outer = outer_;
    o.inner = below_tongue_;
    std::vector<Eigen::Vector2d> surface;
    for (int n : tongue_) surface.push_back(x[n]);
    for (const Eigen::Vector2d& p : refinedSurface(surface)) o.inner.push_back(pt(p));
    if (beyond_tip_.front().x_m > surface.back().x()) o.inner.push_back(beyond_tip_.front());
    return o;
}

acoustics::AreaFunction VocalTract::areaFunction(const std::vector<Eigen::Vector2d>& x, const LipTube& lips,
                                                 std::vector<acoustics::SagittalCut>* cuts) const {
    return acoustics::midSagittalToAreaFunction(grid_, outline(x), lips, cuts);
}

}  // namespace glossa::synth
