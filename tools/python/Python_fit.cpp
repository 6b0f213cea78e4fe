// glossa.fit (`glossa fit`: a vowel's λ targets and lips from formants, or a velar stop's from
// its closure) and glossa.check (`glossa check`: an acoustic regression suite).
#include "Python_common.h"
#include "glossa/DurationLimit.h"
#include "glossa/InputError.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/CheckSuite.h"
#include "glossa/synth/Closure_to_Targets.h"
#include "glossa/synth/Formants_to_Targets.h"

namespace glossa::python {

namespace {

constexpr double kMm = 1e3;  // m → mm

py::object record(py::dict fields) { return py::module_::import("types").attr("SimpleNamespace")(**fields); }

py::dict lambda_mm(const scores::PhonemeTarget& t) {
    py::dict d;
    for (const auto& [m, v] : t.lambda_offset_m) d[py::str(m)] = v * kMm;
    return d;
}

std::string startText(py::handle start) { return start.is_none() ? std::string() : start.cast<std::string>(); }

// The start entry (the phoneme's own by default), as `glossa fit` looks it up.
const scores::PhonemeTarget& startOf(const scores::TargetTable& table, const std::string& phoneme, py::handle start) {
    return scores::startEntry(table, phoneme, startText(start));
}

py::object fitClosure(const std::string& stop, const scores::TargetTable& table, py::handle start,
                      const biomech::TongueModel& model, py::handle muscles, int max_evaluations,
                      const PythonProgress& progress) {
    synth::ClosureFitSettings s;
    if (!muscles.is_none()) s.muscles = muscles.cast<std::vector<std::string>>();
    if (max_evaluations > 0) s.max_evaluations = max_evaluations;
    const scores::PhonemeTarget& from = startOf(table, stop, start);
    const synth::ClosureFit r = withoutGil([&] {
        return synth::fitClosure(from, model, s,
                                 [&](int n, double) { progress("fit", double(n) / s.max_evaluations); });
    });
    py::dict forces;
    for (size_t m = 0; m < model.muscles.size() && m < r.muscle_force_n.size(); ++m)
        forces[py::str(model.muscles[m].name)] = r.muscle_force_n[m];
    py::dict f;
    f["lambda_mm"] = lambda_mm(r.target);
    f["occluded"] = r.closure.occluded && r.closure.contact_force_n >= s.contact_min_n &&
                    r.closure.contact_force_n <= s.contact_max_n;
    f["velar_area_cm2"] = r.closure.velar_area_m2 * 1e4;
    f["contact_force_n"] = r.closure.contact_force_n;
    f["place_mm"] = py::make_tuple(r.closure.place_x_m * kMm, r.closure.place_y_m * kMm);
    f["muscle_force_n"] = forces;
    f["effort"] = r.effort;
    f["violation"] = r.violation;
    f["cost"] = r.cost;
    f["evaluations"] = r.evaluations;
    // The target-table entry `glossa fit STOP --closure` would write.
    f["entry"] = synth::closureFitEntry(stop, r, from.stop ? from : table.at("k"),
                                        synth::closureFitCommand(stop, s, startText(start)));
    return record(f);
}

py::object fit(const std::string& phoneme_arg, py::object F1, py::object F2, py::object F3, bool closure,
               py::object start, py::object muscles, double effort, int max_evaluations, bool lips,
               py::object model_arg, py::object targets_arg, py::object progress_arg) {
    const std::string phoneme =
        closure ? synth::fitStopPhoneme(phoneme_arg)
                : synth::fitVowelPhoneme(phoneme_arg, !F1.is_none() && !F2.is_none() && !F3.is_none());
    const scores::TargetTable table = targetsOf(targets_arg);
    const std::shared_ptr<biomech::TongueModel> model = modelOf(model_arg);
    const PythonProgress progress{progress_arg};
    if (closure) return fitClosure(phoneme, table, start, *model, muscles, max_evaluations, progress);
    synth::VowelFitSettings s;
    if (!muscles.is_none()) s.muscles = muscles.cast<std::vector<std::string>>();
    s.effort_weight = effort;
    if (max_evaluations > 0) s.max_evaluations = max_evaluations;
    s.fit_lips = lips;
    const std::array<double, 3> t{F1.cast<double>(), F2.cast<double>(), F3.cast<double>()};
    const scores::PhonemeTarget& from = startOf(table, phoneme, start);
    const synth::VowelFit r = withoutGil([&] {
        return synth::fitVowel(t, from, *model, s,
                               [&](int n, double) { progress("fit", double(n) / s.max_evaluations); });
    });
    if (r.formants.size() < 3) throw SimulationError("fit: no candidate gave an open vowel tract");
    py::list f_hz, contour;
    for (const auto& x : r.formants) f_hz.append(x.frequency_hz);
    for (const auto& p : r.contour_m) contour.append(py::make_tuple(p[0] * kMm, p[1] * kMm));
    py::dict f;
    f["lambda_mm"] = lambda_mm(r.target);
    f["lips_mm"] = py::dict(py::arg("height") = r.target.lips.opening_height_m * kMm,
                            py::arg("width") = r.target.lips.opening_width_m * kMm,
                            py::arg("length") = r.target.lips.length_m * kMm);
    f["formants_hz"] = f_hz;
    f["formant_error"] = r.formant_error;
    f["effort"] = r.effort;
    f["cost"] = r.cost;
    f["evaluations"] = r.evaluations;
    f["contour_mm"] = contour;
    f["entry"] = synth::vowelFitEntry(phoneme, r, synth::vowelFitCommand(phoneme, t, s, startText(start)));
    return record(f);
}

// Every case's results; the suite and every score it names are read before any render.
py::list check(const std::string& suite_path, py::object model_arg, py::object targets_arg, py::object progress_arg) {
    const synth::CheckSuite suite = synth::readCheckSuite(suite_path);
    const scores::TargetTable targets = targetsOf(targets_arg);
    const std::shared_ptr<biomech::TongueModel> model = modelOf(model_arg);
    const std::vector<scores::Score> scores_of_cases =
        synth::readCheckScores(suite, targets, kDefaultMaxDuration_s, "--max-duration");
    const PythonProgress progress{progress_arg};
    py::list out;
    for (size_t i = 0; i < suite.cases.size(); ++i) {
        progress(suite.cases[i].name.c_str(), double(i) / suite.cases.size());
        const auto results =
            withoutGil([&] { return synth::runCheckCase(suite.cases[i], scores_of_cases[i], targets, *model); });
        for (const auto& r : results) {
            py::dict f;
            f["case"] = r.case_name;
            f["what"] = r.what;
            f["passed"] = r.pass;
            f["measured"] = r.measured;
            f["measured_text"] = r.measured_text;
            f["expected"] = r.expected;
            f["line"] = synth::formatCheckLine(r);  // as `glossa check` prints it
            out.append(record(f));
        }
    }
    return out;
}

}  // namespace

void bindFit(py::module_& m) {
    m.def("fit", &fit, py::arg("phoneme"), py::arg("F1") = py::none(), py::arg("F2") = py::none(),
          py::arg("F3") = py::none(), py::arg("closure") = false, py::arg("start") = py::none(),
          py::arg("muscles") = py::none(), py::arg("effort") = 0.001, py::arg("max_evaluations") = 0,
          py::arg("lips") = true, py::arg("model") = py::none(), py::arg("targets") = py::none(),
          py::arg("progress") = py::none(),
          "`glossa fit`: a vowel's λ targets and lip tube from target formants F1-F3 (Hz) with minimal\n"
          "effort (BOBYQA; effort weight `effort`, at most `max_evaluations` simulations, 0 = the\n"
          "default), or with closure=True a velar stop's (k, g) least-effort occlusion on the velum.\n"
          "start: the table entry to start from; muscles: the muscles to fit (list of names).\n"
          "Returns a namespace: lambda_mm, lips_mm, formants_hz, formant_error, effort, cost,\n"
          "evaluations, contour_mm (vowels); lambda_mm, occluded, velar_area_cm2, contact_force_n,\n"
          "place_mm, muscle_force_n, effort, violation, cost, evaluations (stops).");
    m.def("check", &check, py::arg("suite"), py::arg("model") = py::none(), py::arg("targets") = py::none(),
          py::arg("progress") = py::none(),
          "`glossa check`: renders each case of a TOML suite and checks its expectations. Returns one\n"
          "namespace per expectation: case, what, passed, measured, measured_text, expected, and line\n"
          "(the program's PASS|FAIL line).");
}

}  // namespace glossa::python
