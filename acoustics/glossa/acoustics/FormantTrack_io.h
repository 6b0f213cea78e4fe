// Writing formant tracks: CSV with units in the header, or a Praat "Formant 2" text file.
#pragma once
#include <string>

#include "glossa/acoustics/FormantTrack.h"

namespace glossa::acoustics {

// Header time_s,intensity_db,F1_hz,B1_hz,…,Fn_hz,Bn_hz (n = track.max_formants); an absent
// formant, or the intensity of a silent frame, is an empty cell.
std::string formatFormantTrackCsv(const FormantTrack& track);

// Praat's long text format for a Formant object (ooTextFile, class "Formant 2").
std::string formatPraatFormant(const FormantTrack& track);

}  // namespace glossa::acoustics
