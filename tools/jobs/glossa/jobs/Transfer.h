// transfer: the exact formants (F1–F5, bandwidths), the spectrum and, with the nasal port open, the
// antiresonances of an area function.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/jobs/Options.h"

namespace glossa::jobs {

struct TransferRequest {
    std::string areas, spectrum, zeros;
    bool lossless = false;
    double fmax_hz = 8000, df_hz = 5;
    std::optional<double> nasal_port_cm2, nasal_port_at_cm;      // every frame's port; absent: the file's
    int max_formants = acoustics::FormantSearch{}.max_formants;  // not an option: the rows printed (Python's)
};
const Job<TransferRequest>& transferJob();

struct TransferResult {
    std::vector<acoustics::Formant> formants;
    std::string csv;  // formant,frequency_hz,bandwidth_hz, one row per formant asked for: what the program prints
};
// Writes the spectrum and the zeros when asked. `af`: the area function (read from r.areas by the
// short form), its port opened as the request says; `name`: what a problem with it names.
TransferResult transfer(const TransferRequest& r, acoustics::AreaFunction af, const std::string& name);
TransferResult transfer(const TransferRequest& r);

}  // namespace glossa::jobs
