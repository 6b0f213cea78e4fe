// The LPC formant tracker (Sound_to_Formant) against known formants and against Praat itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "TestSupport.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/LPC.h"
#include "glossa/acoustics/Noise.h"
#include "glossa/acoustics/Sound_to_Formant.h"
#include "glossa/acoustics/Waveform_io.h"

using namespace glossa::acoustics;
using namespace glossa::test;

namespace {

int run(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

// Burg recovers the coefficients of a known AR(2) process (a resonance at 1 kHz, r = 0.95).
TEST(Burg, RecoversAnAutoregressiveProcess) {
    const double fs = 10000, r = 0.95, th = 2 * std::numbers::pi * 1000 / fs;
    const double a1 = 2 * r * std::cos(th), a2 = -r * r;
    std::vector<double> x(20000);
    Noise noise(3);
    for (size_t n = 2; n < x.size(); ++n) x[n] = a1 * x[n - 1] + a2 * x[n - 2] + noise.gaussian();
    std::vector<double> a;
    ASSERT_TRUE(burg(x.data(), static_cast<int>(x.size()), 2, a));
    EXPECT_NEAR(a[0], a1, 0.01);
    EXPECT_NEAR(a[1], a2, 0.01);
    const auto roots = lpcRoots(a);
    for (const auto& z : roots) EXPECT_NEAR(std::abs(std::arg(z)), th, 0.01);
}

TEST(LpcRoots, FindsKnownRootsAndReflectsOutsideOnes) {
    // (z − 0.5)(z + 0.25)(z² − 2·0.9cos(1)z + 0.81) = z⁴ − a1 z³ − …: build a from the roots.
    std::vector<std::complex<double>> want = {0.5, -0.25, std::polar(0.9, 1.0), std::polar(0.9, -1.0)};
    std::vector<std::complex<double>> poly = {1.0};
    for (auto r : want) {
        std::vector<std::complex<double>> next(poly.size() + 1, 0.0);
        for (size_t i = 0; i < poly.size(); ++i) {
            next[i] += poly[i];
            next[i + 1] -= r * poly[i];
        }
        poly = next;
    }
    std::vector<double> a;
    for (size_t i = 1; i < poly.size(); ++i) a.push_back(-poly[i].real());
    auto got = lpcRoots(a);
    for (auto w : want) {
        double best = 1e9;
        for (auto g : got) best = std::min(best, std::abs(g - w));
        EXPECT_LT(best, 1e-9);
    }
    // A root at 2 is reflected to 1/2.
    auto refl = lpcRoots({2.0});
    EXPECT_NEAR(refl[0].real(), 0.5, 1e-12);
}

// Praat's frame layout: for 1 s at 44.1 kHz and the defaults, 191 frames from 0.025 s.
TEST(SoundToFormant, FrameLayoutFollowsPraat) {
    Waveform w;
    w.samples.assign(44100, 0.0);
    for (size_t i = 0; i < w.samples.size(); ++i) w.samples[i] = std::sin(0.07 * i) * 0.1;
    const FormantTrack t = soundToFormants(w);
    EXPECT_EQ(t.frames.size(), 191u);
    EXPECT_NEAR(t.frames[0].time_s, 0.025, 1e-9);
    EXPECT_NEAR(t.frames[1].time_s - t.frames[0].time_s, 0.005, 1e-12);
    Waveform silent;
    silent.samples.assign(22050, 0.0);
    silent.sample_rate_hz = 22050;
    const FormantTrack s = soundToFormants(silent);
    for (const auto& f : s.frames) {
        EXPECT_TRUE(f.formants.empty());
        EXPECT_FALSE(std::isfinite(f.intensity_db));
    }
    EXPECT_THROW(soundToFormants(Waveform{}), std::invalid_argument);
}

// Criterion 1: vowels of known formants (make_vowel.py --glottal) within 5 % or 25 Hz.
TEST(SoundToFormant, KnownVowelsWithin5Percent) {
    const std::vector<std::vector<double>> vowels = {
        {700, 1220, 2600}, {300, 2200, 3000}, {320, 800, 2300}, {500, 1500, 2500}, {450, 1900, 2600}};
    int k = 0;
    for (const auto& v : vowels) {
        const std::string wav = tempPath("vowel" + std::to_string(k++) + ".wav");
        std::ostringstream cmd;
        cmd << "/usr/bin/env python3 '" << sharedDir() << "/tools/praat/make_vowel.py' '" << wav << "' --glottal --f "
            << v[0] << "," << v[1] << "," << v[2] << ",3500,4500 --dur 0.6";
        ASSERT_EQ(run(cmd.str()), 0) << cmd.str();
        const FormantTrack t = soundToFormants(readSoundFile(wav));
        for (int f = 0; f < 3; ++f) {
            std::vector<double> vals;  // median over the middle half
            for (const auto& fr : t.frames)
                if (fr.time_s > 0.15 && fr.time_s < 0.45 && static_cast<int>(fr.formants.size()) > f)
                    vals.push_back(fr.formants[f].frequency_hz);
            ASSERT_FALSE(vals.empty());
            std::nth_element(vals.begin(), vals.begin() + vals.size() / 2, vals.end());
            EXPECT_NEAR(vals[vals.size() / 2], v[f], std::max(0.05 * v[f], 25.0)) << "vowel " << k << " F" << f + 1;
        }
    }
}

// Praat's track of a file (../shared/tools/praat/measure.sh), by frame time.
std::map<long, std::vector<double>> praatTrack(const std::string& wav) {
    std::map<long, std::vector<double>> out;
    const std::string csv = wav + ".praat.csv";
    if (run("sh '" + sharedDir() + "/tools/praat/measure.sh' '" + wav + "' '" + csv + "' 5000") != 0) return out;
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string cell;
        std::vector<double> v;
        while (std::getline(ss, cell, ',')) v.push_back(cell == "NA" ? NAN : std::stod(cell));
        if (v.size() == 4) out[std::lround(v[0] * 1e4)] = {v[1], v[2], v[3]};
    }
    return out;
}

// Criterion 2: per-formant median |glossa/Praat − 1| ≤ 2 % over frames where both find the
// formant and the intensity is within 30 dB of the file's maximum.
void expectAgreesWithPraat(const std::string& wav) {
    const auto praat = praatTrack(wav);
    ASSERT_FALSE(praat.empty()) << "Praat failed on " << wav;
    const FormantTrack t = soundToFormants(readSoundFile(wav));
    double top = -INFINITY;
    for (const auto& fr : t.frames) top = std::max(top, fr.intensity_db);
    for (int f = 0; f < 3; ++f) {
        std::vector<double> d;
        for (const auto& fr : t.frames) {
            auto it = praat.find(std::lround(fr.time_s * 1e4));
            if (it == praat.end() || !(fr.intensity_db >= top - 30) || static_cast<int>(fr.formants.size()) <= f ||
                !std::isfinite(it->second[f]))
                continue;
            d.push_back(std::abs(fr.formants[f].frequency_hz / it->second[f] - 1));
        }
        ASSERT_GT(d.size(), 20u) << wav;
        std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
        EXPECT_LE(d[d.size() / 2], 0.02) << wav << " F" << f + 1 << " over " << d.size() << " frames";
    }
}

class AgainstPraat : public ::testing::Test {
protected:
    void SetUp() override {
        if (!praatAvailable() || run("command -v espeak-ng") != 0)
            FAIL() << "praat or espeak-ng missing (tools/scripts/install-deps.sh installs them)";
    }
};

TEST_F(AgainstPraat, EspeakEnglishAndFrench) {
    const std::vector<std::pair<std::string, std::string>> texts = {
        {"en", "The quick brown fox jumps over the lazy dog. Where were you when the lights went out?"},
        {"en-us", "She sells sea shells by the sea shore, and I would like a cup of coffee."},
        {"fr", "Le petit chat boit du lait dans la cuisine. Il fait beau aujourd'hui."},
        {"fr", "Les enfants jouent au ballon pendant que leurs parents parlent du voyage."}};
    int k = 0;
    for (const auto& [voice, text] : texts) {
        const std::string wav = tempPath("espeak" + std::to_string(k++) + ".wav");
        ASSERT_EQ(run("espeak-ng -v " + voice + " -w '" + wav + "' \"" + text + "\""), 0);
        expectAgreesWithPraat(wav);
    }
}

TEST_F(AgainstPraat, GlossaWaveguideOutput) {
    AreaFunction a = twoTube(1, 9, 7, 8), i = twoTube(8, 9, 1, 6);
    const Waveform w =
        renderSound({{0.0, 0.3, 1.2, 1.5}, {a, a, i, i}}, SourceControls::constant(110), 0, 1.5, RenderSettings{});
    const std::string wav = tempPath("glide.wav");
    writeWav(wav, w);
    expectAgreesWithPraat(wav);
}

// Criterion 3: Praat opens the --format praat file and has as many frames as ours.
TEST_F(AgainstPraat, PraatOpensFormantFile) {
    const std::string wav = tempPath("open.wav"), out = tempPath("open.Formant"), script = tempPath("count.praat"),
                      info = tempPath("count.txt");
    ASSERT_EQ(run("espeak-ng -w '" + wav + "' 'Praat should read this file.'"), 0);
    ASSERT_EQ(run("'" + glossaProgram() + "' formants '" + wav + "' --format praat -o '" + out + "'"), 0);
    glossa::writeTextFileAtomically(script,
                                    "form F\n sentence file x\nendform\nf = Read from file: file$\n"
                                    "n = Get number of frames\nwriteInfoLine: n\n");
    const std::string praat = std::system("command -v praat_nogui >/dev/null 2>&1") == 0 ? "praat_nogui" : "praat";
    ASSERT_EQ(
        std::system((praat + " --no-pref-files --run '" + script + "' '" + out + "' > '" + info + "' 2>&1").c_str()),
        0);
    std::ifstream in(info);
    long n = -1;
    in >> n;
    const FormantTrack t = soundToFormants(readSoundFile(wav));
    EXPECT_EQ(n, static_cast<long>(t.frames.size()));
}

}  // namespace

