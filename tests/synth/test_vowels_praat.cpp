// The shipped target table's French oral vowels, sustained (`_ V _`, a 0.5 s
// vowel), measured by Praat (ceiling 5000 Hz, medians over the vowel's middle half), against the
// French male targets of ../shared/reference/formants.md (F1, F2 within 15 %, F3 within 10 %),
// /i/ against the seed paper's 321/2095/2988 Hz (within 8 %), and the vowel-space relations
// listed there. The reference values are read from formants.md, not copied. Fails without praat.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "SpeechChecks.h"
#include "TestSupport.h"
#include "glossa/acoustics/Waveform_io.h"
#include "glossa/scores/Score.h"

using namespace glossa;
using namespace glossa::test;

namespace {

using Formants = std::array<double, 3>;

// The French male table of formants.md: rows `| ɛ | 530 | 1720 | 2650 |`, keyed by IPA.
std::map<std::string, Formants> frenchTargets() {
    std::ifstream in(sharedDir() + "/reference/formants.md");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto start = text.find("French male vowel targets");
    if (start == std::string::npos) return {};
    std::map<std::string, Formants> t;
    const std::regex row(R"(\|\s*(\S+)\s*\|\s*(\d+)\s*\|\s*(\d+)\s*\|\s*(\d+)\s*\|)");
    std::istringstream lines(text.substr(start));
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, row)) continue;
        t[m[1]] = {std::stod(m[2]), std::stod(m[3]), std::stod(m[4])};
    }
    return t;
}

// Praat's medians over the middle half of the vowel of `_ V _` (0.1 s silences).
Formants sustainedVowel(const std::string& v) {
    const scores::Score score = scores::parseScore("0 0.1 _\n0.1 0.6 " + v + "\n0.6 0.7 _\n", "sustained_" + v);
    const RenderedExample r = renderExample(score, false);
    const std::string wav = tempPath("sustained_" + v + ".wav");
    acoustics::writeWav(wav, r.speech.sound);
    return praatMedians(wav, 0.225, 0.475);
}

const std::vector<std::string> kVowels{"i", "e", "E", "a", "O", "o", "u", "y", "2", "9"};

}  // namespace

TEST(FrenchVowels, SustainedVowelsMatchTheFrenchTargetsAndTheVowelSpace) {
    if (!praatAvailable()) FAIL() << "praat is not installed (tools/scripts/install-deps.sh installs it)";
    const auto targets = frenchTargets();
    ASSERT_EQ(targets.size(), kVowels.size()) << "formants.md's French table not found";
    std::map<std::string, Formants> P;
    for (const auto& v : kVowels) {
        P[v] = sustainedVowel(v);
        ASSERT_TRUE(std::isfinite(P[v][0]) && std::isfinite(P[v][1]) && std::isfinite(P[v][2])) << v;
        const Formants& T = targets.at(scores::ipaPhoneme(v));
        const double tol[3] = {0.15, 0.15, 0.10};
        for (int f = 0; f < 3; ++f)
            EXPECT_LE(std::abs(P[v][f] / T[f] - 1), tol[f])
                << "/" << v << "/ F" << f + 1 << ": Praat " << P[v][f] << " Hz, target " << T[f] << " Hz";
        RecordProperty("praat_" + v,
                       std::to_string(P[v][0]) + " " + std::to_string(P[v][1]) + " " + std::to_string(P[v][2]));
        std::printf("/%s/ Praat %.0f/%.0f/%.0f Hz, target %.0f/%.0f/%.0f\n", v.c_str(), P[v][0], P[v][1], P[v][2], T[0],
                    T[1], T[2]);
    }
    const Formants seed_i{321, 2095, 2988};  // the seed paper's /i/ (formants.md)
    for (int f = 0; f < 3; ++f)
        EXPECT_LE(std::abs(P["i"][f] / seed_i[f] - 1), 0.08) << "/i/ F" << f + 1 << " vs the seed";
    // F1 grows with openness: i, y, u < e, ø, o < ɛ, œ, ɔ < a.
    const std::vector<std::vector<std::string>> open{{"i", "y", "u"}, {"e", "2", "o"}, {"E", "9", "O"}, {"a"}};
    for (size_t g = 0; g + 1 < open.size(); ++g)
        for (const auto& lo : open[g])
            for (const auto& hi : open[g + 1]) EXPECT_LT(P[lo][0], P[hi][0]) << "F1 /" << lo << "/ < /" << hi << "/";
    // F2 falls from front to back and with rounding.
    auto f2_above = [&](const std::string& a, const std::string& b) {
        EXPECT_GT(P[a][1], P[b][1]) << "F2 /" << a << "/ > /" << b << "/";
    };
    f2_above("i", "e");
    f2_above("e", "E");
    f2_above("y", "2");
    f2_above("2", "9");
    f2_above("i", "y");
    for (const char* front : {"i", "e", "E", "y", "2", "9"})
        for (const char* back : {"u", "o", "O"}) f2_above(front, back);
    f2_above("O", "o");
}
