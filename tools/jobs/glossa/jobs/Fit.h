// fit: a vowel's λ targets and lip tube from formant targets with minimal effort
// (synth::fitVowel), or a velar stop's: the least effort that closes the tract at the velum
// (synth::fitClosure), or planned on V–stop–V utterances (--contexts: synth::planStop); the
// target-table entry, whose `source` is the command that reproduces it.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/synth/Closure_to_Targets.h"
#include "glossa/synth/Formants_to_Targets.h"
#include "glossa/synth/Utterances_to_StopTarget.h"

namespace glossa::jobs {

struct FitRequest {
    std::string phoneme;
    std::optional<double> f1_hz, f2_hz, f3_hz;
    bool closure = false;
    double effort = synth::VowelFitSettings{}.effort_weight;
    std::string contexts;        // with closure: the context vowels, comma-separated ("": a held closure)
    std::string start, muscles;  // muscles: comma-separated; "" = the fit's own
    std::string start_lambda, start_lips, start_timing;  // the start given in place of the entry's ("": its own)
    std::optional<int> max_evaluations;                  // the fit's own: 200 for a vowel, 300 for a closure
    bool no_lips = false;
    double tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
    biomech::ContactSurface contact = biomech::ContactLaw{}.surface;  // the tongue's own
    std::string output, report, model = biomech::defaultTongueModelPath(), targets = scores::defaultTargetTablePath();
};
const Job<FitRequest>& fitJob();

struct FitResult {
    std::string phoneme;  // canonical
    std::shared_ptr<const biomech::TongueModel> model;
    synth::VowelFit vowel;
    synth::ClosureFit stop;
    synth::StopPlan plan;               // a planned stop (--contexts)
    std::vector<std::string> contexts;  // … its context vowels, canonical
    bool closed = false;  // a closure fit: occluded, with the contact within its range; a plan: every constraint met
    double contact_min_n = 0, contact_max_n = 0;
    int max_evaluations = 0;  // the budget the fit ran with
    std::string command;      // the recorded command (the entry's source, before its result)
    std::string entry;        // the [phoneme.X] TOML entry
    std::string report_csv;   // --report
};
// Writes the entry to r.output (or prints it) and the report when asked; a closure fit that did
// not close the tract, or a plan that did not meet its constraints, is status 3 in the program
// (FitResult::closed).
FitResult fit(const FitRequest& r, Reporter& report, std::shared_ptr<const biomech::TongueModel> model = nullptr);

}  // namespace glossa::jobs
