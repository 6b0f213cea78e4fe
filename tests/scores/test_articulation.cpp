// The target table reader and the score → articulation planner: λ ramps at a constant rate, the
// lead before each segment, ramps cut short, the rate scaling only the timing, the glottal plan.
#include <gtest/gtest.h>

#include <cmath>

#include "glossa/InputError.h"
#include "glossa/PiecewiseLinear.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score_to_Articulation.h"

using namespace glossa;
using namespace glossa::scores;

namespace {

const char* kTable = R"(
[timing]
transition_ms = 50
lead_ms = 20
voicing_ramp_ms = 10
[phoneme._]
glottis = "silent"
[phoneme.a]
lambda_mm = { HG = -20, GGA = -10 }
lip_height_mm = 20
[phoneme.i]
lambda_mm = { GGP = -30 }
[phoneme.k]
lambda_mm = { STY = -60 }
stop = true
glottis = "voiceless"
aspiration_ms = 30
)";

int errorLine(const std::string& text) {
    try {
        parseTargetTable(text, "t.toml");
    } catch (const InputError& e) { return e.line(); }
    return -1;
}

double lambdaOf(const Articulation& a, const std::string& muscle, double t) {
    const auto v = a.lambda.at(t);
    for (size_t m = 0; m < a.lambda.muscles.size(); ++m)
        if (a.lambda.muscles[m] == muscle) return v[m];
    return NAN;
}

}  // namespace

TEST(TargetTable, ReadsTargetsInSIUnits) {
    const TargetTable t = parseTargetTable(kTable, "t.toml");
    EXPECT_EQ(t.muscles, (std::vector<std::string>{"GGA", "GGP", "HG", "STY"}));
    EXPECT_DOUBLE_EQ(t.at("a").lambda_offset_m.at("HG"), -0.020);
    EXPECT_DOUBLE_EQ(t.at("a").lips.opening_height_m, 0.020);
    EXPECT_TRUE(t.at("k").stop);
    EXPECT_EQ(t.at("k").glottis, Glottis::voiceless);
    EXPECT_DOUBLE_EQ(t.timing.lead_s, 0.020);
}

TEST(TargetTable, ProblemsAreReportedAtTheirLine) {
    EXPECT_EQ(errorLine("[phoneme._]\n[phoneme.x]\nlambda_mm = {}\n"), 2);            // unknown phoneme
    EXPECT_EQ(errorLine("[phoneme._]\n[phoneme.a]\nlambda_mm = { HG = 'x' }\n"), 3);  // not a number
    EXPECT_EQ(errorLine("[phoneme._]\n[phoneme.a]\nlip_height_mm = 99\n"), 3);        // out of range
    EXPECT_EQ(errorLine("[phoneme._]\n[phoneme.a]\ncolour = 1\n"), 3);                // unknown key
    EXPECT_EQ(errorLine("[phoneme.a]\nlambda_mm = {}\n"), 0);                         // no silence target
    EXPECT_EQ(errorLine("[phoneme._]\nlambda_mm = {\n"), 2);                          // TOML syntax
    EXPECT_EQ(errorLine("[timing]\nlead_ms = 1\n[phoneme._]\n[phoneme.a]\nglottis = \"hum\"\n"), 5);
}

TEST(TargetTable, IpaNamesAreAccepted) {
    const TargetTable t = parseTargetTable("[phoneme._]\n[phoneme.\"ɛ\"]\nlambda_mm = { GGP = -5 }\n", "t.toml");
    EXPECT_TRUE(t.phonemes.count("E"));
}

