#include "glossa/synth/Formants_to_Targets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "Bobyqa.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/biomech/TongueModes.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/synth/VocalTract.h"

namespace glossa::synth {

namespace {

constexpr double kFailedCost = 100;  // a candidate the tongue cannot reach or whose tract closes

struct Evaluation {
    double cost = kFailedCost, error = 0, effort = 0;
    std::vector<acoustics::Formant> formants;
    std::vector<Eigen::Vector2d> x;
};

// The parameter vector: one λ per fitted muscle (m), then, with the lips fitted, the lip tube's
// opening height, width and length (m) — written and read only by these two functions.
void appendLips(std::vector<double>& p, const LipTube& l) {
    p.insert(p.end(), {l.opening_height_m, l.opening_width_m, l.length_m});
}
LipTube lipsAt(const std::vector<double>& p, size_t first) {
    return {.length_m = p[first + 2], .opening_height_m = p[first], .opening_width_m = p[first + 1]};
}

class Problem {
public:
    Problem(const std::array<double, 3>& t, const scores::PhonemeTarget& start, const biomech::TongueModel& model,
            const VowelFitSettings& s)
        : t_(t), start_(start), model_(model), s_(s), tract_(model), sim_(model, settings(s)) {}

    Evaluation evaluate(const std::vector<double>& p) {
        Evaluation e;
        const std::vector<double> lam(p.begin(), p.begin() + s_.muscles.size());
        biomech::TongueFrame f;
        try {
            f = biomech::heldPosture(sim_, s_.muscles, lam, s_.ramp_s, s_.hold_s);  // every run starts from rest
        } catch (const SimulationError&) { return e; }
        const LipTube lips = s_.fit_lips ? lipsAt(p, lam.size()) : start_.lips;
        const acoustics::AreaFunction af = tract_.areaFunction(f.x, lips);
        if (af.minArea_m2() < acoustics::kOcclusionArea_m2) return e;  // closed: not a vowel
        e.formants = acoustics::areaFunctionFormants(af, acoustics::TractAcoustics{});
        if (e.formants.size() < 3) return e;
        for (int i = 0; i < 3; ++i) e.error += std::pow(std::log(e.formants[i].frequency_hz / t_[i]), 2);
        for (size_t m = 0; m < model_.muscles.size(); ++m)
            if (model_.muscles[m].max_force_n > 0) e.effort += f.muscle_force_n[m] / model_.muscles[m].max_force_n;
        e.cost = e.error + s_.effort_weight * e.effort;
        e.x = f.x;
        return e;
    }

private:
    std::array<double, 3> t_;
    const scores::PhonemeTarget& start_;
    const biomech::TongueModel& model_;
    const VowelFitSettings& s_;
    VocalTract tract_;
    biomech::TongueSimulation sim_;

    static biomech::SimulationSettings settings(const VowelFitSettings& s) {
        biomech::SimulationSettings ss = s.simulation;
        ss.frame_s = s.hold_s;  // only the final posture is needed
        return ss;
    }
};

}  // namespace

void VowelFitSettings::validate() const {
    if (muscles.empty()) throw std::invalid_argument("fit: no muscles to fit");
    if (!(lambda_min_m < lambda_max_m)) throw std::invalid_argument("fit: λ bounds must increase");
    if (!(effort_weight >= 0) || max_evaluations < 1)
        throw std::invalid_argument("fit: effort weight ≥ 0, evaluations ≥ 1");
    if (!(ramp_s > 0 && hold_s > ramp_s)) throw std::invalid_argument("fit: 0 < ramp < hold");
}

VowelFit fitVowel(const std::array<double, 3>& target_hz, const scores::PhonemeTarget& start,
                  const biomech::TongueModel& model, const VowelFitSettings& s,
                  const std::function<void(int, double)>& progress) {
    s.validate();
    for (double t : target_hz)
        if (!(t > 50 && t < 6000)) throw std::invalid_argument("fit: target formants must lie in 50–6000 Hz");
    for (const auto& m : s.muscles)
        if (!model.muscle(m)) throw std::invalid_argument("fit: the tongue model has no muscle '" + m + "'");
    // 1. Start and bounds.
    std::vector<double> p, lo, hi;
    for (const auto& m : s.muscles) {
        const auto it = start.lambda_offset_m.find(m);
        p.push_back(std::clamp(it == start.lambda_offset_m.end() ? 0.0 : it->second, s.lambda_min_m, s.lambda_max_m));
        lo.push_back(s.lambda_min_m);
        hi.push_back(s.lambda_max_m);
    }
    if (s.fit_lips) {
        const LipTube low{.length_m = 0.006, .opening_height_m = 0.002, .opening_width_m = 0.008};
        const LipTube high{.length_m = 0.025, .opening_height_m = 0.025, .opening_width_m = 0.055};
        const LipTube& l = start.lips;
        appendLips(p, {.length_m = std::clamp(l.length_m, low.length_m, high.length_m),
                       .opening_height_m = std::clamp(l.opening_height_m, low.opening_height_m, high.opening_height_m),
                       .opening_width_m = std::clamp(l.opening_width_m, low.opening_width_m, high.opening_width_m)});
        appendLips(lo, low);
        appendLips(hi, high);
    }
    // 2. BOBYQA on the cost; every evaluation is a tongue simulation.
    Problem problem(target_hz, start, model, s);
    int n = 0;
    Evaluation best;
    std::vector<double> best_p = p;
    auto objective = [&](const std::vector<double>& q) {
        const Evaluation e = problem.evaluate(q);
        ++n;
        if (e.cost < best.cost) {
            best = e;
            best_p = q;
        }
        if (progress) progress(n, best.cost);
        return e.cost;
    };
    minimiseBobyqa(p, lo, hi, 0.004, s.max_evaluations, objective);  // initial step: 4 mm of λ, 4 mm of lip
    // 3. The result, from the best evaluation seen.
    VowelFit r;
    r.target = start;
    r.target.lambda_offset_m.clear();
    for (size_t m = 0; m < s.muscles.size(); ++m)
        if (best_p[m] < -1e-4) r.target.lambda_offset_m[s.muscles[m]] = std::round(best_p[m] * 1e4) / 1e4;  // 0.1 mm
    if (s.fit_lips) r.target.lips = lipsAt(best_p, s.muscles.size());
    r.formants = best.formants;
    r.cost = best.cost;
    r.formant_error = best.error;
    r.effort = best.effort;
    r.evaluations = n;
    const biomech::TongueSurface surf = biomech::findTongueSurface(model.mesh);
    for (int node : surf.contour)
        if (!best.x.empty()) r.contour_m.push_back({best.x[node].x(), best.x[node].y()});
    return r;
}

std::string vowelFitEntry(const std::string& vowel, const VowelFit& r, const std::string& command) {
    scores::PhonemeTarget target = r.target;
    char result[120];
    std::snprintf(result, sizeof result, " → %.0f/%.0f/%.0f Hz, effort %.3f",
                  r.formants.size() > 0 ? r.formants[0].frequency_hz : NAN,
                  r.formants.size() > 1 ? r.formants[1].frequency_hz : NAN,
                  r.formants.size() > 2 ? r.formants[2].frequency_hz : NAN, r.effort);
    target.source = command + result;
    return scores::formatTargetEntry(vowel, target);
}

}  // namespace glossa::synth
