// FormantTrack: formant frequencies and bandwidths per analysis frame, with Praat's time
// sampling (x1, dx, nx) so that a track can be written as a Praat "Formant 2" object.
#pragma once
#include <vector>

#include "glossa/acoustics/AreaFunction_to_Formants.h"

namespace glossa::acoustics {

struct FormantFrame {
    double time_s = 0;
    double intensity_db = 0;        // mean square of the samples in the window, dB re (2e-5)²; −∞ if silent
    double praat_intensity = 0;     // Praat's frame intensity: largest squared sample in the window
    std::vector<Formant> formants;  // increasing frequency
};

struct FormantTrack {
    double xmin_s = 0, xmax_s = 0;  // the sound's time domain
    double dx_s = 0, x1_s = 0;      // frame step and the first frame's centre
    int max_formants = 5;
    std::vector<FormantFrame> frames;
};

}  // namespace glossa::acoustics
