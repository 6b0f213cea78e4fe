#include "glossa/jobs/Transfer.h"

#include <cstdio>

#include "NasalPort.h"
#include "glossa/AtomicFile.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

namespace glossa::jobs {

const Job<TransferRequest>& transferJob() {
    using R = TransferRequest;
    static const Job<R> job{
        "transfer",
        "Exact formants (F1–F5, bandwidths) of an area function",
        "Output (stdout): formant,frequency_hz,bandwidth_hz for formants 1..5; an empty cell\n"
        "where no formant lies below 7 kHz. With the nasal port open (--nasal-port, or the file's\n"
        "nasal_port_cm2 column) the formants are the poles of the tract with its nose, and --zeros\n"
        "lists its antiresonances (none with the port closed). Physics: docs/acoustics.md.",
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
             .help = "write |U_out/U_glottis| as CSV frequency_hz,magnitude_db (U_out: the lips' and nostrils' "
                     "flow)",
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
            nasalPortRow(&R::nasal_port_cm2),
            nasalPortAtRow(&R::nasal_port_at_cm),
            {.names = "--zeros",
             .field = &R::zeros,
             .help = "write the antiresonances (zeros of U_out/U_glottis, nasal port open) as CSV "
                     "antiresonance,frequency_hz,bandwidth_hz",
             .flags = kOutput},
        }};
    return job;
}

namespace {

// `rows` as CSV: NAME,frequency_hz,bandwidth_hz for 1..count, empty cells where there is none.
std::string formantRows(const char* name, const std::vector<acoustics::Formant>& rows, int count) {
    std::string text = std::string(name) + ",frequency_hz,bandwidth_hz\n";
    char buf[96];
    for (int i = 0; i < count; ++i) {
        if (i < static_cast<int>(rows.size()))
            std::snprintf(buf, sizeof buf, "%d,%.2f,%.2f\n", i + 1, rows[i].frequency_hz, rows[i].bandwidth_hz);
        else
            std::snprintf(buf, sizeof buf, "%d,,\n", i + 1);
        text += buf;
    }
    return text;
}

}  // namespace

TransferResult transfer(const TransferRequest& r, acoustics::AreaFunction af, const std::string& name) {
    using namespace acoustics;
    validate(transferJob(), r);
    std::vector<AreaFunction> one = {std::move(af)};
    applyNasalPort(one, name, r.nasal_port_cm2, r.nasal_port_at_cm);
    const AreaFunction& tract = one.front();
    const TractAcoustics ac = r.lossless ? TractAcoustics::lossless() : TractAcoustics{};
    FormantSearch search;
    search.max_formants = r.max_formants;
    TransferResult res;
    res.formants = areaFunctionFormants(tract, ac, search);
    if (!r.zeros.empty())
        writeTextFileAtomically(r.zeros, formantRows("antiresonance", areaFunctionZeros(tract, ac), 5));
    if (!r.spectrum.empty()) {
        std::vector<double> f;
        for (double x = 0; x <= r.fmax_hz + 1e-9; x += r.df_hz) f.push_back(x);
        const std::vector<double> db = transferMagnitude_db(tract, ac, f);
        std::string text = "frequency_hz,magnitude_db\n";
        char buf[64];
        for (size_t i = 0; i < f.size(); ++i) {
            std::snprintf(buf, sizeof buf, "%.3f,%.4f\n", f[i], db[i]);
            text += buf;
        }
        writeTextFileAtomically(r.spectrum, text);
    }
    res.csv = formantRows("formant", res.formants, r.max_formants);
    return res;
}

TransferResult transfer(const TransferRequest& r) {
    validate(transferJob(), r);
    return transfer(r, acoustics::readAreaFunction(r.areas), r.areas);
}

}  // namespace glossa::jobs
