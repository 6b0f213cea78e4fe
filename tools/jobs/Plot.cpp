// glossa plot (--wav W [--formants F.csv] [--textgrid T] | --areas A.csv | --motion M.csv |
//              --compare C1.csv C2.csv --textgrid T1 T2 [--labels L1 L2]) -o OUT.svg [--png OUT.png]
// Figures of glossa's outputs (or of any recording and EMA-like track), each an SVG with axes,
// ticks and units, and on request a PNG of it (rsvg-convert, librsvg).
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <memory>

#include "Commands.h"
#include "Figures.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Waveform_io.h"

extern char** environ;

namespace glossa::tools {

namespace {

struct PlotOptions {
    std::string output, png, wav, formants, areas, motion, title;
    std::vector<std::string> textgrids, compare, labels;
    std::string model = biomech::defaultTongueModelPath();
};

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

std::string figure(const PlotOptions& o) {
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
        const std::vector<Interval> segs =
            o.textgrids.empty() ? std::vector<Interval>{} : readIntervals(o.textgrids[0]);
        return spectrogramFigureSvg(sg, o.formants.empty() ? nullptr : &track, segs, title(o.wav));
    }
    if (!o.areas.empty()) return areaFigureSvg(acoustics::readAreaFunctionFile(o.areas), title(o.areas));
    if (!o.motion.empty()) return motionFigureSvg(o.motion, title(o.motion));
    if (o.textgrids.size() != 2)
        throw InputError(o.compare[0], 0, "--compare needs each render's TextGrid: --textgrid T1 T2");
    if (!o.labels.empty() && o.labels.size() != 2) throw InputError("--labels", 0, "takes two labels");
    const biomech::TongueModel model = biomech::readTongueModel(o.model);
    const auto surf = biomech::findTongueSurface(model.mesh);
    const SurfaceMotion a = readSurfaceMotion(o.compare[0], surf, readIntervals(o.textgrids[0]));
    const SurfaceMotion b = readSurfaceMotion(o.compare[1], surf, readIntervals(o.textgrids[1]));
    return compareFigureSvg(tractWalls(model), a, o.labels.empty() ? o.compare[0] : o.labels[0], b,
                            o.labels.empty() ? o.compare[1] : o.labels[1]);
}

}  // namespace

Runner addPlotCommand(CLI::App& app) {
    auto opt = std::make_shared<PlotOptions>();
    CLI::App* sub = app.add_subcommand("plot", "Figures (SVG, optionally PNG) of sounds, area functions and motion");
    sub->add_option("-o,--output", opt->output, "the figure, SVG")->required();
    sub->add_option("--png", opt->png, "also this PNG of the figure (rsvg-convert)");
    sub->add_option("--wav", opt->wav, "a sound: its spectrogram 0–5 kHz (5-ms Gaussian window, 50 dB)");
    sub->add_option("--formants", opt->formants, "with --wav: a formant CSV ('glossa formants', 'render --formants')");
    sub->add_option("--textgrid", opt->textgrids, "with --wav: the segments below; with --compare: each render's")
        ->expected(1, 2);
    sub->add_option("--areas", opt->areas,
                    "an area-function sequence: time × distance from the glottis, area as colour");
    sub->add_option("--motion", opt->motion, "landmark tracks (time_s,NAME_x_mm,NAME_y_mm,…): paths and speeds");
    sub->add_option("--compare", opt->compare,
                    "two renders' --contours files side by side: walls, contours at the targets, trajectories")
        ->expected(2);
    sub->add_option("--labels", opt->labels, "with --compare: the two panels' titles")->expected(2);
    sub->add_option("--model", opt->model, "with --compare: the tongue model the contours come from")
        ->capture_default_str();
    sub->add_option("--title", opt->title, "the figure's title (default: the input file)");
    sub->footer("Bad input: FILE:LINE: problem, exit 2, no figure written (nor the PNG).");
    return [opt]() {
        const std::string svg = figure(*opt);
        AtomicFile out(opt->output);
        {
            std::ofstream f(out.temporaryPath(), std::ios::binary);
            f << svg;
            if (!f.flush()) throw FileAccessError(opt->output, "write failed");
        }
        std::unique_ptr<AtomicFile> png;
        if (!opt->png.empty()) {
            png = std::make_unique<AtomicFile>(opt->png);
            svgToPng(out.temporaryPath(), png->temporaryPath());
        }
        out.commit();
        if (png) png->commit();
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
