#include "glossa/jobs/Formants.h"

#include <stdexcept>

#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Waveform_io.h"

namespace glossa::jobs {

const Job<FormantsRequest>& formantsJob() {
    using R = FormantsRequest;
    static const Job<R> job{"formants",
                            "Track formants of a recording (Praat's To Formant (burg))",
                            "CSV: time_s,intensity_db,F1_hz,B1_hz,…,F5_hz,B5_hz; an absent formant is an empty cell.\n"
                            "intensity_db: mean square of the samples in the analysis window, dB re (2e-5)² with the\n"
                            "samples read as pascals (as Praat's Intensity does); empty for a silent frame.\n"
                            "Frame times follow Praat's convention for the same settings.",
                            {
                                {.names = "IN",
                                 .field = &R::sound,
                                 .help = "sound file (WAV, FLAC, AIFF, …; any rate; channel 1 of a stereo file)",
                                 .flags = kRequired,
                                 .python = "sound"},
                                {.names = "-o,--output",
                                 .field = &R::output,
                                 .help = "output file (default: standard output)",
                                 .flags = kOutput},
                                {.names = "--ceiling",
                                 .field = &R::ceiling_hz,
                                 .help = "formant ceiling (5000 male, 5500 female)",
                                 .unit = "Hz",
                                 .check = inRange(500, 50000)},
                                {.names = "--step",
                                 .field = &R::step_s,
                                 .help = "time step (0 = window/4)",
                                 .unit = "s",
                                 .check = inRange(0, 1)},
                                {.names = "--window",
                                 .field = &R::window_s,
                                 .help = "window length (Praat's: the Gaussian spans twice this)",
                                 .unit = "s",
                                 .check = inRange(0.001, 1)},
                                {.names = "--formants",
                                 .field = &R::formants,
                                 .help = "number of formants (LPC order = 2 × this; 5.5 allowed)",
                                 .check = inRange(1, 20)},
                                {.names = "--format",
                                 .field = &R::format,
                                 .help = "csv, or praat (a Formant 2 text file Praat opens)",
                                 .check = oneOf({"csv", "praat"})},
                            }};
    return job;
}

acoustics::Waveform readSound(const std::string& path) {
    acoustics::Waveform w = acoustics::readSoundFile(path);
    if (w.samples.empty()) throw InputError(path, 0, "the sound file contains no samples");
    return w;
}

acoustics::FormantTrack formants(const FormantsRequest& r, const acoustics::Waveform& sound, const std::string& name,
                                 Reporter& report) {
    validate(formantsJob(), r);
    acoustics::FormantAnalysis a;
    a.ceiling_hz = r.ceiling_hz;
    a.step_s = r.step_s;
    a.window_s = r.window_s;
    a.formants = r.formants;
    acoustics::FormantTrack track;
    try {
        track = acoustics::soundToFormants(sound, a, [&](double f) { report.progress("formants", f); });
    } catch (const std::invalid_argument& e) { throw InputError(name, 0, e.what()); }
    const std::string text =
        r.format == "praat" ? acoustics::formatPraatFormant(track) : acoustics::formatFormantTrackCsv(track);
    if (r.output.empty())
        report.print(text);
    else
        writeTextFileAtomically(r.output, text);
    return track;
}

acoustics::FormantTrack formants(const FormantsRequest& r, Reporter& report) {
    validate(formantsJob(), r);
    return formants(r, readSound(r.sound), r.sound, report);
}

}  // namespace glossa::jobs
