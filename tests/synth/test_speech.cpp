// The shipped /kVk/ scores, through the whole pipeline: the sound lasts the
// score, each /k/ holds a closure ≥ 30 ms and ≥ 25 dB below the vowel followed by a burst, the
// vowels' exact formants lie in their regions, the dorsum moves at human speeds with
// single-peaked releases, and two renders are bit-identical. (Praat's view of the same audio:
// test_speech_praat.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SpeechChecks.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Score_to_Speech.h"

using namespace glossa;
using namespace glossa::test;

namespace {

class KvkExample : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(KvkExample, ClosuresBurstsFormantsAndSpeeds) {
    const std::string name = GetParam();
    const scores::Score score = scores::readScore(exampleScore(name));
    const RenderedExample r = renderExample(score, /*formants=*/true);
    const synth::Speech& sp = r.speech;
    const char vowel[2] = {name[1], 0};
    // 1. Duration, finite samples.
    EXPECT_NEAR(sp.sound.duration_s(), score.duration_s(), 0.010);
    for (double s : sp.sound.samples) ASSERT_TRUE(std::isfinite(s));
    // 2. Each /k/: a closure of ≥ 30 ms ≥ 25 dB below the vowel, then a burst.
    const scores::Segment& v = segmentOf(sp, vowel);
    const double vowel_db =
        levelDb(sp.sound, v.start_s + 0.25 * (v.end_s - v.start_s), v.end_s - 0.25 * (v.end_s - v.start_s));
    int stops = 0;
    for (const auto& seg : sp.articulation.segments) {
        if (seg.phoneme != "k") continue;
        ++stops;
        const StopAnalysis st = analyseStop(sp.sound, seg, vowel_db);
        std::printf("%s /k/ at %.3f s: closure %.0f ms, burst %s\n", name.c_str(), seg.start_s, 1e3 * st.closure_s,
                    st.burst ? "yes" : "no");
        EXPECT_GE(st.closure_s, 0.030) << name << " /k/ at " << seg.start_s << " s";
        EXPECT_TRUE(st.burst) << name << " /k/ at " << seg.start_s << " s: no burst after the closure";
    }
    EXPECT_EQ(stops, 2);
    // 3. The vowel's exact formants (medians over its middle half) in its region.
    const auto F = medianFormants(sp, v);
    if (name == "kak") {
        EXPECT_GE(F[0], 550);
        EXPECT_GE(F[1], 1000);
        EXPECT_LE(F[1], 1700);
    }
    if (name == "kik") {
        EXPECT_LE(F[0], 400);
        EXPECT_GE(F[1], 1800);
    }
    if (name == "kuk") {
        EXPECT_LE(F[0], 420);
        EXPECT_LE(F[1], 1100);
    }
    // 4. Dorsum (TD) speeds between targets in the human range; the releases single-peaked.
    const auto moves = dorsumMovements(sp, r.surface);
    ASSERT_EQ(moves.size(), 4u);
    for (const auto& m : moves) {
        std::printf("%s dorsum %.3f–%.3f s: peak %.1f cm/s, %d peak(s)\n", name.c_str(), m.start_s, m.end_s,
                    m.peak_cm_s, m.peaks);
        EXPECT_GE(m.peak_cm_s, 5) << name << " movement from " << m.start_s << " s";
        EXPECT_LE(m.peak_cm_s, 50) << name << " movement from " << m.start_s << " s";
    }
    EXPECT_EQ(moves[1].peaks, 1) << name << ": the release /k/ → vowel";
}

TEST(Speech, RendersAreBitIdentical) {
    const scores::Score score = scores::readScore(exampleScore("kak"));
    const auto a = renderExample(score, false), b = renderExample(score, false);
    ASSERT_EQ(a.speech.sound.samples.size(), b.speech.sound.samples.size());
    EXPECT_TRUE(a.speech.sound.samples == b.speech.sound.samples);
}

INSTANTIATE_TEST_SUITE_P(Examples, KvkExample, ::testing::Values("kak", "kik", "kuk"));

// A voiced stop's closure is not silent: behind the occlusion the glottal flow fills the cavity
// and its yielding walls radiate a voice bar — periodic, below 500 Hz, well under the vowel —
// which fades as the cavity pressure nears the lung pressure (acoustics/ClosedTractVoicing.h).
TEST(VoicedStop, ClosureCarriesAVoiceBarThatFades) {
    const scores::Score score = scores::parseScore("0 0.1 _\n0.1 0.3 a\n0.3 0.6 g\n0.6 0.8 a\n0.8 0.9 _\n", "aga");
    const RenderedExample r = renderExample(score, false);
    const synth::Speech& sp = r.speech;
    double c0 = -1, c1 = -1;  // the occlusion, from the area functions
    for (size_t k = 0; k < sp.areas.time_s.size(); ++k)
        if (sp.areas.frames[k].minArea_m2() < acoustics::kOcclusionArea_m2) {
            if (c0 < 0) c0 = sp.areas.time_s[k];
            c1 = sp.areas.time_s[k];
        }
    ASSERT_GT(c1 - c0, 0.15) << "the /g/ should close the tract for over 150 ms";
    const scores::Segment& v = segmentOf(sp, "a");
    const double vowel_db =
        levelDb(sp.sound, v.start_s + 0.25 * (v.end_s - v.start_s), v.end_s - 0.25 * (v.end_s - v.start_s));
    const double onset_db = levelDb(sp.sound, c0 + 0.005, c0 + 0.035) - vowel_db;
    const double late_db = levelDb(sp.sound, c1 - 0.025, c1 - 0.005) - vowel_db;
    std::printf("/aga/: closure %.0f ms, voice bar %.1f dB re the vowel at its onset, %.1f dB at its end\n",
                1e3 * (c1 - c0), onset_db, late_db);
    EXPECT_GT(onset_db, -30);
    EXPECT_LT(onset_db, -8);
    EXPECT_GE(periodicity(sp.sound, c0 + 0.005, c0 + 0.035), 0.45);
    EXPECT_GE(energyShareBelow(sp.sound, c0 + 0.005, c0 + 0.035, 500), 0.8);
    EXPECT_LT(late_db, onset_db - 10) << "passive voicing must fade during a long closure";
}
