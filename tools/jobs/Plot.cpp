#include "glossa/jobs/Plot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <memory>

#include "Figures.h"
#include "Rows.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Waveform_io.h"

extern char** environ;

namespace glossa::jobs {

const Job<PlotRequest>& plotJob() {
    using R = PlotRequest;
    static const Job<R> job{
        "plot",
        "Figures (SVG, optionally PNG) of sounds, area functions and motion",
        "Bad input: FILE:LINE: problem, exit 2, no figure written (nor the PNG).",
        {
            {.names = "-o,--output", .field = &R::output, .help = "the figure, SVG", .flags = kOutput | kRequired},
            {.names = "--png",
             .field = &R::png,
             .help = "also this PNG of the figure (rsvg-convert)",
             .flags = kOutput},
            {.names = "--wav",
             .field = &R::wav,
             .help = "a sound: its spectrogram 0–5 kHz (5-ms Gaussian window, 50 dB)"},
            {.names = "--formants",
             .field = &R::formants,
             .help = "with --wav: a formant CSV ('glossa formants', 'render --formants')"},
            {.names = "--textgrid",
             .field = &R::textgrids,
             .help = "with --wav: the segments below; with --compare: each render's",
             .python = "textgrid",
             .min_values = 1,
             .max_values = 2},
            {.names = "--areas",
             .field = &R::areas,
             .help = "an area-function sequence: time × distance from the glottis, area as colour"},
            {.names = "--motion",
             .field = &R::motion,
             .help = "landmark tracks (time_s,NAME_x_mm,NAME_y_mm,…): paths and speeds"},
            {.names = "--compare",
             .field = &R::compare,
             .help = "two renders' --contours files side by side: walls, contours at the targets, trajectories",
             .min_values = 2,
             .max_values = 2},
            {.names = "--labels",
             .field = &R::labels,
             .help = "with --compare: the two panels' titles",
             .min_values = 2,
             .max_values = 2},
            modelRow(&R::model, "with --compare: the tongue model the contours come from"),
            {.names = "--title", .field = &R::title, .help = "the figure's title (default: the input file)"},
        }};
    return job;
}

namespace {

// rsvg-convert -f png -o PNG SVG; throws when it cannot run or fails, with the first line of
// what it wrote to stderr (read through a pipe, so that the user sees one message).
void svgToPng(const std::string& svg, const std::string& png) {
    std::vector<std::string> args = {"rsvg-convert", "-f", "png", "-o", png, svg};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int err[2];
    if (pipe(err) != 0) throw std::runtime_error("cannot run rsvg-convert: no pipe");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, err[1], 2);
    posix_spawn_file_actions_addclose(&actions, err[0]);
    pid_t pid = 0;
    const int spawned = posix_spawnp(&pid, "rsvg-convert", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(err[1]);
    std::string message;
    char buf[512];
    for (ssize_t n; spawned == 0 && (n = read(err[0], buf, sizeof buf)) > 0;) message.append(buf, n);
    close(err[0]);
    if (spawned != 0) throw std::runtime_error("cannot run rsvg-convert (Debian package librsvg2-bin) for --png");
    int status = 0;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        message = message.substr(0, message.find('\n'));
        throw std::runtime_error("rsvg-convert failed to convert the figure to PNG" +
                                 (message.empty() ? std::string() : ": " + message));
    }
}

std::string figure(const PlotRequest& o) {
    const int modes = !o.wav.empty() + !o.areas.empty() + !o.motion.empty() + !o.compare.empty();
    if (modes != 1) throw InputError("plot", 0, "give exactly one of --wav, --areas, --motion, --compare");
    if (!o.formants.empty() && o.wav.empty()) throw InputError(o.formants, 0, "--formants goes with --wav");
    auto title = [&](const std::string& fallback) { return o.title.empty() ? fallback : o.title; };
    if (!o.wav.empty()) {
        if (o.textgrids.size() > 1) throw InputError(o.textgrids[1], 0, "--wav takes one --textgrid");
        const acoustics::Waveform w = acoustics::readSoundFile(o.wav);
        acoustics::Spectrogram sg;
        try {
            sg = acoustics::soundToSpectrogram(w);
        } catch (const std::invalid_argument& e) { throw InputError(o.wav, 0, e.what()); }
        acoustics::FormantTrack track;
        if (!o.formants.empty()) track = acoustics::readFormantTrackCsv(o.formants);
        const std::vector<tools::Interval> segs =
            o.textgrids.empty() ? std::vector<tools::Interval>{} : tools::readIntervals(o.textgrids[0]);
        return tools::spectrogramFigureSvg(sg, o.formants.empty() ? nullptr : &track, segs, title(o.wav));
    }
    if (!o.areas.empty()) return tools::areaFigureSvg(acoustics::readAreaFunctionFile(o.areas), title(o.areas));
    if (!o.motion.empty()) return tools::motionFigureSvg(o.motion, title(o.motion));
    if (o.compare.size() != 2) throw InputError("--compare", 0, "takes two --contours files");
    if (o.textgrids.size() != 2)
        throw InputError(o.compare[0], 0, "--compare needs each render's TextGrid: --textgrid T1 T2");
    if (!o.labels.empty() && o.labels.size() != 2) throw InputError("--labels", 0, "takes two labels");
    const biomech::TongueModel model = biomech::readTongueModel(o.model);
    const auto surf = biomech::findTongueSurface(model.mesh);
    const tools::SurfaceMotion a = tools::readSurfaceMotion(o.compare[0], surf, tools::readIntervals(o.textgrids[0]));
    const tools::SurfaceMotion b = tools::readSurfaceMotion(o.compare[1], surf, tools::readIntervals(o.textgrids[1]));
    return tools::compareFigureSvg(tools::tractWalls(model), a, o.labels.empty() ? o.compare[0] : o.labels[0], b,
                                   o.labels.empty() ? o.compare[1] : o.labels[1]);
}

void writeSvg(const std::string& path, const std::string& svg) {
    std::ofstream f(path, std::ios::binary);
    f << svg;
    if (!f.flush()) throw FileAccessError(path, "write failed");
}

}  // namespace

std::string plot(const PlotRequest& r) {
    validate(plotJob(), r);
    const std::string svg = figure(r);
    if (r.output.empty() && r.png.empty()) return svg;
    // The SVG first (a temporary file: rsvg-convert reads it), then the PNG; both appear together.
    AtomicFile out(r.output.empty() ? r.png + ".svg" : r.output);
    writeSvg(out.temporaryPath(), svg);
    std::unique_ptr<AtomicFile> png;
    if (!r.png.empty()) {
        png = std::make_unique<AtomicFile>(r.png);
        svgToPng(out.temporaryPath(), png->temporaryPath());
    }
    if (!r.output.empty()) out.commit();
    if (png) png->commit();
    return svg;
}

}  // namespace glossa::jobs
