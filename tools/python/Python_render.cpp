// glossa.render (`glossa render`): a score → speech, with every intermediate as arrays.
#include "Python_common.h"
#include "glossa/DurationLimit.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/scores/Score.h"
#include "glossa/scores/TextGrid.h"
#include "glossa/synth/Score_to_Speech.h"

namespace glossa::python {

namespace {

constexpr double kMm = 1e3;  // m → mm

struct RenderResult {
    synth::Speech speech;
    synth::SpeechSettings settings;
    std::shared_ptr<biomech::TongueModel> model;
    biomech::TongueSurface surface;
    acoustics::FormantTrack formants;  // the exact formants per frame (when asked for)
    bool has_formants = false;
};

// A score from a path, or from a list of (start_s, end_s, phoneme) and one of (time_s, f0_hz): the
// items are counted from 1, segments first, like the lines of a score file.
scores::Score scoreOf(py::handle score, py::handle pitch) {
    if (const std::string path = pathOf(score); !path.empty()) {
        if (!pitch.is_none()) throw py::type_error("render: pitch= goes with a list of segments, not a score file");
        return scores::readScore(path);
    }
    std::vector<scores::Segment> segments;
    std::vector<scores::PitchPoint> points;
    int line = 0;
    try {
        for (py::handle item : score) {
            const auto [start, end, phoneme] = item.cast<std::tuple<double, double, std::string>>();
            segments.push_back({start, end, phoneme, ++line});
        }
        if (!pitch.is_none())
            for (py::handle item : pitch) {
                const auto [time, hz] = item.cast<std::tuple<double, double>>();
                points.push_back({time, hz, ++line});
            }
    } catch (const py::cast_error&) {
        throw py::type_error("render: item " + std::to_string(line + 1) +
                             ": expected (start_s, end_s, phoneme) segments and (time_s, f0_hz) pitch points");
    }
    return scores::scoreFromSegments(segments, points, "score");
}

// (frames × n × 2) positions in mm of the given nodes.
py::array_t<double> nodePositions_mm(const std::vector<biomech::TongueFrame>& frames, const std::vector<int>& nodes) {
    py::array_t<double> out(
        {static_cast<py::ssize_t>(frames.size()), static_cast<py::ssize_t>(nodes.size()), static_cast<py::ssize_t>(2)});
    auto o = out.mutable_unchecked<3>();
    for (size_t f = 0; f < frames.size(); ++f)
        for (size_t k = 0; k < nodes.size(); ++k) {
            o(f, k, 0) = frames[f].x[nodes[k]].x() * kMm;
            o(f, k, 1) = frames[f].x[nodes[k]].y() * kMm;
        }
    return out;
}

template <class F>
py::array_t<double> perFrame(const std::vector<biomech::TongueFrame>& frames, F value) {
    py::array_t<double> out(static_cast<py::ssize_t>(frames.size()));
    for (size_t f = 0; f < frames.size(); ++f) out.mutable_at(f) = value(frames[f]);
    return out;
}

std::unique_ptr<RenderResult> render(py::object score_arg, py::object pitch, double rate, double fs, double frame,
                                     uint64_t seed, bool no_noise, py::object model_arg, py::object targets_arg,
                                     double max_duration, bool formants, py::object progress) {
    requireRange("rate", rate, 0.1, 10);
    requireRange("fs", fs, 8000, 192000);
    requireRange("frame", frame, 0.001, 0.02);
    // The inputs as `glossa render` reads them (any problem: ValueError FILE:LINE).
    const scores::Score score = scoreOf(score_arg, pitch);
    requireDuration(score.file, score.segments.back().line, score.duration_s() / rate, max_duration,
                    "the score, after --rate,", "--max-duration");
    const scores::TargetTable targets = targetsOf(targets_arg);
    scores::requireTargets(score, targets);
    auto r = std::make_unique<RenderResult>();
    r->model = modelOf(model_arg);
    synth::SpeechSettings& s = r->settings;
    s.articulation.rate = rate;
    s.simulation.frame_s = frame;
    s.render.sample_rate_hz = fs;
    s.render.noise.seed = seed;
    if (no_noise) {
        s.render.noise.frication = s.render.noise.bursts = false;
        s.render.voice.aspiration_flow_m3_s = 0;
    }
    s.formants = r->has_formants = formants;
    const PythonProgress report{progress};
    withoutGil([&] {
        r->speech = synth::scoreToSpeech(score, targets, *r->model, s, report);
        if (formants) r->formants = synth::exactFormantTrack(r->speech, s);
    });
    r->surface = biomech::findTongueSurface(r->model->mesh);
    return r;
}

void bindRenderResult(py::module_& m);

}  // namespace

void bindRender(py::module_& m) {
    bindRenderResult(m);
    m.def("render", &render, py::arg("score"), py::arg("pitch") = py::none(), py::arg("rate") = 1.0,
          py::arg("fs") = 44100.0, py::arg("frame") = 0.005, py::arg("seed") = 1, py::arg("no_noise") = false,
          py::arg("model") = py::none(), py::arg("targets") = py::none(), py::arg("max_duration") = 600.0,
          py::arg("formants") = true, py::arg("progress") = py::none(),
          "A phoneme score rendered to speech through the FEM tongue, as `glossa render`: the score's λ\n"
          "commands move the tongue, each frame's area function is cut out and the waveguide sounds it.\n"
          "score: a score file or TextGrid path, or a list of (start_s, end_s, phoneme) (IPA or X-SAMPA;\n"
          "pitch: a list of (time_s, f0_hz)). rate: R times faster; fs: Hz; frame: the tongue's frame\n"
          "period, s; seed: the noise's; model, targets: paths (default: glossa's own) or a\n"
          "glossa.TongueModel; formants: compute each frame's exact formants; progress(stage, fraction):\n"
          "called now and then. Returns a glossa.Render. Raises ValueError on a bad score (FILE:LINE:\n"
          "problem), glossa.SimulationError when the tongue fails, KeyboardInterrupt on Ctrl-C.");
}

namespace {

// The tongue's tracks of a render: landmarks and contours (mm), muscle and contact forces (N).
void bindTongueTracks(py::class_<RenderResult>& c) {
    c.def_property_readonly("landmarks_mm",
                            [](const RenderResult& r) {
                                py::dict out;
                                for (size_t i = 0; i < r.surface.landmarks.size(); ++i) {
                                    py::array_t<double> xy =
                                        nodePositions_mm(r.speech.frames, {r.surface.landmarks[i]});
                                    out[biomech::TongueSurface::kLandmarkNames[i]] = xy.attr("reshape")(xy.shape(0), 2);
                                }
                                return out;
                            })
        .def_property_readonly(
            "contours_mm", [](const RenderResult& r) { return nodePositions_mm(r.speech.frames, r.surface.contour); })
        .def_property_readonly("muscles",
                               [](const RenderResult& r) {
                                   std::vector<std::string> names;
                                   for (const auto& mu : r.model->muscles) names.push_back(mu.name);
                                   return names;
                               })
        .def_property_readonly(
            "forces_n",
            [](const RenderResult& r) {
                const auto& fr = r.speech.frames;
                const size_t nm = r.model->muscles.size();
                py::array_t<double> out({static_cast<py::ssize_t>(fr.size()), static_cast<py::ssize_t>(nm)});
                auto o = out.mutable_unchecked<2>();
                for (size_t f = 0; f < fr.size(); ++f)
                    for (size_t k = 0; k < nm; ++k)
                        o(f, k) = k < fr[f].muscle_force_n.size() ? fr[f].muscle_force_n[k] : 0.0;
                return out;
            })
        .def_property_readonly("contact_force_n",
                               [](const RenderResult& r) {
                                   return perFrame(r.speech.frames, [](const auto& f) { return f.contact_force_n; });
                               })
        .def_property_readonly("penetration_mm", [](const RenderResult& r) {
            return perFrame(r.speech.frames, [](const auto& f) { return f.penetration_m * kMm; });
        });
}

void bindRenderResult(py::module_& m) {
    py::class_<RenderResult> c(m, "Render",
                               "The result of glossa.render: .audio (Pa at 1 m, a numpy view), .fs, .sound (a\n"
                               "glossa.Sound), .frame_times (s), .formants (exact, per frame; a glossa.FormantTrack\n"
                               "as `render --formants`), .areas (glossa.AreaFunctionSequence as `--areas`),\n"
                               "tongue landmarks and contours (mm), muscle and contact forces (N), .segments as\n"
                               "rendered and .textgrid().");
    bindTongueTracks(c);
    c.def_property_readonly("audio",
                            [](py::object self) { return view(self.cast<RenderResult&>().speech.sound.samples, self); })
        .def_property_readonly("fs", [](const RenderResult& r) { return r.speech.sound.sample_rate_hz; })
        .def_property_readonly(
            "sound", [](const RenderResult& r) -> const acoustics::Waveform& { return r.speech.sound; },
            py::return_value_policy::reference_internal)
        .def_property_readonly(
            "frame_times", [](py::object self) { return view(self.cast<RenderResult&>().speech.areas.time_s, self); })
        .def_property_readonly("formants",
                               [](py::object self) -> py::object {
                                   auto& r = self.cast<RenderResult&>();
                                   if (!r.has_formants) return py::none();
                                   return py::cast(&r.formants, py::return_value_policy::reference_internal, self);
                               })
        .def_property_readonly(
            "areas", [](const RenderResult& r) -> const acoustics::AreaFunctionSequence& { return r.speech.areas; },
            py::return_value_policy::reference_internal)
        .def_property_readonly("segments",
                               [](const RenderResult& r) {
                                   py::list out;
                                   for (const auto& g : r.speech.articulation.segments)
                                       out.append(py::make_tuple(g.start_s, g.end_s, g.phoneme));
                                   return out;
                               })
        .def_property_readonly("stats",
                               [](const RenderResult& r) {
                                   const auto& sp = r.speech;
                                   py::dict d;
                                   d["tongue_s"] = sp.tongue_s;
                                   d["areas_s"] = sp.areas_s;
                                   d["sound_s"] = sp.sound_s;
                                   d["formants_s"] = sp.formants_s;
                                   // SUNDIALS IDA's counters, as `glossa render --stats` prints them
                                   const auto& t = sp.tongue_stats;
                                   d["steps"] = t.steps;
                                   d["residual_evaluations"] = t.residual_evaluations;
                                   d["jacobian_evaluations"] = t.jacobian_evaluations;
                                   d["linear_setups"] = t.linear_setups;
                                   d["nonlinear_iterations"] = t.nonlinear_iterations;
                                   d["error_test_failures"] = t.error_test_failures;
                                   d["convergence_failures"] = t.convergence_failures;
                                   return d;
                               })
        .def(
            "textgrid",
            [](const RenderResult& r) {
                const auto& a = r.speech.articulation;
                return scores::formatTextGrid(a.segments, 0, a.end_s, a.pitch);
            },
            "The segments as rendered, a Praat TextGrid (`render --textgrid`).");
}

}  // namespace

}  // namespace glossa::python
