// Helpers shared by glossa's tests: reference data location, spectra of test signals, Praat.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/Waveform.h"

namespace glossa::test {

std::string sharedDir();                        // ../shared beside the repository (GLOSSA_SHARED_DIR)
std::string glossaProgram();                    // path of the built `glossa` program
std::string tempPath(const std::string& name);  // a fresh path in a per-test temporary folder
bool praatAvailable();

// Two-tube area function: glottis tube (a1, l1) then lip tube (a2, l2), cm and cm².
acoustics::AreaFunction twoTube(double a1_cm2, double l1_cm, double a2_cm2, double l2_cm, double dz_cm = 0.25);

// Render settings for an impulse response: one flow impulse, no noise sources.
acoustics::RenderSettings impulseSettings(const acoustics::TractAcoustics& ac);

// Magnitude of the (Hann-windowed) DFT of x at frequency f (direct sum; test sizes only).
double dftMagnitude(const acoustics::Waveform& w, double f_hz);
// The frequency of the largest DFT magnitude within [lo, hi], searched on a `step` grid then
// refined by golden-section search.
double spectralPeak(const acoustics::Waveform& w, double lo_hz, double hi_hz, double step_hz = 2.0);

// Praat's mean F1–F3 over the middle half of a WAV (../shared/tools/praat/measure.sh).
std::optional<std::vector<double>> praatMeanFormants(const std::string& wav, double ceiling_hz = 5000);
// Praat's F1–F3 medians over the frames between t0 and t1 (NaN where Praat gives none).
std::array<double, 3> praatMedians(const std::string& wav, double t0, double t1, double ceiling_hz = 5000);

}  // namespace glossa::test