TEST(Articulation, LambdaRampsAtConstantRateFromTheLeadOn) {
    const TargetTable t = parseTargetTable(kTable, "t.toml");
    const Score s = parseScore("0 0.2 _\n0.2 0.5 a\n0.5 0.7 _\n", "s.txt");
    const Articulation a = scoreToArticulation(s, t, {});
    // /a/ takes over at 0.2 − 0.02 s and HG reaches −20 mm 50 ms later, linearly.
    EXPECT_DOUBLE_EQ(lambdaOf(a, "HG", 0.17), 0.0);
    EXPECT_NEAR(lambdaOf(a, "HG", 0.18 + 0.025), -0.010, 1e-12);
    EXPECT_NEAR(lambdaOf(a, "HG", 0.23), -0.020, 1e-12);
    EXPECT_NEAR(lambdaOf(a, "HG", 0.40), -0.020, 1e-12);
    EXPECT_NEAR(lambdaOf(a, "GGA", 0.18 + 0.025), -0.005, 1e-12);  // every muscle on the same ramp
    EXPECT_NEAR(lambdaOf(a, "HG", 0.48 + 0.025), -0.010, 1e-12);   // back to rest from 0.48 s
    EXPECT_NEAR(a.lipsAt(0.23).opening_height_m, 0.020, 1e-12);
}

TEST(Articulation, ASwitchBeforeTheRampEndsStartsFromWhereLambdaIs) {
    const TargetTable t = parseTargetTable(kTable, "t.toml");
    const Score s = parseScore("0 0.1 _\n0.1 0.12 a\n0.12 0.4 i\n", "s.txt");
    const Articulation a = scoreToArticulation(s, t, {});
    // /a/ from 0.08 s; /i/ takes over at 0.10 s when HG is at −8 mm; HG then returns to 0 by 0.15 s.
    EXPECT_NEAR(lambdaOf(a, "HG", 0.10), -0.008, 1e-12);
    EXPECT_NEAR(lambdaOf(a, "HG", 0.125), -0.004, 1e-12);
    EXPECT_NEAR(lambdaOf(a, "HG", 0.15), 0.0, 1e-12);
    EXPECT_NEAR(lambdaOf(a, "GGP", 0.15), -0.030, 1e-12);
}

TEST(Articulation, RateScalesTheTimingOnly) {
    const TargetTable t = parseTargetTable(kTable, "t.toml");
    const Score s =
        parseScore("0 0.1 _\n0.1 0.2 k\n0.2 0.45 a\n0.45 0.55 k\n0.55 0.7 _\nf0 0.1 120\nf0 0.5 90\n", "s.txt");
    const Articulation normal = scoreToArticulation(s, t, {});
    ArticulationSettings fast;
    fast.rate = 2;
    const Articulation quick = scoreToArticulation(s, t, fast);
    EXPECT_DOUBLE_EQ(quick.end_s, 0.35);
    ASSERT_EQ(quick.segments.size(), normal.segments.size());
    for (size_t i = 0; i < quick.segments.size(); ++i)
        EXPECT_NEAR(quick.segments[i].start_s, normal.segments[i].start_s / 2, 1e-12);
    ASSERT_EQ(quick.lambda.time_s.size(), normal.lambda.time_s.size());
    for (size_t r = 0; r < quick.lambda.time_s.size(); ++r) {
        EXPECT_NEAR(quick.lambda.time_s[r], normal.lambda.time_s[r] / 2, 1e-12);
        EXPECT_EQ(quick.lambda.offset_m[r], normal.lambda.offset_m[r]);  // the same targets
    }
    EXPECT_NEAR(quick.pitch[1].time_s, 0.25, 1e-12);
    EXPECT_DOUBLE_EQ(quick.pitch[1].f0_hz, 90);
}

