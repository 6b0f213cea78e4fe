#include "glossa/biomech/TongueModel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "glossa/CsvTable.h"
#include "glossa/DataFiles.h"
#include "glossa/InputError.h"

namespace glossa::biomech {

using nlohmann::json;

Eigen::Vector2d TongueModel::position(const FiberPoint& p, const std::vector<Eigen::Vector2d>& x) const {
    switch (p.kind) {
        case FiberPoint::Kind::node:
            return x[p.node];
        case FiberPoint::Kind::fixed:
            return p.fixed_m;
        case FiberPoint::Kind::embedded:
            break;
    }
    const auto& q = mesh.quads[p.element];
    const auto N = bilinearShape(p.xi, p.eta);
    Eigen::Vector2d r = Eigen::Vector2d::Zero();
    for (int a = 0; a < 4; ++a) r += N[a] * x[q[a]];
    return r;
}

double TongueModel::fiberLength(const Fiber& f, const std::vector<Eigen::Vector2d>& x) const {
    double l = 0;
    for (size_t i = 1; i < f.points.size(); ++i) l += (position(f.points[i], x) - position(f.points[i - 1], x)).norm();
    return l;
}

const Muscle* TongueModel::muscle(const std::string& name) const {
    for (const auto& m : muscles)
        if (m.name == name) return &m;
    return nullptr;
}

std::string defaultTongueModelPath() { return findDataFile("tongue2d.json", GLOSSA_BIOMECH_DATA_DIR); }

namespace {

// Line of a byte offset, for messages about a JSON document.
int lineOf(const std::string& text, size_t offset) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min(offset, text.size()), '\n'));
}

