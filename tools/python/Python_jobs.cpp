// glossa.options and the jobs without a binding file of their own (simulate, analyze, plot,
// batch); the signatures and argument conversion of every job (Python_jobs.h).
#include "Python_jobs.h"

#include <pybind11/eval.h>
#include <pybind11/functional.h>

#include <cmath>

#include "Python_tongue.h"
#include "glossa/biomech/TongueFrames_csv.h"
#include "glossa/jobs/Jobs.h"

namespace glossa::python {

namespace {

// glossa._job(name, core, params, doc): a function with that signature whose call hands the bound
// arguments (defaults applied) to core.
py::object jobMaker() {
    static py::object maker = [] {
        py::dict scope;
        py::exec(R"(
import inspect
def _job(name, core, params, doc):
    sig = inspect.Signature([inspect.Parameter(n, k, default=d) for n, k, d in params])
    def job(*args, **kwargs):
        bound = sig.bind(*args, **kwargs)
        bound.apply_defaults()
        return core(dict(bound.arguments))
    job.__signature__ = sig
    job.__name__ = job.__qualname__ = name
    job.__doc__ = doc
    job.__module__ = "glossa"
    return job
)",
                 scope);
        return py::object(scope["_job"]);
    }();
    return maker;
}

}  // namespace

std::shared_ptr<const biomech::TongueModel> modelArgument(py::handle model, std::string& path) {
    if (model.is_none()) return nullptr;
    if (const std::string p = pathOf(model); !p.empty()) {
        path = p;
        return nullptr;
    }
    return modelOf(model);
}

py::object record(py::dict fields) { return py::module_::import("types").attr("SimpleNamespace")(**fields); }

py::object pythonDefault(const jobs::OptionInfo& o) {
    if ((o.flags & jobs::kOutput) || (o.flags & jobs::kShippedData) || o.optional || o.kind == jobs::Kind::list)
        return py::none();
    switch (o.kind) {
        case jobs::Kind::flag:
            return py::bool_((o.flags & jobs::kNegated) ? !o.default_flag : o.default_flag);
        case jobs::Kind::real:
            return py::float_(o.default_number);
        case jobs::Kind::integer:
            return py::int_(static_cast<long long>(o.default_number));
        default:
            return o.default_text.empty() ? py::object(py::none()) : py::object(py::str(o.default_text));
    }
}

void defineJob(py::module_& m, const jobs::JobInfo& job, const std::vector<std::string>& positional,
               const std::vector<Extra>& extras, const std::function<py::object(py::dict)>& core, const char* doc) {
    const py::object kind = py::module_::import("inspect").attr("Parameter");
    const py::object empty = kind.attr("empty");
    std::map<std::string, py::object> defaults;  // every parameter's
    std::vector<std::string> order;              // the rows', then the extras'
    for (const jobs::OptionInfo& o : job.options) {
        if (o.flags & jobs::kProgramOnly) continue;
        defaults[o.pythonName()] = (o.flags & jobs::kRequired) && o.positional() ? empty : pythonDefault(o);
        order.push_back(o.pythonName());
    }
    for (const Extra& e : extras) {
        if (!defaults.count(e.name)) order.push_back(e.name);
        defaults[e.name] = e.default_value;
    }
    py::list params;
    for (const std::string& n : positional)
        params.append(py::make_tuple(n, kind.attr("POSITIONAL_OR_KEYWORD"), defaults.at(n)));
    for (const std::string& n : order)
        if (std::find(positional.begin(), positional.end(), n) == positional.end())
            params.append(py::make_tuple(n, kind.attr("KEYWORD_ONLY"), defaults.at(n)));
    m.attr(job.name.c_str()) = jobMaker()(job.name, py::cpp_function(core), params, doc);
}

