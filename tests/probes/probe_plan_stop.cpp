// A stop planned on V–stop–V utterances (synth::planStop), with the physiology's switches:
//   build/tests/probe_plan_stop [--stop k] [--contexts a,i,u] [--start k] [--targets TABLE]
//       [--contact nodes|curve] [--stiffening S] [--stiffening-law isotropic|fibre_shear]
//       [--max-evaluations N] [--evaluate]
// Prints the fitted entry (TOML) and each context's closure; --evaluate only measures the start.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "glossa/scores/PhonemeTargets.h"
#include "glossa/synth/Utterances_to_StopTarget.h"

using namespace glossa;

namespace {

void print(const std::vector<synth::StopClosure>& cs, const std::vector<std::string>& contexts) {
    for (size_t i = 0; i < cs.size(); ++i) {
        const auto& c = cs[i];
        std::printf(
            "  %s: occluded %d, onset %+.1f ms, release %+.1f ms, %.0f %%, longest %.1f ms, contact %.2f/%.2f N, "
            "penetration %.3f mm, place (%.1f, %.1f) arc %.1f mm\n",
            contexts[i].c_str(), c.occluded, (c.onset_s - c.start_s) * 1e3, (c.release_s - c.end_s) * 1e3,
            100 * c.occludedFraction(), c.longest_s * 1e3, c.median_contact_n, c.peak_contact_n,
            c.peak_penetration_m * 1e3, c.place_x_m * 1e3, c.place_y_m * 1e3, c.place_arc_m * 1e3);
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::string stop = "k", start, table_path = scores::defaultTargetTablePath();
    synth::StopPlanSettings s;
    s.contexts = {"a", "i", "u"};
    bool evaluate_only = false;
    double stiffening = -1;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        auto next = [&]() { return std::string(argv[++k]); };
        if (a == "--stop")
            stop = next();
        else if (a == "--start")
            start = next();
        else if (a == "--targets")
            table_path = next();
        else if (a == "--contact")
            s.closure.simulation.forces.contact.surface =
                next() == "curve" ? biomech::ContactSurface::curve : biomech::ContactSurface::nodes;
        else if (a == "--stiffening")
            stiffening = std::atof(next().c_str());
        else if (a == "--stiffening-law")
            s.forces.muscle.stiffening = next() == "isotropic" ? biomech::MuscleLaw::Stiffening::isotropic
                                                               : biomech::MuscleLaw::Stiffening::fibre_shear;
        else if (a == "--max-evaluations")
            s.closure.max_evaluations = std::atoi(next().c_str());
        else if (a == "--evaluate")
            evaluate_only = true;
        else if (a == "--contexts") {
            s.contexts.clear();
            std::stringstream ss(next());
            for (std::string v; std::getline(ss, v, ',');) s.contexts.push_back(v);
        }
    }
    if (stiffening > 0) s.forces.muscle.max_stiffening = stiffening;
    const auto model = biomech::readTongueModel(biomech::defaultTongueModelPath());
    const auto table = scores::readTargetTable(table_path);
    const scores::PhonemeTarget& from = scores::startEntry(table, stop, start, "--start");
    if (evaluate_only) {
        const auto e = synth::evaluateStop(stop, from, table, model, s);
        std::printf("violation %.4f, timing error %.3f\n", e.violation, e.timing_error);
        print(e.closures, s.contexts);
        return 0;
    }
    const synth::StopPlan p = synth::planStop(stop, from, table, model, s, [](int n, double best) {
        if (n % 10 == 0) std::fprintf(stderr, "  %d evaluations, best %.4f\n", n, best);
    });
    std::printf("effort %.3f, violation %.4f, timing error %.3f, cost %.4f, %d evaluations\n", p.effort, p.violation,
                p.timing_error, p.cost, p.evaluations);
    print(p.closures, s.contexts);
    std::printf("%s", scores::formatTargetEntry(stop, p.target).c_str());
}
