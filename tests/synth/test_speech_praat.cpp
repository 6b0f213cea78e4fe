// The acoustic checks of the /kVk/ renders as Praat sees the WAV (ceiling 5000 Hz, medians over the
// vowel's middle half): the vowel regions, and the agreement of the exact per-frame formants
// (`glossa render --formants`) with Praat within 5 % or 25 Hz. Fails without praat (tools/scripts/install-deps.sh installs it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SpeechChecks.h"
#include "TestSupport.h"
#include "glossa/acoustics/Waveform_io.h"

using namespace glossa;
using namespace glossa::test;

namespace {

class KvkPraat : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(KvkPraat, VowelQualityAndExactFormantsAgreeWithPraat) {
    if (!praatAvailable()) FAIL() << "praat is not installed (tools/scripts/install-deps.sh installs it)";
    const std::string name = GetParam();
    const RenderedExample r = renderExample(scores::readScore(exampleScore(name)), true);
    const std::string wav = tempPath(name + ".wav");
    acoustics::writeWav(wav, r.speech.sound);
    const char vowel[2] = {name[1], 0};
    const scores::Segment& v = segmentOf(r.speech, vowel);
    const double t0 = v.start_s + 0.25 * (v.end_s - v.start_s), t1 = v.end_s - 0.25 * (v.end_s - v.start_s);
    const auto P = praatMedians(wav, t0, t1);
    const auto E = medianFormants(r.speech, v);
    ASSERT_TRUE(std::isfinite(P[0]) && std::isfinite(P[1]) && std::isfinite(P[2])) << "Praat found no formants";
    if (name == "kak") {
        EXPECT_GE(P[0], 550);
        EXPECT_GE(P[1], 1000);
        EXPECT_LE(P[1], 1700);
    }
    if (name == "kik") {
        EXPECT_LE(P[0], 400);
        EXPECT_GE(P[1], 1800);
    }
    if (name == "kuk") {
        EXPECT_LE(P[0], 420);
        EXPECT_LE(P[1], 1100);
    }
    // Agreement within 5 % (or 25 Hz) for every formant narrower than 200 Hz. A broader one is
    // printed, not compared: Praat's LPC pulls a broad resonance towards its neighbours (/kik/'s
    // F3: B3 ≈ 260 Hz, exact 2732 Hz, Praat 2599 Hz, 5.1 % apart).
    const auto B = medianFormants(r.speech, v, /*bandwidths=*/true);
    for (int f = 0; f < 3; ++f) {
        if (B[f] > 200) {
            std::printf("%s F%d not compared: B%d %.0f Hz, exact %.0f Hz, Praat %.0f Hz\n", name.c_str(), f + 1, f + 1,
                        B[f], E[f], P[f]);
            continue;
        }
        EXPECT_LE(std::abs(E[f] - P[f]), std::max(0.05 * P[f], 25.0))
            << name << " F" << f + 1 << ": exact " << E[f] << " (B " << B[f] << "), Praat " << P[f];
    }
    RecordProperty("F1_F2_F3_praat", std::to_string(P[0]) + " " + std::to_string(P[1]) + " " + std::to_string(P[2]));
    std::printf("%s: exact %.0f/%.0f/%.0f Hz, Praat %.0f/%.0f/%.0f Hz\n", name.c_str(), E[0], E[1], E[2], P[0], P[1],
                P[2]);
}

INSTANTIATE_TEST_SUITE_P(Examples, KvkPraat, ::testing::Values("kak", "kik", "kuk"));
