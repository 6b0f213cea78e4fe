// glossa.model and glossa.TongueModel (`glossa model`): the tongue model's geometry at rest, mm.
#include "Python_jobs.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/jobs/Model.h"

namespace glossa::python {

namespace {

constexpr double kMm = 1e3;  // m → mm

// Points of a polyline as (n × 2) mm.
py::array_t<double> polyline_mm(const std::vector<Eigen::Vector2d>& points) {
    py::array_t<double> out({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(2)});
    auto o = out.mutable_unchecked<2>();
    for (size_t i = 0; i < points.size(); ++i) {
        o(i, 0) = points[i].x() * kMm;
        o(i, 1) = points[i].y() * kMm;
    }
    return out;
}

py::dict walls_mm(const std::vector<biomech::Wall>& walls) {
    py::dict out;
    for (const auto& w : walls) out[py::str(w.name)] = polyline_mm(w.points_m);
    return out;
}

}  // namespace

void bindModel(py::module_& m) {
    using biomech::TongueModel;
    py::class_<TongueModel, std::shared_ptr<TongueModel>>(
        m, "TongueModel", py::dynamic_attr(),
        "The 2D tongue model at rest (mm): .nodes_mm, .quads (node indices), .muscles, .max_force_n,\n"
        ".fibers_mm (each muscle's macrofibres), .walls_mm (contact surfaces), .outlines_mm, .landmarks_mm,\n"
        ".fixed_nodes, .hyoid_nodes, .surface (contour node indices root -> tip), .surface_landmarks; from\n"
        "glossa.model() also .summary (what `glossa model` prints) and .modes (with modes=True).")
        .def_property_readonly("nodes_mm", [](const TongueModel& t) { return polyline_mm(t.mesh.nodes_m); })
        .def_property_readonly("quads", [](const TongueModel& t) { return t.mesh.quads; })
        .def_property_readonly("thickness_mm", [](const TongueModel& t) { return t.mesh.thickness_m * kMm; })
        .def_readonly("fixed_nodes", &TongueModel::fixed_nodes)
        .def_readonly("hyoid_nodes", &TongueModel::hyoid_nodes)
        .def_property_readonly("muscles",
                               [](const TongueModel& t) {
                                   std::vector<std::string> names;
                                   for (const auto& mu : t.muscles) names.push_back(mu.name);
                                   return names;
                               })
        .def_property_readonly("max_force_n",
                               [](const TongueModel& t) {
                                   py::dict d;
                                   for (const auto& mu : t.muscles) d[py::str(mu.name)] = mu.max_force_n;
                                   return d;
                               })
        .def_property_readonly("fibers_mm",
                               [](const TongueModel& t) {
                                   py::dict d;
                                   for (const auto& mu : t.muscles) {
                                       py::list fibers;
                                       for (const auto& f : mu.fibers) {
                                           std::vector<Eigen::Vector2d> p;
                                           for (const auto& q : f.points) p.push_back(t.position(q, t.mesh.nodes_m));
                                           fibers.append(polyline_mm(p));
                                       }
                                       d[py::str(mu.name)] = fibers;
                                   }
                                   return d;
                               })
        .def_property_readonly("walls_mm", [](const TongueModel& t) { return walls_mm(t.walls); })
        .def_property_readonly("outlines_mm", [](const TongueModel& t) { return walls_mm(t.outlines); })
        .def_property_readonly("landmarks_mm",
                               [](const TongueModel& t) {
                                   py::dict d;
                                   for (const auto& [name, p] : t.landmarks)
                                       d[py::str(name)] = py::make_tuple(p.x() * kMm, p.y() * kMm);
                                   return d;
                               })
        .def_property_readonly("surface",
                               [](const TongueModel& t) { return biomech::findTongueSurface(t.mesh).contour; })
        .def_property_readonly("surface_landmarks", [](const TongueModel& t) {
            const biomech::TongueSurface s = biomech::findTongueSurface(t.mesh);
            py::dict d;
            for (size_t i = 0; i < s.landmarks.size(); ++i)
                d[biomech::TongueSurface::kLandmarkNames[i]] = s.landmarks[i];
            return d;
        });
    defineJob(
        m, jobs::describe(jobs::modelJob()), {"path"}, {{"progress", py::none()}},
        [](py::dict a) -> py::object {
            const jobs::ModelRequest r = requestOf(jobs::modelJob(), a);
            PythonReporter report(a["progress"]);
            const jobs::ModelResult res = withoutGil([&] { return jobs::model(r, report); });
            py::object out = py::cast(std::const_pointer_cast<TongueModel>(res.model));
            out.attr("summary") = res.summary;
            py::object modes = py::none();
            if (r.modes) {
                std::vector<double> f, zeta;
                for (const auto& mode : res.modes) {
                    f.push_back(mode.frequency_hz);
                    zeta.push_back(mode.damping_ratio);
                }
                modes = record(py::dict(py::arg("frequency_hz") = copyOf(f), py::arg("damping_ratio") = copyOf(zeta),
                                        py::arg("csv") = res.modes_csv));
            }
            out.attr("modes") = modes;
            return out;
        },
        "The tongue model (glossa's own, or the file `path`), its geometry at rest; `glossa model`. With\n"
        "modes=True also the linearised tongue's modes at the held posture of `posture` (.modes:\n"
        "frequency_hz, damping_ratio arrays and the program's csv); svg= and output= write the drawing and\n"
        "the modes' CSV.");
}

}  // namespace glossa::python
