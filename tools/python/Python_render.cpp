// glossa.render (`glossa render`): a score → speech, with every intermediate as arrays.
#include "Python_jobs.h"
#include "Python_tongue.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/jobs/Render.h"
#include "glossa/scores/Score.h"
#include "glossa/scores/TextGrid.h"
#include "glossa/synth/Score_to_Speech.h"

namespace glossa::python {

namespace {

using RenderResult = jobs::RenderResult;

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

// glossa.render: the job on a score file or a list of segments, with the shipped or a given model.
py::object render(py::dict a) {
    jobs::RenderRequest r = requestOf(jobs::renderJob(), a, {"score", "model", "formants"});
    const py::handle formants = a["formants"];
    if (py::isinstance<py::bool_>(formants))
        r.exact_formants = formants.cast<bool>();
    else
        r.formants = textArgument(*jobs::describe(jobs::renderJob()).find("--formants"), formants);
    // The inputs as `glossa render` reads them (any problem: ValueError FILE:LINE).
    const py::handle score_arg = a["score"];
    r.score = pathOf(score_arg);
    const scores::Score score = scoreOf(score_arg, a["pitch"]);
    const std::shared_ptr<const biomech::TongueModel> given = modelArgument(a["model"], r.model);
    const jobs::RenderInputs in = jobs::readRenderInputs(r, &score, given);
    PythonReporter report(a["progress"]);
    auto res = std::make_unique<RenderResult>(withoutGil([&] { return jobs::render(r, in, report); }));
    py::object out = py::cast(std::move(res));
    out.attr("messages") = report.messages;
    return out;
}

void bindRenderResult(py::module_& m);

}  // namespace

void bindRender(py::module_& m) {
    bindRenderResult(m);
    defineJob(m, jobs::describe(jobs::renderJob()),
              {"score", "pitch", "rate", "fs", "frame", "seed", "no_noise", "model", "targets", "max_duration",
               "formants", "progress"},
              {{"pitch", py::none()}, {"formants", py::bool_(true)}, {"progress", py::none()}}, render,
              "A phoneme score rendered to speech through the FEM tongue, as `glossa render`: the score's λ\n"
              "commands move the tongue, each frame's area function is cut out and the waveguide sounds it.\n"
              "score: a score file or TextGrid path, or a list of (start_s, end_s, phoneme) (IPA or X-SAMPA;\n"
              "pitch: a list of (time_s, f0_hz)). rate: R times faster; fs: Hz; frame: the tongue's frame\n"
              "period, s; seed: the noise's; model, targets: paths (default: glossa's own) or a\n"
              "glossa.TongueModel; formants: compute each frame's exact formants (a path: also write them);\n"
              "output, areas, motion, …: the files `glossa render` writes, each written when named;\n"
              "progress(stage, fraction): called now and then. Returns a glossa.Render (.messages: the --stats\n"
              "lines). Raises ValueError on a bad score (FILE:LINE: problem), glossa.SimulationError when the\n"
              "tongue fails, KeyboardInterrupt on Ctrl-C.");
}

namespace {

void bindRenderResult(py::module_& m) {
    py::class_<RenderResult> c(m, "Render", py::dynamic_attr(),
                               "The result of glossa.render: .audio (Pa at 1 m, a numpy view), .fs, .sound (a\n"
                               "glossa.Sound), .frame_times (s), .formants (exact, per frame; a glossa.FormantTrack\n"
                               "as `render --formants`), .areas (glossa.AreaFunctionSequence as `--areas`),\n"
                               "tongue landmarks and contours (mm), muscle and contact forces (N), .segments as\n"
                               "rendered and .textgrid().");
    bindTongueTracks(
        c, [](const RenderResult& r) -> const auto& { return r.speech.frames; });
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
                                   addIntegratorCounters(d, sp.tongue_stats);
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
