// The tongue's tracks of a job's result as numpy arrays (render, simulate): landmarks and
// contours in mm, muscle and contact forces in N, one row per frame.
#pragma once
#include <string>
#include <vector>

#include "Python_common.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/biomech/TongueSurface.h"

namespace glossa::python {

namespace tongue {
constexpr double kMm = 1e3;  // m → mm
// (frames × n × 2) positions in mm of the given nodes.
inline py::array_t<double> nodePositions_mm(const std::vector<biomech::TongueFrame>& frames,
                                            const std::vector<int>& nodes) {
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

}  // namespace tongue

// SUNDIALS IDA's counters of a run, as `--stats` prints them.
inline void addIntegratorCounters(py::dict& d, const biomech::SimulationStats& t) {
    d["steps"] = t.steps;
    d["residual_evaluations"] = t.residual_evaluations;
    d["jacobian_evaluations"] = t.jacobian_evaluations;
    d["linear_setups"] = t.linear_setups;
    d["nonlinear_iterations"] = t.nonlinear_iterations;
    d["error_test_failures"] = t.error_test_failures;
    d["convergence_failures"] = t.convergence_failures;
}

// The tongue's tracks of a result with .model, .surface and frames (framesOf(result)): landmarks
// and contours (mm), muscle and contact forces (N).
template <class T, class Frames>
void bindTongueTracks(py::class_<T>& c, Frames framesOf) {
    c.def_property_readonly("landmarks_mm",
                            [framesOf](const T& r) {
                                py::dict out;
                                for (size_t i = 0; i < r.surface.landmarks.size(); ++i) {
                                    py::array_t<double> xy =
                                        tongue::nodePositions_mm(framesOf(r), {r.surface.landmarks[i]});
                                    out[biomech::TongueSurface::kLandmarkNames[i]] = xy.attr("reshape")(xy.shape(0), 2);
                                }
                                return out;
                            })
        .def_property_readonly(
            "contours_mm", [framesOf](const T& r) { return tongue::nodePositions_mm(framesOf(r), r.surface.contour); })
        .def_property_readonly("muscles",
                               [](const T& r) {
                                   std::vector<std::string> names;
                                   for (const auto& mu : r.model->muscles) names.push_back(mu.name);
                                   return names;
                               })
        .def_property_readonly(
            "forces_n",
            [framesOf](const T& r) {
                const auto& fr = framesOf(r);
                const size_t nm = r.model->muscles.size();
                py::array_t<double> out({static_cast<py::ssize_t>(fr.size()), static_cast<py::ssize_t>(nm)});
                auto o = out.mutable_unchecked<2>();
                for (size_t f = 0; f < fr.size(); ++f)
                    for (size_t k = 0; k < nm; ++k)
                        o(f, k) = k < fr[f].muscle_force_n.size() ? fr[f].muscle_force_n[k] : 0.0;
                return out;
            })
        .def_property_readonly("contact_force_n",
                               [framesOf](const T& r) {
                                   return tongue::perFrame(framesOf(r),
                                                           [](const auto& f) { return f.contact_force_n; });
                               })
        .def_property_readonly("penetration_mm", [framesOf](const T& r) {
            return tongue::perFrame(framesOf(r), [](const auto& f) { return f.penetration_m * tongue::kMm; });
        });
}

}  // namespace glossa::python
