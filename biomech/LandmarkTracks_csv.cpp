#include "glossa/biomech/LandmarkTracks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "glossa/CsvTable.h"
#include "glossa/InputError.h"

namespace glossa::biomech {

namespace {

constexpr size_t kMinSamples = 5;        // a speed peak needs neighbours on both sides
constexpr double kStepTolerance = 0.01;  // a step may differ from the median step by 1 %

std::vector<LandmarkTrack> landmarkColumns(const CsvTable& t, std::vector<std::pair<int, int>>& columns) {
    std::vector<LandmarkTrack> tracks;
    auto endsWith = [](const std::string& s, const std::string& tail) {
        return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
    };
    for (size_t j = 1; j < t.columns.size(); ++j) {
        const std::string& c = t.columns[j];
        if (endsWith(c, "_y_mm") && t.column(c.substr(0, c.size() - 5) + "_x_mm") < 0)
            throw InputError(t.file, t.header_line,
                             "column " + c + " has no " + c.substr(0, c.size() - 5) + "_x_mm beside it");
        if (!endsWith(c, "_x_mm")) continue;
        const std::string name = c.substr(0, c.size() - 5);
        const int y = t.column(name + "_y_mm");
        if (y < 0) throw InputError(t.file, t.header_line, "column " + c + " has no " + name + "_y_mm beside it");
        tracks.push_back({name, {}, {}});
        columns.emplace_back(static_cast<int>(j), y);
    }
    if (tracks.empty()) throw InputError(t.file, t.header_line, "no landmark columns (<NAME>_x_mm,<NAME>_y_mm)");
    return tracks;
}

// The sampling step: times strictly increasing, every step within kStepTolerance of the median
// (central differences and the recursive filter assume a uniform rate; no silent resampling).
double uniformStep(const CsvTable& t) {
    std::vector<double> steps;
    for (size_t r = 1; r < t.rows.size(); ++r) {
        const double step = t.rows[r][0] - t.rows[r - 1][0];
        if (!(step > 0)) throw InputError(t.file, t.row_lines[r], "time must increase");
        steps.push_back(step);
    }
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double dt = sorted[sorted.size() / 2];
    for (size_t r = 0; r < steps.size(); ++r)
        if (std::abs(steps[r] - dt) > kStepTolerance * dt) {
            char msg[160];
            std::snprintf(msg, sizeof msg,
                          "not uniformly sampled: a step of %.6g s where the others are %.6g s (tolerance 1 %%)",
                          steps[r], dt);
            throw InputError(t.file, t.row_lines[r + 1], msg);
        }
    return dt;
}

LandmarkTracks tracksFromTable(const CsvTable& t) {
    const std::string& path = t.file;
    if (t.columns.empty() || t.columns[0] != "time_s")
        throw InputError(path, t.header_line, "the first column must be time_s");
    std::vector<std::pair<int, int>> columns;
    LandmarkTracks m;
    m.landmarks = landmarkColumns(t, columns);
    if (t.rows.size() < kMinSamples)
        throw InputError(
            path, t.rows.empty() ? t.header_line : t.row_lines.back(),
            "too few samples: " + std::to_string(t.rows.size()) + " (at least " + std::to_string(kMinSamples) + ")");
    m.dt_s = uniformStep(t);
    m.t0_s = t.rows[0][0];
    for (size_t k = 0; k < m.landmarks.size(); ++k)
        for (const auto& row : t.rows) {
            m.landmarks[k].x_m.push_back(row[static_cast<size_t>(columns[k].first)] * 1e-3);
            m.landmarks[k].y_m.push_back(row[static_cast<size_t>(columns[k].second)] * 1e-3);
        }
    return m;
}

}  // namespace

LandmarkTracks readLandmarkTracks(const std::string& path) { return tracksFromTable(readCsvTable(path)); }

LandmarkTracks parseLandmarkTracks(const std::string& text, const std::string& name) {
    return tracksFromTable(parseCsvTable(text, name));
}

}  // namespace glossa::biomech
