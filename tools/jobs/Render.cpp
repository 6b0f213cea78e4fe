// glossa render SCORE [-o OUT.wav] [--formants F.csv] [--areas A.csv] [--motion M.csv]
//                     [--commands C.csv] [--textgrid T.TextGrid] [--svg FIG.svg] [--html VIEW.html]
//                     [--rate R] [--fs HZ]
// The main job: a phoneme score → λ commands → FEM tongue → area functions → sound (Score_to_Speech).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "Commands.h"
#include "Figures.h"
#include "Progress.h"
#include "Viewer_html.h"
#include "glossa/AtomicFile.h"
#include "glossa/CsvTable.h"
#include "glossa/DurationLimit.h"
#include "glossa/InputError.h"
#include "glossa/MotorCommands_csv.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Waveform_io.h"
#include "glossa/biomech/TongueFrames_csv.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Score_to_Speech.h"

namespace glossa::tools {

namespace {

struct RenderOptions {
    std::string score, wav = "out.wav", formants, areas, motion, textgrid, contours, forces, commands, svg, html;
    std::string model = biomech::defaultTongueModelPath(), targets = scores::defaultTargetTablePath();
    std::string contact = "nodes";
    double rate = 1, fs_hz = 44100, frame_s = 0.005, tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
    uint64_t seed = 1;
    bool float_wav = false, no_noise = false, stats = false;
    double full_scale_pa = 0;
    double max_duration_s = kDefaultMaxDuration_s, progress_s = kDefaultProgressInterval_s;
};

// The figure and the viewer of a render (--svg, --html); the viewer embeds the WAV as written.
void writeFigures(const RenderOptions& opt, const synth::Speech& sp, const biomech::TongueModel& model,
                  const biomech::TongueSurface& surf) {
    std::vector<Interval> segs;
    for (const auto& g : sp.articulation.segments) segs.push_back({g.start_s, g.end_s, g.phoneme});
    char rate[32];
    std::snprintf(rate, sizeof rate, ", rate %g", opt.rate);
    const std::string title = std::filesystem::path(opt.score).filename().string() + (opt.rate == 1 ? "" : rate);
    if (!opt.svg.empty())
        writeTextFileAtomically(opt.svg,
                                tractFigureSvg(tractWalls(model), surfaceMotion(sp.frames, surf, segs), title));
    if (opt.html.empty()) return;
    const std::vector<std::vector<acoustics::Formant>> shown = synth::openTractFormants(sp);
    ViewerInput in;
    in.title = title;
    in.wav_bytes = readTextFile(opt.wav);
    in.duration_s = sp.sound.duration_s();
    in.model = &model;
    in.frames = &sp.frames;
    in.areas = &sp.areas;
    in.formants = &shown;
    in.spectrogram = acoustics::soundToSpectrogram(sp.sound);
    in.segments = segs;
    writeTextFileAtomically(opt.html, viewerHtml(in));
}

}  // namespace

Runner addRenderCommand(CLI::App& app) {
    auto opt = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand("render", "Render a phoneme score to speech through the biomechanical tongue");
    sub->add_option("SCORE", opt->score,
                    "score: lines 'START_S END_S PHONEME', 'f0 TIME_S HZ', '#' comments; or a Praat TextGrid")
        ->required();
    sub->add_option("-o,--output", opt->wav, "WAV file")->capture_default_str();
    sub->add_option("--formants", opt->formants,
                    "per-frame exact formants of the area function (CSV, the columns of 'glossa formants')");
    sub->add_option("--areas", opt->areas,
                    "the area-function sequence (time_s,length_cm,area_cm2; 'glossa tube' reads it)");
    sub->add_option("--motion", opt->motion, "tongue landmarks (the MOTION file of 'glossa simulate')");
    sub->add_option("--contours", opt->contours, "tongue surface contours (time_s,point,x_mm,y_mm)");
    sub->add_option("--forces", opt->forces,
                    "per frame each muscle's summed fibre force and the total contact force "
                    "(time_s,<MUSCLE>_n,…,contact_n; N)");
    sub->add_option("--commands", opt->commands,
                    "the λ motor commands the tongue obeyed (time_s,<MUSCLE>,… in mm; 'glossa simulate' reads it)");
    sub->add_option("--textgrid", opt->textgrid, "the segments as rendered (after --rate), a Praat TextGrid");
    sub->add_option("--svg", opt->svg,
                    "a figure: the walls, the tongue contour at each segment's kinematic target (its slowest "
                    "frame), the landmarks' trajectories (mm)");
    sub->add_option("--html", opt->html,
                    "a self-contained page that plays the sound and animates the tongue, walls, area function "
                    "and spectrogram");
    sub->add_option("--rate", opt->rate, "speaking rate: R times faster (timing only; targets unchanged)")
        ->capture_default_str()
        ->check(CLI::Range(0.1, 10.0));
    sub->add_option("--fs", opt->fs_hz, "output sample rate, Hz")
        ->capture_default_str()
        ->check(CLI::Range(8000.0, 192000.0));
    sub->add_option("--frame", opt->frame_s, "tongue and area-function frame period, s")
        ->capture_default_str()
        ->check(CLI::Range(0.001, 0.02));
    sub->add_option("--seed", opt->seed, "noise seed (renders are bit-identical for a seed)")->capture_default_str();
    sub->add_option("--model", opt->model, "tongue model file")->capture_default_str();
    addToleranceOption(sub, opt->tolerance_mm);
    addContactOption(sub, opt->contact);
    sub->add_option("--targets", opt->targets, "phoneme target table (TOML)")->capture_default_str();
    sub->add_option("--full-scale-pa", opt->full_scale_pa,
                    "calibrated WAV: this pressure (Pa at 1 m) is full scale (default: peak −1 dBFS)");
    sub->add_flag("--float", opt->float_wav, "32-bit float WAV");
    sub->add_flag("--no-noise", opt->no_noise, "no frication, bursts or aspiration");
    sub->add_option("--max-duration", opt->max_duration_s,
                    "longest rendered duration (after --rate) accepted, s; longer scores are refused before any work")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    sub->add_option("--progress", opt->progress_s, "seconds between progress lines when stderr is not a terminal")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    sub->add_flag("--stats", opt->stats,
                  "print compute times per stage, the tongue solver's counts and each muscle's peak "
                  "force against its maximum on stderr");
    sub->footer(
        "Times in every output count from the score's first boundary. Exit 2 on a bad score (FILE:LINE: problem),\n"
        "3 if the simulation fails (time and place named); nothing is written then.");
    return [opt]() {
        // 1. Inputs: score, targets, model (any problem is a FILE:LINE error, exit 2).
        const scores::Score score = scores::readScore(opt->score);
        requireDuration(score.file, score.segments.back().line, score.duration_s() / opt->rate, opt->max_duration_s,
                        "the score, after --rate,", "--max-duration");
        const scores::TargetTable targets = scores::readTargetTable(opt->targets);
        scores::requireTargets(score, targets);
        const biomech::TongueModel model = biomech::readTongueModel(opt->model);
        // 2. Settings.
        synth::SpeechSettings s;
        s.articulation.rate = opt->rate;
        s.simulation.frame_s = opt->frame_s;
        s.simulation.tolerance_m = 1e-3 * opt->tolerance_mm;
        s.simulation.forces.contact.surface =
            opt->contact == "curve" ? biomech::ContactSurface::curve : biomech::ContactSurface::nodes;
        s.render.sample_rate_hz = opt->fs_hz;
        s.render.noise.seed = opt->seed;
        if (opt->no_noise) {
            s.render.noise.frication = s.render.noise.bursts = false;
            s.render.voice.aspiration_flow_m3_s = 0;
        }
        s.formants = !opt->formants.empty() || !opt->html.empty();
        // 3. Run, with progress on stderr.
        const synth::Speech sp = [&] {
            Progress progress("render", opt->progress_s);
            return synth::scoreToSpeech(score, targets, model, s,
                                        [&](const char* stage, double f) { progress.update(stage, f); });
        }();
        if (opt->stats) {
            const auto& st = sp.tongue_stats;
            std::fprintf(stderr,
                         "render: %.3f s of audio; compute tongue %.3f s (IDA: %s), areas %.3f s, sound %.3f s, "
                         "formants %.3f s\n",
                         sp.sound.duration_s(), sp.tongue_s, biomech::statsLine(st).c_str(), sp.areas_s, sp.sound_s,
                         sp.formants_s);
            std::fputs(biomech::peakForcesReport(sp.frames, model).c_str(), stderr);
        }
        // 4. Outputs, each written atomically.
        acoustics::WavScaling scaling;
        scaling.full_scale_pa = opt->full_scale_pa;
        acoustics::writeWav(opt->wav, sp.sound, scaling,
                            opt->float_wav ? acoustics::SampleFormat::float32 : acoustics::SampleFormat::pcm16);
        if (!opt->formants.empty())
            writeTextFileAtomically(opt->formants, acoustics::formatFormantTrackCsv(synth::exactFormantTrack(sp, s)));
        if (!opt->areas.empty()) writeTextFileAtomically(opt->areas, acoustics::formatAreaFunctionSequence(sp.areas));
        const biomech::TongueSurface surf = biomech::findTongueSurface(model.mesh);
        if (!opt->motion.empty()) writeTextFileAtomically(opt->motion, biomech::motionCsv(sp.frames, surf, model.mesh));
        if (!opt->contours.empty()) writeTextFileAtomically(opt->contours, biomech::contoursCsv(sp.frames, surf));
        if (!opt->forces.empty()) writeTextFileAtomically(opt->forces, biomech::forcesCsv(sp.frames, model));
        if (!opt->commands.empty()) writeTextFileAtomically(opt->commands, motorCommandsCsv(sp.articulation.lambda));
        if (!opt->textgrid.empty())
            writeTextFileAtomically(
                opt->textgrid,
                scores::formatTextGrid(sp.articulation.segments, 0, sp.articulation.end_s, sp.articulation.pitch));
        writeFigures(*opt, sp, model, surf);
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
