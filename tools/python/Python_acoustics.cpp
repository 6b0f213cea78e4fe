// glossa.AreaFunction, AreaFunctionSequence and Formants, and the jobs on area functions:
// transfer and spectrum (`glossa transfer`).
#include <cmath>

#include "Python_jobs.h"
#include "glossa/CsvTable.h"
#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"
#include "glossa/jobs/Transfer.h"

namespace glossa::python {

namespace {

using namespace acoustics;
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr double kCm = 1e-2, kCm2 = 1e-4;

// Columns as a CsvTable, row i at "line" i + 1, so that AreaFunction_io checks them as a file.
CsvTable tableOf(const std::vector<std::string>& names, const std::vector<Doubles>& columns, const std::string& name) {
    CsvTable t;
    t.file = name;
    t.columns = names;
    const py::ssize_t n = columns[0].size();
    for (size_t j = 0; j < columns.size(); ++j)
        if (columns[j].ndim() != 1 || columns[j].size() != n)
            throw InputError(name, 0, "'" + names[j] + "' must be a 1-D array as long as '" + names[0] + "'");
    for (py::ssize_t i = 0; i < n; ++i) {
        std::vector<double> row;
        for (size_t j = 0; j < columns.size(); ++j) {
            const double v = columns[j].at(i);
            if (!std::isfinite(v))
                throw InputError(name, static_cast<int>(i + 1), "the value in column '" + names[j] + "' is not finite");
            row.push_back(v);
        }
        t.rows.push_back(std::move(row));
        t.row_lines.push_back(static_cast<int>(i + 1));
    }
    return t;
}

// Rows (n, 2) = length_cm, area_cm2 or (n, 3) = time_s, length_cm, area_cm2.
AreaFunctionSequence sequenceOfRows(const Doubles& a, const std::string& name) {
    if (a.ndim() != 2 || (a.shape(1) != 2 && a.shape(1) != 3))
        throw InputError(name, 0, "expected rows (length_cm, area_cm2) or (time_s, length_cm, area_cm2)");
    std::vector<std::string> names = {"length_cm", "area_cm2"};
    if (a.shape(1) == 3) names.insert(names.begin(), "time_s");
    std::vector<Doubles> columns;
    for (py::ssize_t j = 0; j < a.shape(1); ++j) {
        std::vector<double> c(a.shape(0));
        for (py::ssize_t i = 0; i < a.shape(0); ++i) c[i] = a.at(i, j);
        columns.push_back(Doubles(static_cast<py::ssize_t>(c.size()), c.data()));
    }
    return areaFunctionSequence(tableOf(names, columns, name));
}

// Exact formants of one shape, as arrays.
struct Formants {
    std::vector<double> f, b;
    std::string csv;  // `glossa transfer`'s output
};

}  // namespace

acoustics::AreaFunctionSequence areaSequenceOf(py::handle obj, const std::string& name) {
    if (py::isinstance<AreaFunctionSequence>(obj)) return obj.cast<AreaFunctionSequence>();
    if (py::isinstance<AreaFunction>(obj)) return AreaFunctionSequence{{0.0}, {obj.cast<AreaFunction>()}};
    if (const std::string path = pathOf(obj); !path.empty()) return readAreaFunctionFile(path);
    if (!py::isinstance<py::array>(obj) && !py::isinstance<py::sequence>(obj))
        throw py::type_error(name + ": expected an AreaFunction, an AreaFunctionSequence, a path or rows");
    return sequenceOfRows(py::cast<Doubles>(obj), name);
}

acoustics::AreaFunction areaFunctionOf(py::handle obj, const std::string& name) {
    if (py::isinstance<AreaFunction>(obj)) return obj.cast<AreaFunction>();
    if (const std::string path = pathOf(obj); !path.empty()) return readAreaFunction(path);
    AreaFunctionSequence seq = areaSequenceOf(obj, name);
    if (seq.frames.size() != 1)
        throw InputError(
            name, 0,
            "expected a single area function, found a sequence of " + std::to_string(seq.frames.size()) + " frames");
    return seq.frames[0];
}

namespace {
// cm and cm² of a shape, as its file has them (formatAreaFunction's conversion).
py::array_t<double> scaled(const std::vector<double>& v, double unit) {
    py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) out.mutable_at(i) = v[i] / unit;
    return out;
}

void bindAreaFunctions(py::module_& m) {
    py::class_<AreaFunction>(m, "AreaFunction",
                             "A vocal-tract shape: sections from the glottis to the lips, each a length and an area.\n"
                             "AreaFunction(length_cm, area_cm2) checks them as glossa's CSV reader does (errors\n"
                             "'AreaFunction:ROW: problem', ROW from 1); AreaFunction.read(path) reads a CSV.")
        .def(py::init([](const Doubles& length_cm, const Doubles& area_cm2) {
                 const std::string name = "AreaFunction";
                 AreaFunctionSequence seq =
                     areaFunctionSequence(tableOf({"length_cm", "area_cm2"}, {length_cm, area_cm2}, name));
                 return seq.frames[0];
             }),
             py::arg("length_cm"), py::arg("area_cm2"))
        .def_static("read", &readAreaFunction, py::arg("path"), "Reads a CSV length_cm,area_cm2 (one shape).")
        .def_property_readonly("length_cm", [](const AreaFunction& a) { return scaled(a.length_m, kCm); })
        .def_property_readonly("area_cm2", [](const AreaFunction& a) { return scaled(a.area_m2, kCm2); })
        .def_property_readonly("length_m",
                               [](py::object self) { return view(self.cast<AreaFunction&>().length_m, self); })
        .def_property_readonly("area_m2",
                               [](py::object self) { return view(self.cast<AreaFunction&>().area_m2, self); })
        .def_property_readonly("total_length_cm", [](const AreaFunction& a) { return a.totalLength_m() / kCm; })
        .def("csv", &formatAreaFunction, "The shape as glossa's CSV (length_cm,area_cm2).")
        .def("__len__", &AreaFunction::sections)
        .def("__repr__", [](const AreaFunction& a) {
            return "glossa.AreaFunction(" + std::to_string(a.sections()) + " sections, " +
                   std::to_string(a.totalLength_m() / kCm) + " cm)";
        });
    py::class_<AreaFunctionSequence>(m, "AreaFunctionSequence",
                                     "Shapes at increasing times (interpolated in between by the waveguide).\n"
                                     "AreaFunctionSequence(rows): rows (time_s, length_cm, area_cm2) as in the CSV,\n"
                                     "rows of equal time forming a frame; .read(path) reads either CSV format.")
        .def(py::init([](const Doubles& rows) { return sequenceOfRows(rows, "AreaFunctionSequence"); }),
             py::arg("rows"))
        .def_static("read", &readAreaFunctionFile, py::arg("path"))
        .def_property_readonly("time",
                               [](py::object self) { return view(self.cast<AreaFunctionSequence&>().time_s, self); })
        .def_property_readonly("frames",
                               [](py::object self) {
                                   py::list out;
                                   for (const AreaFunction& f : self.cast<AreaFunctionSequence&>().frames)
                                       out.append(py::cast(&f, py::return_value_policy::reference_internal, self));
                                   return out;
                               })
        .def("csv", &formatAreaFunctionSequence, "The sequence as glossa's CSV (time_s,length_cm,area_cm2).")
        .def("__len__", [](const AreaFunctionSequence& s) { return s.frames.size(); })
        .def("__repr__", [](const AreaFunctionSequence& s) {
            return "glossa.AreaFunctionSequence(" + std::to_string(s.frames.size()) + " frames)";
        });
}

}  // namespace