double numberArgument(const jobs::OptionInfo& o, py::handle value) {
    if (py::isinstance<py::bool_>(value) ||
        !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")))
        throw py::type_error(o.pythonName() + ": expected a number");
    const double v = value.cast<double>();
    if (o.integer && !(std::floor(v) == v)) throw py::type_error(o.pythonName() + ": expected a whole number");
    if (const std::string p = jobs::numberProblem(o.check, v, py::str(value).cast<std::string>(), o.integer);
        !p.empty())
        throw jobs::OptionError(o.name() + ": " + p);
    return v;
}

std::string textArgument(const jobs::OptionInfo& o, py::handle value) {
    const std::string text = pathOf(value);
    if (text.empty() && !py::isinstance<py::str>(value))
        throw py::type_error(o.pythonName() + ": expected a str or a path");
    if (const std::string p = jobs::textProblem(o.check, text); !p.empty())
        throw jobs::OptionError(o.name() + ": " + p);
    return text;
}

namespace {

const char* kindName(jobs::Kind k) {
    switch (k) {
        case jobs::Kind::flag:
            return "flag";
        case jobs::Kind::real:
            return "real";
        case jobs::Kind::integer:
            return "integer";
        case jobs::Kind::list:
            return "list";
        case jobs::Kind::choice:
            return "choice";
        case jobs::Kind::text:
            break;
    }
    return "text";
}

// One row of a table as Python sees it.
py::object optionRecord(const jobs::OptionInfo& o) {
    py::dict f;
    f["name"] = o.name();
    f["names"] = o.names;
    f["python"] = (o.flags & jobs::kProgramOnly) ? py::object(py::none()) : py::object(py::str(o.pythonName()));
    f["keys"] = o.keys();
    f["kind"] = kindName(o.kind);
    f["unit"] = o.unit;
    f["help"] = o.help;
    f["default"] = o.default_text;
    f["python_default"] = (o.flags & jobs::kProgramOnly) ? py::object(py::none()) : pythonDefault(o);
    f["check"] = jobs::checkDescription(o.check, o.integer);
    f["range"] = o.check.kind == jobs::Check::Kind::range ? py::object(py::make_tuple(o.check.lo, o.check.hi))
                                                          : py::object(py::none());
    f["choices"] = o.check.choices;
    f["output"] = (o.flags & jobs::kOutput) != 0;
    f["required"] = (o.flags & jobs::kRequired) != 0;
    f["program_only"] = (o.flags & jobs::kProgramOnly) != 0;
    f["negated"] = (o.flags & jobs::kNegated) != 0;
    f["positional"] = o.positional();
    f["needs"] = o.needs;
    return record(f);
}

py::object simulate(py::dict a) {
    jobs::SimulateRequest r = requestOf(jobs::simulateJob(), a, {"model"});
    const std::shared_ptr<const biomech::TongueModel> m = modelArgument(a["model"], r.model);
    PythonReporter report(a["progress"]);
    auto res = std::make_unique<jobs::SimulateResult>(withoutGil([&] { return jobs::simulate(r, report, m); }));
    py::object out = py::cast(std::move(res));
    out.attr("messages") = report.messages;
    return out;
}

py::object analyze(py::dict a) {
    const jobs::AnalyzeRequest r = requestOf(jobs::analyzeJob(), a);
    PythonReporter report{py::none()};
    const jobs::AnalyzeResult res = jobs::analyze(r, report);
    py::list movements;
    for (const auto& row : res.movements) {
        const biomech::Movement& mv = row.movement;
        py::dict f;
        f["landmark"] = row.landmark;
        f["segment"] = row.segment;
        f["start_s"] = mv.start_s;
        f["end_s"] = mv.end_s;
        f["amplitude_mm"] = mv.amplitude_m * 1e3;
        f["duration_s"] = mv.duration_s();
        f["peak_speed_cm_s"] = mv.peak_speed_m_s * 1e2;
        f["peak_time_rel"] = mv.peakTimeRel();
        f["speed_peaks"] = mv.speed_peaks;
        f["c_index"] = mv.cIndex();
        movements.append(record(f));
    }
    return record(py::dict(py::arg("movements") = movements, py::arg("csv") = res.csv));
}

py::object batch(py::dict a) {
    jobs::BatchRequest r = requestOf(jobs::batchJob(), a);
    r.program = GLOSSA_PROGRAM;  // each job runs the program of this build
    PythonReporter report(a["progress"]);
    const jobs::BatchOutcome out = withoutGil([&] { return jobs::batch(r, report); });
    py::dict f;
    f["jobs"] = out.jobs;
    f["ok"] = out.ok;
    f["skipped"] = out.skipped;
    f["failed_lines"] = out.failed_lines;
    f["text"] = report.printed;  // the status lines and the summary, as the program prints them
    return record(f);
}

void bindMotion(py::module_& m) {
    py::class_<jobs::SimulateResult> c(m, "Motion", py::dynamic_attr(),
                                       "The result of glossa.simulate: .time (s), the tongue's landmarks and contours\n"
                                       "(mm), muscle and contact forces (N), .stats (IDA's counters), .csv() (the\n"
                                       "MOTION file) and .contours_csv().");
    bindTongueTracks(
        c, [](const jobs::SimulateResult& r) -> const auto& { return r.frames; });
    c.def_property_readonly("time",
                            [](const jobs::SimulateResult& r) {
                                return tongue::perFrame(r.frames, [](const auto& f) { return f.time_s; });
                            })
        .def_property_readonly("stats",
                               [](const jobs::SimulateResult& r) {
                                   py::dict d;
                                   addIntegratorCounters(d, r.stats);
                                   return d;
                               })
        .def(
            "csv", [](const jobs::SimulateResult& r) { return biomech::motionCsv(r.frames, r.surface, r.model->mesh); },
            "The landmark tracks as `glossa simulate` writes them (MOTION)")
        .def(
            "contours_csv", [](const jobs::SimulateResult& r) { return biomech::contoursCsv(r.frames, r.surface); },
            "The surface contours as `glossa simulate --contours` writes them");
}

}  // namespace

void bindJobs(py::module_& m) {
    m.def(
        "options",
        [](const std::string& job) {
            const jobs::JobInfo* info = jobs::findJob(job);
            if (!info) throw py::value_error("no job '" + job + "'");
            py::list rows;
            for (const jobs::OptionInfo& o : info->options) rows.append(optionRecord(o));
            return rows;
        },
        py::arg("job"),
        "The option table of a job (`glossa JOB --help`): one namespace per option — name, python (the\n"
        "keyword), keys (batch's), kind, unit, help, default (as --help shows it), python_default, check,\n"
        "range, choices, output (names a file the job writes), required, program_only, negated, positional.");
    m.attr("jobs") = [] {
        std::vector<std::string> names;
        for (const jobs::JobInfo& j : jobs::allJobs()) names.push_back(j.name);
        return names;
    }();
    bindMotion(m);
    defineJob(m, jobs::describe(jobs::simulateJob()), {"commands"}, {{"progress", py::none()}}, simulate,
              "The FEM tongue under λ motor commands (a COMMANDS CSV), as `glossa simulate`: a glossa.Motion\n"
              "(output=, contours= write the files the program writes).");
    defineJob(m, jobs::describe(jobs::analyzeJob()), {"motion"}, {}, analyze,
              "Movement kinematics of landmark tracks, as `glossa analyze`: a namespace with .movements (one\n"
              "namespace per movement: landmark, segment, start_s, end_s, amplitude_mm, duration_s,\n"
              "peak_speed_cm_s, peak_time_rel, speed_peaks, c_index) and .csv (the program's output).");
    defineJob(
        m, jobs::describe(jobs::plotJob()), {}, {},
        [](py::dict a) -> py::object {
            const jobs::PlotRequest r = requestOf(jobs::plotJob(), a);
            return py::str(withoutGil([&] { return jobs::plot(r); }));
        },
        "A figure, as `glossa plot`: the SVG text (written to output=, and as PNG to png=, when named).");
    defineJob(m, jobs::describe(jobs::batchJob()), {"job_file"}, {{"progress", py::none()}}, batch,
              "Many jobs from a JSON-lines job file, as `glossa batch` (each job a `glossa` process of this\n"
              "build): a namespace with jobs, ok, skipped, failed_lines and text (the status lines).");
}

}  // namespace glossa::python
