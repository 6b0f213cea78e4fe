// The tongue integrator's accuracy and cost per setting: build/tests/probe_tolerance [SCORE…]
//
// Renders each example score (default kak, kik, kuk) with the tongue at a setting and at 1/100
// of its tolerance, and prints per setting: IDA's counters, the tongue's compute time per audio
// second, the largest distance of a tongue-surface node from the tight run over all frames, and
// the largest relative difference of F1–F3 (exact formants) at any frame. The rows of the table
// in docs/tongue-model.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "glossa/acoustics/TractAcoustics.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Score_to_Speech.h"

using namespace glossa;

namespace {

struct Variant {
    std::string name;
    std::function<void(biomech::SimulationSettings&)> apply;
};

synth::Speech render(const scores::Score& score, const scores::TargetTable& targets, const biomech::TongueModel& model,
                     const biomech::SimulationSettings& sim) {
    synth::SpeechSettings s;
    s.simulation = sim;
    s.formants = true;
    return synth::scoreToSpeech(score, targets, model, s);
}

}  // namespace

int main(int argc, char** argv) {
    // Arguments: score names, and base settings as tolerance_mm=X, velocity_time_s=Y, only=default.
    std::vector<std::string> names;
    biomech::SimulationSettings base;
    bool only_default = false;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a.rfind("tolerance_mm=", 0) == 0)
            base.tolerance_m = 1e-3 * std::stod(a.substr(13));
        else if (a.rfind("velocity_time_s=", 0) == 0)
            base.velocity_time_s = std::stod(a.substr(16));
        else if (a == "only=default")
            only_default = true;
        else
            names.push_back(a);
    }
    if (names.empty()) names = {"kak", "kik", "kuk"};
    const auto model = biomech::readTongueModel(biomech::defaultTongueModelPath());
    const auto targets = scores::readTargetTable(scores::defaultTargetTablePath());
    const auto surface = biomech::findTongueSurface(model.mesh);
    const double tol = base.tolerance_m;
    // Each variant changes the default settings; every run is compared with its own 1/100.
    const std::vector<Variant> variants = {
        {"default", [](auto&) {}},
        {"tolerance x3", [=](auto& s) { s.tolerance_m = 3 * tol; }},
        {"tolerance /3", [=](auto& s) { s.tolerance_m = tol / 3; }},
        {"velocity time x10", [](auto& s) { s.velocity_time_s *= 10; }},
        {"velocity time /10", [](auto& s) { s.velocity_time_s /= 10; }},
        {"max order 2", [](auto& s) { s.max_order = 2; }},
        {"max order 5", [](auto& s) { s.max_order = 5; }},
        {"lagged coefficients", [](auto& s) { s.lagged_coefficients = true; }},
    };
    std::printf(
        "score,variant,tolerance_mm,velocity_time_s,steps,residuals,jacobians,setups,nonlinear,error_fails,conv_fails,"
        "tongue_x_realtime,contour_err_mm,formant_err_pct,worst_at\n");
    for (const auto& name : names) {
        const auto score = scores::readScore(std::string(GLOSSA_SOURCE_DIR) + "/scores/examples/" + name + ".score");
        for (const auto& v : variants) {
            if (only_default && v.name != "default") continue;
            biomech::SimulationSettings s = base;
            v.apply(s);
            biomech::SimulationSettings tight = s;
            tight.tolerance_m = s.tolerance_m / 100;
            const auto a = render(score, targets, model, s);
            const auto r = render(score, targets, model, tight);
            double dx = 0, df = 0, worst_t = 0, fa = 0, fr = 0;
            size_t worst_j = 0;
            for (size_t k = 0; k < std::min(a.frames.size(), r.frames.size()); ++k) {
                for (int n : surface.contour) dx = std::max(dx, (a.frames[k].x[n] - r.frames[k].x[n]).norm());
                const bool open_a = a.areas.frames[k].minArea_m2() >= acoustics::kOcclusionArea_m2,
                           open_r = r.areas.frames[k].minArea_m2() >= acoustics::kOcclusionArea_m2;
                if (open_a != open_r) df = 1;      // occluded in one run only
                if (!open_a || !open_r) continue;  // an occluded frame has no formants (glossa render --formants)
                for (size_t j = 0; j < 3 && j < a.formants[k].size() && j < r.formants[k].size(); ++j) {
                    const double e = std::abs(a.formants[k][j].frequency_hz / r.formants[k][j].frequency_hz - 1);
                    if (e > df) {
                        df = e;
                        worst_t = a.frames[k].time_s;
                        worst_j = j;
                        fa = a.formants[k][j].frequency_hz;
                        fr = r.formants[k][j].frequency_hz;
                    }
                }
            }
            const auto& st = a.tongue_stats;
            std::printf("%s,%s,%.4g,%.4g,%ld,%ld,%ld,%ld,%ld,%ld,%ld,%.3f,%.4f,%.3f,F%zu %.0f/%.0f Hz at %.3f s\n",
                        name.c_str(), v.name.c_str(), s.tolerance_m * 1e3, s.velocity_time_s, st.steps,
                        st.residual_evaluations, st.jacobian_evaluations, st.linear_setups, st.nonlinear_iterations,
                        st.error_test_failures, st.convergence_failures, a.tongue_s / a.sound.duration_s(), dx * 1e3,
                        df * 100, worst_j + 1, fa, fr, worst_t);
            std::fflush(stdout);
        }
    }
}
