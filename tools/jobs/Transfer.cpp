// glossa transfer AREAS.csv [--lossless] [--spectrum OUT.csv]
// Prints F1–F5 with bandwidths (poles of U_lips/U_glottis) as CSV on stdout.
#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "glossa/AtomicFile.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

namespace glossa::tools {

namespace {
struct TransferOptions {
    std::string areas, spectrum;
    bool lossless = false;
    double fmax_hz = 8000, df_hz = 5;
};
}  // namespace

Runner addTransferCommand(CLI::App& app) {
    auto opt = std::make_shared<TransferOptions>();
    CLI::App* sub = app.add_subcommand("transfer", "Exact formants (F1–F5, bandwidths) of an area function");
    sub->add_option("AREAS", opt->areas, "area function CSV: length_cm,area_cm2, glottis first")->required();
    sub->add_flag("--lossless", opt->lossless, "hard walls, no losses, ideal open end (p = 0 at the lips)");
    sub->add_option("--spectrum", opt->spectrum, "write |U_lips/U_glottis| as CSV frequency_hz,magnitude_db");
    sub->add_option("--fmax", opt->fmax_hz, "highest frequency of --spectrum, Hz")
        ->capture_default_str()
        ->check(CLI::Range(10.0, 100000.0));
    sub->add_option("--df", opt->df_hz, "frequency step of --spectrum, Hz")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 1000.0));
    sub->footer(
        "Output (stdout): formant,frequency_hz,bandwidth_hz for formants 1..5; an empty cell\n"
        "where no formant lies below 7 kHz. Physics: docs/acoustics.md.");
    return [opt]() {
        using namespace acoustics;
        const AreaFunction af = readAreaFunction(opt->areas);
        const TractAcoustics ac = opt->lossless ? TractAcoustics::lossless() : TractAcoustics{};
        const std::vector<Formant> fm = areaFunctionFormants(af, ac);
        if (!opt->spectrum.empty()) {
            std::vector<double> f;
            for (double x = 0; x <= opt->fmax_hz + 1e-9; x += opt->df_hz) f.push_back(x);
            const std::vector<double> db = transferMagnitude_db(af, ac, f);
            std::string text = "frequency_hz,magnitude_db\n";
            char buf[64];
            for (size_t i = 0; i < f.size(); ++i) {
                std::snprintf(buf, sizeof buf, "%.3f,%.4f\n", f[i], db[i]);
                text += buf;
            }
            writeTextFileAtomically(opt->spectrum, text);
        }
        std::printf("formant,frequency_hz,bandwidth_hz\n");
        for (int i = 0; i < 5; ++i) {
            if (i < static_cast<int>(fm.size()))
                std::printf("%d,%.2f,%.2f\n", i + 1, fm[i].frequency_hz, fm[i].bandwidth_hz);
            else
                std::printf("%d,,\n", i + 1);
        }
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
