// Praat's short text TextGrid (what "Save as short text file" writes): read as the long one,
// and damaged ones refused at the right line.
#include <gtest/gtest.h>

#include "glossa/InputError.h"
#include "glossa/scores/Score.h"

using namespace glossa;
using namespace glossa::scores;

namespace {

// Lines 4… : xmin, xmax, <exists>, 2 tiers; phones (3 intervals), f0 (1 point).
const char* kShort = R"(File type = "ooTextFile"
Object class = "TextGrid"

0
0.3
<exists>
2
"IntervalTier"
"phones"
0
0.3
3
0
0.1
""
0.1
0.2
"ɛ"
0.2
0.3
""
"TextTier"
"f0"
0
0.3
1
0.15
"110"
)";

int errorLine(const std::string& text) {
    try {
        parseScore(text, "s.TextGrid");
    } catch (const InputError& e) { return e.line(); }
    return -1;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
}

TEST(TextGridShort, ReadsLikeTheLongFormat) {
    const Score s = parseScore(kShort, "s.TextGrid");
    const Score l = parseScore(formatTextGrid(s.segments, 0, 0.3, s.pitch), "l.TextGrid");
    ASSERT_EQ(s.segments.size(), 3u);
    EXPECT_EQ(s.segments[1].phoneme, "E");
    EXPECT_EQ(s.segments[1].line, 18);
    EXPECT_DOUBLE_EQ(s.segments[2].end_s, 0.3);
    ASSERT_EQ(s.pitch.size(), 1u);
    EXPECT_DOUBLE_EQ(s.pitch[0].time_s, 0.15);
    EXPECT_DOUBLE_EQ(s.pitch[0].f0_hz, 110);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(s.segments[i].phoneme, l.segments[i].phoneme);
        EXPECT_EQ(s.segments[i].start_s, l.segments[i].start_s);
        EXPECT_EQ(s.segments[i].end_s, l.segments[i].end_s);
    }
}

TEST(TextGridShort, RejectsDamageAtTheRightLine) {
    const std::string t = kShort;
    EXPECT_EQ(errorLine(t.substr(0, t.find("0.2\n0.3"))), 18);             // ends before interval 3
    EXPECT_EQ(errorLine(replaced(t, "0.1\n0.2\n", "0.1\nzz\n")), 17);      // not a number
    EXPECT_EQ(errorLine(replaced(t, "0.3\n3\n", "0.3\n3e9\n")), 12);       // a count beyond the file
    EXPECT_EQ(errorLine(replaced(t, "\"IntervalTier\"", "\"Tier\"")), 8);  // unknown class
    EXPECT_EQ(errorLine(t.substr(0, t.find("\"phones\"") + 7)), 9);        // ends inside a string
    EXPECT_EQ(errorLine(replaced(t, "0.15\n", "0.45\n")), 28);             // pitch after the end
}

TEST(TextGridLong, RefusesFewerItemsThanAnnounced) {
    const std::string l = formatTextGrid({{0, 0.1, "_", 1}, {0.1, 0.3, "a", 2}}, 0, 0.3);
    EXPECT_EQ(errorLine(l.substr(0, l.rfind("intervals [2]"))), 14);  // `intervals: size = 2`
}

}  // namespace
