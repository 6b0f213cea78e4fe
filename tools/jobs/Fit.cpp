#include "glossa/jobs/Fit.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "Rows.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/scores/Score.h"

namespace glossa::jobs {

const Job<FitRequest>& fitJob() {
    using R = FitRequest;
    // The order of the rows is the order of the recorded command's options.
    static const Job<R> job{
        "fit",
        "Find a vowel's λ targets and lips from formant targets with minimal effort (Perrier & Ma 2008)",
        "Cost = Σ ln²(F_i/T_i) + w·Σ F_m/F_max,m over F1–F3 of the posture held 0.35 s after a 0.1 s ramp.",
        {
            {.names = "VOWEL",
             .field = &R::phoneme,
             .help = "the vowel (X-SAMPA or IPA), or with --closure the stop (k, g)",
             .flags = kRequired | kRecorded,
             .python = "phoneme"},
            {.names = "--F1",
             .field = &R::f1_hz,
             .help = "target F1 (vowels: required)",
             .unit = "Hz",
             .check = inRange(100, 1500),
             .flags = kRecorded,
             .python = "F1"},
            {.names = "--F2",
             .field = &R::f2_hz,
             .help = "target F2 (vowels: required)",
             .unit = "Hz",
             .check = inRange(400, 3500),
             .flags = kRecorded,
             .python = "F2"},
            {.names = "--F3",
             .field = &R::f3_hz,
             .help = "target F3 (vowels: required)",
             .unit = "Hz",
             .check = inRange(1200, 4500),
             .flags = kRecorded,
             .python = "F3"},
            {.names = "--closure",
             .field = &R::closure,
             .help = "fit a velar stop: the least effort that occludes the tract at the velum with "
                     "0.5–5 N of contact (default muscles GGP,GGM,GGA,STY,HG,MH,IL,SL,VERT; λ within −100…0 mm)",
             .flags = kRecorded},
            {.names = "--contexts",
             .field = &R::contexts,
             .help = "with --closure: plan the stop on V-stop-V utterances at the normal rate, one per vowel "
                     "(comma-separated, e.g. a,i,u): the least effort occluding the tract on the velum for ≥ 60 % of "
                     "the stop's segment, from within 20 ms of its start to within 20 ms of its end, with 0.5–5 N of "
                     "contact and ≤ 0.5 mm of penetration; also fits the stop's lead and release lead",
             .flags = kRecorded},
            {.names = "--effort",
             .field = &R::effort,
             .help = "weight w of the effort term",
             .check = inRange(0, 10),
             .flags = kRecorded | kAlwaysRecorded},
            {.names = "--start",
             .field = &R::start,
             .help = "start from this phoneme's entry in the target table (default: the vowel's own)"},
            {.names = "--start-lambda",
             .field = &R::start_lambda,
             .help = "start from these λ offsets instead, MUSCLE=MM,… ('rest': none); the fit's entry records its "
                     "start so, with --start-lips (and --start-timing), to be reproducible from its command alone",
             .flags = kRecorded | kAlwaysRecorded},
            {.names = "--start-lips",
             .field = &R::start_lips,
             .help = "start from this lip tube instead, HEIGHT,WIDTH,LENGTH in mm",
             .flags = kRecorded | kAlwaysRecorded},
            {.names = "--start-timing",
             .field = &R::start_timing,
             .help = "with --contexts: start from this command timing instead, LEAD,RELEASE_LEAD in ms",
             .flags = kRecorded | kAlwaysRecorded},
            {.names = "--muscles",
             .field = &R::muscles,
             .help = "muscles to fit, comma-separated (default GGP,GGM,GGA,STY,HG,IL,SL,VERT)",
             .flags = kRecorded},
            {.names = "--max-evaluations",
             .field = &R::max_evaluations,
             .help = "tongue simulations at most (default 200; with --closure 300)",
             .check = inRange(1, 5000),
             .flags = kRecorded},
            toleranceRow(&R::tolerance_mm),
            contactRow(&R::contact),
            {.names = "--no-lips",
             .field = &R::no_lips,
             .help = "keep the start's lip tube",
             .flags = kRecorded | kNegated,
             .python = "lips"},
            {.names = "-o,--output",
             .field = &R::output,
             .help = "write the fitted [phoneme.V] entry (TOML; default: standard output)",
             .flags = kOutput},
            {.names = "--report",
             .field = &R::report,
             .help = "fit report CSV: targets, achieved formants, effort, evaluations, tongue contour",
             .flags = kOutput},
            modelRow(&R::model),
            targetsRow(&R::targets, "phoneme target table with the start (TOML)"),
        }};
    return job;
}

namespace {

// The phoneme of a fit, checked: a vowel with its three formant targets, or a velar stop.
std::string fitPhoneme(const FitRequest& r) {
    if (r.closure) {
        const std::string stop = scores::canonicalPhoneme(r.phoneme);
        if (stop != "k" && stop != "g")
            throw InputError("VOWEL", 0, "--closure fits a velar stop (k, g), not '" + r.phoneme + "'");
        return stop;
    }
    if (!r.f1_hz || !r.f2_hz || !r.f3_hz) throw InputError("--F1", 0, "a vowel fit needs --F1, --F2 and --F3");
    const std::string vowel = scores::canonicalPhoneme(r.phoneme);
    if (vowel.empty() || vowel == "_" || vowel == "k" || vowel == "g")
        throw InputError("VOWEL", 0, "'" + r.phoneme + "' is not a vowel");
    return vowel;
}

std::vector<std::string> muscleList(const std::string& list, const biomech::TongueModel& model) {
    std::vector<std::string> out;
    std::stringstream ss(list);
    for (std::string m; std::getline(ss, m, ',');)
        if (!model.muscle(m))
            throw InputError("--muscles", 0, "unknown muscle '" + m + "'");
        else
            out.push_back(m);
    return out;
}

// The fit's start: the table's entry (--start, or the phoneme's own), with the λ, lips and timing
// given in its place.
scores::PhonemeTarget startOf(const FitRequest& r, const scores::TargetTable& table, const std::string& phoneme) {
    scores::PhonemeTarget from = scores::startEntry(table, phoneme, r.start, "--start");
    if (!r.start_lambda.empty()) scores::readStartLambda(r.start_lambda, "--start-lambda", from);
    if (!r.start_lips.empty()) scores::readStartLips(r.start_lips, "--start-lips", from);
    if (!r.start_timing.empty()) scores::readStartTiming(r.start_timing, "--start-timing", from);
    return from;
}

// The context vowels of a planned stop, canonical, each a vowel of the table.
std::vector<std::string> contextList(const std::string& list, const scores::TargetTable& table) {
    std::vector<std::string> out;
    std::stringstream ss(list);
    for (std::string v; std::getline(ss, v, ',');) {
        const std::string ph = scores::canonicalPhoneme(v);
        if (ph.empty() || !table.phonemes.count(ph) || table.at(ph).stop || ph == "_")
            throw InputError("--contexts", 0, "'" + v + "' is not a vowel of the target table");
        out.push_back(ph);
    }
    if (out.empty()) throw InputError("--contexts", 0, "no context vowel");
    return out;
}

biomech::SimulationSettings simulationOf(const FitRequest& r) {
    biomech::SimulationSettings s;
    s.tolerance_m = 1e-3 * r.tolerance_mm;
    s.forces.contact.surface = r.contact;
    return s;
}

// The command that reproduces the fit: the recorded rows that apply to its kind, the start
// written out (its λ and lips, and a plan's timing), the muscles and the budget only when not the
// fit's own.
std::string recordedCommand(const FitRequest& given, const FitResult& res, const scores::PhonemeTarget& from,
                            const scores::TargetTable& table, const std::vector<std::string>& muscles,
                            const std::vector<std::string>& default_muscles, int default_evaluations) {
    FitRequest r = given;
    r.phoneme = res.phoneme;  // canonical
    r.start_lambda = scores::startLambdaText(from);
    r.start_lips = scores::startLipsText(from);
    r.start_timing = scores::startTimingText(from, table.timing);
    r.contexts.clear();
    for (const std::string& v : res.contexts) r.contexts += (r.contexts.empty() ? "" : ",") + v;
    const bool plan = !res.contexts.empty();
    return commandLine(fitJob(), r, [&](const Option<FitRequest>& o) {
        const std::string name = describe(o).name();
        if (name == "--muscles") return muscles != default_muscles;
        if (name == "--max-evaluations") return res.max_evaluations != default_evaluations;
        if (name == "--start-timing") return plan;
        if (r.closure)
            return name != "--F1" && name != "--F2" && name != "--F3" && name != "--effort" && name != "--no-lips";
        return name != "--contexts";
    });
}

std::string closureReportCsv(const synth::ClosureFit& r, const biomech::TongueModel& model) {
    std::ostringstream o;
    char buf[512];
    o << "quantity,value\n";
    std::snprintf(buf, sizeof buf,
                  "occluded,%d\nvelar_area_cm2,%.5f\nother_occlusions,%.0f\ncontact_force_n,%.3f\n"
                  "place_x_mm,%.2f\nplace_y_mm,%.2f\neffort,%.4f\nviolation,%.6f\ncost,%.6f\nevaluations,%d\n",
                  r.closure.occluded ? 1 : 0, r.closure.velar_area_m2 * 1e4, r.closure.other_occlusions,
                  r.closure.contact_force_n, r.closure.place_x_m * 1e3, r.closure.place_y_m * 1e3, r.effort,
                  r.violation, r.cost, r.evaluations);
    o << buf;
    for (size_t m = 0; m < model.muscles.size() && m < r.muscle_force_n.size(); ++m) {
        std::snprintf(buf, sizeof buf, "%s_force_n,%.3f\n%s_max_force_n,%.1f\n", model.muscles[m].name.c_str(),
                      r.muscle_force_n[m], model.muscles[m].name.c_str(), model.muscles[m].max_force_n);
        o << buf;
    }
    return o.str();
}

std::string stopPlanReportCsv(const synth::StopPlan& r, const std::vector<std::string>& contexts,
                              const biomech::TongueModel& model) {
    std::ostringstream o;
    char buf[512];
    o << "context,occluded,onset_ms,release_ms,occluded_pct,longest_ms,median_contact_n,peak_contact_n,penetration_mm,"
         "place_x_mm,place_y_mm,place_arc_mm";
    for (const auto& m : model.muscles) o << "," << m.name << "_peak_n";
    o << "\n";
    for (size_t i = 0; i < r.closures.size() && i < contexts.size(); ++i) {
        const synth::StopClosure& c = r.closures[i];
        std::snprintf(buf, sizeof buf, "%s,%d,%.1f,%.1f,%.1f,%.1f,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f", contexts[i].c_str(),
                      c.occluded ? 1 : 0, (c.onset_s - c.start_s) * 1e3, (c.release_s - c.end_s) * 1e3,
                      100 * c.occludedFraction(), c.longest_s * 1e3, c.median_contact_n, c.peak_contact_n,
                      c.peak_penetration_m * 1e3, c.place_x_m * 1e3, c.place_y_m * 1e3, c.place_arc_m * 1e3);
        o << buf;
        for (double f : c.peak_muscle_force_n) {
            std::snprintf(buf, sizeof buf, ",%.2f", f);
            o << buf;
        }
        o << "\n";
    }
    return o.str();
}

std::string vowelReportCsv(const std::array<double, 3>& t, const synth::VowelFit& r) {
    std::ostringstream o;
    char buf[120];
    o << "quantity,value\n";
    for (int i = 0; i < 3; ++i) {
        std::snprintf(buf, sizeof buf, "target_F%d_hz,%.1f\nachieved_F%d_hz,%.1f\n", i + 1, t[i], i + 1,
                      r.formants.size() > static_cast<size_t>(i) ? r.formants[i].frequency_hz : NAN);
        o << buf;
    }
    std::snprintf(buf, sizeof buf, "formant_error,%.6f\neffort,%.4f\ncost,%.6f\nevaluations,%d\n", r.formant_error,
                  r.effort, r.cost, r.evaluations);
    o << buf;
    for (size_t k = 0; k < r.contour_m.size(); ++k) {
        std::snprintf(buf, sizeof buf, "contour_%zu_x_mm,%.3f\ncontour_%zu_y_mm,%.3f\n", k, r.contour_m[k][0] * 1e3, k,
                      r.contour_m[k][1] * 1e3);
        o << buf;
    }
    return o.str();
}

// Progress: the share of the budget used, and the best cost so far.
std::function<void(int, double)> fitProgress(Reporter& report, int budget) {
    return [&report, budget](int n, double cost) {
        char detail[64];
        std::snprintf(detail, sizeof detail, "%d simulations, cost %.5f", n, cost);
        report.progress("fit", static_cast<double>(n) / budget, detail);
    };
}

void planStop(const scores::TargetTable& table, const scores::PhonemeTarget& from, const biomech::TongueModel& model,
              const synth::ClosureFitSettings& closure, Reporter& report, FitResult& res) {
    synth::StopPlanSettings s;
    s.closure = closure;
    s.contexts = res.contexts;
    const size_t utterances = s.contexts.size();
    res.plan = synth::planStop(res.phoneme, from, table, model, s, [&](int n, double cost) {
        char detail[96];
        std::snprintf(detail, sizeof detail, "%d evaluations (%zu utterances each), cost %.5f", n, utterances, cost);
        report.progress("fit", static_cast<double>(n) / closure.max_evaluations, detail);
    });
    res.closed = res.plan.violation == 0;
}

void fitClosure(const FitRequest& r, const scores::TargetTable& table, const scores::PhonemeTarget& from,
                const biomech::TongueModel& model, Reporter& report, FitResult& res) {
    synth::ClosureFitSettings s;
    const synth::ClosureFitSettings d;
    if (!r.muscles.empty()) s.muscles = muscleList(r.muscles, model);
    if (r.max_evaluations) s.max_evaluations = *r.max_evaluations;
    s.simulation = simulationOf(r);
    res.max_evaluations = s.max_evaluations;
    res.contact_min_n = s.contact_min_n;
    res.contact_max_n = s.contact_max_n;
    if (!r.contexts.empty()) res.contexts = contextList(r.contexts, table);
    res.command = recordedCommand(r, res, from, table, s.muscles, d.muscles, d.max_evaluations);
    if (!res.contexts.empty()) {
        planStop(table, from, model, s, report, res);
        res.entry = synth::stopPlanEntry(res.phoneme, res.plan, res.contexts, res.command);
        res.report_csv = stopPlanReportCsv(res.plan, res.contexts, model);
        return;
    }
    res.stop = synth::fitClosure(from, model, s, fitProgress(report, s.max_evaluations));
    const synth::ClosureFit& c = res.stop;
    res.closed = c.closure.occluded && c.closure.contact_force_n >= s.contact_min_n &&
                 c.closure.contact_force_n <= s.contact_max_n;
    // The stop's lips, glottis and aspiration from the start entry (/k/'s when it starts from a vowel).
    res.entry = synth::closureFitEntry(res.phoneme, c, from.stop ? from : table.at("k"), res.command);
    res.report_csv = closureReportCsv(c, model);
}

void fitVowel(const FitRequest& r, const scores::TargetTable& table, const scores::PhonemeTarget& from,
              const biomech::TongueModel& model, Reporter& report, FitResult& res) {
    synth::VowelFitSettings s;
    const synth::VowelFitSettings d;
    if (!r.muscles.empty()) s.muscles = muscleList(r.muscles, model);
    s.effort_weight = r.effort;
    if (r.max_evaluations) s.max_evaluations = *r.max_evaluations;
    s.fit_lips = !r.no_lips;
    s.simulation = simulationOf(r);
    res.max_evaluations = s.max_evaluations;
    const std::array<double, 3> t{*r.f1_hz, *r.f2_hz, *r.f3_hz};
    res.vowel = synth::fitVowel(t, from, model, s, fitProgress(report, s.max_evaluations));
    if (res.vowel.formants.size() < 3) throw SimulationError("fit: no candidate gave an open vowel tract");
    res.command = recordedCommand(r, res, from, table, s.muscles, d.muscles, d.max_evaluations);
    res.entry = synth::vowelFitEntry(res.phoneme, res.vowel, res.command);
    res.report_csv = vowelReportCsv(t, res.vowel);
}

std::string summaryLine(const FitRequest& r, const FitResult& res) {
    char line[256];
    if (!res.contexts.empty()) {
        std::snprintf(line, sizeof line, "fit: %s, effort %.3f, %d evaluations",
                      res.closed ? "every context meets the constraints" : "constraints NOT met", res.plan.effort,
                      res.plan.evaluations);
    } else if (r.closure) {
        const synth::ClosureFit& c = res.stop;
        std::snprintf(line, sizeof line,
                      "fit: %s at (%.1f, %.1f) mm, velar area %.4f cm2, contact %.2f N, effort %.3f, %d simulations",
                      c.closure.occluded ? "occluded" : "NOT occluded", c.closure.place_x_m * 1e3,
                      c.closure.place_y_m * 1e3, c.closure.velar_area_m2 * 1e4, c.closure.contact_force_n, c.effort,
                      c.evaluations);
    } else {
        const synth::VowelFit& v = res.vowel;
        std::snprintf(line, sizeof line, "fit: %.0f/%.0f/%.0f Hz for %.0f/%.0f/%.0f, effort %.3f, %d simulations",
                      v.formants[0].frequency_hz, v.formants[1].frequency_hz, v.formants[2].frequency_hz, *r.f1_hz,
                      *r.f2_hz, *r.f3_hz, v.effort, v.evaluations);
    }
    return line;
}

}  // namespace

FitResult fit(const FitRequest& r, Reporter& report, std::shared_ptr<const biomech::TongueModel> given) {
    validate(fitJob(), r);
    FitResult res;
    res.phoneme = fitPhoneme(r);
    const scores::TargetTable table = scores::readTargetTable(r.targets);
    const scores::PhonemeTarget from = startOf(r, table, res.phoneme);
    res.model =
        given ? std::move(given) : std::make_shared<const biomech::TongueModel>(biomech::readTongueModel(r.model));
    if (r.closure)
        fitClosure(r, table, from, *res.model, report, res);
    else
        fitVowel(r, table, from, *res.model, report, res);
    if (!r.report.empty()) writeTextFileAtomically(r.report, res.report_csv);
    if (r.output.empty())
        report.print(res.entry);
    else
        writeTextFileAtomically(r.output, res.entry);
    report.message(summaryLine(r, res));
    return res;
}

}  // namespace glossa::jobs
