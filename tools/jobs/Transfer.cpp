#include "glossa/jobs/Transfer.h"

#include <cstdio>

#include "glossa/AtomicFile.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

namespace glossa::jobs {

const Job<TransferRequest>& transferJob() {
    using R = TransferRequest;
    static const Job<R> job{"transfer",
                            "Exact formants (F1–F5, bandwidths) of an area function",
                            "Output (stdout): formant,frequency_hz,bandwidth_hz for formants 1..5; an empty cell\n"
                            "where no formant lies below 7 kHz. Physics: docs/acoustics.md.",
                            {
                                {.names = "AREAS",
                                 .field = &R::areas,
                                 .help = "area function CSV: length_cm,area_cm2, glottis first",
                                 .flags = kRequired},
                                {.names = "--lossless",
                                 .field = &R::lossless,
                                 .help = "hard walls, no losses, ideal open end (p = 0 at the lips)"},
                                {.names = "--spectrum",
                                 .field = &R::spectrum,
                                 .help = "write |U_lips/U_glottis| as CSV frequency_hz,magnitude_db",
                                 .flags = kOutput},
                                {.names = "--fmax",
                                 .field = &R::fmax_hz,
                                 .help = "highest frequency of --spectrum",
                                 .unit = "Hz",
                                 .check = inRange(10, 100000)},
                                {.names = "--df",
                                 .field = &R::df_hz,
                                 .help = "frequency step of --spectrum",
                                 .unit = "Hz",
                                 .check = inRange(0.01, 1000)},
                            }};
    return job;
}

TransferResult transfer(const TransferRequest& r, const acoustics::AreaFunction& af) {
    using namespace acoustics;
    validate(transferJob(), r);
    const TractAcoustics ac = r.lossless ? TractAcoustics::lossless() : TractAcoustics{};
    FormantSearch search;
    search.max_formants = r.max_formants;
    TransferResult res;
    res.formants = areaFunctionFormants(af, ac, search);
    if (!r.spectrum.empty()) {
        std::vector<double> f;
        for (double x = 0; x <= r.fmax_hz + 1e-9; x += r.df_hz) f.push_back(x);
        const std::vector<double> db = transferMagnitude_db(af, ac, f);
        std::string text = "frequency_hz,magnitude_db\n";
        char buf[64];
        for (size_t i = 0; i < f.size(); ++i) {
            std::snprintf(buf, sizeof buf, "%.3f,%.4f\n", f[i], db[i]);
            text += buf;
        }
        writeTextFileAtomically(r.spectrum, text);
    }
    res.csv = "formant,frequency_hz,bandwidth_hz\n";
    char row[96];
    for (int i = 0; i < r.max_formants; ++i) {
        if (i < static_cast<int>(res.formants.size()))
            std::snprintf(row, sizeof row, "%d,%.2f,%.2f\n", i + 1, res.formants[i].frequency_hz,
                          res.formants[i].bandwidth_hz);
        else
            std::snprintf(row, sizeof row, "%d,,\n", i + 1);
        res.csv += row;
    }
    return res;
}

TransferResult transfer(const TransferRequest& r) {
    validate(transferJob(), r);
    return transfer(r, acoustics::readAreaFunction(r.areas));
}

}  // namespace glossa::jobs
