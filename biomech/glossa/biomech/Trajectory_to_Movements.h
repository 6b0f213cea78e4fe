// Trajectory_to_Movements: the kinematic measures of speech-motor studies, from the track of one
// flesh point (an EMA coil, or a landmark of the simulated tongue) sampled at a uniform rate.
// Pure analysis, no I/O; SI units inside (m, s, m/s). `glossa analyze` is its command line.
//
// The pipeline, as in EMA practice (Munhall, Ostry & Parush 1985; the velocity-threshold onset
// that Botzer & Karniel 2009, Front Neurosci 3: 61–68, call the conventional technique):
//  1. positions low-passed, zero-phase (a 2nd-order Butterworth run forward then backward);
//  2. tangential speed by central differences;
//  3. movements cut at the speed minima that fall below a fraction (10 %) of the larger of the
//     two movements' peaks, each movement's onset and offset where the speed crosses that
//     fraction of its own peak (the rule in Trajectory_to_Movements.cpp, Segmenter);
//  4. per movement: amplitude, duration, peak speed and its relative time, number of distinct
//     speed peaks, and the c index (peak speed × duration / amplitude).
#pragma once
#include <vector>

namespace glossa::biomech {

struct MovementSettings {
    // Low-pass cut-off of each pass (−3 dB per pass, so −6 dB for the pair), Hz; 0 = no
    // filtering. 20 Hz: above the few-hertz rhythm of syllables and the ≈ 10 Hz content of the
    // fastest tongue movements, below the noise of EMA coils and of the simulation's frames.
    double lowpass_hz = 20;
    // Onset/offset threshold and the test of a separating minimum, as a fraction of the peak.
    double threshold_fraction = 0.10;
    // A speed peak inside a movement counts as distinct when it stands at least this fraction of
    // the movement's peak speed above the higher of the lowest speeds reached on either side
    // before a higher peak (its topographic prominence), so that numerical ripple is one peak.
    double peak_prominence_fraction = 0.10;
    // Movements whose peak speed is lower are not reported (drift, noise, ripple during holds).
    // 1 cm/s: a tenth of the slowest tongue movements of speech (≈ 5–50 cm/s).
    double min_peak_speed_m_s = 0.01;
};

struct Movement {
    double start_s = 0, end_s = 0;  // onset, offset: the threshold crossings, interpolated
    double peak_time_s = 0;         // the time of the peak speed (parabola through 3 samples)
    double peak_speed_m_s = 0;
    double amplitude_m = 0;  // distance between the (filtered) positions at onset and offset
    int speed_peaks = 1;     // distinct speed peaks within [start, end]
    double duration_s() const { return end_s - start_s; }
    double peakTimeRel() const { return (peak_time_s - start_s) / duration_s(); }
    // Munhall, Ostry & Parush 1985 (J Exp Psychol HPP 11(4): 457–474): nearly constant across
    // speaking rates; 1.57 for a minimum-jerk movement cut at 10 % of its peak speed.
    double cIndex() const { return peak_speed_m_s * duration_s() / amplitude_m; }
};

// Zero-phase low-pass: a 2nd-order Butterworth (bilinear transform, pre-warped cut-off) run
// forward and backward (Winter 2009, Biomechanics and Motor Control of Human Movement, §3.4),
// the ends padded by odd reflection and the filter started in its steady state so that a track
// that starts or ends moving keeps its slope. Requires 0 < cutoff_hz < sample_rate_hz / 2.
std::vector<double> lowpassZeroPhase(const std::vector<double>& x, double sample_rate_hz, double cutoff_hz);

// |dp/dt| of a 2-D track sampled every dt_s: central differences inside, second-order one-sided
// differences at the two ends. At least 3 samples.
std::vector<double> tangentialSpeed(const std::vector<double>& x_m, const std::vector<double>& y_m, double dt_s);

// The movements of one point track sampled at t0_s + i·dt_s, in time order. A movement cut by
// the start or the end of the track (no onset or no offset crossing) is not reported.
std::vector<Movement> findMovements(double t0_s, double dt_s, const std::vector<double>& x_m,
                                    const std::vector<double>& y_m, const MovementSettings& settings = {});

}  // namespace glossa::biomech
