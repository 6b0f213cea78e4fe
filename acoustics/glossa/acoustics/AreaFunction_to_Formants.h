// Exact formants of an area function: the complex poles of H = U_out/U_glottis
// (AreaFunction_to_TransferFunction), s = −πB + j2πF, so F and B come out together and the
// bandwidth is the pole's, not a −3 dB width. Peaks of 1/|D(j2πf)| on a coarse grid give the
// starting points; a complex secant iteration on the denominator D converges to the pole. With
// the nasal port open the poles are those of the branched system (oral and nasal resonances
// together, as VocalTractLab and Praat report them), and the antiresonances — the zeros of the
// numerator N, found the same way from the minima of |N(j2πf)| — come from areaFunctionZeros.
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

// Antiresonances of H = (U_lips + U_nostrils)/U_glottis in increasing frequency (at most
// search.max_formants of them, within the same scan), each as a complex zero s = −πB + j2πF;
// B < 0 would be a zero in the right half-plane. Empty while the nasal port is closed: the
// unbranched tract has no zeros.
std::vector<Formant> areaFunctionZeros(const AreaFunction& af, const TractAcoustics& ac,
                                       const FormantSearch& search = {});

}  // namespace glossa::acoustics
