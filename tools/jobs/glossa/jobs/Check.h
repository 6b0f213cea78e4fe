// check: acoustic regression tests — renders each case of a TOML suite and checks its
// expectations (synth::CheckSuite); one PASS|FAIL line each, then the counts.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "glossa/DurationLimit.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/synth/CheckSuite.h"

namespace glossa::jobs {

struct CheckRequest {
    std::string suite, junit;
    std::string model = biomech::defaultTongueModelPath(), targets = scores::defaultTargetTablePath();
    double tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
    std::string transitions = "scaled";                               // scores::Transitions, of every case
    biomech::ContactSurface contact = biomech::ContactLaw{}.surface;  // the tongue's own
    double max_duration_s = kDefaultMaxDuration_s;
};
const Job<CheckRequest>& checkJob();

struct CheckOutcome {
    std::vector<synth::CheckResult> results;
    int passed = 0, failed = 0;
};
// Reads the suite and every score it names before any render; prints each expectation's line
// as its case is measured, then "N passed, N failed"; writes the JUnit XML when asked. A failed
// expectation is status 1 in the program. `model`, when given, is used instead of r.model.
CheckOutcome check(const CheckRequest& r, Reporter& report,
                   std::shared_ptr<const biomech::TongueModel> model = nullptr);

}  // namespace glossa::jobs
