#include "glossa/jobs/Analyze.h"

#include <cstdio>
#include <memory>

#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/biomech/LandmarkTracks.h"
#include "glossa/scores/TextGrid.h"

namespace glossa::jobs {

const Job<AnalyzeRequest>& analyzeJob() {
    using R = AnalyzeRequest;
    static const Job<R> job{
        "analyze",
        "Kinematic measures of each movement of each landmark (EMA-style)",
        "KINEMATICS: "
        "landmark,start_s,end_s,segment,amplitude_mm,duration_s,peak_speed_cm_s,peak_time_rel,speed_peaks,c_index\n"
        "Positions are low-passed by a 2nd-order Butterworth run forward and backward (zero phase); the tangential\n"
        "speed comes from central differences. A speed minimum separates two movements when it is below 10 % of the\n"
        "larger of their peaks; onset (start_s) and offset (end_s) are where the speed crosses 10 % of the\n"
        "movement's peak, interpolated between samples (movements that abut end at the speed minimum). amplitude_mm: "
        "distance between the positions at onset and\n"
        "offset; peak_time_rel = (peak time - onset) / duration; speed_peaks: peaks standing at least 10 % of the\n"
        "movement's peak above the lower speeds around them (prominence); c_index = peak speed x duration / amplitude\n"
        "(Munhall, Ostry & Parush 1985). Movements cut by the start or end of the file are not reported.",
        {
            {.names = "MOTION",
             .field = &R::motion,
             .help = "CSV: time_s,<NAME>_x_mm,<NAME>_y_mm,… uniformly sampled (glossa simulate/render --motion; other "
                     "columns ignored)",
             .flags = kRequired},
            {.names = "--textgrid",
             .field = &R::textgrid,
             .help = "Praat TextGrid: each movement gets the label of the interval holding its end"},
            {.names = "--tier",
             .field = &R::tier,
             .help = "the interval tier to label with (default: the first interval tier)",
             .needs = "--textgrid"},
            {.names = "-o,--output",
             .field = &R::output,
             .help = "kinematics CSV (default: standard output)",
             .flags = kOutput},
            {.names = "--lowpass",
             .field = &R::lowpass_hz,
             .help = "zero-phase low-pass of the positions before differentiation (0 = off)",
             .unit = "Hz",
             .check = nonNegative()},
            {.names = "--min-speed",
             .field = &R::min_speed_cm_s,
             .help = "movements with a lower peak speed are not reported",
             .unit = "cm/s",
             .check = nonNegative()},
        }};
    return job;
}

namespace {

// A CSV field: quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string kinematicsCsv(const std::vector<AnalyzeResult::Row>& rows, bool labelled) {
    std::string out =
        "landmark,start_s,end_s,segment,amplitude_mm,duration_s,peak_speed_cm_s,peak_time_rel,speed_peaks,c_index\n";
    for (const AnalyzeResult::Row& row : rows) {
        const biomech::Movement& mv = row.movement;
        char buf[256];
        std::snprintf(buf, sizeof buf, ",%.3f,%.4f,%.3f,%.3f,%d,%.3f\n", mv.amplitude_m * 1e3, mv.duration_s(),
                      mv.peak_speed_m_s * 1e2, mv.peakTimeRel(), mv.speed_peaks, mv.cIndex());
        char times[64];
        std::snprintf(times, sizeof times, ",%.4f,%.4f,", mv.start_s, mv.end_s);
        out += csvField(row.landmark) + times + (labelled ? csvField(row.segment) : "") + buf;
    }
    return out;
}

}  // namespace

AnalyzeResult analyze(const AnalyzeRequest& r, Reporter& report) {
    validate(analyzeJob(), r);
    const biomech::LandmarkTracks m = biomech::readLandmarkTracks(r.motion);
    if (r.lowpass_hz > 0 && !(r.lowpass_hz < 0.5 / m.dt_s)) {
        char msg[128];
        std::snprintf(msg, sizeof msg, "--lowpass %g Hz must be below half the sample rate (%g Hz)", r.lowpass_hz,
                      0.5 / m.dt_s);
        throw InputError(r.motion, 0, msg);
    }
    std::unique_ptr<scores::TextGridTier> tier;
    if (!r.textgrid.empty())
        tier = std::make_unique<scores::TextGridTier>(scores::readIntervalTier(r.textgrid, r.tier));
    biomech::MovementSettings settings;
    settings.lowpass_hz = r.lowpass_hz;
    settings.min_peak_speed_m_s = r.min_speed_cm_s * 1e-2;
    AnalyzeResult res;
    for (const biomech::LandmarkTrack& l : m.landmarks)
        for (const biomech::Movement& mv : biomech::findMovements(m.t0_s, m.dt_s, l.x_m, l.y_m, settings))
            res.movements.push_back({l.name, tier ? scores::labelAt(*tier, mv.end_s) : std::string(), mv});
    res.csv = kinematicsCsv(res.movements, tier != nullptr);
    if (r.output.empty())
        report.print(res.csv);
    else
        writeTextFileAtomically(r.output, res.csv);
    return res;
}

}  // namespace glossa::jobs
