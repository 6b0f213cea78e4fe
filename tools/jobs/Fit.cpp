// glossa fit VOWEL --F1 HZ --F2 HZ --F3 HZ [--start PHONEME] [--muscles LIST] [--effort W]
//                  [--max-evaluations N] [-o TARGET.toml] [--report REPORT.csv]
// glossa fit k --closure [--start PHONEME] [--muscles LIST] [--max-evaluations N] [-o …] [--report …]
// A vowel's λ targets and lip tube from formant targets with minimal effort (Formants_to_Targets);
// a velar stop's λ targets: the least effort that closes the tract at the velum (Closure_to_Targets).
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "Commands.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Closure_to_Targets.h"
#include "glossa/synth/Formants_to_Targets.h"

namespace glossa::tools {

namespace {

struct FitOptions {
    std::string vowel, start, muscles, output, report, contact = "nodes";
    std::string model = biomech::defaultTongueModelPath(), targets = scores::defaultTargetTablePath();
    double f1 = 0, f2 = 0, f3 = 0, effort = 0.001, tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
    int max_evaluations = 200;
    bool no_lips = false, closure = false;
};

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

std::string reportCsv(const std::array<double, 3>& t, const synth::VowelFit& r) {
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

int runClosureFit(const FitOptions& opt) {
    const std::string stop = synth::fitStopPhoneme(opt.vowel);
    const scores::TargetTable table = scores::readTargetTable(opt.targets);
    const scores::PhonemeTarget& from = scores::startEntry(table, stop, opt.start);
    const biomech::TongueModel model = biomech::readTongueModel(opt.model);
    synth::ClosureFitSettings s;
    if (!opt.muscles.empty()) s.muscles = muscleList(opt.muscles, model);
    s.max_evaluations = opt.max_evaluations == FitOptions{}.max_evaluations ? s.max_evaluations : opt.max_evaluations;
    s.simulation.tolerance_m = 1e-3 * opt.tolerance_mm;
    if (opt.contact == "curve") s.simulation.forces.contact.surface = biomech::ContactSurface::curve;
    const bool tty = ::isatty(2);
    const synth::ClosureFit r = synth::fitClosure(from, model, s, [&](int n, double cost) {
        if (tty) std::fprintf(stderr, "\rfit: %d simulations, cost %.5f", n, cost);
    });
    if (tty) std::fprintf(stderr, "\n");
    // The stop's lips, glottis and aspiration from the start entry (/k/'s when it starts from a vowel).
    const std::string entry =
        synth::closureFitEntry(stop, r, from.stop ? from : table.at("k"), synth::closureFitCommand(stop, s, opt.start));
    if (!opt.report.empty()) writeTextFileAtomically(opt.report, closureReportCsv(r, model));
    if (opt.output.empty())
        std::fwrite(entry.data(), 1, entry.size(), stdout);
    else
        writeTextFileAtomically(opt.output, entry);
    std::fprintf(stderr,
                 "fit: %s at (%.1f, %.1f) mm, velar area %.4f cm2, contact %.2f N, effort %.3f, %d simulations\n",
                 r.closure.occluded ? "occluded" : "NOT occluded", r.closure.place_x_m * 1e3, r.closure.place_y_m * 1e3,
                 r.closure.velar_area_m2 * 1e4, r.closure.contact_force_n, r.effort, r.evaluations);
    const bool closed = r.closure.occluded && r.closure.contact_force_n >= s.contact_min_n &&
                        r.closure.contact_force_n <= s.contact_max_n;
    return closed ? static_cast<int>(kOk) : static_cast<int>(kSimulationFailed);
}

}  // namespace

Runner addFitCommand(CLI::App& app) {
    auto opt = std::make_shared<FitOptions>();
    CLI::App* sub = app.add_subcommand(
        "fit", "Find a vowel's λ targets and lips from formant targets with minimal effort (Perrier & Ma 2008)");
    sub->add_option("VOWEL", opt->vowel, "the vowel (X-SAMPA or IPA), or with --closure the stop (k, g)")->required();
    sub->add_option("--F1", opt->f1, "target F1, Hz (vowels: required)")->check(CLI::Range(100.0, 1500.0));
    sub->add_option("--F2", opt->f2, "target F2, Hz (vowels: required)")->check(CLI::Range(400.0, 3500.0));
    sub->add_option("--F3", opt->f3, "target F3, Hz (vowels: required)")->check(CLI::Range(1200.0, 4500.0));
    sub->add_flag("--closure", opt->closure,
                  "fit a velar stop: the least effort that occludes the tract at the velum with "
                  "0.5–5 N of contact (default muscles GGP,GGM,GGA,STY,HG,MH,IL,SL,VERT; λ within −100…0 mm)");
    sub->add_option("--start", opt->start,
                    "start from this phoneme's entry in the target table (default: the vowel's own)");
    sub->add_option("--muscles", opt->muscles,
                    "muscles to fit, comma-separated (default GGP,GGM,GGA,STY,HG,IL,SL,VERT)");
    sub->add_option("--effort", opt->effort, "weight w of the effort term")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 10.0));
    sub->add_option("--max-evaluations", opt->max_evaluations, "tongue simulations at most")
        ->capture_default_str()
        ->check(CLI::Range(1, 5000));
    sub->add_flag("--no-lips", opt->no_lips, "keep the start's lip tube");
    addToleranceOption(sub, opt->tolerance_mm);
    addContactOption(sub, opt->contact);
    sub->add_option("-o,--output", opt->output, "write the fitted [phoneme.V] entry (TOML; default: standard output)");
    sub->add_option("--report", opt->report,
                    "fit report CSV: targets, achieved formants, effort, evaluations, tongue contour");
    sub->add_option("--model", opt->model, "tongue model file")->capture_default_str();
    sub->add_option("--targets", opt->targets, "phoneme target table with the start (TOML)")->capture_default_str();
    sub->footer("Cost = Σ ln²(F_i/T_i) + w·Σ F_m/F_max,m over F1–F3 of the posture held 0.35 s after a 0.1 s ramp.");
    return [opt]() {
        if (opt->closure) return runClosureFit(*opt);
        const std::string vowel = synth::fitVowelPhoneme(opt->vowel, opt->f1 != 0 && opt->f2 != 0 && opt->f3 != 0);
        const scores::TargetTable table = scores::readTargetTable(opt->targets);
        const scores::PhonemeTarget& from = scores::startEntry(table, vowel, opt->start);
        const biomech::TongueModel model = biomech::readTongueModel(opt->model);
        synth::VowelFitSettings s;
        if (!opt->muscles.empty()) s.muscles = muscleList(opt->muscles, model);
        s.effort_weight = opt->effort;
        s.max_evaluations = opt->max_evaluations;
        s.fit_lips = !opt->no_lips;
        s.simulation.tolerance_m = 1e-3 * opt->tolerance_mm;
        if (opt->contact == "curve") s.simulation.forces.contact.surface = biomech::ContactSurface::curve;
        const std::array<double, 3> t{opt->f1, opt->f2, opt->f3};
        const bool tty = ::isatty(2);
        const synth::VowelFit r = synth::fitVowel(t, from, model, s, [&](int n, double cost) {
            if (tty) std::fprintf(stderr, "\rfit: %d simulations, cost %.5f", n, cost);
        });
        if (tty) std::fprintf(stderr, "\n");
        if (r.formants.size() < 3) throw SimulationError("fit: no candidate gave an open vowel tract");
        // The whole command in the entry's `source`, so that it reproduces the fit.
        const std::string entry = synth::vowelFitEntry(vowel, r, synth::vowelFitCommand(vowel, t, s, opt->start));
        if (!opt->report.empty()) writeTextFileAtomically(opt->report, reportCsv(t, r));
        if (opt->output.empty())
            std::fwrite(entry.data(), 1, entry.size(), stdout);
        else
            writeTextFileAtomically(opt->output, entry);
        std::fprintf(stderr, "fit: %.0f/%.0f/%.0f Hz for %.0f/%.0f/%.0f, effort %.3f, %d simulations\n",
                     r.formants[0].frequency_hz, r.formants[1].frequency_hz, r.formants[2].frequency_hz, t[0], t[1],
                     t[2], r.effort, r.evaluations);
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
