// glossa.Sound and glossa.FormantTrack, and the jobs on sound: tube (`glossa tube`), read_sound
// and formants (`glossa formants`, Praat's To Formant (burg)).
#include <cmath>
#include <limits>

#include "Python_jobs.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Sound_to_Formant.h"
#include "glossa/acoustics/Waveform_io.h"
#include "glossa/jobs/Formants.h"
#include "glossa/jobs/Tube.h"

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
    if (name = pathOf(sound); !name.empty()) return jobs::readSound(name);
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

// glossa.tube: the job on an AreaFunction, an AreaFunctionSequence, a path or rows.
py::object tube(py::dict a) {
    jobs::TubeRequest r = requestOf(jobs::tubeJob(), a, {"areas"});
    const py::handle areas = a["areas"];
    r.areas = pathOf(areas);
    const AreaFunctionSequence seq = areaSequenceOf(areas, "areas");
    PythonReporter report(a["progress"]);
    return py::cast(withoutGil([&] { return jobs::tube(r, seq, r.areas.empty() ? "areas" : r.areas, report); }));
}

// glossa.formants: the job on samples with their rate, a glossa.Sound or a sound file's path.
py::object formants(py::dict a) {
    jobs::FormantsRequest r = requestOf(jobs::formantsJob(), a, {"sound"});
    std::string name;
    const Waveform w = soundOf(a["sound"], a["fs"], name);
    PythonReporter report(a["progress"]);
    return py::cast(withoutGil([&] { return jobs::formants(r, w, name, report); }));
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
    defineJob(m, jobs::describe(jobs::tubeJob()),
              {"areas", "f0", "duration", "fs", "rd", "seed", "no_noise", "lossless", "impulse"},
              {{"progress", py::none()}}, tube,
              "The Kelly-Lochbaum sound of an area function or a sequence (then the sequence's own duration), as\n"
              "`glossa tube`: a glossa.Sound, radiated pressure in Pa at 1 m (written to output= when named).\n"
              "areas: AreaFunction, AreaFunctionSequence, a CSV path, or rows (length_cm, area_cm2) / (time_s,\n"
              "length_cm, area_cm2). progress(stage, fraction): called every 10 ms of sound.");
    bindFormantTrack(m);
    defineJob(m, jobs::describe(jobs::formantsJob()),
              {"sound", "fs", "ceiling", "step", "window", "formants", "progress"},
              {{"fs", py::none()}, {"progress", py::none()}}, formants,
              "Praat-compatible formant tracking (To Formant (burg)) of a 1-D array of samples at fs Hz, a\n"
              "glossa.Sound or a sound file's path; `glossa formants` (output=PATH also writes the track in\n"
              "`format`). progress(stage, fraction): called every 100 frames. Returns a glossa.FormantTrack.");
}

}  // namespace glossa::python
