// The TextGrid tier reader (scores/TextGrid.h): any interval tier, labels as written, the
// interval holding a time, and malformed TextGrids as FILE:LINE.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "glossa/InputError.h"
#include "glossa/scores/TextGrid.h"

using namespace glossa;
using namespace glossa::scores;

namespace {

// Two interval tiers, words then phones; labels that are no phoneme glossa knows.
const char* kTwoTiers =
    "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = 0.6\ntiers? <exists>\nsize = 2\nitem "
    "[]:\n"
    "    item [1]:\n        class = \"IntervalTier\"\n        name = \"words\"\n        xmin = 0\n        xmax = 0.6\n"
    "        intervals: size = 2\n        intervals [1]:\n            xmin = 0\n            xmax = 0.3\n            "
    "text = \"say \"\"kak\"\"\"\n"
    "        intervals [2]:\n            xmin = 0.3\n            xmax = 0.6\n            text = \"\"\n"
    "    item [2]:\n        class = \"IntervalTier\"\n        name = \"phones\"\n        xmin = 0\n        xmax = 0.6\n"
    "        intervals: size = 3\n        intervals [1]:\n            xmin = 0\n            xmax = 0.2\n            "
    "text = \"kʰ\"\n"
    "        intervals [2]:\n            xmin = 0.2\n            xmax = 0.4\n            text = \"a\"\n"
    "        intervals [3]:\n            xmin = 0.4\n            xmax = 0.6\n            text = \"k\"\n";

std::string writeTemp(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

TEST(TextGrid, FirstIntervalTierOrTheNamedOne) {
    const std::string path = writeTemp("two_tiers.TextGrid", kTwoTiers);
    const TextGridTier words = readIntervalTier(path);
    EXPECT_EQ(words.name, "words");
    ASSERT_EQ(words.items.size(), 2u);
    EXPECT_EQ(words.items[0].text, "say \"kak\"");  // Praat's doubled quotes undone
    const TextGridTier phones = readIntervalTier(path, "phones");
    ASSERT_EQ(phones.items.size(), 3u);
    EXPECT_EQ(phones.items[0].text, "kʰ");  // as written, not a score's phoneme
    EXPECT_EQ(phones.items[2].line, 40);
}

TEST(TextGrid, LabelAtTakesTheIntervalHoldingTheTime) {
    const TextGridTier phones = readIntervalTier(writeTemp("label.TextGrid", kTwoTiers), "phones");
    EXPECT_EQ(labelAt(phones, 0.0), "kʰ");
    EXPECT_EQ(labelAt(phones, 0.1999), "kʰ");
    EXPECT_EQ(labelAt(phones, 0.2), "a");  // a boundary belongs to the interval it starts
    EXPECT_EQ(labelAt(phones, 0.45), "k");
    EXPECT_EQ(labelAt(phones, 0.6), "k");  // the end of the last interval is inside it
    EXPECT_EQ(labelAt(phones, 0.61), "");
    EXPECT_EQ(labelAt(phones, -0.1), "");
}

int errorLine(const std::string& text, const std::string& tier = "") {
    const std::string path = writeTemp("bad.TextGrid", text);
    try {
        readIntervalTier(path, tier);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        return e.line();
    }
    return -1;
}

TEST(TextGrid, MalformedTextGridsAreFileLineErrors) {
    EXPECT_EQ(errorLine("0 0.1 a\n"), 1);             // not a TextGrid
    EXPECT_EQ(errorLine(kTwoTiers, "syllables"), 0);  // no such tier
    std::string bad = kTwoTiers;
    bad.replace(bad.find("xmax = 0.4"), 10, "xmax = 0.1");  // interval 2 of phones ends before it starts
    EXPECT_EQ(errorLine(bad, "phones"), 36);
    bad = kTwoTiers;
    bad.replace(bad.find("xmax = 0.3"), 10, "xmax = zz");
    EXPECT_EQ(errorLine(bad), 17);
    EXPECT_EQ(errorLine("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n"), 0);  // no interval tier
    try {
        readIntervalTier(::testing::TempDir() + "nowhere.TextGrid");
        ADD_FAILURE() << "a missing file must throw";
    } catch (const InputError& e) { EXPECT_EQ(e.line(), 0); }
}

}  // namespace
