// CheckSuite: acoustic regression tests for users (`glossa check`). A TOML suite lists
// cases — a score (path relative to the suite file), an optional rate — each with expectations
// on named segments, measured over the segment's middle half (every occurrence of it, or the
// one given by `occurrence`, 1-based):
//   F1_hz … F4_hz = [lo, hi]   the median formant, inclusive range; source = "audio" (glossa's
//                              Praat-compatible tracker on the rendered sound, ceiling 5000 Hz)
//                              or "area" (the exact formants of the area functions)
//   closure = true | false     the segment does (not) contain an occlusion of the tract
#pragma once
#include <string>
#include <vector>

#include "glossa/biomech/TongueSimulation.h"
#include "glossa/scores/Score_to_Articulation.h"

namespace glossa::synth {

struct Expectation {
    int line = 0;
    std::string segment;           // X-SAMPA
    int occurrence = 0;            // 0: every occurrence
    std::string source = "audio";  // "audio" | "area"
    struct Range {
        int formant;
        double lo, hi;
    };
    std::vector<Range> formants;  // formant 1..4
    int closure = -1;             // -1: not checked, 0: no occlusion, 1: an occlusion
};

struct CheckCase {
    int line = 0;
    std::string name, score;  // score: resolved path
    double rate = 1;
    std::vector<Expectation> expect;
};

struct CheckSuite {
    std::string file;
    std::vector<CheckCase> cases;
};

// Reads a suite; any problem (syntax, unknown key, bad range, missing score file) is an
// InputError at FILE:LINE.
CheckSuite readCheckSuite(const std::string& path);
// The same from text; score files are looked for beside `path`.
CheckSuite parseCheckSuite(const std::string& text, const std::string& path);

struct CheckResult {
    std::string case_name, what;  // what: e.g. "a F1_hz (audio)" or "k closure"
    bool pass = false;
    double measured = 0;        // Hz, or 1/0 for a closure
    std::string measured_text;  // as printed: "574" or "true"
    std::string expected;       // e.g. "[550, 800]" or "true"
    double seconds = 0;         // render time of the case (on its first result)
};

}  // namespace glossa::synth

namespace glossa::scores {
struct TargetTable;
struct Score;
}  // namespace glossa::scores
namespace glossa::biomech {
struct TongueModel;
}

namespace glossa::synth {

// Every case's score, read and checked against the targets and the duration limit (after the
// case's rate; `limit` names the setting, core/DurationLimit.h) before anything renders: a bad
// one is an InputError at its FILE:LINE.
std::vector<scores::Score> readCheckScores(const CheckSuite& suite, const scores::TargetTable& targets,
                                           double max_duration_s, const std::string& limit = "");

// Renders the case's score (read and checked against the targets by the caller: the default
// pipeline with the tongue's `simulation` settings, the case's rate and the commands' timing
// policy at that rate) and measures every expectation. A failed simulation is a SimulationError.
std::vector<CheckResult> runCheckCase(const CheckCase& c, const scores::Score& score,
                                      const scores::TargetTable& targets, const biomech::TongueModel& model,
                                      const biomech::SimulationSettings& simulation = {},
                                      scores::Transitions transitions = scores::Transitions::scaled);

// One result as `glossa check` prints it: "PASS|FAIL case: what = measured, expected range".
std::string formatCheckLine(const CheckResult& r);

// JUnit XML (one testsuite, one testcase per expectation) for CI dashboards.
std::string formatJUnit(const std::string& suite_name, const std::vector<CheckResult>& results);

}  // namespace glossa::synth
