// Writing formant tracks: CSV with units in the header, or a Praat "Formant 2" text file.
#pragma once
#include <string>

#include "glossa/acoustics/FormantTrack.h"

namespace glossa::acoustics {

// Header time_s,intensity_db,F1_hz,B1_hz,…,Fn_hz,Bn_hz (n = track.max_formants); an absent
// formant, or the intensity of a silent frame, is an empty cell.
std::string formatFormantTrackCsv(const FormantTrack& track);
// Reads that CSV back (any number of formant pairs; empty cells: absent formant, silent frame).
// Only time, intensity and formants are kept; x1/dx from the first two rows. InputError at
// FILE:LINE for a bad header, a non-numeric cell, a row of the wrong width or time not increasing.
FormantTrack parseFormantTrackCsv(const std::string& text, const std::string& name);
FormantTrack readFormantTrackCsv(const std::string& path);

// Praat's long text format for a Formant object (ooTextFile, class "Formant 2").
std::string formatPraatFormant(const FormantTrack& track);

}  // namespace glossa::acoustics
