// Closure_to_Targets: a stop consonant's λ targets by planning, as for the vowels (Perrier & Ma
// 2008): the least effort Σ_m F_m/F_max,m whose held posture closes the tract at the velum —
// an occlusion (area ≤ 0.01 cm²) at a grid line whose wall end lies on the velum (between the
// model's `hard_palate_end` and `velum_end` landmarks), with a palate-wall contact force within
// [0.5, 5] N, and no occlusion elsewhere. Every muscle is within its maximum by construction
// (the λ-model saturates at F_max). The target may be virtual, beyond the wall: contact shapes
// the closure (Perrier et al. 2003). Constraints enter the cost as penalties:
//     effort + W·(ln² of the velar area above 0.01 cm² + ln² of the force outside [0.5, 5] N
//                 + ln² of every occlusion elsewhere).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/scores/PhonemeTargets.h"

namespace glossa::synth {

struct ClosureFitSettings {
    std::vector<std::string> muscles = {"GGP", "GGM", "GGA", "STY", "HG", "MH", "IL", "SL", "VERT"};
    double lambda_min_m = -0.100, lambda_max_m = 0.0;
    double contact_min_n = 0.5, contact_max_n = 5.0;
    double occlusion_area_m2 = 1e-6;  // 0.01 cm²
    double penalty_weight = 10;       // W
    int max_evaluations = 300;
    double ramp_s = 0.1, hold_s = 0.35;
    biomech::SimulationSettings simulation;  // the tongue's (tolerance, contact); its frame is the hold
    void validate() const;                   // throws std::invalid_argument
};

// What a held posture does at the velum.
struct VelarClosure {
    bool occluded = false;                // an occlusion on the velum, none elsewhere
    double velar_area_m2 = 0;             // the narrowest section on the velum
    double other_occlusions = 0;          // grid lines occluded elsewhere
    double contact_force_n = 0;           // against the palate–velum–pharynx wall
    double place_x_m = 0, place_y_m = 0;  // the narrowest velar line's wall end
};

class VocalTract;
// The velar closure of a tongue frame among the model's walls (lips irrelevant: neutral tube).
VelarClosure velarClosure(const biomech::TongueModel& model, const VocalTract& tract, const biomech::TongueFrame& frame,
                          double occlusion_area_m2 = 1e-6);

struct ClosureFit {
    scores::PhonemeTarget target;  // the start with the fitted λ
    VelarClosure closure;
    std::vector<double> muscle_force_n;  // at the held posture, per model muscle
    double cost = 0, effort = 0, violation = 0;
    int evaluations = 0;
};

// Throws std::invalid_argument for unknown muscles, a model without the velum landmarks.
ClosureFit fitClosure(const scores::PhonemeTarget& start, const biomech::TongueModel& model,
                      const ClosureFitSettings& settings, const std::function<void(int, double)>& progress = {});

// The stop's target-table entry (TOML): the fitted λ with the lips, glottis and aspiration of
// `stop_start` (the start entry, or /k/'s when the fit started from a vowel), its `source` the
// command that made it (given by the caller, as for the vowels) and the closure it achieved.
std::string closureFitEntry(const std::string& stop, const ClosureFit& fit, const scores::PhonemeTarget& stop_start,
                            const std::string& command);

}  // namespace glossa::synth
