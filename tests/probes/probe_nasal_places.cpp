// Where the nose and the nasal closures lie in the model's tract: build/tests/probe_nasal_places
//   [--port CM2] [OUTDIR]
//
// Prints, for the rest posture (tongue at rest, lips at rest: the /ə/ of the target table), every
// grid cut's distance from the glottis along the midline, its wall point and area, and marks:
//   velum: the cut whose wall point is nearest the uvula (the model's velum_end landmark): the
//          oropharynx meets the oral cavity and, behind the velum, the nasopharynx there, so the
//          velopharyngeal port opens at this cut;
//   ridge: the cut nearest the alveolar ridge, taken as the midpoint of the flattest segment of the
//          palate contour within 40 mm (along the wall) of the upper incisor's tip — the ridge's
//          crest before the contour turns up into the vault.
// With OUTDIR it writes OUTDIR/nasal_m.csv (lips closed: the lip tube's two sections at 0) and
// OUTDIR/nasal_n.csv (the two half sections at the ridge cut at 0), both with the port open to
// CM2 (default 1.63 cm², the shipped nasal tract's own port, velum lowered) at the velum cut.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/synth/VocalTract.h"

using namespace glossa;

namespace {

double dist(const acoustics::Point2& a, const acoustics::Point2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

// The midpoint of the flattest wall segment within 40 mm of the wall's first point (the incisor).
acoustics::Point2 ridgePoint(const std::vector<Eigen::Vector2d>& wall) {
    double along = 0, flattest = 1e9;
    acoustics::Point2 best;
    for (size_t i = 1; i < wall.size() && along < 0.040; ++i) {
        const Eigen::Vector2d d = wall[i] - wall[i - 1];
        along += d.norm();
        if (i == 1) continue;  // the incisor's own lingual face
        const double slope = std::abs(std::atan2(d.y(), std::abs(d.x())));
        if (slope < flattest) {
            flattest = slope;
            const Eigen::Vector2d m = 0.5 * (wall[i] + wall[i - 1]);
            best = {m.x(), m.y()};
        }
    }
    return best;
}

// The area function with the sections that touch the point `at_m` from the glottis set to 0.
acoustics::AreaFunction closedAt(acoustics::AreaFunction af, double at_m) {
    double start = 0;
    for (int i = 0; i < af.sections(); ++i) {
        const double end = start + af.length_m[i];
        if (std::abs(end - at_m) < 1e-9 || std::abs(start - at_m) < 1e-9) af.area_m2[i] = 0;
        start = end;
    }
    return af;
}

void write(const std::string& path, const acoustics::AreaFunction& af, const std::string& comment) {
    std::ofstream out(path);
    out << comment << acoustics::formatAreaFunction(af);
    std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    double port_cm2 = 1.63;
    std::string outdir;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--port") && i + 1 < argc)
            port_cm2 = std::atof(argv[++i]);
        else
            outdir = argv[i];
    }
    const biomech::TongueModel model = biomech::readTongueModel(biomech::defaultTongueModelPath());
    const synth::VocalTract tract(model);
    std::vector<acoustics::SagittalCut> cuts;
    const acoustics::AreaFunction rest = tract.areaFunction(model.mesh.nodes_m, model.anatomy.lips, &cuts);
    const Eigen::Vector2d uvula = model.landmarks.at("velum_end");
    const acoustics::Point2 ridge = ridgePoint(model.anatomy.upper_wall_m);
    auto mid = [&](size_t k) {
        return acoustics::Point2{0.5 * (cuts[k].inner.x_m + cuts[k].outer.x_m),
                                 0.5 * (cuts[k].inner.y_m + cuts[k].outer.y_m)};
    };
    std::vector<double> from_glottis(cuts.size(), 0.0);
    size_t velum = 0, alveolar = 0;
    for (size_t k = 0; k < cuts.size(); ++k) {
        if (k > 0) from_glottis[k] = from_glottis[k - 1] + dist(mid(k - 1), mid(k));
        if (dist(cuts[k].outer, {uvula.x(), uvula.y()}) < dist(cuts[velum].outer, {uvula.x(), uvula.y()})) velum = k;
        if (dist(cuts[k].outer, ridge) < dist(cuts[alveolar].outer, ridge)) alveolar = k;
    }
    std::printf("rest tract: %d sections, %.2f cm (lip tube %.2f cm); uvula (%.1f, %.1f) mm, ridge (%.1f, %.1f) mm\n",
                rest.sections(), rest.totalLength_m() * 100, model.anatomy.lips.length_m * 100, uvula.x() * 1e3,
                uvula.y() * 1e3, ridge.x_m * 1e3, ridge.y_m * 1e3);
    std::printf("cut,line,from_glottis_cm,wall_x_mm,wall_y_mm,area_cm2,mark\n");
    for (size_t k = 0; k < cuts.size(); ++k)
        std::printf("%zu,%d,%.3f,%.1f,%.1f,%.3f,%s\n", k, cuts[k].line, from_glottis[k] * 100, cuts[k].outer.x_m * 1e3,
                    cuts[k].outer.y_m * 1e3, cuts[k].area_m2 * 1e4,
                    k == velum ? "velum" : (k == alveolar ? "ridge" : ""));
    if (outdir.empty()) return 0;
    acoustics::AreaFunction m = rest, n = closedAt(rest, from_glottis[alveolar]);
    m.area_m2[m.sections() - 1] = m.area_m2[m.sections() - 2] = 0;
    for (acoustics::AreaFunction* a : {&m, &n}) {
        a->nasal_port_area_m2 = port_cm2 * 1e-4;
        a->nasal_port_position_m = from_glottis[velum];
    }
    char port[200];
    std::snprintf(port, sizeof port,
                  "# the nasal port (%.2f cm2) at the cut nearest the uvula, %.2f cm from the glottis.\n"
                  "# Made by build/tests/probe_nasal_places --port %.2f DIR (tests/probes/probe_nasal_places.cpp).\n",
                  port_cm2, from_glottis[velum] * 100, port_cm2);
    char ridge_at[160];
    std::snprintf(ridge_at, sizeof ridge_at,
                  "# closed at the cut nearest the alveolar ridge, %.2f cm from the glottis;\n",
                  from_glottis[alveolar] * 100);
    write(outdir + "/nasal_m.csv", m,
          "# An /m/-like tract: glossa's rest posture (tongue and lips at rest, /@/) with the lips closed;\n" +
              std::string(port));
    write(outdir + "/nasal_n.csv", n,
          "# An /n/-like tract: glossa's rest posture (tongue and lips at rest, /@/)\n" + std::string(ridge_at) +
              std::string(port));
    return 0;
}
