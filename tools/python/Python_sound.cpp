// glossa.Sound and glossa.FormantTrack, and the jobs on sound: tube (`glossa tube`), read_sound
// and formants (`glossa formants`, Praat's To Formant (burg)).
#include <cmath>
#include <limits>

#include "Python_common.h"
#include "glossa/DurationLimit.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Sound_to_Formant.h"
#include "glossa/acoustics/Waveform_io.h"

namespace glossa::python {

namespace {

using namespace acoustics;
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Samples at a rate (> 0 Hz: the files' rates are, libsndfile checks them there).
Waveform soundOfSamples(const Doubles& samples, double fs) {
    if (!(fs > 0 && std::isfinite(fs))) throw py::value_error("fs: the sample rate must be > 0 Hz");
    Waveform w;
    w.sample_rate_hz = fs;
    w.samples.assign(samples.data(), samples.data() + samples.size());
    return w;
}

// The sound of an argument: a glossa.Sound, a path, or samples with their rate.
Waveform soundOf(py::handle sound, py::handle fs, std::string& name) {
    if (py::isinstance<Waveform>(sound)) {
        name = "sound";
        return sound.cast<Waveform>();
    }
    if (name = pathOf(sound); !name.empty()) {
        Waveform w = readSoundFile(name);
        if (w.samples.empty()) throw InputError(name, 0, "the sound file contains no samples");
        return w;
    }
    name = "samples";
    if (fs.is_none()) throw py::type_error("formants: samples given as an array need their rate, fs=HZ");
    const Doubles a = py::cast<Doubles>(sound);
    if (a.ndim() != 1) throw InputError(name, 0, "expected a 1-D array of samples");
    return soundOfSamples(a, fs.cast<double>());
}

// A track's values as (frames × max_formants) arrays, NaN where a frame has fewer formants.
py::array_t<double> formantMatrix(const FormantTrack& t, double Formant::*field) {
    py::array_t<double> out({static_cast<py::ssize_t>(t.frames.size()), static_cast<py::ssize_t>(t.max_formants)});
    auto o = out.mutable_unchecked<2>();
    for (size_t i = 0; i < t.frames.size(); ++i)
        for (int k = 0; k < t.max_formants; ++k)
            o(i, k) = k < static_cast<int>(t.frames[i].formants.size()) ? t.frames[i].formants[k].*field : kNaN;
    return out;
}

Waveform tube(py::object areas, double f0_hz, double duration_s, double fs_hz, double rd, uint64_t seed, bool no_noise,
              bool lossless, bool impulse) {
    requireRange("f0", f0_hz, 20, 1000);
    requireRange("duration", duration_s, 0.001, 600);
    requireRange("rd", rd, 0.3, 2.7);
    const AreaFunctionSequence seq = areaSequenceOf(areas, "areas");
    RenderSettings rs;
    rs.sample_rate_hz = fs_hz;
    if (lossless) rs.acoustics = TractAcoustics::lossless();
    rs.voice.rd = rd;
    rs.voice.impulse = impulse;
    rs.noise.seed = seed;
    if (no_noise || impulse) {
        rs.voice.jitter = rs.voice.shimmer = rs.voice.aspiration_flow_m3_s = 0;
        rs.noise.frication = rs.noise.bursts = false;
    }
    const double start = seq.startTime_s();
    const double end = seq.frames.size() > 1 ? seq.endTime_s() : start + duration_s;
    requireDuration(pathOf(areas).empty() ? "areas" : pathOf(areas), 0, end - start, kDefaultMaxDuration_s,
                    "the sequence", "--max-duration");
    const PythonProgress report{py::none()};
    return withoutGil([&] {
        return renderSound(seq, SourceControls::constant(f0_hz), start, end, rs, [&](double f) { report("sound", f); });
    });
}

FormantTrack formants(py::object sound, py::object fs, double ceiling_hz, double step_s, double window_s,
                      double formants, py::object progress) {
    std::string name;
    const Waveform w = soundOf(sound, fs, name);
    FormantAnalysis a;
    a.ceiling_hz = ceiling_hz;
    a.step_s = step_s;
    a.window_s = window_s;
    a.formants = formants;
    try {
        const PythonProgress report{progress};
        return withoutGil([&] { return soundToFormants(w, a, [&](double f) { report("formants", f); }); });
    } catch (const std::invalid_argument& e) { throw InputError(name, 0, e.what()); }
}

void bindFormantTrack(py::module_& m) {
    py::class_<FormantTrack>(
        m, "FormantTrack",
        "Formants per analysis frame with Praat's time sampling: .time (s), .f and .b (Hz,\n"
        "frames x max_formants, NaN where a frame has fewer), .intensity (dB re (20 uPa)^2 of the\n"
        "window's mean square, NaN when silent); .csv() is `glossa formants`'s CSV, .praat() a\n"
        "Formant object Praat reads.")
        .def_property_readonly("time",
                               [](const FormantTrack& t) {
                                   py::array_t<double> out(static_cast<py::ssize_t>(t.frames.size()));
                                   for (size_t i = 0; i < t.frames.size(); ++i) out.mutable_at(i) = t.frames[i].time_s;
                                   return out;
                               })
        .def_property_readonly("f", [](const FormantTrack& t) { return formantMatrix(t, &Formant::frequency_hz); })
        .def_property_readonly("b", [](const FormantTrack& t) { return formantMatrix(t, &Formant::bandwidth_hz); })
        .def_property_readonly("intensity",
                               [](const FormantTrack& t) {
                                   py::array_t<double> out(static_cast<py::ssize_t>(t.frames.size()));
                                   for (size_t i = 0; i < t.frames.size(); ++i)
                                       out.mutable_at(i) =
                                           std::isfinite(t.frames[i].intensity_db) ? t.frames[i].intensity_db : kNaN;
                                   return out;
                               })
        .def_readonly("max_formants", &FormantTrack::max_formants)
        .def_readonly("dx", &FormantTrack::dx_s, "frame step, s")
        .def_readonly("x1", &FormantTrack::x1_s, "the first frame's centre, s")
        .def("csv", &formatFormantTrackCsv, "time_s,intensity_db,F1_hz,B1_hz,… as `glossa formants` writes it")
        .def("praat", &formatPraatFormant, "a Praat Formant 2 text file (`glossa formants --format praat`)")
        .def("__len__", [](const FormantTrack& t) { return t.frames.size(); })
        .def("__repr__", [](const FormantTrack& t) {
            return "glossa.FormantTrack(" + std::to_string(t.frames.size()) + " frames)";
        });
}

}  // namespace

void bindSound(py::module_& m) {
    py::class_<Waveform>(m, "Sound",
                         "Mono samples with their rate: .samples (a numpy view, no copy), .fs (Hz). Rendered speech\n"
                         "is the radiated pressure in Pa at 1 m. Sound(samples, fs) copies an array.")
        .def(py::init([](const Doubles& samples, double fs) {
                 if (samples.ndim() != 1) throw py::value_error("Sound: expected a 1-D array of samples");
                 return soundOfSamples(samples, fs);
             }),
             py::arg("samples"), py::arg("fs"))
        .def_property_readonly("samples", [](py::object self) { return view(self.cast<Waveform&>().samples, self); })
        .def_readonly("fs", &Waveform::sample_rate_hz)
        .def_property_readonly("duration", &Waveform::duration_s)
        .def(
            "write_wav",
            [](const Waveform& w, const std::string& path, double peak_dbfs, double full_scale_pa, bool float32) {
                WavScaling s;
                s.peak_dbfs = peak_dbfs;
                s.full_scale_pa = full_scale_pa;
                return writeWav(path, w, s, float32 ? SampleFormat::float32 : SampleFormat::pcm16);
            },
            py::arg("path"), py::arg("peak_dbfs") = -1.0, py::arg("full_scale_pa") = 0.0, py::arg("float32") = false,
            "Writes a mono WAV atomically, peak-normalised to peak_dbfs or calibrated (full_scale_pa Pa = full\n"
            "scale, scaled down rather than clipped), as the program does; returns the factor applied.")
        .def("__len__", [](const Waveform& w) { return w.samples.size(); })
        .def("__repr__", [](const Waveform& w) {
            return "glossa.Sound(" + std::to_string(w.samples.size()) + " samples, " +
                   std::to_string(w.sample_rate_hz) + " Hz)";
        });
    m.def("read_sound", &readSoundFile, py::arg("path"),
          "Reads any file libsndfile reads (WAV, FLAC, AIFF, …; channel 1), samples in [-1, 1].");
    m.def("tube", &tube, py::arg("areas"), py::arg("f0") = 90.0, py::arg("duration") = 1.0, py::arg("fs") = 44100.0,
          py::arg("rd") = 0.45, py::arg("seed") = 1, py::arg("no_noise") = false, py::arg("lossless") = false,
          py::arg("impulse") = false,
          "The Kelly-Lochbaum sound of an area function or a sequence (then the sequence's own duration), as\n"
          "`glossa tube`: a glossa.Sound, radiated pressure in Pa at 1 m. areas: AreaFunction,\n"
          "AreaFunctionSequence, a CSV path, or rows (length_cm, area_cm2) / (time_s, length_cm, area_cm2).");
    bindFormantTrack(m);
    m.def("formants", &formants, py::arg("sound"), py::arg("fs") = py::none(), py::arg("ceiling") = 5000.0,
          py::arg("step") = 0.005, py::arg("window") = 0.025, py::arg("formants") = 5.0,
          py::arg("progress") = py::none(),
          "Praat-compatible formant tracking (To Formant (burg)) of a 1-D array of samples at fs Hz, a\n"
          "glossa.Sound or a sound file's path; `glossa formants`. progress(stage, fraction): called every 100\n"
          "frames. Returns a glossa.FormantTrack.");
}

}  // namespace glossa::python
