#include "glossa/jobs/Check.h"

#include "Rows.h"
#include "glossa/AtomicFile.h"
#include "glossa/scores/Score.h"

namespace glossa::jobs {

const Job<CheckRequest>& checkJob() {
    using R = CheckRequest;
    static const Job<R> job{
        "check",
        "Acoustic regression tests: render the cases of a suite and check their expectations",
        "One line per expectation: PASS|FAIL case: what = measured, expected range; then 'N passed, N failed'.\n"
        "Formants are medians over the segment's middle half: source \"audio\" = glossa's Praat-compatible tracker\n"
        "(ceiling 5000 Hz) on the rendered sound, \"area\" = exact formants of the area functions.",
        {
            {.names = "SUITE",
             .field = &R::suite,
             .help =
                 "TOML suite: [[case]] name, score, rate; [[case.expect]] segment, F1_hz..F4_hz = [lo, hi], source, "
                 "closure",
             .flags = kRequired},
            {.names = "--junit", .field = &R::junit, .help = "also write the results as JUnit XML", .flags = kOutput},
            modelRow(&R::model),
            targetsRow(&R::targets),
            transitionsRow(&R::transitions),
            toleranceRow(&R::tolerance_mm),
            contactRow(&R::contact),
            maxDurationRow(&R::max_duration_s,
                           "a case's score longer than this (after its rate) is refused before any work"),
        }};
    return job;
}

CheckOutcome check(const CheckRequest& r, Reporter& report, std::shared_ptr<const biomech::TongueModel> given) {
    validate(checkJob(), r);
    // 1. The suite and every score it names are read first: a bad one writes nothing.
    const synth::CheckSuite suite = synth::readCheckSuite(r.suite);
    const scores::TargetTable targets = scores::readTargetTable(r.targets);
    const std::shared_ptr<const biomech::TongueModel> model =
        given ? std::move(given) : std::make_shared<const biomech::TongueModel>(biomech::readTongueModel(r.model));
    const std::vector<scores::Score> scores_of_cases =
        synth::readCheckScores(suite, targets, r.max_duration_s, kMaxDurationOption);
    biomech::SimulationSettings simulation;
    simulation.tolerance_m = 1e-3 * r.tolerance_mm;
    simulation.forces.contact.surface = r.contact;
    // 2. Each case rendered and measured.
    CheckOutcome out;
    for (size_t i = 0; i < suite.cases.size(); ++i) {
        const auto& c = suite.cases[i];
        report.progress(c.name.c_str(), static_cast<double>(i) / suite.cases.size());
        for (const auto& res :
             synth::runCheckCase(c, scores_of_cases[i], targets, *model, simulation, transitionsOf(r.transitions))) {
            report.print(synth::formatCheckLine(res) + "\n");
            (res.pass ? out.passed : out.failed)++;
            out.results.push_back(res);
        }
    }
    report.print(std::to_string(out.passed) + " passed, " + std::to_string(out.failed) + " failed\n");
    if (!r.junit.empty()) writeTextFileAtomically(r.junit, synth::formatJUnit(r.suite, out.results));
    return out;
}

}  // namespace glossa::jobs
