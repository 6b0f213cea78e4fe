// The velar stops in running speech, measured on /kVk/ and /gVg/ scores with other timings and
// pitch than the shipped examples: each stop's segment is its closure (the convention of a
// phonetician's TextGrid, docs/pipeline.md) — the tract occluded (narrowest section < 0.001 cm²)
// from within 20 ms of the segment's start, by a surface pressing the palate–velum wall with
// 0.5–5 N, at most 0.5 mm into it, every muscle within its maximum, and never a closed tract
// without contact. Then the voicing (Praat): /k/'s voice onset 15–45 ms after its burst.
// These checks fail when the closure is not real: the /k/ target removed, the contact 100 times
// softer, contact on the surface nodes only while the area function reads the curve between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "SpeechChecks.h"
#include "TestSupport.h"
#include "glossa/acoustics/Waveform_io.h"
#include "glossa/synth/Speech_to_StopClosures.h"

using namespace glossa;

namespace {

// C V C with silence around: durations in ms, pitch falling from f0_start to f0_end.
scores::Score cvc(const std::string& c, const std::string& v, double c1_ms, double v_ms, double c2_ms, double f0_start,
                  double f0_end) {
    std::vector<scores::Segment> segs;
    double t = 0;
    int line = 1;
    for (const auto& [ph, ms] :
         std::vector<std::pair<std::string, double>>{{"_", 80}, {c, c1_ms}, {v, v_ms}, {c, c2_ms}, {"_", 120}}) {
        segs.push_back({t, t + ms * 1e-3, ph, line++});
        t += ms * 1e-3;
    }
    return scores::scoreFromSegments(segs, {{0.08, f0_start, 1}, {t - 0.12, f0_end, 2}}, c + v + c);
}

struct Case {
    std::string c, v;
    double c1_ms, v_ms, c2_ms, f0_start, f0_end;
};

const std::vector<Case>& cases() {
    static const std::vector<Case> c = {
        {"k", "a", 90, 180, 80, 120, 95}, {"k", "i", 80, 200, 95, 110, 90}, {"k", "u", 95, 160, 85, 130, 100},
        {"g", "a", 85, 190, 90, 115, 95}, {"g", "i", 90, 170, 80, 125, 98}, {"g", "u", 80, 210, 90, 105, 88},
    };
    return c;
}

std::string name(const Case& c) { return c.c + c.v + c.c; }

// gtest prints a parameter in test listings; without this it dumps the struct's bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << name(c); }

class RunningStops : public ::testing::TestWithParam<Case> {};

void print(const std::string& name, double rate, const synth::StopClosure& c) {
    std::printf(
        "%s %g×, /%s/ %.3f–%.3f s: occluded %.0f %%, onset %+.1f ms, release %+.1f ms, contact %.2f/%.2f N, "
        "penetration %.3f mm, place %.1f mm along the wall\n",
        name.c_str(), rate, c.phoneme.c_str(), c.start_s, c.end_s, 100 * c.occludedFraction(),
        (c.onset_s - c.start_s) * 1e3, (c.release_s - c.end_s) * 1e3, c.median_contact_n, c.peak_contact_n,
        c.peak_penetration_m * 1e3, c.place_arc_m * 1e3);
}

std::vector<synth::StopClosure> closuresAt(const Case& k, double rate, int* closed_without_contact = nullptr) {
    const auto ex = test::renderExample(cvc(k.c, k.v, k.c1_ms, k.v_ms, k.c2_ms, k.f0_start, k.f0_end), false, rate);
    if (closed_without_contact) *closed_without_contact = synth::closedFramesWithoutContact(ex.speech);
    return synth::stopClosures(ex.speech, test::shippedTargets(), test::shippedModel());
}

TEST_P(RunningStops, CloseTheTractWithTheSurfaceTheAreaFunctionReads) {
    const Case& k = GetParam();
    int without_contact = -1;
    const auto closures = closuresAt(k, 1.0, &without_contact);
    ASSERT_EQ(closures.size(), 2u);
    EXPECT_EQ(without_contact, 0) << name(k) << ": frames whose area is 0 with no contact";
    for (const synth::StopClosure& c : closures) {
        print(name(k), 1.0, c);
        ASSERT_TRUE(c.occluded) << name(k);
        EXPECT_LE(std::abs(c.onset_s - c.start_s), 0.020) << name(k) << ": the occlusion begins with the segment";
        EXPECT_GE(c.median_contact_n, 0.5) << name(k);
        EXPECT_LE(c.peak_contact_n, 5.0) << name(k);
        EXPECT_LE(c.peak_penetration_m, 0.5e-3) << name(k);
        for (size_t m = 0; m < c.peak_muscle_force_n.size(); ++m)
            EXPECT_LE(c.peak_muscle_force_n[m], test::shippedModel().muscles[m].max_force_n * (1 + 1e-9))
                << name(k) << " " << test::shippedModel().muscles[m].name;
    }
}

// What the stops do not yet do everywhere on these timings: hold the occlusion for ≥ 60 % of the
// segment (the second /g/ of /gig/: 50 %) and stay occluded ≥ 10 ms at twice the rate (the first
// stop of /kik/ and /gig/ does not occlude at all there); every release falls within 20 ms of its
// segment's end at 1×. Measurements in docs/results.md; run with --gtest_also_run_disabled_tests.
TEST_P(RunningStops, DISABLED_HoldTheClosureForTheSegmentAtEveryRate) {
    const Case& k = GetParam();
    for (double rate : {1.0, 2.0})
        for (const synth::StopClosure& c : closuresAt(k, rate)) {
            print(name(k), rate, c);
            if (rate == 2.0) {
                EXPECT_GE(c.longest_s, 0.010) << name(k) << " at 2×: still occluded for 10 ms";
                continue;
            }
            EXPECT_GE(c.occludedFraction(), 0.6) << name(k);
            EXPECT_LE(std::abs(c.release_s - c.end_s), 0.020) << name(k) << ": the release ends the segment";
        }
}

struct Voicing {
    std::vector<double> voiced_s;  // Praat's voiced frames
    synth::StopClosure first;      // the stop before the vowel
};

Voicing voicing(const Case& k) {
    const auto ex = test::renderExample(cvc(k.c, k.v, k.c1_ms, k.v_ms, k.c2_ms, k.f0_start, k.f0_end), false);
    const std::string wav = test::tempPath(name(k) + ".wav");
    acoustics::writeWav(wav, ex.speech.sound, {}, acoustics::SampleFormat::pcm16);
    return {test::praatVoicedFrames(wav),
            synth::stopClosures(ex.speech, test::shippedTargets(), test::shippedModel()).front()};
}

// Voicing, by Praat's pitch track: a voiceless stop's voice returns 15–45 ms after its burst (the
// release; French short-lag VOT, Abdelli-Beruh 2009: /k/ 25–45 ms).
TEST_P(RunningStops, VoiceOnsetAsFrenchStopsHaveIt) {
    if (!test::praatAvailable()) GTEST_FAIL() << "praat is not installed (bash tools/scripts/install-deps.sh)";
    const Case& k = GetParam();
    if (k.c != "k") GTEST_SKIP() << "a voiced stop (DISABLED_VoicedThroughTheClosure)";
    const Voicing v = voicing(k);
    ASSERT_TRUE(v.first.occluded);
    const auto after =
        std::find_if(v.voiced_s.begin(), v.voiced_s.end(), [&](double t) { return t >= v.first.release_s; });
    ASSERT_NE(after, v.voiced_s.end());
    const double vot = *after - v.first.release_s;
    std::printf("%s: burst %.3f s, Praat's first voiced frame %.3f s: VOT %.1f ms\n", name(k).c_str(),
                v.first.release_s, *after, vot * 1e3);
    EXPECT_GE(vot, 0.015) << name(k);
    EXPECT_LE(vot, 0.045) << name(k);
}

// A voiced stop is voiced through its closure and on into the vowel without a gap (French /g/ is
// prevoiced; ../shared/reference/consonants.md). Not met: the voice bar is passive (the closed
// tract's yielding walls, acoustics/ClosedTractVoicing.h) and fades as the cavity pressure rises —
// Praat finds voicing at 7 of 13 frames from /gag/'s closure middle to 30 ms after its release —
// while speakers sustain it by enlarging the cavity actively (Westbury 1983), which glossa does
// not model. Run with --gtest_also_run_disabled_tests.
TEST_P(RunningStops, DISABLED_VoicedThroughTheClosure) {
    if (!test::praatAvailable()) GTEST_FAIL() << "praat is not installed (bash tools/scripts/install-deps.sh)";
    const Case& k = GetParam();
    if (k.c != "g") GTEST_SKIP() << "a voiceless stop (VoiceOnsetAsFrenchStopsHaveIt)";
    const Voicing v = voicing(k);
    ASSERT_TRUE(v.first.occluded);
    int frames = 0, gaps = 0;  // Praat's frames from the closure's middle to 30 ms into the vowel
    for (double t = 0.5 * (v.first.onset_s + v.first.release_s); t <= v.first.release_s + 0.030; t += 0.005) {
        ++frames;
        gaps += std::none_of(v.voiced_s.begin(), v.voiced_s.end(), [&](double x) { return std::abs(x - t) < 0.003; });
    }
    std::printf("%s: %d of %d frames from the closure's middle to 30 ms after the release voiced\n", name(k).c_str(),
                frames - gaps, frames);
    EXPECT_EQ(gaps, 0) << name(k);
}

INSTANTIATE_TEST_SUITE_P(OtherTimings, RunningStops, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& p) { return name(p.param); });

}  // namespace
