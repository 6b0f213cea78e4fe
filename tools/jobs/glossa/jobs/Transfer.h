// transfer: the exact formants (F1–F5, bandwidths) and the spectrum of an area function.
#pragma once
#include <string>
#include <vector>

#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/jobs/Options.h"

namespace glossa::jobs {

struct TransferRequest {
    std::string areas, spectrum;
    bool lossless = false;
    double fmax_hz = 8000, df_hz = 5;
    int max_formants = acoustics::FormantSearch{}.max_formants;  // not an option: the rows printed (Python's)
};
const Job<TransferRequest>& transferJob();

struct TransferResult {
    std::vector<acoustics::Formant> formants;
    std::string csv;  // formant,frequency_hz,bandwidth_hz, one row per formant asked for: what the program prints
};
// Writes the spectrum when asked. `af`: the area function (read from r.areas by the short form).
TransferResult transfer(const TransferRequest& r, const acoustics::AreaFunction& af);
TransferResult transfer(const TransferRequest& r);

}  // namespace glossa::jobs
