#include "TestSupport.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace glossa::test {

std::string sharedDir() { return GLOSSA_SHARED_DIR; }
std::string glossaProgram() { return GLOSSA_PROGRAM; }

std::string tempPath(const std::string& name) {
    static const std::string dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("glossa-test-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d.string();
    }();
    return dir + "/" + name;
}

bool praatAvailable() {
    return std::system("command -v praat_nogui >/dev/null 2>&1 || command -v praat >/dev/null 2>&1") == 0;
}

acoustics::AreaFunction twoTube(double a1, double l1, double a2, double l2, double dz) {
    acoustics::AreaFunction af;
    for (auto [a, l] : {std::pair{a1, l1}, std::pair{a2, l2}}) {
        const int n = std::max(1, static_cast<int>(std::lround(l / dz)));
        for (int i = 0; i < n; ++i) {
            af.length_m.push_back(l / n * 1e-2);
            af.area_m2.push_back(a * 1e-4);
        }
    }
    return af;
}

acoustics::RenderSettings impulseSettings(const acoustics::TractAcoustics& ac) {
    acoustics::RenderSettings rs;
    rs.acoustics = ac;
    rs.voice.impulse = true;
    rs.noise.frication = rs.noise.bursts = false;
    return rs;
}

double dftMagnitude(const acoustics::Waveform& w, double f) {
    const size_t n = w.samples.size();
    double re = 0, im = 0;
    const double step = 2 * std::numbers::pi * f / w.sample_rate_hz;
    for (size_t i = 0; i < n; ++i) {
        const double hann = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / n);
        re += w.samples[i] * hann * std::cos(step * i);
        im -= w.samples[i] * hann * std::sin(step * i);
    }
    return std::hypot(re, im);
}

double spectralPeak(const acoustics::Waveform& w, double lo, double hi, double step) {
    double best = lo, best_mag = -1;
    for (double f = lo; f <= hi; f += step) {
        const double m = dftMagnitude(w, f);
        if (m > best_mag) {
            best_mag = m;
            best = f;
        }
    }
    double a = best - step, b = best + step;  // golden-section refinement
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 30; ++it) {
        const double c = b - g * (b - a), d = a + g * (b - a);
        if (dftMagnitude(w, c) > dftMagnitude(w, d))
            b = d;
        else
            a = c;
    }
    return 0.5 * (a + b);
}

namespace {
// Runs ../shared/tools/praat/measure.sh: OUT (per-frame time,F1,F2,F3,…) and OUT.mean.
bool runPraatMeasure(const std::string& wav, const std::string& out, double ceiling_hz) {
    const std::string cmd = "sh '" + sharedDir() + "/tools/praat/measure.sh' '" + wav + "' '" + out + "' " +
                            std::to_string(static_cast<int>(ceiling_hz)) + " >/dev/null 2>&1";
    return std::system(cmd.c_str()) == 0;
}
}  // namespace

std::optional<std::vector<double>> praatMeanFormants(const std::string& wav, double ceiling_hz) {
    const std::string out = wav + ".praat.csv";
    if (!runPraatMeasure(wav, out, ceiling_hz)) return std::nullopt;
    std::ifstream in(out + ".mean");
    std::string header, line;
    if (!std::getline(in, header) || !std::getline(in, line)) return std::nullopt;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    for (int i = 0; std::getline(ss, cell, ','); ++i)
        if (i >= 2) v.push_back(cell == "NA" ? std::nan("") : std::stod(cell));
    return v;
}

std::array<double, 3> praatMedians(const std::string& wav, double t0, double t1, double ceiling_hz) {
    const std::string out = wav + ".praat.csv";
    if (!runPraatMeasure(wav, out, ceiling_hz)) return {NAN, NAN, NAN};
    std::ifstream in(out);
    std::string line;
    std::getline(in, line);
    std::array<std::vector<double>, 3> v;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string cell;
        std::vector<std::string> c;
        while (std::getline(ss, cell, ',')) c.push_back(cell);
        if (c.size() < 4) continue;
        const double t = std::stod(c[0]);
        if (t < t0 || t > t1) continue;
        for (int f = 0; f < 3; ++f)
            if (c[f + 1] != "NA" && c[f + 1] != "--undefined--") v[f].push_back(std::stod(c[f + 1]));
    }
    std::array<double, 3> m{NAN, NAN, NAN};
    for (int f = 0; f < 3; ++f)
        if (!v[f].empty()) {
            std::nth_element(v[f].begin(), v[f].begin() + v[f].size() / 2, v[f].end());
            m[f] = v[f][v[f].size() / 2];
        }
    return m;
}

std::vector<double> praatVoicedFrames(const std::string& wav) {
    const std::string out = wav + ".pitch.csv";
    // The program praatAvailable() and measure.sh find: praat_nogui, else praat.
    const std::string cmd = "\"$(command -v praat_nogui || command -v praat)\" --no-pref-files --run '" +
                            std::string(GLOSSA_TEST_SUPPORT_DIR) + "/praat_pitch.praat' '" + wav + "' '" + out +
                            "' >/dev/null 2>&1";
    std::vector<double> t;
    if (std::system(cmd.c_str()) != 0) return t;
    std::ifstream in(out);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        const size_t comma = line.find(',');
        if (comma != std::string::npos && line.substr(comma + 1) != "NA") t.push_back(std::stod(line.substr(0, comma)));
    }
    return t;
}

}  // namespace glossa::test
