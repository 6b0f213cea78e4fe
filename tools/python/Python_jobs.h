// The Python side of the jobs' tables: every glossa.JOB(…) takes the options of `glossa JOB` as
// keyword arguments, made from the job's table (tools/jobs) — the long name with '_' for '-' —
// and checks them with the table's own checks (ValueError with the program's line):
//   - a file the job writes is written only when named (default None);
//   - None for the model and the target table is glossa's own; an option without a default, or
//     whose default is an empty text, is None when not given;
//   - a flag --no-X is X=True (lips);
//   - the program's own options (--progress: its progress lines) are not arguments; a call's
//     progress(stage, fraction) callable is.
// The arguments a call had before the tables keep their positions; the others are keyword-only.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "Python_common.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"

namespace glossa::python {

// A parameter of the Python call that is no row of the table (pitch=, progress=, fs=), or a row
// whose Python default differs (render's formants=True: computed, and written when a path).
struct Extra {
    std::string name;
    py::object default_value;
};

// Defines glossa.NAME with the job's signature. `positional`: the parameters, in order, that take
// positions; `core(arguments)` gets every parameter's value (a dict, defaults applied).
void defineJob(py::module_& m, const jobs::JobInfo& job, const std::vector<std::string>& positional,
               const std::vector<Extra>& extras, const std::function<py::object(py::dict)>& core, const char* doc);

// The Python default of a row (see above).
py::object pythonDefault(const jobs::OptionInfo& o);

// The value given for a number row, converted and checked as the program checks it.
double numberArgument(const jobs::OptionInfo& o, py::handle value);
// A text row's value: str or os.PathLike, checked (choices).
std::string textArgument(const jobs::OptionInfo& o, py::handle value);

// The request from the arguments, row by row (the rows named in `custom` are the caller's: an
// argument that may be an object rather than a path).
template <class R>
R requestOf(const jobs::Job<R>& job, const py::dict& args, const std::set<std::string>& custom = {}) {
    R r;
    for (const jobs::Option<R>& o : job.options) {
        const jobs::OptionInfo info = jobs::describe(o);
        if ((info.flags & jobs::kProgramOnly) || custom.count(info.pythonName())) continue;
        const py::handle v = args[py::str(info.pythonName())];
        std::visit(jobs::detail::Overloaded{
                       [&](bool R::*m) {
                           if (v.is_none()) return;
                           const bool b = v.cast<bool>();
                           r.*m = (info.flags & jobs::kNegated) ? !b : b;
                       },
                       [&](double R::*m) {
                           if (!v.is_none()) r.*m = numberArgument(info, v);
                       },
                       [&](int R::*m) {
                           if (!v.is_none()) r.*m = static_cast<int>(numberArgument(info, v));
                       },
                       [&](uint64_t R::*m) {
                           if (!v.is_none()) r.*m = v.cast<uint64_t>();
                       },
                       [&](std::optional<double> R::*m) {
                           if (!v.is_none()) r.*m = numberArgument(info, v);
                       },
                       [&](std::optional<int> R::*m) {
                           if (!v.is_none()) r.*m = static_cast<int>(numberArgument(info, v));
                       },
                       [&](std::string R::*m) {
                           if (!v.is_none())
                               r.*m = textArgument(info, v);
                           else if (info.flags & jobs::kOutput)
                               r.*m = "";  // written only when named
                       },
                       [&](std::vector<std::string> R::*m) {
                           if (v.is_none()) return;
                           if (py::isinstance<py::str>(v) || !pathOf(v).empty())
                               r.*m = {textArgument(info, v)};
                           else
                               for (py::handle x : v) (r.*m).push_back(textArgument(info, x));
                       },
                       [&](biomech::ContactSurface R::*m) {
                           if (!v.is_none()) r.*m = jobs::contactSurfaceOf(textArgument(info, v));
                       },
                   },
                   o.field);
    }
    jobs::validate(job, r);  // what only the whole request shows (an option's need of another)
    return r;
}

// A job's reporter in Python: progress to the caller's callable (and Ctrl-C looked at there),
// the job's printed text and messages kept.
struct PythonReporter : jobs::Reporter {
    explicit PythonReporter(py::object callback) : report{std::move(callback)} {}
    void progress(const char* stage, double fraction, const std::string&) override { report(stage, fraction); }
    void print(const std::string& text) override { printed += text; }
    void message(const std::string& line) override { messages.push_back(line); }
    PythonProgress report;
    std::string printed;
    std::vector<std::string> messages;
};

// A job's model= argument: a glossa.TongueModel (returned; the job uses it), a path (into
// `path`, which the job reads), or None (the job reads the shipped model, `path`'s default).
std::shared_ptr<const biomech::TongueModel> modelArgument(py::handle model, std::string& path);

// A types.SimpleNamespace of the fields.
py::object record(py::dict fields);

void bindJobs(py::module_& m);  // glossa.options(JOB), glossa.simulate, analyze, plot, batch

}  // namespace glossa::python
