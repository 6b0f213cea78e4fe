// The mid-sagittal figures: the tract's walls, the tongue's contours and trajectories (after the
// seed paper's Figure 6: Perrier et al. 2003, contours at the targets and surface-node paths),
// and the model at rest. Everything in mm, x towards the lips, y up.
#include <algorithm>
#include <cmath>
#include <map>

#include "Figures.h"
#include "glossa/CsvTable.h"
#include "glossa/InputError.h"
#include "glossa/biomech/SurfaceCurve.h"
#include "glossa/scores/TextGrid.h"

namespace glossa::tools {

namespace {

Points mm(const std::vector<Eigen::Vector2d>& p) {
    Points o;
    for (const auto& q : p) o.push_back({q.x() * 1e3, q.y() * 1e3});
    return o;
}

const char* kContourColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"};
const char* kLandmarkColours[] = {"#444444", "#777777", "#000000", "#aaaaaa"};  // TT, TB, TD, TR
const char* kWallColour = "#1f3a93";

struct Extent {
    Range x{1e9, -1e9}, y{1e9, -1e9};
    void include(const Points& p) {
        for (const auto& q : p) {
            x.include(q[0]);
            y.include(q[1]);
        }
    }
};

Extent tractExtent(const std::vector<TractWall>& walls, const SurfaceMotion& m) {
    Extent e;
    for (const auto& w : walls) e.include(w.points_mm);
    for (const auto& s : m.surface_mm) e.include(s);
    e.x = e.x.padded(0.04);
    e.y = e.y.padded(0.04);
    return e;
}

// A surface drawn as the area function sees it: the Catmull–Rom curve through its points.
Points smoothSurface(const Points& p) {
    std::vector<Eigen::Vector2d> q;
    for (const auto& a : p) q.emplace_back(a[0], a[1]);
    Points out;
    for (const auto& a : biomech::refinedSurface(q)) out.push_back({a.x(), a.y()});
    return out;
}

// One panel: walls, trajectories, target contours, axes, scale bar; returns the legend.
std::vector<LegendEntry> drawTract(Axes& ax, const std::vector<TractWall>& walls, const SurfaceMotion& m) {
    const Stroke wall{kWallColour, 2};
    for (const auto& w : walls) ax.line(w.points_mm, w.name == "lips" ? Stroke{kWallColour, 2, "4,2"} : wall, w.name);
    std::vector<LegendEntry> legend = {{"walls: incisors, palate, velum, pharynx, larynx", wall},
                                       {"lips (tube at rest)", {kWallColour, 2, "4,2"}}};
    for (int k = 0; k < 4; ++k) {
        Points path;
        for (const auto& s : m.surface_mm) path.push_back(s[m.landmark_points[k]]);
        const Stroke st{kLandmarkColours[k], 1.2, "", 0.9};
        ax.line(path, st, std::string(biomech::TongueSurface::kLandmarkNames[k]) + " trajectory");
        for (size_t i = 0; i < path.size(); i += 10) ax.circle(path[i][0], path[i][1], 1.3, kLandmarkColours[k]);
        legend.push_back(
            {std::string(biomech::TongueSurface::kLandmarkNames[k]) + " trajectory (dots every 10 frames)", st});
    }
    const auto targets = targetFrames(m);
    std::map<std::string, int> seen;
    for (size_t i = 0; i < targets.size(); ++i) {
        const size_t frame = targets[i].frame;
        const Points c = smoothSurface(m.surface_mm[frame]);
        const Stroke st{kContourColours[i % 7], 2};
        char when[48];
        std::snprintf(when, sizeof when, " at %.3f s", m.time_s[frame]);
        const std::string& phone = m.segments[targets[i].segment].label;
        const int repeat = seen[phone]++;  // a repeated phoneme: k, k2, … with labels side by side
        const std::string name = repeat ? phone + std::to_string(repeat + 1) : phone;
        ax.line(c, st, "contour of " + phone + when);
        const auto top = *std::max_element(c.begin(), c.end(), [](auto& p, auto& q) { return p[1] < q[1]; });
        ax.label(top[0] + 5.0 * repeat, top[1] + 2.5, name, 11, "middle", st.colour);
        legend.push_back({"contour at " + name + when, st});
    }
    ax.axes("x (mm, towards the lips)", "y (mm, up)");
    ax.scaleBar(10, "10 mm");
    return legend;
}

}  // namespace

std::vector<TractWall> tractWalls(const biomech::TongueModel& model) {
    std::vector<TractWall> w;
    for (const auto& x : model.walls) w.push_back({x.name, mm(x.points_m)});
    for (const auto& x : model.outlines) w.push_back({x.name, mm(x.points_m)});
    // The lip tube ahead of the incisors: its upper and lower edges, the opening about the
    // incisors' midpoint, the tube's length along x (Maeda's lip tube as the area function uses it).
    const auto& a = model.anatomy;
    const auto upper =
        model.landmarks.count("upper_incisor_tip") ? model.landmarks.at("upper_incisor_tip") : a.upper_wall_m.front();
    const Eigen::Vector2d mid = 0.5 * (upper + a.lower_incisor_tip_m);
    const double h = a.lips.opening_height_m / 2, L = a.lips.length_m;
    w.push_back({"lips", {{mid.x() * 1e3, (mid.y() + h) * 1e3}, {(mid.x() + L) * 1e3, (mid.y() + h) * 1e3}}});
    w.push_back({"lips", {{mid.x() * 1e3, (mid.y() - h) * 1e3}, {(mid.x() + L) * 1e3, (mid.y() - h) * 1e3}}});
    return w;
}

SurfaceMotion surfaceMotion(const std::vector<biomech::TongueFrame>& frames, const biomech::TongueSurface& surf,
                            std::vector<Interval> segments) {
    SurfaceMotion m;
    for (const auto& f : frames) {
        m.time_s.push_back(f.time_s);
        Points s;
        for (int n : surf.contour) s.push_back({f.x[n].x() * 1e3, f.x[n].y() * 1e3});
        m.surface_mm.push_back(std::move(s));
    }
    for (int k = 0; k < 4; ++k)
        m.landmark_points[k] = static_cast<int>(std::find(surf.contour.begin(), surf.contour.end(), surf.landmarks[k]) -
                                                surf.contour.begin());
    m.segments = std::move(segments);
    return m;
}

SurfaceMotion readSurfaceMotion(const std::string& path, const biomech::TongueSurface& surf,
                                std::vector<Interval> segments) {
    const CsvTable t = readCsvTable(path);
    requireHeader(t, {"time_s", "point", "x_mm", "y_mm"});
    SurfaceMotion m = surfaceMotion({}, surf, std::move(segments));
    const size_t n = surf.contour.size();
    for (size_t i = 0; i < t.rows.size(); ++i) {
        const auto& r = t.rows[i];
        if (r[1] < 0 || r[1] >= static_cast<double>(n))
            throw InputError(path, t.row_lines[i],
                             "point must be 0…" + std::to_string(n - 1) + " (the model's surface)");
        if (r[1] == 0) {
            if (!m.time_s.empty() && (m.surface_mm.back().size() != n || r[0] <= m.time_s.back()))
                throw InputError(path, t.row_lines[i],
                                 "each frame must hold points 0…" + std::to_string(n - 1) +
                                     " (the model's surface) at an increasing time");
            m.time_s.push_back(r[0]);
            m.surface_mm.emplace_back();
        }
        if (m.time_s.empty() || r[0] != m.time_s.back() || r[1] != static_cast<double>(m.surface_mm.back().size()))
            throw InputError(path, t.row_lines[i],
                             "expected point " + std::to_string(m.time_s.empty() ? 0 : m.surface_mm.back().size()) +
                                 " of the frame at this time");
        m.surface_mm.back().push_back({r[2], r[3]});
    }
    if (m.time_s.empty() || m.surface_mm.back().size() != n)
        throw InputError(path, 0, "no complete frame of " + std::to_string(n) + " surface points");
    return m;
}

std::vector<Interval> readIntervals(const std::string& textgrid) {
    std::vector<Interval> out;
    for (const auto& it : scores::readIntervalTier(textgrid).items) out.push_back({it.xmin_s, it.xmax_s, it.text});
    return out;
}

// The tongue surface's mean speed between frames k − 1 and k + 1 (mm/s; central differences).
double surfaceSpeed(const SurfaceMotion& m, size_t k) {
    const size_t a = k > 0 ? k - 1 : k, b = std::min(k + 1, m.time_s.size() - 1);
    if (b == a) return 0;
    double sum = 0;
    for (size_t p = 0; p < m.surface_mm[k].size(); ++p)
        sum += std::hypot(m.surface_mm[b][p][0] - m.surface_mm[a][p][0], m.surface_mm[b][p][1] - m.surface_mm[a][p][1]);
    return sum / m.surface_mm[k].size() / (m.time_s[b] - m.time_s[a]);
}

std::vector<TargetFrame> targetFrames(const SurfaceMotion& m) {
    std::vector<TargetFrame> out;
    for (size_t i = 0; i < m.segments.size(); ++i) {
        const auto& s = m.segments[i];
        if (s.label.empty() || s.label == "_" || m.time_s.empty()) continue;
        // The frame nearest the midpoint, unless the segment holds slower ones: its slowest.
        const double mid = 0.5 * (s.start_s + s.end_s);
        const auto it = std::lower_bound(m.time_s.begin(), m.time_s.end(), mid);
        size_t k = std::min<size_t>(it - m.time_s.begin(), m.time_s.size() - 1);
        if (k > 0 && mid - m.time_s[k - 1] < m.time_s[k] - mid) --k;
        double slowest = surfaceSpeed(m, k);
        for (size_t j = 0; j < m.time_s.size(); ++j)
            if (m.time_s[j] >= s.start_s && m.time_s[j] <= s.end_s && surfaceSpeed(m, j) < slowest) {
                slowest = surfaceSpeed(m, j);
                k = j;
            }
        out.push_back({i, k});
    }
    return out;
}

std::string tractFigureSvg(const std::vector<TractWall>& walls, const SurfaceMotion& m, const std::string& title) {
    Extent e = tractExtent(walls, m);
    const double w = 620, h = 560;
    Axes::equalAspect(e.x, e.y, w, h);
    SvgDocument doc(0, h + 90, title);
    Axes ax(doc, 70, 35, w, h, e.x, e.y);
    ax.title(title);
    const auto legend = drawTract(ax, walls, m);
    ax.legend(legend, Axes::Place::outside_right);
    doc.width_px = w + 90 + Axes::legendWidth(legend);
    return doc.str();
}

std::string compareFigureSvg(const std::vector<TractWall>& walls, const SurfaceMotion& a, const std::string& title_a,
                             const SurfaceMotion& b, const std::string& title_b) {
    Extent ea = tractExtent(walls, a), eb = tractExtent(walls, b);
    ea.x.include(eb.x.lo), ea.x.include(eb.x.hi), ea.y.include(eb.y.lo), ea.y.include(eb.y.hi);
    const double w = 520, h = 470;
    Axes::equalAspect(ea.x, ea.y, w, h);
    const size_t rows = std::max(a.segments.size(), b.segments.size()) + 6;  // the legend's entries at most
    SvgDocument doc(2 * w + 170, h + 100 + 15.0 * rows, title_a + " | " + title_b);
    Axes left(doc, 70, 35, w, h, ea.x, ea.y), right(doc, w + 150, 35, w, h, ea.x, ea.y);
    left.title(title_a);
    left.legend(drawTract(left, walls, a), Axes::Place::below);
    right.title(title_b);
    right.legend(drawTract(right, walls, b), Axes::Place::below);
    return doc.str();
}

}  // namespace glossa::tools