void bindAcoustics(py::module_& m) {
    bindAreaFunctions(m);
    py::class_<Formants>(m, "Formants", "Exact formants of an area function: .f and .b (Hz), increasing frequency.")
        .def_property_readonly("f", [](py::object self) { return view(self.cast<Formants&>().f, self); })
        .def_property_readonly("b", [](py::object self) { return view(self.cast<Formants&>().b, self); })
        .def(
            "csv", [](const Formants& x) { return x.csv; },
            "formant,frequency_hz,bandwidth_hz, one row per formant asked for, as `glossa transfer` prints it")
        .def("__len__", [](const Formants& x) { return x.f.size(); })
        .def("__repr__", [](const Formants& x) {
            std::string s = "glossa.Formants(f=[";
            for (size_t i = 0; i < x.f.size(); ++i) s += (i ? ", " : "") + std::to_string(std::lround(x.f[i]));
            return s + "] Hz)";
        });
    defineJob(
        m, jobs::describe(jobs::transferJob()), {"areas", "lossless", "max_formants"}, {{"max_formants", py::int_(5)}},
        [](py::dict a) -> py::object {
            jobs::TransferRequest r = requestOf(jobs::transferJob(), a, {"areas"});
            r.max_formants = a["max_formants"].cast<int>();
            const py::handle areas = a["areas"];
            r.areas = pathOf(areas);
            const AreaFunction af = areaFunctionOf(areas, "areas");
            const jobs::TransferResult res =
                withoutGil([&] { return jobs::transfer(r, af, r.areas.empty() ? "areas" : r.areas); });
            Formants out;
            for (const Formant& x : res.formants) {
                out.f.push_back(x.frequency_hz);
                out.b.push_back(x.bandwidth_hz);
            }
            out.csv = res.csv;
            return py::cast(std::move(out));
        },
        "Exact formants and bandwidths (Hz) of an area function: the complex poles of U_lips/U_glottis with\n"
        "viscous, thermal and wall losses, lip radiation and glottal resistance (lossless=True: the hard-walled\n"
        "tube, p = 0 at the lips); `glossa transfer`. areas: a glossa.AreaFunction, a CSV path, or rows\n"
        "(length_cm, area_cm2), glottis first. spectrum=PATH also writes |U_lips/U_glottis| (fmax, df in Hz).\n"
        "Returns glossa.Formants (.f, .b; only the formants below 7 kHz; .csv() as the program prints it).");
    m.def(
        "spectrum",
        [](py::object areas, const Doubles& frequency_hz, bool lossless) {
            const AreaFunction af = areaFunctionOf(areas, "areas");
            const std::vector<double> f(frequency_hz.data(), frequency_hz.data() + frequency_hz.size());
            const TractAcoustics ac = lossless ? TractAcoustics::lossless() : TractAcoustics{};
            const std::vector<double> db = withoutGil([&] { return transferMagnitude_db(af, ac, f); });
            return copyOf(db);
        },
        py::arg("areas"), py::arg("frequency_hz"), py::arg("lossless") = false,
        "|U_lips/U_glottis| in dB at the given frequencies (Hz); `glossa transfer --spectrum`.");
}

}  // namespace glossa::python
