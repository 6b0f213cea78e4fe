// What the binding files of the Python module share: the GIL and Ctrl-C around long calls,
// numpy arrays of the libraries' vectors, and the Python-side values (areas, sounds, models)
// converted to the libraries' types through the libraries' own readers and checks.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/Waveform.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/scores/PhonemeTargets.h"

namespace glossa::python {

namespace py = pybind11;

// Thrown from a progress callback when a signal handler raised (Ctrl-C: KeyboardInterrupt): it
// unwinds the C++ call, and withoutGil() turns it back into the pending Python exception.
struct Interrupted {};

// Runs f() with the GIL released (other Python threads go on), so that a long render or fit
// does not freeze the interpreter; f's progress callbacks call pollSignals().
template <class F>
auto withoutGil(F&& f) {
    try {
        py::gil_scoped_release release;
        return f();
    } catch (const Interrupted&) { throw py::error_already_set(); }
}

// The progress callback of a long call, run without the GIL: takes it, runs Python's signal
// handlers (Ctrl-C) and the user's callback(stage, fraction) if any, and throws Interrupted when
// either raised (the exception stays pending for withoutGil()).
struct PythonProgress {
    py::object callback;  // None: signals only
    void operator()(const char* stage, double fraction) const {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) throw Interrupted{};
        if (callback.is_none()) return;
        try {
            callback(stage, fraction);
        } catch (py::error_already_set& e) {
            e.restore();
            throw Interrupted{};
        }
    }
};

// A numpy view of a vector owned by `owner` (no copy; the array keeps the owner alive).
inline py::array_t<double> view(const std::vector<double>& v, py::handle owner) {
    return py::array_t<double>({static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(double))},
                               v.data(), owner);
}
inline py::array_t<double> copyOf(const std::vector<double>& v) {
    return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// A path given as str or os.PathLike, or "" when `obj` is neither.
std::string pathOf(py::handle obj);

// An area-function sequence from an AreaFunctionSequence, an AreaFunction (one frame at 0 s), a
// file path, or an array of rows (length_cm, area_cm2) or (time_s, length_cm, area_cm2) like
// the file's; problems are InputErrors "NAME:ROW: …" (ROW counted from 1).
acoustics::AreaFunctionSequence areaSequenceOf(py::handle obj, const std::string& name);
// The same for a single shape.
acoustics::AreaFunction areaFunctionOf(py::handle obj, const std::string& name);

// The tongue model: a glossa.TongueModel, a path, or None (the shipped model).
std::shared_ptr<biomech::TongueModel> modelOf(py::handle obj);
// The target table: a path or None (the shipped table).
scores::TargetTable targetsOf(py::handle obj);

// Registration of each file's functions and classes on the module.
void bindAcoustics(py::module_& m);
void bindSound(py::module_& m);
void bindRender(py::module_& m);
void bindModel(py::module_& m);
void bindFit(py::module_& m);

}  // namespace glossa::python
