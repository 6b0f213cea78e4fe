// Exact formants of an area function: the complex poles of H = U_lips/U_glottis
// (AreaFunction_to_TransferFunction), s = −πB + j2πF, so F and B come out together and the
// bandwidth is the pole's, not a −3 dB width. Peaks of |H(j2πf)| on a coarse grid give the
// starting points; a complex secant iteration on the denominator c·Z_r + d converges to the pole.
#pragma once
#include <vector>

#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/TractAcoustics.h"

namespace glossa::acoustics {

struct Formant {
    double frequency_hz = 0;
    double bandwidth_hz = 0;
};

struct FormantSearch {
    int max_formants = 5;
    double min_hz = 50;        // like Praat: poles below this are not formants
    double max_hz = 7000;      // scan limit
    double grid_step_hz = 20;  // peak-picking grid; two formants closer than this may merge
};

// Formants in increasing frequency; fewer than max_formants when the scan limit is reached.
std::vector<Formant> areaFunctionFormants(const AreaFunction& af, const TractAcoustics& ac,
                                          const FormantSearch& search = {});

}  // namespace glossa::acoustics
