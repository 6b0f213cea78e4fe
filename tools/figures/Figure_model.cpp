// The tongue model at rest, drawn in mm with axes and a scale bar: the mesh, each muscle's
// macrofibres, the nodes fixed to the mandible and those on the hyoid springs, the walls and
// outlines, the landmarks and Maeda's area-function grid.
#include <map>

#include "Figures.h"

namespace glossa::tools {

namespace {

const std::map<std::string, std::string> kMuscleColour = {
    {"GGP", "#d62728"}, {"GGM", "#ff7f0e"}, {"GGA", "#e377c2"},  {"STY", "#2ca02c"}, {"HG", "#17becf"},
    {"IL", "#bcbd22"},  {"SL", "#9467bd"},  {"VERT", "#8c564b"}, {"GH", "#7f7f7f"},  {"MH", "#f7b6d2"}};

Points fibrePoints(const biomech::TongueModel& m, const biomech::Fiber& f) {
    Points p;
    for (const auto& q : f.points) {
        const auto r = m.position(q, m.mesh.nodes_m);
        p.push_back({r.x() * 1e3, r.y() * 1e3});
    }
    return p;
}

}  // namespace

std::string modelFigureSvg(const biomech::TongueModel& m) {
    const auto& x = m.mesh.nodes_m;
    Range rx{1e9, -1e9}, ry{1e9, -1e9};
    auto extend = [&](const Eigen::Vector2d& p) {
        rx.include(p.x() * 1e3);
        ry.include(p.y() * 1e3);
    };
    for (const auto& p : x) extend(p);
    for (const auto& w : tractWalls(m))
        for (const auto& p : w.points_mm) extend(Eigen::Vector2d(p[0], p[1]) * 1e-3);
    for (const auto& g : m.anatomy.grid.lines)
        extend(Eigen::Vector2d(g.inner.x_m, g.inner.y_m)), extend(Eigen::Vector2d(g.outer.x_m, g.outer.y_m));
    for (const auto& mu : m.muscles)
        for (const auto& f : mu.fibers)
            for (const auto& p : f.points) extend(m.position(p, x));
    rx = rx.padded(0.04), ry = ry.padded(0.04);
    const double w = 640, h = 640;
    Axes::equalAspect(rx, ry, w, h);
    SvgDocument doc(0, h + 90, "glossa tongue model at rest (mm; x towards the lips, y up)");
    Axes ax(doc, 70, 35, w, h, rx, ry);
    ax.title("the tongue model at rest");
    for (const auto& q : m.mesh.quads) {
        Points p;
        for (int a = 0; a < 4; ++a) p.push_back({x[q[a]].x() * 1e3, x[q[a]].y() * 1e3});
        ax.polygon(p, "#f4d9d0", {"#555", 0.5});
    }
    for (size_t g = 0; g < m.anatomy.grid.lines.size(); ++g) {  // Maeda's semi-polar grid lines
        const auto& l = m.anatomy.grid.lines[g];
        ax.line({{l.inner.x_m * 1e3, l.inner.y_m * 1e3}, {l.outer.x_m * 1e3, l.outer.y_m * 1e3}}, {"#999", 0.6},
                "grid line " + std::to_string(g + 1));
    }
    for (const auto& wl : tractWalls(m)) ax.line(wl.points_mm, {"#1f3a93", 2, wl.name == "lips" ? "4,2" : ""}, wl.name);
    for (const auto& [name, p] : m.landmarks) ax.circle(p.x() * 1e3, p.y() * 1e3, 3, "#1f3a93", name);
    std::vector<LegendEntry> legend;
    for (const auto& mu : m.muscles) {
        const auto it = kMuscleColour.find(mu.name);
        const Stroke st{it == kMuscleColour.end() ? "black" : it->second, 1.2};
        for (const auto& f : mu.fibers) ax.line(fibrePoints(m, f), st, mu.name);
        legend.push_back({mu.name + " fibres", st});
    }
    for (int n : m.fixed_nodes) ax.circle(x[n].x() * 1e3, x[n].y() * 1e3, 2.5, "black", "fixed (mandible)");
    for (int n : m.hyoid_nodes) ax.circle(x[n].x() * 1e3, x[n].y() * 1e3, 2.5, "#2ca02c", "hyoid spring");
    legend.push_back({"walls and outlines", {"#1f3a93", 2}});
    legend.push_back({"lips (tube at rest)", {"#1f3a93", 2, "4,2"}});
    legend.push_back({"area-function grid", {"#999", 0.6}});
    legend.push_back({"landmarks", {"#1f3a93", 1}, true});
    legend.push_back({"fixed nodes (mandible)", {"black", 1}, true});
    legend.push_back({"hyoid-spring nodes", {"#2ca02c", 1}, true});
    ax.axes("x (mm, towards the lips)", "y (mm, up)");
    ax.scaleBar(10, "10 mm");
    ax.legend(legend, Axes::Place::outside_right);
    doc.width_px = w + 90 + Axes::legendWidth(legend);
    return doc.str();
}

}  // namespace glossa::tools
