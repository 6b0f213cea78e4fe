// glossa check SUITE.toml [--junit OUT.xml]
// Acoustic regression tests: renders each case of the suite and checks its expectations.
// Exit 0 when all pass, 1 otherwise, 2 on a bad suite (FILE:LINE: problem).
#include <unistd.h>
#include <cstdio>
#include <memory>

#include "Commands.h"
#include "glossa/AtomicFile.h"
#include "glossa/DurationLimit.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/CheckSuite.h"

namespace glossa::tools {

namespace {

struct CheckOptions {
    std::string suite, junit;
    std::string model = biomech::defaultTongueModelPath(), targets = scores::defaultTargetTablePath();
    double tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
};

}  // namespace

Runner addCheckCommand(CLI::App& app) {
    auto opt = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check", "Acoustic regression tests: render the cases of a suite and check their expectations");
    sub->add_option(
           "SUITE", opt->suite,
           "TOML suite: [[case]] name, score, rate; [[case.expect]] segment, F1_hz..F4_hz = [lo, hi], source, closure")
        ->required();
    sub->add_option("--junit", opt->junit, "also write the results as JUnit XML");
    sub->add_option("--model", opt->model, "tongue model file")->capture_default_str();
    sub->add_option("--targets", opt->targets, "phoneme target table (TOML)")->capture_default_str();
    addToleranceOption(sub, opt->tolerance_mm);
    sub->footer(
        "One line per expectation: PASS|FAIL case: what = measured, expected range; then 'N passed, N failed'.\n"
        "Formants are medians over the segment's middle half: source \"audio\" = glossa's Praat-compatible tracker\n"
        "(ceiling 5000 Hz) on the rendered sound, \"area\" = exact formants of the area functions.");
    return [opt]() {
        // 1. The suite and every score it names are read first: a bad one writes nothing.
        const synth::CheckSuite suite = synth::readCheckSuite(opt->suite);
        const scores::TargetTable targets = scores::readTargetTable(opt->targets);
        const biomech::TongueModel model = biomech::readTongueModel(opt->model);
        const std::vector<scores::Score> scores_of_cases =
            synth::readCheckScores(suite, targets, kDefaultMaxDuration_s, "--max-duration");
        biomech::SimulationSettings simulation;
        simulation.tolerance_m = 1e-3 * opt->tolerance_mm;
        // 2. Each case rendered and measured.
        std::vector<synth::CheckResult> all;
        int passed = 0, failed = 0;
        for (size_t i = 0; i < suite.cases.size(); ++i) {
            const auto& c = suite.cases[i];
            if (::isatty(2)) std::fprintf(stderr, "check: rendering '%s'…\r", c.name.c_str());
            for (const auto& r : synth::runCheckCase(c, scores_of_cases[i], targets, model, simulation)) {
                std::printf("%s\n", synth::formatCheckLine(r).c_str());
                (r.pass ? passed : failed)++;
                all.push_back(r);
            }
        }
        std::printf("%d passed, %d failed\n", passed, failed);
        if (!opt->junit.empty()) writeTextFileAtomically(opt->junit, synth::formatJUnit(opt->suite, all));
        return static_cast<int>(failed ? kCheckFailed : kOk);
    };
}

}  // namespace glossa::tools
