#include "glossa/jobs/Tube.h"

#include <cmath>
#include <sstream>

#include "NasalPort.h"
#include "Rows.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/Waveform_io.h"

namespace glossa::jobs {

const Job<TubeRequest>& tubeJob() {
    using R = TubeRequest;
    static const Job<R> job{
        "tube",
        "Render the sound of an area function (Kelly–Lochbaum waveguide)",
        "The sound is the radiated pressure at 1 m (Pa), normalised to --peak-dbfs unless\n"
        "--full-scale-pa is given. Physics and scaling: docs/acoustics.md.",
        {
            {.names = "AREAS",
             .field = &R::areas,
             .help = "area function CSV (length_cm,area_cm2) or sequence (time_s,length_cm,area_cm2)",
             .flags = kRequired},
            {.names = "-o,--output", .field = &R::output, .help = "output WAV (mono)", .flags = kOutput | kRequired},
            {.names = "--f0",
             .field = &R::f0_hz,
             .help = "fundamental frequency",
             .unit = "Hz",
             .check = inRange(20, 1000)},
            {.names = "--duration",
             .field = &R::duration_s,
             .help = "duration of a static shape",
             .unit = "s",
             .check = inRange(0.001, 600)},
            {.names = "--fs",
             .field = &R::fs_hz,
             .help = "output sample rate",
             .unit = "Hz",
             .check = inRange(8000, 384000)},
            {.names = "--rd",
             .field = &R::rd,
             .help = "LF glottal shape Rd (0.3 pressed … 2.7 breathy)",
             .check = inRange(0.3, 2.7)},
            {.names = "--seed", .field = &R::seed, .help = "seed of the noise sources (jitter, aspiration, frication)"},
            {.names = "--lossless",
             .field = &R::lossless,
             .help = "hard walls, no losses, ideal open end, closed glottis"},
            {.names = "--impulse",
             .field = &R::impulse,
             .help = "excite with one flow impulse instead of the voice (impulse response)"},
            noNoiseRow(&R::no_noise),
            {.names = "--peak-dbfs",
             .field = &R::peak_dbfs,
             .help = "peak level the file is normalised to",
             .unit = "dBFS",
             .check = inRange(-60, 0)},
            {.names = "--full-scale-pa",
             .field = &R::full_scale_pa,
             .help = "calibrated output: full scale = this pressure at 1 m (scaled down, never clipped, if louder; 0: "
                     "--peak-dbfs)",
             .unit = "Pa"},
            {.names = "--float",
             .field = &R::float_wav,
             .help = "32-bit float WAV instead of 16-bit PCM",
             .python = "float32"},
            maxDurationRow(&R::max_duration_s, "a longer sound is refused before any work"),
            nasalPortRow(&R::nasal_port_cm2),
            nasalPortAtRow(&R::nasal_port_at_cm),
        }};
    return job;
}

acoustics::Waveform tube(const TubeRequest& r, acoustics::AreaFunctionSequence seq, const std::string& name,
                         Reporter& report) {
    using namespace acoustics;
    validate(tubeJob(), r);
    applyNasalPort(seq.frames, name, r.nasal_port_cm2, r.nasal_port_at_cm);
    RenderSettings rs;
    rs.sample_rate_hz = r.fs_hz;
    if (r.lossless) rs.acoustics = TractAcoustics::lossless();
    rs.voice.rd = r.rd;
    rs.voice.impulse = r.impulse;
    rs.noise.seed = r.seed;
    if (r.no_noise || r.impulse) removeNoise(rs);
    const double start = seq.startTime_s();
    const double end = seq.frames.size() > 1 ? seq.endTime_s() : start + r.duration_s;
    requireDuration(name, 0, end - start, r.max_duration_s, "the sequence", kMaxDurationOption);
    const Waveform w = renderSound(seq, SourceControls::constant(r.f0_hz), start, end, rs,
                                   [&](double f) { report.progress("sound", f); });
    if (r.output.empty()) return w;
    WavScaling scaling;
    scaling.peak_dbfs = r.peak_dbfs;
    scaling.full_scale_pa = r.full_scale_pa;
    const double factor = writeWav(r.output, w, scaling, r.float_wav ? SampleFormat::float32 : SampleFormat::pcm16);
    if (r.full_scale_pa > 0 && factor < 1 / r.full_scale_pa) {
        std::ostringstream m;
        m << "tube: the sound exceeds " << r.full_scale_pa << " Pa; scaled down by "
          << 20 * std::log10(factor * r.full_scale_pa) << " dB to avoid clipping";
        report.message(m.str());
    }
    return w;
}

acoustics::Waveform tube(const TubeRequest& r, Reporter& report) {
    validate(tubeJob(), r);
    return tube(r, acoustics::readAreaFunctionFile(r.areas), r.areas, report);
}

}  // namespace glossa::jobs
