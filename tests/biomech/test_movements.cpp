// Kinematic measures of point tracks (biomech/Trajectory_to_Movements): every measure against
// the closed form of minimum-jerk movements, p(τ) = A (10τ³ − 15τ⁴ + 6τ⁵) (Flash & Hogan 1985),
// whose speed 30τ²(1−τ)²·A/D peaks at 1.875·A/D at τ = 0.5 and crosses 10 % of the peak where
// 30τ²(1−τ)² = 0.1875.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "glossa/biomech/Trajectory_to_Movements.h"

using namespace glossa::biomech;

namespace {

constexpr double kDt_s = 0.005;  // the simulation's frame step (glossa render --frame)

double minJerk(double tau) {
    tau = std::clamp(tau, 0.0, 1.0);
    return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}

// The 10 % crossings: τ(1−τ) = √(0.1875/30).
const double kTau1 = 0.5 * (1 - std::sqrt(1 - 4 * std::sqrt(0.1875 / 30))), kTau2 = 1 - kTau1;

struct Stroke {
    double start_s, duration_s, amplitude_m, angle_rad;
};

struct Track {
    std::vector<double> x, y;
};

// Strokes added onto a point at (10, 5) mm, sampled every kDt_s from 0 to end_s.
Track strokes(const std::vector<Stroke>& list, double end_s) {
    Track tr;
    for (int i = 0; i * kDt_s <= end_s + 1e-12; ++i) {
        const double t = i * kDt_s;
        double x = 0.010, y = 0.005;
        for (const Stroke& s : list) {
            const double p = s.amplitude_m * minJerk((t - s.start_s) / s.duration_s);
            x += p * std::cos(s.angle_rad);
            y += p * std::sin(s.angle_rad);
        }
        tr.x.push_back(x);
        tr.y.push_back(y);
    }
    return tr;
}

// A closing movement (12 mm up and forward in 200 ms), a hold, an opening (8 mm down and back
// in 150 ms): the /aka/ shape of a dorsum track.
const std::vector<Stroke> kCloseOpen = {{0.10, 0.20, 0.012, std::numbers::pi / 6},
                                        {0.50, 0.15, 0.008, -2 * std::numbers::pi / 3}};

// How far a measured movement may be from the closed form: onset, offset and peak time within
// time_s (the duration within twice that), amplitude, peak speed and c index within rel.
struct Tolerance {
    double time_s, rel;
};
// Unfiltered at 5 ms: central differences lower the peak by 0.3 % and widen the speed's
// tails, linear interpolation of the crossings errs by ≤ 0.43 ms (measured).
constexpr Tolerance kRaw{0.0005, 0.005};
// Low-passed at 20 Hz: the 150-ms stroke widens by 1.6 ms at each end, its c index rises by
// 1.8 % (measured); a 200-ms stroke changes half as much.
constexpr Tolerance kLowPassed{0.002, 0.02};

void expectMinJerk(const Movement& mv, const Stroke& s, Tolerance tol) {
    const double d = s.duration_s, peak = 1.875 * s.amplitude_m / d;
    EXPECT_NEAR(mv.start_s, s.start_s + kTau1 * d, tol.time_s);
    EXPECT_NEAR(mv.end_s, s.start_s + kTau2 * d, tol.time_s);
    EXPECT_NEAR(mv.duration_s(), (kTau2 - kTau1) * d, 2 * tol.time_s);
    EXPECT_NEAR(mv.amplitude_m, s.amplitude_m * (minJerk(kTau2) - minJerk(kTau1)), tol.rel * s.amplitude_m);
    EXPECT_NEAR(mv.peak_speed_m_s, peak, tol.rel * peak);
    EXPECT_NEAR(mv.peak_time_s, s.start_s + 0.5 * d, tol.time_s);
    EXPECT_NEAR(mv.peakTimeRel(), 0.5, 0.01);
    EXPECT_EQ(mv.speed_peaks, 1);
    const double c = 1.875 * (kTau2 - kTau1) / (minJerk(kTau2) - minJerk(kTau1));
    EXPECT_NEAR(c, 1.5683, 5e-4);  // the c index of a minimum-jerk movement cut at 10 %
    EXPECT_NEAR(mv.cIndex(), c, tol.rel * c);
}

TEST(Movements, MinimumJerkStrokesUnfilteredMatchTheClosedForm) {
    const Track tr = strokes(kCloseOpen, 1.0);
    MovementSettings set;
    set.lowpass_hz = 0;
    const auto mv = findMovements(0, kDt_s, tr.x, tr.y, set);
    ASSERT_EQ(mv.size(), 2u);
    expectMinJerk(mv[0], kCloseOpen[0], kRaw);
    expectMinJerk(mv[1], kCloseOpen[1], kRaw);
}

TEST(Movements, MinimumJerkStrokesLowPassedStayNearTheClosedForm) {
    const Track tr = strokes(kCloseOpen, 1.0);
    const auto mv = findMovements(0, kDt_s, tr.x, tr.y);  // 20 Hz, the default
    ASSERT_EQ(mv.size(), 2u);
    expectMinJerk(mv[0], kCloseOpen[0], kLowPassed);
    expectMinJerk(mv[1], kCloseOpen[1], kLowPassed);
    // and the filter is applied: it widens the 150-ms stroke by ≈ 2.3 ms more than the raw track.
    MovementSettings raw;
    raw.lowpass_hz = 0;
    EXPECT_GT(mv[1].duration_s() - findMovements(0, kDt_s, tr.x, tr.y, raw)[1].duration_s(), 0.0015);
}

TEST(Movements, TwoPeakedProfileIsOneMovementWithTwoPeaks) {
    // Two same-direction 100-ms strokes 80 ms apart: between the peaks the speed dips to 26 % of
    // the peak, above the 10 % that would separate them.
    const Track tr = strokes({{0.10, 0.10, 0.010, 0.3}, {0.18, 0.10, 0.010, 0.3}}, 0.8);
    for (double lowpass : {0.0, 20.0}) {
        MovementSettings set;
        set.lowpass_hz = lowpass;
        const auto mv = findMovements(0, kDt_s, tr.x, tr.y, set);
        ASSERT_EQ(mv.size(), 1u) << lowpass;
        EXPECT_EQ(mv[0].speed_peaks, 2) << lowpass;
        EXPECT_NEAR(mv[0].amplitude_m, 0.020, 0.001) << lowpass;
    }
}

TEST(Movements, DipBelowTheMovementsThresholdSeparates) {
    // Three same-direction strokes, peaks 9.9, 11.2 and 17.3 cm/s; the last two overlap into one
    // movement (dip 7.0 cm/s). Between the first two the speed dips to 1.31 cm/s: above 10 % of
    // either neighbouring peak, below 10 % of the 17.3-cm/s movement the second belongs to, so
    // it separates, and the first movement ends there (it never falls to its own 10 %).
    const Track tr = strokes({{0.10, 0.10, 0.00533, 0}, {0.188, 0.10, 0.00603, 0}, {0.258, 0.10, 0.00928, 0}}, 0.8);
    MovementSettings set;
    set.lowpass_hz = 0;
    const auto mv = findMovements(0, kDt_s, tr.x, tr.y, set);
    ASSERT_EQ(mv.size(), 2u);
    EXPECT_NEAR(mv[0].end_s, 0.195, 1e-9);  // the sample of the dip
    EXPECT_EQ(mv[0].speed_peaks, 1);
    EXPECT_NEAR(mv[0].peak_speed_m_s, 0.0993, 0.0005);
    EXPECT_GT(mv[1].start_s, mv[0].end_s);
    EXPECT_EQ(mv[1].speed_peaks, 2);
    EXPECT_NEAR(mv[1].peak_speed_m_s, 0.1728, 0.0005);
}

TEST(Movements, RippleIsNotADistinctPeak) {
    // 20 µm of 60-Hz ripple on the unfiltered x track adds local speed maxima beside the first
    // peak (±0.33 cm/s, about 6 % of its 11.25 cm/s peak to peak), below the 10 % prominence.
    Track tr = strokes(kCloseOpen, 1.0);
    for (size_t i = 0; i < tr.x.size(); ++i) tr.x[i] += 2e-5 * std::sin(2 * std::numbers::pi * 60 * i * kDt_s + 0.3);
    MovementSettings set;
    set.lowpass_hz = 0;
    auto mv = findMovements(0, kDt_s, tr.x, tr.y, set);
    ASSERT_EQ(mv.size(), 2u);
    EXPECT_EQ(mv[0].speed_peaks, 1);
    EXPECT_EQ(mv[1].speed_peaks, 1);
    set.peak_prominence_fraction = 0;  // without the prominence rule the ripple's maxima count
    mv = findMovements(0, kDt_s, tr.x, tr.y, set);
    ASSERT_EQ(mv.size(), 2u);
    EXPECT_GT(mv[0].speed_peaks + mv[1].speed_peaks, 2);
}

TEST(Movements, SubThresholdWiggleIsNotAMovement) {
    // A 0.05-mm wiggle during the hold: peak speed 0.09 cm/s, below the 1-cm/s floor.
    std::vector<Stroke> list = kCloseOpen;
    list.push_back({0.36, 0.10, 0.00005, 1.0});
    const Track tr = strokes(list, 1.0);
    MovementSettings set;
    set.lowpass_hz = 0;
    auto mv = findMovements(0, kDt_s, tr.x, tr.y, set);
    ASSERT_EQ(mv.size(), 2u);
    expectMinJerk(mv[0], kCloseOpen[0], kRaw);
    expectMinJerk(mv[1], kCloseOpen[1], kRaw);
    set.min_peak_speed_m_s = 0;  // it is the floor that leaves it out
    mv = findMovements(0, kDt_s, tr.x, tr.y, set);
    EXPECT_EQ(mv.size(), 3u);
}

TEST(Movements, MovementCutByTheTrackEndIsNotReported) {
    const Track tr = strokes(kCloseOpen, 0.58);  // ends during the opening stroke
    MovementSettings set;
    set.lowpass_hz = 0;
    const auto mv = findMovements(0, kDt_s, tr.x, tr.y, set);
    ASSERT_EQ(mv.size(), 1u);
    expectMinJerk(mv[0], kCloseOpen[0], kRaw);
}

TEST(Movements, LowPassIsZeroPhaseAndKeepsRampsAndLevels) {
    const double fs = 200;
    std::vector<double> ramp, slow, at_cutoff;
    for (int i = 0; i < 400; ++i) {
        ramp.push_back(0.3 + 0.01 * i);
        slow.push_back(std::sin(2 * std::numbers::pi * 2 * i / fs));
        at_cutoff.push_back(std::sin(2 * std::numbers::pi * 20 * i / fs));
    }
    const auto r = lowpassZeroPhase(ramp, fs, 20), s = lowpassZeroPhase(slow, fs, 20),
               c = lowpassZeroPhase(at_cutoff, fs, 20);
    for (size_t i = 0; i < ramp.size(); ++i) EXPECT_NEAR(r[i], ramp[i], 1e-7) << i;  // the ends too
    for (size_t i = 50; i < 350; ++i) {
        EXPECT_NEAR(s[i], slow[i], 2e-4) << i;             // 2 Hz: no lag, no loss
        EXPECT_NEAR(c[i], 0.5 * at_cutoff[i], 1e-3) << i;  // −3 dB per pass: half the amplitude
    }
}

TEST(Movements, SpeedByCentralDifferences) {
    const std::vector<double> x = {0, 1, 4, 9, 16}, y = {0, 0, 0, 0, 0};
    const auto s = tangentialSpeed(x, y, 0.5);  // x = t² / 0.25 at t = 0, 0.5, …: speed 8t
    const std::vector<double> expected = {0, 4, 8, 12, 16};
    for (size_t i = 0; i < s.size(); ++i) EXPECT_NEAR(s[i], expected[i], 1e-12) << i;
}

}  // namespace