// The formant CSV reads back as written (absent formants and silent frames included); a bad
// cell is an InputError at its line.
TEST(FormantTrackCsv, ReadsBackWhatItWrites) {
    FormantTrack tr;
    tr.max_formants = 3;
    tr.frames = {{0.01, 61.5, 0, {{500, 80}, {1500, 90}, {2500, 100}}},
                 {0.02, -std::numeric_limits<double>::infinity(), 0, {}},
                 {0.03, 58.25, 0, {{510, 81}}}};
    const FormantTrack back = parseFormantTrackCsv(formatFormantTrackCsv(tr), "t.csv");
    ASSERT_EQ(back.frames.size(), 3u);
    EXPECT_EQ(back.max_formants, 3);
    EXPECT_DOUBLE_EQ(back.x1_s, 0.01);
    EXPECT_DOUBLE_EQ(back.dx_s, 0.01);
    for (size_t k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(back.frames[k].time_s, tr.frames[k].time_s);
        EXPECT_EQ(back.frames[k].intensity_db, tr.frames[k].intensity_db);
        ASSERT_EQ(back.frames[k].formants.size(), tr.frames[k].formants.size());
        for (size_t i = 0; i < tr.frames[k].formants.size(); ++i) {
            EXPECT_DOUBLE_EQ(back.frames[k].formants[i].frequency_hz, tr.frames[k].formants[i].frequency_hz);
            EXPECT_DOUBLE_EQ(back.frames[k].formants[i].bandwidth_hz, tr.frames[k].formants[i].bandwidth_hz);
        }
    }
    try {
        parseFormantTrackCsv("time_s,intensity_db,F1_hz,B1_hz\n0.01,60,500,80\n0.02,60,x,80\n", "bad.csv");
        ADD_FAILURE() << "no error";
    } catch (const glossa::InputError& e) { EXPECT_EQ(e.line(), 3); }
    EXPECT_THROW(parseFormantTrackCsv("time_s,intensity_db,F1_hz,B1_hz\n0.02,60,500,80\n0.01,60,500,80\n", "t.csv"),
                 glossa::InputError);
}
