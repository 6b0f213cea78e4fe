#include "glossa/synth/VocalTract.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "glossa/biomech/SurfaceCurve.h"
#include "glossa/biomech/TongueSurface.h"

namespace glossa::synth {

namespace {

acoustics::Point2 pt(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

}  // namespace

VocalTract::VocalTract(const biomech::TongueModel& model) {
    const biomech::SpeakerAnatomy& a = model.anatomy;
    if (a.grid.lines.size() < 2) throw std::invalid_argument("the tongue model has no area-function grid");
    grid_ = a.grid;
    glottis_inner_ = pt(a.glottis_front_m);
    glottis_outer_ = pt(a.glottis_rear_m);
    for (auto it = a.laryngopharynx_m.rbegin(); it != a.laryngopharynx_m.rend(); ++it) below_tongue_.push_back(pt(*it));
    beyond_tip_ = {pt(a.lower_incisor_tip_m)};
    // The posterior wall from the glottis up: the contact wall may reach below the glottis
    // (biomech/data/make_tongue_model.py places the glottis above the GIPSA wall's lower end).
    outer_ = {pt(a.glottis_rear_m)};
    auto it = a.upper_wall_m.rbegin();
    while (it != a.upper_wall_m.rend() && it->y() <= a.glottis_rear_m.y()) ++it;
    for (; it != a.upper_wall_m.rend(); ++it) outer_.push_back(pt(*it));
    const biomech::TongueSurface s = biomech::findTongueSurface(model.mesh);
    tongue_ = s.tract;
}

acoustics::MidSagittalOutline VocalTract::outline(const std::vector<Eigen::Vector2d>& x) const {
    acoustics::MidSagittalOutline o;
    o.glottis_inner = glottis_inner_;
    o.glottis_outer = glottis_outer_;
    o.outer = outer_;
    o.inner = below_tongue_;
    std::vector<Eigen::Vector2d> surface;
    for (int n : tongue_) surface.push_back(x[n]);
    for (const Eigen::Vector2d& p : biomech::refinedSurface(surface)) o.inner.push_back(pt(p));
    if (beyond_tip_.front().x_m > surface.back().x()) o.inner.push_back(beyond_tip_.front());
    return o;
}

acoustics::AreaFunction VocalTract::areaFunction(const std::vector<Eigen::Vector2d>& x, const LipTube& lips,
                                                 std::vector<acoustics::SagittalCut>* cuts) const {
    return acoustics::midSagittalToAreaFunction(grid_, outline(x), lips, cuts);
}

}  // namespace glossa::synth
