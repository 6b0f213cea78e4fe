// The score reader: text scores, Praat TextGrids, and every malformed input as
// FILE:LINE.
#include <gtest/gtest.h>

#include "glossa/InputError.h"
#include "glossa/scores/Score.h"

using namespace glossa;
using namespace glossa::scores;

namespace {

int errorLine(const std::string& text) {
    try {
        parseScore(text, "s.score");
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "s.score");
        return e.line();
    }
    return -1;
}

// Segments given as values (the Python module's lists) pass the reader's checks and give the
// score the same lines give.
TEST(Score, FromSegmentsAsFromText) {
    const Score text = parseScore("0 0.1 _\n0.1 0.3 ɛ\n0.3 0.4 k\nf0 0.1 120\n", "s");
    const Score values =
        scoreFromSegments({{0, 0.1, "_", 1}, {0.1, 0.3, "ɛ", 2}, {0.3, 0.4, "k", 3}}, {{0.1, 120, 4}}, "s");
    ASSERT_EQ(values.segments.size(), text.segments.size());
    for (size_t i = 0; i < text.segments.size(); ++i) {
        EXPECT_EQ(values.segments[i].phoneme, text.segments[i].phoneme);
        EXPECT_EQ(values.segments[i].end_s, text.segments[i].end_s);
    }
    ASSERT_EQ(values.pitch.size(), 1u);
    EXPECT_EQ(values.pitch[0].f0_hz, 120);
    auto line = [](const std::vector<Segment>& g, const std::vector<PitchPoint>& p) {
        try {
            scoreFromSegments(g, p, "list");
        } catch (const InputError& e) { return e.line(); }
        return -1;
    };
    EXPECT_EQ(line({{0, 0.1, "_", 1}, {0.1, 0.2, "x", 2}}, {}), 2);            // unknown phoneme
    EXPECT_EQ(line({{0, 0.1, "_", 1}, {0.15, 0.2, "a", 2}}, {}), 2);           // gap
    EXPECT_EQ(line({{0, 0.1, "_", 1}}, {{0.05, 900, 2}}), 2);                  // F0 out of range
    EXPECT_EQ(line({{0, 0.1, "_", 1}}, {{0.05, 100, 2}, {0.04, 100, 3}}), 3);  // pitch times decrease
    EXPECT_EQ(line({}, {}), 0);                                                // no segments
}

TEST(Score, ReadsSegmentsPitchAndAliases) {
    const Score s = parseScore(
        "# /kak/\n0 0.1 _\n0.1 0.18 k\n0.18 0.4 a   # vowel\n0.4 0.48 k\n0.48 0.6 _\n"
        "f0 0.1 120\nf0 0.5 100\n",
        "s.score");
    ASSERT_EQ(s.segments.size(), 5u);
    EXPECT_EQ(s.segments[2].phoneme, "a");
    EXPECT_EQ(s.segments[2].line, 4);
    EXPECT_DOUBLE_EQ(s.duration_s(), 0.6);
    ASSERT_EQ(s.pitch.size(), 2u);
    EXPECT_DOUBLE_EQ(s.pitch[1].f0_hz, 100);
    const Score ipa = parseScore("0 0.2 ɛ\n0.2 0.4 ø\n0.4 0.6 œ\n0.6 0.8 ɔ\n0.8 1 ə\n1 1.2 ɡ\n", "s.score");
    EXPECT_EQ(ipa.segments[0].phoneme, "E");
    EXPECT_EQ(ipa.segments[1].phoneme, "2");
    EXPECT_EQ(ipa.segments[2].phoneme, "9");
    EXPECT_EQ(ipa.segments[3].phoneme, "O");
    EXPECT_EQ(ipa.segments[4].phoneme, "@");
    EXPECT_EQ(ipa.segments[5].phoneme, "g");
}

TEST(Score, RejectsBadScoresAtTheRightLine) {
    EXPECT_EQ(errorLine(""), 0);  // empty
    EXPECT_EQ(errorLine("# only a comment\n"), 0);
    EXPECT_EQ(errorLine("0 0.2 a\n0.1 0.3 i\n"), 2);                  // overlap
    EXPECT_EQ(errorLine("0 0.2 a\n0.25 0.3 i\n"), 2);                 // gap
    EXPECT_EQ(errorLine("0 0.2 a\n0.2 0.3 x\n"), 2);                  // unknown phoneme
    EXPECT_EQ(errorLine("-0.1 0.2 a\n"), 1);                          // negative time
    EXPECT_EQ(errorLine("0 0.2 a\n0.2 0.2 i\n"), 2);                  // empty segment
    EXPECT_EQ(errorLine("0 abc a\n"), 1);                             // non-numeric
    EXPECT_EQ(errorLine("0 0.2\n"), 1);                               // missing field
    EXPECT_EQ(errorLine("0 0.2 a\nf0 0.1 5\n"), 2);                   // F0 out of range
    EXPECT_EQ(errorLine("0 0.2 a\nf0 0.1 100\nf0 0.05 110\n"), 3);    // pitch time decreasing
    EXPECT_EQ(errorLine(std::string("0 0.2 a\n\x01\0\x02", 11)), 1);  // binary garbage
}

