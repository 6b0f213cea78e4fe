// Utterances_to_StopTarget: a stop's λ target and command timing planned on the utterances it
// is spoken in — `glossa fit k --closure --contexts a,i,u`. Perrier et al. (2003) give /k/ a
// virtual target beyond the palate, reached in running speech only as far as the commands'
// timing lets the tongue go; so the plan is made on V–stop–V utterances at the normal rate, one
// per context vowel (with the vowels' own targets and the table's timing), not on a posture
// held for seconds. The least effort (Perrier & Ma 2008: Σ_m F_m/F_max,m at the target's held
// posture, as for the vowels) such that in every context
//   - the tract is occluded (narrowest section < 0.001 cm²) on the velum (the wall between the
//     model's `hard_palate_end` and `velum_end`, as for the held closure fit) for at least 60 % of
//     the stop's segment, its occlusion beginning within 20 ms of the segment's start and its
//     release within 20 ms of its end (a segment is the closure, as in a phonetician's
//     TextGrid: docs/pipeline.md);
//   - the contact force against the palate–velum wall during the occlusion is 0.5–5 N (median
//     at least the lower bound, peak at most the upper), the penetration at most 0.5 mm;
//   - every muscle stays within its maximum (by construction: the λ-model saturates).
// The free parameters: the λ of the fitted muscles and the two timings of the stop's entry —
// its command's lead before the segment, and the release lead (how long before the segment's
// end the next command switches). Constraint violations enter BOBYQA's cost as penalties; the
// timing's mean squared offset from the segment's edges (in units of the 20-ms tolerance)
// enters it with weight `timing_weight`, so that the timing centres the occlusion on the
// segment wherever that costs no effort. The fit returns the least penalised cost among the
// candidates that meet every constraint, the least cost overall only when none does.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "glossa/biomech/TongueModel.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/synth/Closure_to_Targets.h"
#include "glossa/synth/Speech_to_StopClosures.h"

namespace glossa::synth {

struct StopPlanSettings {
    ClosureFitSettings closure;         // muscles, λ bounds, contact range, penalty weight, evaluations, integrator
    biomech::ForceSettings forces;      // the tongue's forces (the contact surface: closure.simulation's)
    std::vector<std::string> contexts;  // the vowels of the V–stop–V utterances (X-SAMPA)
    // The planning utterances' segments: silence, vowel, the stop, vowel, silence. The stop's
    // 100 ms is the upper end of intervocalic closures at a normal rate (60–100 ms; Abdelli-Beruh
    // 2009, consonants.md), the vowels' 200 ms the shipped examples' order.
    double silence_s = 0.1, vowel_s = 0.2, stop_s = 0.1;
    double min_occluded_fraction = 0.6;
    double timing_tolerance_s = 0.02;
    double max_penetration_m = 5e-4;
    double timing_weight = 0.1;
    double lead_max_s = 0.2;  // both timings within [0, this]
    void validate() const;    // throws std::invalid_argument
};

struct StopPlan {
    scores::PhonemeTarget target;        // the start with the fitted λ, lead and release lead
    std::vector<StopClosure> closures;   // per context, in the order given
    std::vector<double> muscle_force_n;  // at the held posture, per model muscle
    double cost = 0, effort = 0, violation = 0, timing_error = 0;
    int evaluations = 0;
};

// The V–stop–V utterance of one context, as a score.
scores::Score planningUtterance(const std::string& stop, const std::string& vowel, const StopPlanSettings& settings);

// How a candidate does in every context: the closures and the constraint violation (0: met).
struct StopCandidate {
    std::vector<StopClosure> closures;
    double violation = 0, timing_error = 0;
};
StopCandidate evaluateStop(const std::string& stop, const scores::PhonemeTarget& candidate,
                           const scores::TargetTable& table, const biomech::TongueModel& model,
                           const StopPlanSettings& settings);

// Throws std::invalid_argument for unknown muscles or contexts without a target.
StopPlan planStop(const std::string& stop, const scores::PhonemeTarget& start, const scores::TargetTable& table,
                  const biomech::TongueModel& model, const StopPlanSettings& settings,
                  const std::function<void(int, double)>& progress = {});

// The stop's target-table entry: the plan's target with the start's glottis and aspiration, its
// `source` the command that made it (given by the caller: the fit job writes it from its table)
// and what it achieved in each context.
std::string stopPlanEntry(const std::string& stop, const StopPlan& plan, const std::vector<std::string>& contexts,
                          const std::string& command);

}  // namespace glossa::synth
