// glossa analyze MOTION.csv [--textgrid SEGMENTS.TextGrid [--tier NAME]] [-o KINEMATICS.csv]
// The kinematic measures of speech-motor studies (amplitude, duration, peak speed, c index …),
// one row per movement of each landmark, from glossa's motion files or EMA data in that format.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "Commands.h"
#include "glossa/AtomicFile.h"
#include "glossa/CsvTable.h"
#include "glossa/InputError.h"
#include "glossa/biomech/Trajectory_to_Movements.h"
#include "glossa/scores/TextGrid.h"

namespace glossa::tools {

namespace {

struct AnalyzeOptions {
    std::string motion, textgrid, tier, output;
    double lowpass_hz = 20, min_speed_cm_s = 1;
};

// A landmark's track in m, sampled at t0_s + i·dt_s.
struct LandmarkTrack {
    std::string name;
    std::vector<double> x_m, y_m;
};

struct MotionTracks {
    double t0_s = 0, dt_s = 0;
    std::vector<LandmarkTrack> landmarks;
};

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

MotionTracks readMotion(const std::string& path) {
    const CsvTable t = readCsvTable(path);
    if (t.columns.empty() || t.columns[0] != "time_s")
        throw InputError(path, t.header_line, "the first column must be time_s");
    std::vector<std::pair<int, int>> columns;
    MotionTracks m;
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

// A CSV field: quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string kinematicsCsv(const MotionTracks& m, const biomech::MovementSettings& settings,
                          const scores::TextGridTier* tier) {
    std::string out =
        "landmark,start_s,end_s,segment,amplitude_mm,duration_s,peak_speed_cm_s,peak_time_rel,speed_peaks,c_index\n";
    for (const LandmarkTrack& l : m.landmarks)
        for (const biomech::Movement& mv : biomech::findMovements(m.t0_s, m.dt_s, l.x_m, l.y_m, settings)) {
            char buf[256];
            std::snprintf(buf, sizeof buf, ",%.3f,%.4f,%.3f,%.3f,%d,%.3f\n", mv.amplitude_m * 1e3, mv.duration_s(),
                          mv.peak_speed_m_s * 1e2, mv.peakTimeRel(), mv.speed_peaks, mv.cIndex());
            char times[64];
            std::snprintf(times, sizeof times, ",%.4f,%.4f,", mv.start_s, mv.end_s);
            out += csvField(l.name) + times + (tier ? csvField(scores::labelAt(*tier, mv.end_s)) : "") + buf;
        }
    return out;
}

}  // namespace

Runner addAnalyzeCommand(CLI::App& app) {
    auto opt = std::make_shared<AnalyzeOptions>();
    CLI::App* sub = app.add_subcommand("analyze", "Kinematic measures of each movement of each landmark (EMA-style)");
    sub->add_option("MOTION", opt->motion,
                    "CSV: time_s,<NAME>_x_mm,<NAME>_y_mm,… uniformly sampled (glossa simulate/render --motion; other "
                    "columns ignored)")
        ->required();
    CLI::Option* tg = sub->add_option("--textgrid", opt->textgrid,
                                      "Praat TextGrid: each movement gets the label of the interval holding its end");
    sub->add_option("--tier", opt->tier, "the interval tier to label with (default: the first interval tier)")
        ->needs(tg);
    sub->add_option("-o,--output", opt->output, "kinematics CSV (default: standard output)");
    sub->add_option("--lowpass", opt->lowpass_hz,
                    "zero-phase low-pass of the positions before differentiation, Hz (0 = off)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--min-speed", opt->min_speed_cm_s, "movements with a lower peak speed are not reported, cm/s")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    sub->footer(
        "KINEMATICS: "
        "landmark,start_s,end_s,segment,amplitude_mm,duration_s,peak_speed_cm_s,peak_time_rel,speed_peaks,c_index\n"
        "Positions are low-passed by a 2nd-order Butterworth run forward and backward (zero phase); the tangential\n"
        "speed comes from central differences. A speed minimum separates two movements when it is below 10 % of the\n"
        "larger of their peaks; onset (start_s) and offset (end_s) are where the speed crosses 10 % of the\n"
        "movement's peak, interpolated between samples (movements that abut end at the speed minimum). amplitude_mm: "
        "distance between the positions at onset and\n"
        "offset; peak_time_rel = (peak time - onset) / duration; speed_peaks: peaks standing at least 10 % of the\n"
        "movement's peak above the lower speeds around them (prominence); c_index = peak speed x duration / amplitude\n"
        "(Munhall, Ostry & Parush 1985). Movements cut by the start or end of the file are not reported.");
    return [opt]() {
        const MotionTracks m = readMotion(opt->motion);
        if (opt->lowpass_hz > 0 && !(opt->lowpass_hz < 0.5 / m.dt_s)) {
            char msg[128];
            std::snprintf(msg, sizeof msg, "--lowpass %g Hz must be below half the sample rate (%g Hz)",
                          opt->lowpass_hz, 0.5 / m.dt_s);
            throw InputError(opt->motion, 0, msg);
        }
        std::unique_ptr<scores::TextGridTier> tier;
        if (!opt->textgrid.empty())
            tier = std::make_unique<scores::TextGridTier>(scores::readIntervalTier(opt->textgrid, opt->tier));
        biomech::MovementSettings settings;
        settings.lowpass_hz = opt->lowpass_hz;
        settings.min_peak_speed_m_s = opt->min_speed_cm_s * 1e-2;
        const std::string csv = kinematicsCsv(m, settings, tier.get());
        if (opt->output.empty())
            std::fwrite(csv.data(), 1, csv.size(), stdout);
        else
            writeTextFileAtomically(opt->output, csv);
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
