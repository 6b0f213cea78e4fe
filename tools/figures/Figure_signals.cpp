// The figures of signals over time: the spectrogram with formants and segments (as Praat paints
// them), the area function over time, and landmark paths with their speeds.
#include <algorithm>
#include <cmath>

#include "Figures.h"
#include "glossa/CsvTable.h"
#include "glossa/InputError.h"
#include "glossa/biomech/Trajectory_to_Movements.h"

namespace glossa::tools {

namespace {

constexpr double kPlotWidth_px = 720, kLeft_px = 70;

// The segments as a strip of labelled intervals under a time axis.
void drawSegments(SvgDocument& doc, const std::vector<Interval>& segments, Range t, double top) {
    Axes ax(doc, kLeft_px, top, kPlotWidth_px, 28, t, {0, 1});
    for (const auto& s : segments) {
        ax.line({{s.start_s, 0}, {s.start_s, 1}}, {"black", 1});
        ax.label(0.5 * (s.start_s + s.end_s), 0.3, s.label, 12);
    }
    ax.axes("time (s)", "", false);
}

// A ramp for a colour bar: `steps` rows, top = 1.
Image rampImage(int steps, auto&& colour) {
    Image im{1, steps, 3, std::vector<uint8_t>(3 * steps)};
    for (int y = 0; y < steps; ++y) {
        const auto c = colour(1 - double(y) / (steps - 1));
        std::copy(c.begin(), c.end(), im.at(0, y));
    }
    return im;
}

}  // namespace

std::array<uint8_t, 3> areaColour(double f) {
    // Stops of matplotlib's "viridis" (van der Walt & Smith 2015), interpolated linearly.
    static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    f = std::clamp(f, 0.0, 1.0) * 4;
    const int i = std::min(3, static_cast<int>(f));
    const double u = f - i;
    std::array<uint8_t, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = static_cast<uint8_t>(std::lround(stops[i][k] * (1 - u) + stops[i + 1][k] * u));
    return c;
}

Image spectrogramImage(const acoustics::Spectrogram& sg, double range_db, double preemphasis_db_oct) {
    Image im{sg.frames, sg.bands, 1, std::vector<uint8_t>(static_cast<size_t>(sg.frames) * sg.bands)};
    std::vector<double> db(sg.power.size());
    double top = -1e300;
    for (int k = 0; k < sg.frames; ++k)
        for (int b = 0; b < sg.bands; ++b) {
            const double e = preemphasis_db_oct * std::log2(sg.frequency_hz(b) / 1000);
            db[static_cast<size_t>(k) * sg.bands + b] = 10 * std::log10(sg.at(k, b) + 1e-300) + e;
            top = std::max(top, db[static_cast<size_t>(k) * sg.bands + b]);
        }
    for (int k = 0; k < sg.frames; ++k)
        for (int b = 0; b < sg.bands; ++b) {
            const double rel = std::clamp((top - db[static_cast<size_t>(k) * sg.bands + b]) / range_db, 0.0, 1.0);
            *im.at(k, sg.bands - 1 - b) = static_cast<uint8_t>(std::lround(255 * rel));  // black = loudest
        }
    return im;
}

std::string spectrogramFigureSvg(const acoustics::Spectrogram& sg, const acoustics::FormantTrack* formants,
                                 const std::vector<Interval>& segments, const std::string& title) {
    const Range t{sg.t1_s - sg.dt_s / 2, sg.time_s(sg.frames - 1) + sg.dt_s / 2};
    const Range f{0, sg.frequency_hz(sg.bands - 1) + sg.df_hz / 2};
    const double h = 320;
    SvgDocument doc(kLeft_px + kPlotWidth_px + 30, 35 + h + (segments.empty() ? 50 : 110), title);
    Axes ax(doc, kLeft_px, 35, kPlotWidth_px, h, t, f);
    ax.title(title);
    ax.image(pngDataUri(spectrogramImage(sg)), t, f);
    std::vector<LegendEntry> legend = {{"spectrogram: 5-ms Gaussian window, 50 dB range", {"#444", 6}}};
    if (formants) {
        for (const auto& fr : formants->frames)
            for (const auto& p : fr.formants)
                if (p.frequency_hz <= f.hi) ax.circle(fr.time_s, p.frequency_hz, 1.6, "#d62728");
        legend.push_back({"formants", {"#d62728", 1}, true});
    }
    ax.axes(segments.empty() ? "time (s)" : "", "frequency (Hz)");
    ax.legend(legend);
    if (!segments.empty()) drawSegments(doc, segments, t, 35 + h + 25);
    return doc.str();
}

std::string areaFigureSvg(const acoustics::AreaFunctionSequence& seq, const std::string& title) {
    // Each frame resampled onto 0.5-mm steps of distance from the glottis (nothing beyond its lips;
    // the sections are 2–4 mm long, and the PNG is uncompressed).
    double longest_m = 0, largest_m2 = 0;
    for (const auto& a : seq.frames) {
        longest_m = std::max(longest_m, a.totalLength_m());
        for (double v : a.area_m2) largest_m2 = std::max(largest_m2, v);
    }
    const double step_m = 0.5e-3;
    const int rows = std::max(1, static_cast<int>(std::ceil(longest_m / step_m)));
    const int cols = static_cast<int>(seq.frames.size());
    Image im{cols, rows, 3, std::vector<uint8_t>(static_cast<size_t>(cols) * rows * 3, 255)};
    for (int k = 0; k < cols; ++k) {
        const auto& a = seq.frames[k];
        double end_m = 0;
        size_t s = 0;
        for (int r = 0; r < rows; ++r) {
            const double d = (r + 0.5) * step_m;
            while (s < a.length_m.size() && end_m + a.length_m[s] < d) end_m += a.length_m[s++];
            if (s == a.length_m.size()) break;
            const auto c = areaColour(a.area_m2[s] / largest_m2);
            std::copy(c.begin(), c.end(), im.at(k, rows - 1 - r));
        }
    }
    const double dt = cols > 1 ? seq.time_s[1] - seq.time_s[0] : 0.005;
    const Range t{seq.time_s.front() - dt / 2, seq.time_s.back() + dt / 2}, d{0, rows * step_m * 100};
    SvgDocument doc(kLeft_px + kPlotWidth_px + 100, 35 + 300 + 50, title);
    Axes ax(doc, kLeft_px, 35, kPlotWidth_px, 300, t, d);
    ax.title(title);
    ax.image(pngDataUri(im), t, d);
    ax.axes("time (s)", "distance from the glottis (cm)");
    ax.colourBar(pngDataUri(rampImage(64, areaColour)), {0, largest_m2 * 1e4}, "area (cm²)");
    return doc.str();
}

std::string motionFigureSvg(const std::string& path, const std::string& title) {
    const CsvTable t = readCsvTable(path);
    const int ti = t.requireColumn("time_s");
    struct Track {
        std::string name;
        std::vector<double> x_m, y_m;
    };
    std::vector<Track> tracks;
    for (const auto& c : t.columns)
        if (c.size() > 5 && c.ends_with("_x_mm") && t.column(c.substr(0, c.size() - 5) + "_y_mm") >= 0) {
            Track tr{c.substr(0, c.size() - 5), {}, {}};
            const int xi = t.column(c), yi = t.column(tr.name + "_y_mm");
            for (const auto& r : t.rows) tr.x_m.push_back(r[xi] * 1e-3), tr.y_m.push_back(r[yi] * 1e-3);
            tracks.push_back(std::move(tr));
        }
    if (tracks.empty()) throw InputError(path, t.header_line, "no NAME_x_mm,NAME_y_mm column pair");
    if (t.rows.size() < 3) throw InputError(path, t.header_line, "at least 3 rows are needed for speeds");
    const double t0 = t.rows.front()[ti], dt = (t.rows.back()[ti] - t0) / (t.rows.size() - 1);
    if (!(dt > 0)) throw InputError(path, t.row_lines.back(), "time_s must increase");
    static const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
    Range px{1e9, -1e9}, py{1e9, -1e9}, pt{t0, t.rows.back()[ti]}, ps{0, 1};
    std::vector<std::vector<double>> speeds;
    for (const auto& tr : tracks) {
        for (size_t i = 0; i < tr.x_m.size(); ++i) px.include(tr.x_m[i] * 1e3), py.include(tr.y_m[i] * 1e3);
        speeds.push_back(biomech::tangentialSpeed(tr.x_m, tr.y_m, dt));
        for (double v : speeds.back()) ps.include(v * 100);
    }
    px = px.padded(0.08), py = py.padded(0.08);
    const double w = 380, h = 380;
    Axes::equalAspect(px, py, w, h);
    SvgDocument doc(kLeft_px + w + 80 + 420 + 30, 35 + h + 50, title);
    Axes paths(doc, kLeft_px, 35, w, h, px, py), speed(doc, kLeft_px + w + 80, 35, 420, h, pt, {0, ps.hi * 1.05});
    paths.title("landmark paths");
    speed.title("landmark speeds");
    std::vector<LegendEntry> legend;
    for (size_t k = 0; k < tracks.size(); ++k) {
        Points p, s;
        for (size_t i = 0; i < tracks[k].x_m.size(); ++i) {
            p.push_back({tracks[k].x_m[i] * 1e3, tracks[k].y_m[i] * 1e3});
            s.push_back({t0 + i * dt, speeds[k][i] * 100});
        }
        const Stroke st{colours[k % 6], 1.5};
        paths.line(p, st, tracks[k].name);
        paths.circle(p.front()[0], p.front()[1], 2.5, st.colour, tracks[k].name + " start");
        speed.line(s, st, tracks[k].name);
        legend.push_back({tracks[k].name, st});
    }
    paths.axes("x (mm)", "y (mm)");
    paths.scaleBar(5, "5 mm");
    speed.axes("time (s)", "speed (cm/s)");
    speed.legend(legend);
    doc.text(kLeft_px, 35 + h + 45, "dots: where each path starts", 10);
    return doc.str();
}

}  // namespace glossa::tools
