// glossa tube AREAS.csv -o OUT.wav [--f0 HZ] [--duration S] [--fs HZ]
// Kelly–Lochbaum audio of a static area function, or of a sequence (then the duration is the
// sequence's, from its first to its last frame).
#include <cmath>
#include <iostream>

#include "Commands.h"
#include "glossa/DurationLimit.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/Waveform_io.h"

namespace glossa::tools {

namespace {
struct TubeOptions {
    std::string areas, out;
    double f0_hz = 90, duration_s = 1.0, fs_hz = 44100, rd = 0.45, full_scale_pa = 0, peak_dbfs = -1;
    bool lossless = false, impulse = false, no_noise = false, float_wav = false;
    uint64_t seed = 1;
};
}  // namespace

Runner addTubeCommand(CLI::App& app) {
    auto opt = std::make_shared<TubeOptions>();
    CLI::App* sub = app.add_subcommand("tube", "Render the sound of an area function (Kelly–Lochbaum waveguide)");
    sub->add_option("AREAS", opt->areas,
                    "area function CSV (length_cm,area_cm2) or sequence (time_s,length_cm,area_cm2)")
        ->required();
    sub->add_option("-o,--output", opt->out, "output WAV (mono)")->required();
    sub->add_option("--f0", opt->f0_hz, "fundamental frequency, Hz")
        ->capture_default_str()
        ->check(CLI::Range(20.0, 1000.0));
    sub->add_option("--duration", opt->duration_s, "duration of a static shape, s")
        ->capture_default_str()
        ->check(CLI::Range(0.001, 600.0));
    sub->add_option("--fs", opt->fs_hz, "output sample rate, Hz")
        ->capture_default_str()
        ->check(CLI::Range(8000.0, 384000.0));
    sub->add_option("--rd", opt->rd, "LF glottal shape Rd (0.3 pressed … 2.7 breathy)")
        ->capture_default_str()
        ->check(CLI::Range(0.3, 2.7));
    sub->add_option("--seed", opt->seed, "seed of the noise sources (jitter, aspiration, frication)")
        ->capture_default_str();
    sub->add_flag("--lossless", opt->lossless, "hard walls, no losses, ideal open end, closed glottis");
    sub->add_flag("--impulse", opt->impulse, "excite with one flow impulse instead of the voice (impulse response)");
    sub->add_flag("--no-noise", opt->no_noise, "no jitter, shimmer, aspiration, frication or bursts");
    sub->add_option("--peak-dbfs", opt->peak_dbfs, "peak level the file is normalised to, dBFS")
        ->capture_default_str()
        ->check(CLI::Range(-60.0, 0.0));
    sub->add_option("--full-scale-pa", opt->full_scale_pa,
                    "calibrated output: full scale = this pressure at 1 m, Pa (scaled down, never clipped, if louder)");
    sub->add_flag("--float", opt->float_wav, "32-bit float WAV instead of 16-bit PCM");
    sub->footer(
        "The sound is the radiated pressure at 1 m (Pa), normalised to --peak-dbfs unless\n"
        "--full-scale-pa is given. Physics and scaling: docs/acoustics.md.");
    return [opt]() {
        using namespace acoustics;
        const AreaFunctionSequence seq = readAreaFunctionFile(opt->areas);
        RenderSettings rs;
        rs.sample_rate_hz = opt->fs_hz;
        if (opt->lossless) rs.acoustics = TractAcoustics::lossless();
        rs.voice.rd = opt->rd;
        rs.voice.impulse = opt->impulse;
        rs.noise.seed = opt->seed;
        if (opt->no_noise || opt->impulse) {
            rs.voice.jitter = rs.voice.shimmer = rs.voice.aspiration_flow_m3_s = 0;
            rs.noise.frication = rs.noise.bursts = false;
        }
        const double start = seq.startTime_s();
        const double end = seq.frames.size() > 1 ? seq.endTime_s() : start + opt->duration_s;
        requireDuration(opt->areas, 0, end - start, kDefaultMaxDuration_s, "the sequence", "--max-duration");
        const Waveform w = renderSound(seq, SourceControls::constant(opt->f0_hz), start, end, rs);
        WavScaling scaling;
        scaling.peak_dbfs = opt->peak_dbfs;
        scaling.full_scale_pa = opt->full_scale_pa;
        const double factor =
            writeWav(opt->out, w, scaling, opt->float_wav ? SampleFormat::float32 : SampleFormat::pcm16);
        if (opt->full_scale_pa > 0 && factor < 1 / opt->full_scale_pa)
            std::cerr << "tube: the sound exceeds " << opt->full_scale_pa << " Pa; scaled down by "
                      << 20 * std::log10(factor * opt->full_scale_pa) << " dB to avoid clipping\n";
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
