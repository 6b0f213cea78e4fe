// glossa.fit (`glossa fit`: a vowel's λ targets and lips from formants, or a velar stop's from
// its closure) and glossa.check (`glossa check`: an acoustic regression suite).
#include "Python_jobs.h"
#include "glossa/jobs/Check.h"
#include "glossa/jobs/Fit.h"
#include "glossa/synth/CheckSuite.h"

namespace glossa::python {

namespace {

constexpr double kMm = 1e3;  // m → mm

py::dict lambda_mm(const scores::PhonemeTarget& t) {
    py::dict d;
    for (const auto& [m, v] : t.lambda_offset_m) d[py::str(m)] = v * kMm;
    return d;
}

py::object closureRecord(const jobs::FitResult& res, const biomech::TongueModel& model) {
    const synth::ClosureFit& r = res.stop;
    py::dict forces;
    for (size_t m = 0; m < model.muscles.size() && m < r.muscle_force_n.size(); ++m)
        forces[py::str(model.muscles[m].name)] = r.muscle_force_n[m];
    py::dict f;
    f["lambda_mm"] = lambda_mm(r.target);
    f["occluded"] = res.closed;
    f["velar_area_cm2"] = r.closure.velar_area_m2 * 1e4;
    f["contact_force_n"] = r.closure.contact_force_n;
    f["place_mm"] = py::make_tuple(r.closure.place_x_m * kMm, r.closure.place_y_m * kMm);
    f["muscle_force_n"] = forces;
    f["effort"] = r.effort;
    f["violation"] = r.violation;
    f["cost"] = r.cost;
    f["evaluations"] = r.evaluations;
    f["entry"] = res.entry;  // the target-table entry `glossa fit STOP --closure` writes
    return record(f);
}

py::object planRecord(const jobs::FitResult& res) {
    const synth::StopPlan& r = res.plan;
    py::list closures;
    for (size_t i = 0; i < r.closures.size() && i < res.contexts.size(); ++i) {
        const synth::StopClosure& c = r.closures[i];
        py::dict k;
        k["context"] = res.contexts[i];
        k["occluded"] = c.occluded;
        k["onset_ms"] = (c.onset_s - c.start_s) * kMm;
        k["release_ms"] = (c.release_s - c.end_s) * kMm;
        k["occluded_fraction"] = c.occludedFraction();
        k["median_contact_n"] = c.median_contact_n;
        k["peak_contact_n"] = c.peak_contact_n;
        k["penetration_mm"] = c.peak_penetration_m * kMm;
        k["place_mm"] = py::make_tuple(c.place_x_m * kMm, c.place_y_m * kMm);
        closures.append(record(k));
    }
    py::dict f;
    f["lambda_mm"] = lambda_mm(r.target);
    f["lead_ms"] = r.target.lead_s.value_or(0) * kMm;
    f["release_lead_ms"] = r.target.release_lead_s.value_or(0) * kMm;
    f["met"] = res.closed;
    f["closures"] = closures;
    f["effort"] = r.effort;
    f["violation"] = r.violation;
    f["cost"] = r.cost;
    f["evaluations"] = r.evaluations;
    f["entry"] = res.entry;  // the target-table entry `glossa fit STOP --closure --contexts …` writes
    return record(f);
}

py::object vowelRecord(const jobs::FitResult& res) {
    const synth::VowelFit& r = res.vowel;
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
    f["entry"] = res.entry;  // the target-table entry `glossa fit` writes, with its source
    return record(f);
}

py::object fit(py::dict a) {
    // max_evaluations=0: the fit's own budget, as None (what it meant before the tables).
    if (py::isinstance<py::int_>(a["max_evaluations"]) && a["max_evaluations"].cast<long long>() == 0)
        a["max_evaluations"] = py::none();
    jobs::FitRequest r = requestOf(jobs::fitJob(), a, {"muscles", "model"});
    const py::handle muscles = a["muscles"];
    if (py::isinstance<py::str>(muscles))
        r.muscles = muscles.cast<std::string>();
    else if (!muscles.is_none())
        for (const std::string& name : muscles.cast<std::vector<std::string>>())
            r.muscles += (r.muscles.empty() ? "" : ",") + name;
    const std::shared_ptr<const biomech::TongueModel> m = modelArgument(a["model"], r.model);
    PythonReporter report(a["progress"]);
    jobs::FitResult res = withoutGil([&] { return jobs::fit(r, report, m); });
    if (!res.contexts.empty()) return planRecord(res);
    return r.closure ? closureRecord(res, *res.model) : vowelRecord(res);
}

// Every case's results; the suite and every score it names are read before any render.
py::list check(py::dict a) {
    jobs::CheckRequest r = requestOf(jobs::checkJob(), a, {"model"});
    const std::shared_ptr<const biomech::TongueModel> m = modelArgument(a["model"], r.model);
    PythonReporter report(a["progress"]);
    const jobs::CheckOutcome out = withoutGil([&] { return jobs::check(r, report, m); });
    py::list results;
    for (const auto& res : out.results) {
        py::dict f;
        f["case"] = res.case_name;
        f["what"] = res.what;
        f["passed"] = res.pass;
        f["measured"] = res.measured;
        f["measured_text"] = res.measured_text;
        f["expected"] = res.expected;
        f["line"] = synth::formatCheckLine(res);  // as `glossa check` prints it
        results.append(record(f));
    }
    return results;
}

}  // namespace

void bindFit(py::module_& m) {
    defineJob(m, jobs::describe(jobs::fitJob()),
              {"phoneme", "F1", "F2", "F3", "closure", "start", "muscles", "effort", "max_evaluations", "lips", "model",
               "targets", "progress"},
              {{"progress", py::none()}}, fit,
              "`glossa fit`: a vowel's λ targets and lip tube from target formants F1-F3 (Hz) with minimal\n"
              "effort (BOBYQA; effort weight `effort`, at most `max_evaluations` simulations, None or 0 = the\n"
              "fit's own), or with closure=True a velar stop's (k, g) least-effort occlusion on the velum.\n"
              "start: the table entry to start from; muscles: the muscles to fit (names, a list or 'A,B').\n"
              "output=, report= write the entry and the report as the program does.\n"
              "Returns a namespace: lambda_mm, lips_mm, formants_hz, formant_error, effort, cost,\n"
              "evaluations, contour_mm (vowels); lambda_mm, occluded, velar_area_cm2, contact_force_n,\n"
              "place_mm, muscle_force_n, effort, violation, cost, evaluations (stops); with contexts= (a planned\n"
              "stop): lambda_mm, lead_ms, release_lead_ms, met, closures (one per context), effort, violation,\n"
              "cost, evaluations; entry (the TOML).");
    defineJob(
        m, jobs::describe(jobs::checkJob()), {"suite", "model", "targets", "progress"}, {{"progress", py::none()}},
        [](py::dict a) -> py::object { return check(a); },
        "`glossa check`: renders each case of a TOML suite and checks its expectations. Returns one\n"
        "namespace per expectation: case, what, passed, measured, measured_text, expected, and line\n"
        "(the program's PASS|FAIL line); junit= writes the JUnit XML.");
}

}  // namespace glossa::python