Eigen::Vector2d point(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

// An index into `count` nodes or elements: an integer in [0, count). Checked before conversion:
// nlohmann's get<int> of 1e111 or 2^40 is a C++ out-of-range conversion, not an exception.
int indexIn(const json& j, int count, const std::string& what) {
    if (!j.is_number_integer()) throw std::invalid_argument(what + " must be an integer index");
    const std::int64_t v = j.is_number_unsigned() && j.get<std::uint64_t>() > INT64_MAX ? -1 : j.get<std::int64_t>();
    if (v < 0 || v >= count) throw std::out_of_range(what + " out of range");
    return static_cast<int>(v);
}

std::vector<int> indicesIn(const json& j, int count, const std::string& what) {
    if (!j.is_array()) throw std::invalid_argument(what + " must be an array of indices");
    std::vector<int> out;
    for (const auto& e : j) out.push_back(indexIn(e, count, what));
    return out;
}

FiberPoint fiberPoint(const json& j, int nodes, int elements) {
    FiberPoint p;
    if (j.contains("node")) {
        p.node = indexIn(j.at("node"), nodes, "fibre node");
    } else if (j.contains("element")) {
        p.kind = FiberPoint::Kind::embedded;
        p.element = indexIn(j.at("element"), elements, "fibre element");
        p.xi = j.at("xi").get<double>();
        p.eta = j.at("eta").get<double>();
        if (std::abs(p.xi) > 1 + 1e-9 || std::abs(p.eta) > 1 + 1e-9)
            throw std::out_of_range("embedded fibre point outside its element");
    } else {
        p.kind = FiberPoint::Kind::fixed;
        p.fixed_m = point(j.at("fixed"));
    }
    return p;
}

const std::vector<Eigen::Vector2d>& named(const std::vector<Wall>& walls, const std::string& name) {
    for (const auto& w : walls)
        if (w.name == name) {
            if (w.points_m.empty()) throw std::invalid_argument("the outline '" + name + "' has no points");
            return w.points_m;
        }
    throw std::invalid_argument("the area function needs the outline or wall '" + name + "'");
}

// The speaker's anatomy for the area function: the lips, Maeda's grid and laws, and the outlines
// around the tongue, found once here by their names in the file.
void readAnatomy(const json& j, TongueModel& m) {
    SpeakerAnatomy& a = m.anatomy;
    if (j.contains("lips")) {
        const json& lj = j.at("lips");
        a.lips.length_m = lj.value("length_m", a.lips.length_m);
        a.lips.opening_height_m = lj.value("opening_height_m", a.lips.opening_height_m);
        a.lips.opening_width_m = lj.value("opening_width_m", a.lips.opening_width_m);
    }
    if (!j.contains("area_function")) return;  // a tongue without a tract (tests, simulate)
    const json& aj = j.at("area_function");
    a.grid.area_scale = aj.value("area_scale", 1.0);
    const auto plane = [](const json& p) {
        const Eigen::Vector2d v = point(p);
        return Point2{v.x(), v.y()};
    };
    for (const auto& gj : aj.at("grid"))
        a.grid.lines.push_back(
            {plane(gj.at("inner")), plane(gj.at("outer")), gj.at("alpha").get<double>(), gj.at("beta").get<double>()});
    if (aj.contains("larynx")) {
        const json& lj = aj.at("larynx");
        a.grid.larynx_length_m = lj.at("length_m").get<double>();
        a.grid.larynx_alpha = lj.at("alpha").get<double>();
        a.grid.larynx_beta = lj.at("beta").get<double>();
    }
    const auto& larynx = named(m.outlines, "larynx");  // front → rear: the glottis
    a.glottis_front_m = larynx.front();
    a.glottis_rear_m = larynx.back();
    a.laryngopharynx_m = named(m.outlines, "anterior_laryngopharynx");     // top → larynx front
    a.upper_wall_m = named(m.walls, "incisor_palate_velum_pharynx");       // incisor → pharynx
    a.lower_incisor_tip_m = named(m.walls, "lower_incisor_floor").back();  // floor → incisor tip
}

TongueModel fromJson(const json& j) {
    if (j.at("format").get<std::string>() != "glossa-tongue-2d")
        throw std::invalid_argument("not a glossa-tongue-2d file");
    TongueModel m;
    for (const auto& n : j.at("nodes")) m.mesh.nodes_m.push_back(point(n));
    const int nn = m.mesh.nodeCount();
    for (const auto& e : j.at("elements")) {
        std::array<int, 4> q{};
        if (!e.is_array() || e.size() != 4) throw std::invalid_argument("an element must list 4 nodes");
        for (int a = 0; a < 4; ++a) q[a] = indexIn(e.at(a), nn, "element node");
        m.mesh.quads.push_back(q);
    }
    const int ne = m.mesh.elementCount();
    m.fixed_nodes = indicesIn(j.at("fixed_nodes"), nn, "fixed node");
    m.hyoid_nodes = indicesIn(j.at("hyoid_nodes"), nn, "hyoid node");
    for (const auto& mj : j.at("muscles")) {
        Muscle mu;
        mu.name = mj.at("name").get<std::string>();
        mu.max_force_n = mj.at("max_force_n").get<double>();
        mu.elements = indicesIn(mj.at("elements"), ne, "muscle element");
        for (const auto& fj : mj.at("fibers")) {
            Fiber f;
            for (const auto& pj : fj) f.points.push_back(fiberPoint(pj, nn, ne));
            if (f.points.size() < 2) throw std::invalid_argument("a fibre needs two points");
            mu.fibers.push_back(std::move(f));
        }
        m.muscles.push_back(std::move(mu));
    }
    if (j.contains("thickness_m")) m.mesh.thickness_m = j.at("thickness_m").get<double>();
    if (j.contains("hyoid_stiffness_n_m")) m.hyoid_stiffness_n_m = j.at("hyoid_stiffness_n_m").get<double>();
    if (j.contains("material")) {
        const json& mj = j.at("material");
        Material& mat = m.material;
        const std::string law = mj.value("law", "yeoh");
        if (law != "yeoh" && law != "linear") throw std::invalid_argument("material law must be yeoh or linear");
        mat.law = law == "yeoh" ? Material::Law::yeoh : Material::Law::linear;
        mat.c10_pa = mj.value("c10_pa", mat.c10_pa);
        mat.c20_pa = mj.value("c20_pa", mat.c20_pa);
        mat.youngs_pa = mj.value("youngs_pa", mat.youngs_pa);
        mat.poisson = mj.value("poisson", mat.poisson);
        mat.density_kg_m3 = mj.value("density_kg_m3", mat.density_kg_m3);
        mat.rayleigh_mass_per_s = mj.value("rayleigh_mass_per_s", mat.rayleigh_mass_per_s);
        mat.rayleigh_stiffness_s = mj.value("rayleigh_stiffness_s", mat.rayleigh_stiffness_s);
        mat.validate();
    }
    if (j.contains("landmarks"))
        for (const auto& [name, p] : j.at("landmarks").items()) m.landmarks[name] = point(p);
    if (j.contains("outlines"))
        for (const auto& oj : j.at("outlines")) {
            Wall o;
            o.name = oj.at("name").get<std::string>();
            for (const auto& p : oj.at("points")) o.points_m.push_back(point(p));
            m.outlines.push_back(std::move(o));
        }
    for (const auto& wj : j.at("walls")) {
        Wall w;
        w.name = wj.at("name").get<std::string>();
        for (const auto& p : wj.at("points")) w.points_m.push_back(point(p));
        m.walls.push_back(std::move(w));
    }
    readAnatomy(j, m);
    return m;
}

}  // namespace

TongueModel readTongueModel(const std::string& path) { return parseTongueModel(readTextFile(path), path); }

TongueModel parseTongueModel(const std::string& text, const std::string& path) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(path, lineOf(text, e.byte), "not valid JSON");
    } catch (const json::out_of_range& e) {  // a number beyond double ("1e2096"): the message quotes it
        const std::string what = e.what();
        const size_t q = what.find('\''), q2 = what.rfind('\'');
        const size_t at = q < q2 ? text.find(what.substr(q + 1, q2 - q - 1)) : std::string::npos;
        throw InputError(path, at == std::string::npos ? 0 : lineOf(text, at), "a number beyond the range of a double");
    }
    try {
        return fromJson(j);
    } catch (const std::exception& e) {
        throw InputError(path, 0, std::string("not a valid tongue model: ") + e.what());
    }
}

}  // namespace glossa::biomech
