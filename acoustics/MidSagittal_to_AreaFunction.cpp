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

// Step 1: the cut of one line, or false when it misses a contour. `through` (t along the line),
// when given, is a point of the inner contour on the line: it counts as a crossing even where
// rounding puts it a hair off its two segments.
bool cutLine(const SagittalGridLine& g, const MidSagittalOutline& o, Point2& in, Point2& out, double through = -1) {
    auto ti = crossings(g.inner, g.outer, o.inner);
    const auto to = crossings(g.inner, g.outer, o.outer);
    if (through >= 0) ti.push_back(through);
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

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// The line of the family between grid lines a and b (ends interpolated at s ∈ (0, 1), so are
// α and β) that passes through p, with p's parameter t along it; false when p lies outside the
// quadrilateral the two lines span. Solves cross(p − A(s), B(s) − A(s)) = 0, a quadratic in s.
bool lineThrough(const SagittalGridLine& a, const SagittalGridLine& b, Point2 p, SagittalGridLine& line, double& s,
                 double& t) {
    const double ex = b.inner.x_m - a.inner.x_m, ey = b.inner.y_m - a.inner.y_m;  // A(s) = A0 + s·E
    const double fx = a.outer.x_m - a.inner.x_m, fy = a.outer.y_m - a.inner.y_m;  // B(s) − A(s) = F + s·G
    const double gx = (b.outer.x_m - b.inner.x_m) - fx, gy = (b.outer.y_m - b.inner.y_m) - fy;
    const double hx = p.x_m - a.inner.x_m, hy = p.y_m - a.inner.y_m;
    const double qa = -cross(ex, ey, gx, gy), qb = cross(hx, hy, gx, gy) - cross(ex, ey, fx, fy),
                 qc = cross(hx, hy, fx, fy);
    double roots[2];
    int n = 0;
    if (std::abs(qa) < 1e-12 * (std::abs(qb) + 1e-30)) {
        if (qb != 0) roots[n++] = -qc / qb;
    } else {
        const double disc = qb * qb - 4 * qa * qc;
        if (disc < 0) return false;
        const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));  // the stable pair
        roots[n++] = q / qa;
        if (q != 0) roots[n++] = qc / q;
    }
    for (int i = 0; i < n; ++i) {
        s = roots[i];
        if (!(s > 0 && s < 1)) continue;
        const double dx = fx + s * gx, dy = fy + s * gy, len2 = dx * dx + dy * dy;
        t = ((hx - s * ex) * dx + (hy - s * ey) * dy) / len2;
        if (t < 0 || t > 1) continue;
        line.inner = lerp(a.inner, b.inner, s);
        line.outer = lerp(a.outer, b.outer, s);
        line.alpha = a.alpha + s * (b.alpha - a.alpha);
        line.beta = a.beta + s * (b.beta - a.beta);
        return true;
    }
    return false;
}

struct Cut {
    SagittalCut cut;
    double alpha, beta;
};

// Steps 1 (and the cuts between grid lines): each grid line's cut, and between two consecutive
// lines a cut through every inner-contour point they enclose, along the line of the family
// they span — the points of the tongue's surface curve, where contact acts, so that a surface
// that meets the wall between grid lines closes the tract there, and only there.
std::vector<Cut> cutOutline(const SagittalGrid& grid, const MidSagittalOutline& o) {
    std::vector<Cut> cuts;
    for (size_t k = 0; k < grid.lines.size(); ++k) {
        const SagittalGridLine& g = grid.lines[k];
        Cut c{{static_cast<int>(k), {}, {}, 0, 0, 0}, g.alpha, g.beta};
        const bool on_line = cutLine(g, o, c.cut.inner, c.cut.outer);
        if (on_line) cuts.push_back(c);
        if (k + 1 == grid.lines.size() || !on_line) continue;
        std::vector<Cut> between;
        for (const Point2& p : o.inner) {
            SagittalGridLine line;
            double s = 0, t = 0;
            if (!lineThrough(g, grid.lines[k + 1], p, line, s, t)) continue;
            Cut b{{static_cast<int>(k), {}, {}, 0, 0, s}, line.alpha, line.beta};
            if (cutLine(line, o, b.cut.inner, b.cut.outer, t)) between.push_back(b);
        }
        std::sort(between.begin(), between.end(),
                  [](const Cut& a, const Cut& b) { return a.cut.fraction < b.cut.fraction; });
        cuts.insert(cuts.end(), between.begin(), between.end());
    }
    return cuts;
}

}  // namespace

AreaFunction midSagittalToAreaFunction(const SagittalGrid& grid, const MidSagittalOutline& outline, const LipTube& lips,
                                       std::vector<SagittalCut>* cuts_out) {
    if (grid.lines.empty()) throw std::invalid_argument("the sagittal grid has no lines");
    const SagittalGridLine& first = grid.lines.front();
    std::vector<Cut> cuts{{{-1, outline.glottis_inner, outline.glottis_outer, 0, 0, 0}, first.alpha, first.beta}};
    for (const Cut& c : cutOutline(grid, outline)) cuts.push_back(c);
    const size_t n = cuts.size();
    if (std::count_if(cuts.begin(), cuts.end(), [](const Cut& c) { return c.cut.fraction == 0; }) < 2)
        throw std::invalid_argument("fewer than two grid lines cut the vocal-tract outline");
    auto mid = [&](size_t k) { return lerp(cuts[k].cut.inner, cuts[k].cut.outer, 0.5); };
    double from_glottis = 0;
    for (size_t k = 0; k < n; ++k) {  // steps 2 and 3
        SagittalCut& c = cuts[k].cut;
        if (k > 0) from_glottis += dist(mid(k - 1), mid(k));
        const Point2 a = mid(k == 0 ? 0 : k - 1), b = mid(k + 1 == n ? k : k + 1);
        const double mx = b.x_m - a.x_m, my = b.y_m - a.y_m;
        const double cx = c.outer.x_m - c.inner.x_m, cy = c.outer.y_m - c.inner.y_m;
        const double d = std::hypot(cx, cy), m = std::hypot(mx, my);
        const double sine = (d > 0 && m > 0) ? std::abs(cx * my - cy * mx) / (d * m) : 1.0;
        c.width_m = d * std::max(sine, 0.5);  // a cut never counts less than half its length
        const double w_cm = c.width_m * 100;
        c.area_m2 = grid.larynx_length_m > 0 && from_glottis <= grid.larynx_length_m
                        ? grid.larynx_alpha * std::pow(w_cm, grid.larynx_beta) * 1e-4
                        : grid.area_scale * cuts[k].alpha * std::pow(w_cm, cuts[k].beta) * 1e-4;
    }
    AreaFunction af;
    for (size_t k = 0; k + 1 < n; ++k) {  // step 4
        const double half = 0.5 * dist(mid(k), mid(k + 1));
        if (half <= 0) continue;
        af.length_m.insert(af.length_m.end(), {half, half});
        af.area_m2.insert(af.area_m2.end(), {cuts[k].cut.area_m2, cuts[k + 1].cut.area_m2});
    }
    if (af.length_m.empty()) throw std::invalid_argument("the vocal-tract outline has zero length");
    af.length_m.insert(af.length_m.end(), {0.5 * lips.length_m, 0.5 * lips.length_m});  // step 5
    af.area_m2.insert(af.area_m2.end(), {lips.area_m2(), lips.area_m2()});
    if (cuts_out) {
        cuts_out->clear();
        for (const Cut& c : cuts) cuts_out->push_back(c.cut);
    }
    return af;
}

}  // namespace glossa::acoustics
