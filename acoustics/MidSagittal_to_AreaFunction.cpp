#include "glossa/acoustics/MidSagittal_to_AreaFunction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace glossa::acoustics {

namespace {

Point2 lerp(Point2 a, Point2 b, double t) { return {a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)}; }
double dist(Point2 a, Point2 b) { return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m); }

// Parameters t ∈ [0, 1] along p→q where the polyline crosses the segment.
std::vector<double> crossings(Point2 p, Point2 q, const Polyline& line) {
    std::vector<double> ts;
    const double rx = q.x_m - p.x_m, ry = q.y_m - p.y_m;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        const Point2 a = line[i], b = line[i + 1];
        const double sx = b.x_m - a.x_m, sy = b.y_m - a.y_m;
        const double den = rx * sy - ry * sx;
        if (std::abs(den) < 1e-18) continue;  // parallel
        const double ax = a.x_m - p.x_m, ay = a.y_m - p.y_m;
        const double t = (ax * sy - ay * sx) / den, u = (ax * ry - ay * rx) / den;
        const bool last = i + 2 == line.size();
        if (t >= 0 && t <= 1 && u >= 0 && (u < 1 || (last && u <= 1))) ts.push_back(t);
    }
    return ts;
}

// Step 1: the cut of one grid line, or false when it misses a contour.
bool cutLine(const SagittalGridLine& g, const MidSagittalOutline& o, Point2& in, Point2& out) {
    const auto ti = crossings(g.inner, g.outer, o.inner), to = crossings(g.inner, g.outer, o.outer);
    if (ti.empty() || to.empty()) return false;
    const double t_in = *std::max_element(ti.begin(), ti.end());
    double t_out = std::numeric_limits<double>::infinity();
    for (double t : to)
        if (t >= t_in) t_out = std::min(t_out, t);
    if (!std::isfinite(t_out)) t_out = t_in;  // the tongue is at (or a little behind) the wall
    in = lerp(g.inner, g.outer, t_in);
    out = lerp(g.inner, g.outer, t_out);
    return true;
}

}  // namespace

AreaFunction midSagittalToAreaFunction(const SagittalGrid& grid, const MidSagittalOutline& outline, const LipTube& lips,
                                       std::vector<SagittalCut>* cuts_out) {
    if (grid.lines.empty()) throw std::invalid_argument("the sagittal grid has no lines");
    std::vector<SagittalCut> cuts{{-1, outline.glottis_inner, outline.glottis_outer, 0, 0}};
    std::vector<const SagittalGridLine*> law{&grid.lines.front()};
    for (size_t k = 0; k < grid.lines.size(); ++k) {
        SagittalCut c;
        c.line = static_cast<int>(k);
        if (!cutLine(grid.lines[k], outline, c.inner, c.outer)) continue;
        cuts.push_back(c);
        law.push_back(&grid.lines[k]);
    }
    const size_t n = cuts.size();
    if (n < 2) throw std::invalid_argument("fewer than two grid lines cut the vocal-tract outline");
    auto mid = [&](size_t k) { return lerp(cuts[k].inner, cuts[k].outer, 0.5); };
    double from_glottis = 0;
    for (size_t k = 0; k < n; ++k) {  // steps 2 and 3
        if (k > 0) from_glottis += dist(mid(k - 1), mid(k));
        const Point2 a = mid(k == 0 ? 0 : k - 1), b = mid(k + 1 == n ? k : k + 1);
        const double mx = b.x_m - a.x_m, my = b.y_m - a.y_m;
        const double cx = cuts[k].outer.x_m - cuts[k].inner.x_m, cy = cuts[k].outer.y_m - cuts[k].inner.y_m;
        const double d = std::hypot(cx, cy), m = std::hypot(mx, my);
        const double sine = (d > 0 && m > 0) ? std::abs(cx * my - cy * mx) / (d * m) : 1.0;
        cuts[k].width_m = d * std::max(sine, 0.5);  // a cut never counts less than half its length
        const double w_cm = cuts[k].width_m * 100;
        cuts[k].area_m2 = grid.larynx_length_m > 0 && from_glottis <= grid.larynx_length_m
                              ? grid.larynx_alpha * std::pow(w_cm, grid.larynx_beta) * 1e-4
                              : grid.area_scale * law[k]->alpha * std::pow(w_cm, law[k]->beta) * 1e-4;
    }
    AreaFunction af;
    for (size_t k = 0; k + 1 < n; ++k) {  // step 4
        const double half = 0.5 * dist(mid(k), mid(k + 1));
        if (half <= 0) continue;
        af.length_m.insert(af.length_m.end(), {half, half});
        af.area_m2.insert(af.area_m2.end(), {cuts[k].area_m2, cuts[k + 1].area_m2});
    }
    if (af.length_m.empty()) throw std::invalid_argument("the vocal-tract outline has zero length");
    af.length_m.insert(af.length_m.end(), {0.5 * lips.length_m, 0.5 * lips.length_m});  // step 5
    af.area_m2.insert(af.area_m2.end(), {lips.area_m2(), lips.area_m2()});
    if (cuts_out) *cuts_out = std::move(cuts);
    return af;
}

}  // namespace glossa::acoustics
