// Formants_to_Targets: a vowel's λ targets (and lip tube) found from formant targets with
// minimal effort, after Perrier & Ma (2008) — `glossa fit`. The cost of a candidate is
//     Σ_{i=1..3} ln²(F_i/T_i) + w·Σ_m F_m/F_max,m,
// the formant error in log frequency plus w times the effort (each muscle's force at the held
// posture over its maximal force); F_i are the exact formants of the area function of the
// tongue's posture 0.35 s after a 0.1 s ramp to the candidate's λ (the dynamic model at rest,
// so the posture is the one `glossa render` reaches). NLopt's derivative-free BOBYQA (Powell
// 2009) minimises it within bounds, from a documented start (a target-table entry).
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/scores/PhonemeTargets.h"

namespace glossa::synth {

struct VowelFitSettings {
    std::vector<std::string> muscles = {"GGP", "GGM", "GGA", "STY", "HG", "IL", "SL", "VERT"};
    double lambda_min_m = -0.060, lambda_max_m = 0.0;
    bool fit_lips = true;          // lip height 2–25 mm, width 8–55 mm, length 6–25 mm
    double effort_weight = 0.001;  // w
    int max_evaluations = 200;
    double ramp_s = 0.1, hold_s = 0.35;
    biomech::SimulationSettings simulation;  // the tongue's (tolerance, contact); its frame is the hold
    void validate() const;                   // throws std::invalid_argument
};

struct VowelFit {
    scores::PhonemeTarget target;              // the start with the fitted λ and lips
    std::vector<acoustics::Formant> formants;  // achieved (exact)
    double cost = 0, formant_error = 0, effort = 0;
    int evaluations = 0;
    std::vector<std::array<double, 2>> contour_m;  // the tongue surface at the fitted posture
};

// Throws std::invalid_argument for unknown muscles or bad targets.
VowelFit fitVowel(const std::array<double, 3>& target_hz, const scores::PhonemeTarget& start,
                  const biomech::TongueModel& model, const VowelFitSettings& settings,
                  const std::function<void(int, double)>& progress = {});

// The fit's target-table entry (TOML): the fitted target, its `source` the command that made it
// (given by the caller: the fit job writes it from its table, tools/jobs/Fit.cpp) and the
// formants and effort it achieved.
std::string vowelFitEntry(const std::string& vowel, const VowelFit& fit, const std::string& command);

}  // namespace glossa::synth
