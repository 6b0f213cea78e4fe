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
#include "glossa/biomech/LandmarkTracks.h"
#include "glossa/biomech/Trajectory_to_Movements.h"
#include "glossa/scores/TextGrid.h"

namespace glossa::tools {

namespace {

struct AnalyzeOptions {
    std::string motion, textgrid, tier, output;
    double lowpass_hz = 20, min_speed_cm_s = 1;
};

// A CSV field: quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string kinematicsCsv(const biomech::LandmarkTracks& m, const biomech::MovementSettings& settings,
                          const scores::TextGridTier* tier) {
    std::string out =
        "landmark,start_s,end_s,segment,amplitude_mm,duration_s,peak_speed_cm_s,peak_time_rel,speed_peaks,c_index\n";
    for (const biomech::LandmarkTrack& l : m.landmarks)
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
        const biomech::LandmarkTracks m = biomech::readLandmarkTracks(opt->motion);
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