const char* kTextGrid = R"(File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0
xmax = 0.6
tiers? <exists>
size = 2
item []:
    item [1]:
        class = "TextTier"
        name = "events"
        xmin = 0
        xmax = 0.6
        points: size = 0
    item [2]:
        class = "IntervalTier"
        name = "phones"
        xmin = 0
        xmax = 0.6
        intervals: size = 3
        intervals [1]:
            xmin = 0
            xmax = 0.1
            text = ""
        intervals [2]:
            xmin = 0.1
            xmax = 0.45
            text = "i"
        intervals [3]:
            xmin = 0.45
            xmax = 0.6
            text = "k"
)";

TEST(Score, ReadsPraatTextGrids) {
    const Score s = parseScore(kTextGrid, "t.TextGrid");
    ASSERT_EQ(s.segments.size(), 3u);
    EXPECT_EQ(s.segments[0].phoneme, "_");  // an empty interval is silence
    EXPECT_EQ(s.segments[1].phoneme, "i");
    EXPECT_DOUBLE_EQ(s.segments[2].end_s, 0.6);
}

TEST(Score, TextGridWithoutIntervalTierIsAnError) {
    std::string only_points = kTextGrid;
    only_points = only_points.substr(0, only_points.find("    item [2]:"));
    try {
        parseScore(only_points, "t.TextGrid");
        FAIL() << "accepted a TextGrid without an interval tier";
    } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("no interval tier"), std::string::npos); }
    std::string bad_phone = kTextGrid;
    bad_phone.replace(bad_phone.find("\"i\""), 3, "\"zz\"");
    EXPECT_EQ(errorLine(bad_phone), 28);  // the line `text = "zz"`
}

}  // namespace

TEST(Score, TextGridRoundTripKeepsSegmentsAndPitch) {
    const Score s = parseScore("0 0.1 _\n0.1 0.2 k\n0.2 0.45 E\n0.45 0.6 _\nf0 0.1 110\nf0 0.45 92.5\n", "s.score");
    const Score t = parseScore(formatTextGrid(s.segments, 0, 0.6, s.pitch), "s.TextGrid");
    ASSERT_EQ(t.segments.size(), s.segments.size());
    for (size_t i = 0; i < s.segments.size(); ++i) {
        EXPECT_EQ(t.segments[i].phoneme, s.segments[i].phoneme);
        EXPECT_DOUBLE_EQ(t.segments[i].start_s, s.segments[i].start_s);
        EXPECT_DOUBLE_EQ(t.segments[i].end_s, s.segments[i].end_s);
    }
    ASSERT_EQ(t.pitch.size(), 2u);
    EXPECT_DOUBLE_EQ(t.pitch[1].time_s, 0.45);
    EXPECT_DOUBLE_EQ(t.pitch[1].f0_hz, 92.5);
}

TEST(Score, OnlyThePhonesTierMustHoldPhonemes) {
    const std::string tg = R"(File type = "ooTextFile"
Object class = "TextGrid"
xmin = 0
xmax = 0.3
tiers? <exists>
size = 2
item []:
    item [1]:
        class = "IntervalTier"
        name = "words"
        xmin = 0
        xmax = 0.3
        intervals: size = 1
        intervals [1]:
            xmin = 0
            xmax = 0.3
            text = "caque"
    item [2]:
        class = "IntervalTier"
        name = "phones"
        xmin = 0
        xmax = 0.3
        intervals: size = 3
        intervals [1]:
            xmin = 0
            xmax = 0.1
            text = "k"
        intervals [2]:
            xmin = 0.1
            xmax = 0.2
            text = "a"
        intervals [3]:
            xmin = 0.2
            xmax = 0.3
            text = "k"
)";
    const Score s = parseScore(tg, "w.TextGrid");
    ASSERT_EQ(s.segments.size(), 3u);
    EXPECT_EQ(s.segments[1].phoneme, "a");
}