TEST(Articulation, VoicelessStopsAreAspiratedBeforeTheVoiceReturns) {
    const TargetTable t = parseTargetTable(kTable, "t.toml");
    const Score s = parseScore("0 0.1 _\n0.1 0.2 k\n0.2 0.45 a\n0.45 0.6 _\n", "s.txt");
    const Articulation a = scoreToArticulation(s, t, {});
    auto at = [&](double time, double GlottalPoint::*field) {
        const PiecewiseLinear p = PiecewiseLinear::at(a.glottis, time, &GlottalPoint::time_s);
        return p.mix(a.glottis[p.lo].*field, a.glottis[p.hi].*field);
    };
    EXPECT_DOUBLE_EQ(at(0.15, &GlottalPoint::voicing), 0);   // the closure is voiceless
    EXPECT_DOUBLE_EQ(at(0.215, &GlottalPoint::voicing), 0);  // aspiration: 30 ms after the release
    EXPECT_DOUBLE_EQ(at(0.215, &GlottalPoint::aspiration), 1);
    EXPECT_DOUBLE_EQ(at(0.30, &GlottalPoint::voicing), 1);
    EXPECT_DOUBLE_EQ(at(0.30, &GlottalPoint::aspiration), 0);
    EXPECT_DOUBLE_EQ(at(0.50, &GlottalPoint::voicing), 0);  // silence
}

TEST(Articulation, MissingTargetIsAnError) {
    const TargetTable t = parseTargetTable(kTable, "t.toml");
    EXPECT_THROW(scoreToArticulation(parseScore("0 0.1 _\n0.1 0.2 u\n", "s.txt"), t, {}), std::out_of_range);
}

// The writer of `glossa fit`'s entries: what it writes reads back as the same target, to the
// file's 0.1-mm (λ, lips) and 1-ms (aspiration) resolution, whatever the phoneme's name and the
// characters of its source.
TEST(TargetTable, AnEntryWrittenReadsBackAsTheSameTarget) {
    PhonemeTarget k;
    k.lambda_offset_m = {{"GGP", -0.01083}, {"STY", -0.04594}};
    k.stop = true;
    k.glottis = Glottis::voiceless;
    k.aspiration_s = 0.035;
    k.lips = {.length_m = 0.012, .opening_height_m = 0.0084, .opening_width_m = 0.047};
    k.source = "glossa fit k --closure → \"velar\" \\ occlusion\tat (4.8, 109.0) mm";
    PhonemeTarget schwa;
    schwa.lambda_offset_m = {{"HG", -0.0021}};
    schwa.lips = {.length_m = 0.006, .opening_height_m = 0.025, .opening_width_m = 0.051};
    const std::string text = "[phoneme._]\nglottis = \"silent\"\n" + formatTargetEntry("k", k) + "\n" +
                             formatTargetEntry("@", schwa) + "\n" + formatTargetEntry("ɛ", schwa);
    const TargetTable t = parseTargetTable(text, "fit.toml");
    ASSERT_EQ(t.phonemes.count("k"), 1u);
    ASSERT_EQ(t.phonemes.count("@"), 1u);
    ASSERT_EQ(t.phonemes.count("E"), 1u) << "the IPA ɛ is quoted and read as X-SAMPA E";
    const PhonemeTarget& r = t.at("k");
    EXPECT_EQ(r.source, k.source);
    ASSERT_EQ(r.lambda_offset_m.size(), 2u);
    EXPECT_NEAR(r.lambda_offset_m.at("GGP"), -0.0108, 1e-9);
    EXPECT_NEAR(r.lambda_offset_m.at("STY"), -0.0459, 1e-9);
    EXPECT_TRUE(r.stop);
    EXPECT_EQ(r.glottis, Glottis::voiceless);
    EXPECT_NEAR(r.aspiration_s, 0.035, 1e-9);
    EXPECT_NEAR(r.lips.length_m, 0.012, 1e-9);
    EXPECT_NEAR(r.lips.opening_height_m, 0.0084, 1e-9);
    EXPECT_NEAR(r.lips.opening_width_m, 0.047, 1e-9);
    const PhonemeTarget& s = t.at("@");
    EXPECT_FALSE(s.stop);
    EXPECT_EQ(s.glottis, Glottis::voiced);
    EXPECT_NEAR(s.lambda_offset_m.at("HG"), -0.0021, 1e-9);
    EXPECT_NEAR(s.lips.opening_width_m, 0.051, 1e-9);
}
