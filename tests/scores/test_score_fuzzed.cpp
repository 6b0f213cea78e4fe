// Inputs the fuzzer (tests/fuzz/fuzz_score) found the score reader failing on, kept as tests of
// the g++ build; the raw inputs are in tests/fuzz/regressions/score/.
#include <gtest/gtest.h>

#include "glossa/InputError.h"
#include "glossa/scores/Score.h"

using namespace glossa;
using namespace glossa::scores;

namespace {

// A line of blanks that trim() keeps (vertical tab, form feed) split into no word at all, and
// the reader looked at the first word of none.
TEST(ScoreFuzzed, LinesOfOtherBlanksAreBlank) {
    const Score s = parseScore("0 0.1 _\n\v\n\f \v\n0.1 0.3 a\n", "s.score");
    ASSERT_EQ(s.segments.size(), 2u);
    EXPECT_EQ(s.segments[1].line, 4);
}

// A short TextGrid's tier count of 2.2e93 was cast to long before it was compared with what
// the file can hold (undefined behaviour, which the ASan/UBSan pass of tools/test.sh reports);
// it is refused at its line.
TEST(ScoreFuzzed, AHugeCountIsRefusedBeforeAnyCast) {
    const std::string t = "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n0.3\n<exists>\n" +
                          std::string(93, '2') + "\n\"IntervalTier\"\n";
    try {
        parseScore(t, "s.TextGrid");
        FAIL() << "accepted a count of 2.2e93";
    } catch (const InputError& e) { EXPECT_EQ(e.line(), 7); }
}

}  // namespace
