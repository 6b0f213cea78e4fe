// The Python module `glossa`: the library's jobs with numpy arrays in and out (docs/python.md).
// Errors carry the program's one-line messages: a file that cannot be opened is an OSError, any
// other bad input (FILE:LINE: problem) a ValueError, a failed simulation glossa.SimulationError.
#include <pybind11/pybind11.h>

#include "Python_jobs.h"
#include "glossa/InputError.h"

namespace glossa::python {

std::string pathOf(py::handle obj) {
    if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
    if (py::hasattr(obj, "__fspath__")) {
        py::object p = obj.attr("__fspath__")();
        if (py::isinstance<py::str>(p)) return p.cast<std::string>();
    }
    return "";
}

std::shared_ptr<biomech::TongueModel> modelOf(py::handle obj) {
    if (py::isinstance<biomech::TongueModel>(obj)) return obj.cast<std::shared_ptr<biomech::TongueModel>>();
    const std::string path = obj.is_none() ? biomech::defaultTongueModelPath() : pathOf(obj);
    if (path.empty()) throw py::type_error("model: expected a glossa.TongueModel, a path or None");
    return std::make_shared<biomech::TongueModel>(biomech::readTongueModel(path));
}

scores::TargetTable targetsOf(py::handle obj) {
    const std::string path = obj.is_none() ? scores::defaultTargetTablePath() : pathOf(obj);
    if (path.empty()) throw py::type_error("targets: expected a path or None");
    return scores::readTargetTable(path);
}

}  // namespace glossa::python

PYBIND11_MODULE(glossa, m) {
    namespace gp = glossa::python;
    namespace py = pybind11;
    m.doc() =
        "glossa: articulatory speech synthesis (FEM tongue -> area function -> Kelly-Lochbaum sound).\n\n"
        "Area functions -> exact formants, spectra and sound (transfer, spectrum, tube); Praat-compatible\n"
        "formant tracking of arrays (formants); phoneme scores -> speech with every intermediate (render);\n"
        "the tongue model's geometry (model); fits of phoneme targets (fit) and regression suites (check).\n"
        "Units: Hz, s, Pa (sound at 1 m); geometry in mm and areas in cm2 as in glossa's files.\n"
        "Errors: OSError (a file cannot be opened), ValueError (bad input, 'FILE:LINE: problem' as the\n"
        "glossa program prints it), glossa.SimulationError (the simulation failed, time named).\n"
        "Long calls release the GIL and stop on Ctrl-C (KeyboardInterrupt).";
    m.attr("__version__") = GLOSSA_VERSION;
    py::exception<glossa::SimulationError> simulation_error(m, "SimulationError", PyExc_RuntimeError);
    simulation_error.doc() = "The tongue or the waveguide failed; the message names the time (exit 3 of glossa).";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const glossa::FileAccessError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        } catch (const glossa::InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const glossa::SimulationError& e) {
            PyErr_SetString(py::module_::import("glossa").attr("SimulationError").ptr(), e.what());
        }
    });
    gp::bindAcoustics(m);
    gp::bindSound(m);
    gp::bindModel(m);
    gp::bindRender(m);
    gp::bindFit(m);
    gp::bindJobs(m);
}
