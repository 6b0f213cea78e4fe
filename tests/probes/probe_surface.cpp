// Where the tongue's surface meets the palate: build/tests/probe_surface [--contact curve]
//                                                [--targets TABLE] [SCORE | held-P …]
//
// Contact acts on the tongue's surface nodes (biomech::TongueForces, 5–18 mm apart), while the
// area function reads the centripetal Catmull–Rom curve through them (biomech::refinedSurface).
// This probe renders each example score (default kak, kik, kuk, and "held-k": /k/ held for
// 0.7 s after 0.1 s of rest; any held-P) and reports, for each segment (its lead included:
// from the previous segment's end − 0.05 s to its own end) its narrowest section and the contact
// force then, the frame where the curve lies deepest behind the contact wall (the palate–velum–
// pharynx polyline), where, on which chord, how deep the nodes lie then, and the largest contact
// force. A positive depth is behind the wall.
//   score,segment,start_s,end_s,narrowest_s,min_area_cm2,contact_n,deepest_s,curve_depth_mm,
//   curve_x_mm,curve_y_mm,chord_mm,node_depth_mm,max_contact_n
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "glossa/biomech/Polyline.h"
#include "glossa/biomech/SurfaceCurve.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Score_to_Speech.h"
#include "glossa/synth/VocalTract.h"

using namespace glossa;

namespace {

// Signed distance of p behind a wall polyline whose tract side is on the left of its direction:
// along the nearest segment's normal (contact measures along the wall's interpolated normal
// field, WallContact.cpp; the two differ by µm at these depths).
double depthBehind(const std::vector<Eigen::Vector2d>& w, const Eigen::Vector2d& p) {
    const biomech::PolylinePoint near = biomech::nearestOnPolyline(w, p);
    const Eigen::Vector2d d = w[near.segment + 1] - w[near.segment];
    return -(p - (w[near.segment] + near.t * d)).dot(Eigen::Vector2d(-d.y(), d.x()).normalized());
}

struct Deepest {
    double curve = -1e18, node = -1e18, chord = 0;
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

Deepest deepest(const std::vector<Eigen::Vector2d>& wall, const std::vector<Eigen::Vector2d>& surface) {
    const int per_edge = 4;
    const auto curve = biomech::refinedSurface(surface, per_edge);
    Deepest d;
    for (const auto& p : surface) d.node = std::max(d.node, depthBehind(wall, p));
    for (size_t k = 0; k + 1 < curve.size(); ++k) {
        if (k % per_edge == 0) continue;  // a node itself
        const double e = depthBehind(wall, curve[k]);
        if (e > d.curve) {
            d.curve = e;
            d.at = curve[k];
            d.chord = (surface[k / per_edge + 1] - surface[k / per_edge]).norm();
        }
    }
    return d;
}

scores::Score scoreNamed(const std::string& name) {
    if (name.rfind("held-", 0) == 0)  // held-P: phoneme P held for 0.7 s after 0.1 s of rest
        return scores::scoreFromSegments({{0.0, 0.1, "_", 1}, {0.1, 0.8, name.substr(5), 2}}, {}, name);
    return scores::readScore(std::string(GLOSSA_SOURCE_DIR) + "/scores/examples/" + name + ".score");
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> names;
    std::string table = scores::defaultTargetTablePath();
    synth::SpeechSettings settings;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--contact" && k + 1 < argc)
            settings.simulation.forces.contact.surface =
                std::string(argv[++k]) == "curve" ? biomech::ContactSurface::curve : biomech::ContactSurface::nodes;
        else if (a == "--targets" && k + 1 < argc)
            table = argv[++k];
        else
            names.push_back(a);
    }
    if (names.empty()) names = {"kak", "kik", "kuk", "held-k"};
    const auto model = biomech::readTongueModel(biomech::defaultTongueModelPath());
    const auto targets = scores::readTargetTable(table);
    const synth::VocalTract tract(model);
    const auto& wall = model.walls.front().points_m;
    std::printf(
        "score,segment,start_s,end_s,narrowest_s,min_area_cm2,contact_n,deepest_s,curve_depth_mm,curve_x_mm,curve_y_mm,"
        "chord_mm,node_depth_mm,max_contact_n\n");
    for (const auto& name : names) {
        const synth::Speech s = synth::scoreToSpeech(scoreNamed(name), targets, model, settings);
        const auto& segs = s.articulation.segments;
        for (size_t i = 0; i < segs.size(); ++i) {
            if (segs[i].phoneme == "_") continue;
            const double from = (i > 0 ? segs[i - 1].end_s : segs[i].start_s) - 0.05;
            Deepest worst;
            size_t at = 0, narrowest = 0;
            double max_contact = 0, min_area = 1e9;
            for (size_t k = 0; k < s.frames.size(); ++k) {
                const auto& f = s.frames[k];
                if (f.time_s < from || f.time_s > segs[i].end_s) continue;
                std::vector<Eigen::Vector2d> surface;
                for (int n : tract.tongueNodes()) surface.push_back(f.x[n]);
                const Deepest d = deepest(wall, surface);
                if (d.curve > worst.curve) {
                    worst = d;
                    at = k;
                }
                if (s.areas.frames[k].minArea_m2() < min_area) {
                    min_area = s.areas.frames[k].minArea_m2();
                    narrowest = k;
                }
                max_contact = std::max(max_contact, f.contact_force_n);
            }
            std::printf("%s,%s,%.3f,%.3f,%.3f,%.4f,%.2f,%.3f,%.3f,%.2f,%.2f,%.1f,%.3f,%.2f\n", name.c_str(),
                        segs[i].phoneme.c_str(), segs[i].start_s, segs[i].end_s, s.frames[narrowest].time_s,
                        min_area * 1e4, s.frames[narrowest].contact_force_n, s.frames[at].time_s, worst.curve * 1e3,
                        worst.at.x() * 1e3, worst.at.y() * 1e3, worst.chord * 1e3, worst.node * 1e3, max_contact);
        }
    }
}
