// glossa formants IN.wav [-o OUT.csv] [--ceiling HZ] [--step S] [--window S] [--formants N]
//                        [--format csv|praat]
// Praat-compatible Burg formant tracking of any sound file libsndfile reads.
#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Sound_to_Formant.h"
#include "glossa/acoustics/Waveform_io.h"

namespace glossa::tools {

namespace {
struct FormantsOptions {
    std::string in, out, format = "csv";
    acoustics::FormantAnalysis analysis;
};
}  // namespace

Runner addFormantsCommand(CLI::App& app) {
    auto opt = std::make_shared<FormantsOptions>();
    CLI::App* sub = app.add_subcommand("formants", "Track formants of a recording (Praat's To Formant (burg))");
    sub->add_option("IN", opt->in, "sound file (WAV, FLAC, AIFF, …; any rate; channel 1 of a stereo file)")->required();
    sub->add_option("-o,--output", opt->out, "output file (default: standard output)");
    sub->add_option("--ceiling", opt->analysis.ceiling_hz, "formant ceiling, Hz (5000 male, 5500 female)")
        ->capture_default_str()
        ->check(CLI::Range(500.0, 50000.0));
    sub->add_option("--step", opt->analysis.step_s, "time step, s (0 = window/4)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    sub->add_option("--window", opt->analysis.window_s, "window length, s (Praat's: the Gaussian spans twice this)")
        ->capture_default_str()
        ->check(CLI::Range(0.001, 1.0));
    sub->add_option("--formants", opt->analysis.formants, "number of formants (LPC order = 2 × this; 5.5 allowed)")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 20.0));
    sub->add_option("--format", opt->format, "csv, or praat (a Formant 2 text file Praat opens)")
        ->capture_default_str()
        ->check(CLI::IsMember({"csv", "praat"}));
    sub->footer(
        "CSV: time_s,intensity_db,F1_hz,B1_hz,…,F5_hz,B5_hz; an absent formant is an empty cell.\n"
        "intensity_db: mean square of the samples in the analysis window, dB re (2e-5)² with the\n"
        "samples read as pascals (as Praat's Intensity does); empty for a silent frame.\n"
        "Frame times follow Praat's convention for the same settings.");
    return [opt]() {
        using namespace acoustics;
        const Waveform w = readSoundFile(opt->in);
        if (w.samples.empty()) throw InputError(opt->in, 0, "the sound file contains no samples");
        FormantTrack track;
        try {
            track = soundToFormants(w, opt->analysis);
        } catch (const std::invalid_argument& e) { throw InputError(opt->in, 0, e.what()); }
        const std::string text = opt->format == "praat" ? formatPraatFormant(track) : formatFormantTrackCsv(track);
        if (opt->out.empty())
            std::fwrite(text.data(), 1, text.size(), stdout);
        else
            writeTextFileAtomically(opt->out, text);
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
