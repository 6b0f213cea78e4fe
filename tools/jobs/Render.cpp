#include "glossa/jobs/Render.h"

#include <cstdio>
#include <filesystem>

#include "Figures.h"
#include "Rows.h"
#include "Viewer_html.h"
#include "glossa/AtomicFile.h"
#include "glossa/MotorCommands_csv.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Waveform_io.h"
#include "glossa/biomech/TongueFrames_csv.h"
#include "glossa/scores/TextGrid.h"

namespace glossa::jobs {

const Job<RenderRequest>& renderJob() {
    using R = RenderRequest;
    static const Job<R> job{
        "render",
        "Render a phoneme score to speech through the biomechanical tongue",
        "Times in every output count from the score's first boundary. Exit 2 on a bad score (FILE:LINE: problem),\n"
        "3 if the simulation fails (time and place named); nothing is written then.",
        {
            {.names = "SCORE",
             .field = &R::score,
             .help = "score: lines 'START_S END_S PHONEME', 'f0 TIME_S HZ', '#' comments; or a Praat TextGrid",
             .flags = kRequired},
            {.names = "-o,--output", .field = &R::wav, .help = "WAV file", .flags = kOutput},
            {.names = "--formants",
             .field = &R::formants,
             .help = "per-frame exact formants of the area function (CSV, the columns of 'glossa formants')",
             .flags = kOutput},
            {.names = "--areas",
             .field = &R::areas,
             .help = "the area-function sequence (time_s,length_cm,area_cm2; 'glossa tube' reads it)",
             .flags = kOutput},
            {.names = "--motion",
             .field = &R::motion,
             .help = "tongue landmarks (the MOTION file of 'glossa simulate')",
             .flags = kOutput},
            {.names = "--contours",
             .field = &R::contours,
             .help = "tongue surface contours (time_s,point,x_mm,y_mm)",
             .flags = kOutput},
            {.names = "--forces",
             .field = &R::forces,
             .help = "per frame each muscle's summed fibre force and the total contact force "
                     "(time_s,<MUSCLE>_n,…,contact_n; N)",
             .flags = kOutput},
            {.names = "--commands",
             .field = &R::commands,
             .help = "the λ motor commands the tongue obeyed (time_s,<MUSCLE>,… in mm; 'glossa simulate' reads it)",
             .flags = kOutput},
            {.names = "--textgrid",
             .field = &R::textgrid,
             .help = "the segments as rendered (after --rate), a Praat TextGrid",
             .flags = kOutput},
            {.names = "--svg",
             .field = &R::svg,
             .help = "a figure: the walls, the tongue contour at each segment's kinematic target (its slowest "
                     "frame), the landmarks' trajectories (mm)",
             .flags = kOutput},
            {.names = "--html",
             .field = &R::html,
             .help = "a self-contained page that plays the sound and animates the tongue, walls, area function "
                     "and spectrogram",
             .flags = kOutput},
            {.names = "--rate",
             .field = &R::rate,
             .help = "speaking rate: R times faster (timing only; targets unchanged)",
             .check = inRange(scores::ArticulationSettings::kMinRate, scores::ArticulationSettings::kMaxRate)},
            transitionsRow(&R::transitions),
            {.names = "--fs",
             .field = &R::fs_hz,
             .help = "output sample rate",
             .unit = "Hz",
             .check = inRange(8000, 192000)},
            {.names = "--frame",
             .field = &R::frame_s,
             .help = "tongue and area-function frame period",
             .unit = "s",
             .check = inRange(0.001, 0.02)},
            {.names = "--seed", .field = &R::seed, .help = "noise seed (renders are bit-identical for a seed)"},
            modelRow(&R::model),
            toleranceRow(&R::tolerance_mm),
            contactRow(&R::contact),
            targetsRow(&R::targets),
            {.names = "--full-scale-pa",
             .field = &R::full_scale_pa,
             .help = "calibrated WAV: this pressure (Pa at 1 m) is full scale (0: peak −1 dBFS)",
             .unit = "Pa"},
            {.names = "--float", .field = &R::float_wav, .help = "32-bit float WAV", .python = "float32"},
            noNoiseRow(&R::no_noise),
            maxDurationRow(&R::max_duration_s, "a longer score (after --rate) is refused before any work"),
            {.names = "--progress",
             .field = &R::progress_s,
             .help = "time between progress lines when stderr is not a terminal",
             .unit = "s",
             .check = positive(),
             .flags = kProgramOnly},
            {.names = "--stats",
             .field = &R::stats,
             .help = "print compute times per stage, the tongue solver's counts and each muscle's peak "
                     "force against its maximum on stderr"},
        }};
    return job;
}

RenderInputs readRenderInputs(const RenderRequest& r, const scores::Score* score,
                              std::shared_ptr<const biomech::TongueModel> model) {
    RenderInputs in;
    in.score = score ? *score : scores::readScore(r.score);
    requireDuration(in.score.file, in.score.segments.back().line, in.score.duration_s() / r.rate, r.max_duration_s,
                    "the score, after --rate,", kMaxDurationOption);
    in.targets = scores::readTargetTable(r.targets);
    scores::requireTargets(in.score, in.targets);
    in.model =
        model ? std::move(model) : std::make_shared<const biomech::TongueModel>(biomech::readTongueModel(r.model));
    return in;
}

namespace {

synth::SpeechSettings speechSettings(const RenderRequest& r) {
    synth::SpeechSettings s;
    s.articulation.rate = r.rate;
    s.articulation.transitions = transitionsOf(r.transitions);
    s.simulation.frame_s = r.frame_s;
    s.simulation.tolerance_m = 1e-3 * r.tolerance_mm;
    s.simulation.forces.contact.surface = r.contact;
    s.render.sample_rate_hz = r.fs_hz;
    s.render.noise.seed = r.seed;
    if (r.no_noise) removeNoise(s.render);
    s.formants = r.exact_formants || !r.formants.empty() || !r.html.empty();
    return s;
}

// The WAV as written (the viewer embeds it): the -o file, or one written aside and removed.
std::string wavBytes(const RenderRequest& r, const acoustics::Waveform& sound, const acoustics::WavScaling& scaling,
                     acoustics::SampleFormat format) {
    if (!r.wav.empty()) return readTextFile(r.wav);
    AtomicFile aside(r.html + ".wav");
    acoustics::writeWav(aside.temporaryPath(), sound, scaling, format);
    return readTextFile(aside.temporaryPath());
}

// The figure and the viewer of a render (--svg, --html).
void writeFigures(const RenderRequest& r, const RenderResult& res, const std::string& wav) {
    const synth::Speech& sp = res.speech;
    std::vector<tools::Interval> segs;
    for (const auto& g : sp.articulation.segments) segs.push_back({g.start_s, g.end_s, g.phoneme});
    char rate[32];
    std::snprintf(rate, sizeof rate, ", rate %g", r.rate);
    const std::string title = std::filesystem::path(r.score).filename().string() + (r.rate == 1 ? "" : rate);
    if (!r.svg.empty())
        writeTextFileAtomically(r.svg,
                                tools::tractFigureSvg(tools::tractWalls(*res.model),
                                                      tools::surfaceMotion(sp.frames, res.surface, segs), title));
    if (r.html.empty()) return;
    const std::vector<std::vector<acoustics::Formant>> shown = synth::openTractFormants(sp);
    tools::ViewerInput in;
    in.title = title;
    in.wav_bytes = wav;
    in.duration_s = sp.sound.duration_s();
    in.model = res.model.get();
    in.frames = &sp.frames;
    in.areas = &sp.areas;
    in.formants = &shown;
    in.spectrogram = acoustics::soundToSpectrogram(sp.sound);
    in.segments = segs;
    writeTextFileAtomically(r.html, tools::viewerHtml(in));
}

void reportStats(const RenderResult& res, Reporter& report) {
    const synth::Speech& sp = res.speech;
    char line[600];
    std::snprintf(
        line, sizeof line,
        "render: %.3f s of audio; compute tongue %.3f s (IDA: %s), areas %.3f s, sound %.3f s, formants %.3f s",
        sp.sound.duration_s(), sp.tongue_s, biomech::statsLine(sp.tongue_stats).c_str(), sp.areas_s, sp.sound_s,
        sp.formants_s);
    report.message(line);
    std::string peaks = biomech::peakForcesReport(sp.frames, *res.model);
    while (!peaks.empty() && peaks.back() == '\n') peaks.pop_back();
    if (!peaks.empty()) report.message(peaks);
}

void writeOutputs(const RenderRequest& r, const RenderResult& res) {
    const synth::Speech& sp = res.speech;
    acoustics::WavScaling scaling;
    scaling.full_scale_pa = r.full_scale_pa;
    const auto format = r.float_wav ? acoustics::SampleFormat::float32 : acoustics::SampleFormat::pcm16;
    if (!r.wav.empty()) acoustics::writeWav(r.wav, sp.sound, scaling, format);
    if (!r.formants.empty()) writeTextFileAtomically(r.formants, acoustics::formatFormantTrackCsv(res.formants));
    if (!r.areas.empty()) writeTextFileAtomically(r.areas, acoustics::formatAreaFunctionSequence(sp.areas));
    const biomech::TongueModel& model = *res.model;
    if (!r.motion.empty()) writeTextFileAtomically(r.motion, biomech::motionCsv(sp.frames, res.surface, model.mesh));
    if (!r.contours.empty()) writeTextFileAtomically(r.contours, biomech::contoursCsv(sp.frames, res.surface));
    if (!r.forces.empty()) writeTextFileAtomically(r.forces, biomech::forcesCsv(sp.frames, model));
    if (!r.commands.empty()) writeTextFileAtomically(r.commands, motorCommandsCsv(sp.articulation.lambda));
    if (!r.textgrid.empty())
        writeTextFileAtomically(r.textgrid, scores::formatTextGrid(sp.articulation.segments, 0, sp.articulation.end_s,
                                                                   sp.articulation.pitch));
    if (!r.svg.empty() || !r.html.empty())
        writeFigures(r, res, r.html.empty() ? std::string() : wavBytes(r, sp.sound, scaling, format));
}

}  // namespace

RenderResult render(const RenderRequest& r, const RenderInputs& in, Reporter& report) {
    validate(renderJob(), r);
    RenderResult res;
    res.settings = speechSettings(r);
    res.model = in.model;
    res.speech = synth::scoreToSpeech(in.score, in.targets, *in.model, res.settings,
                                      [&](const char* stage, double f) { report.progress(stage, f); });
    res.surface = biomech::findTongueSurface(in.model->mesh);
    if (res.settings.formants) {
        res.formants = synth::exactFormantTrack(res.speech, res.settings);
        res.has_formants = true;
    }
    if (r.stats) reportStats(res, report);
    writeOutputs(r, res);
    return res;
}

RenderResult render(const RenderRequest& r, Reporter& report) {
    validate(renderJob(), r);
    return render(r, readRenderInputs(r), report);
}

}  // namespace glossa::jobs
