// glossa model [--model FILE] [--svg OUT.svg]
// glossa model --modes [--posture PHONEME] [--targets FILE] [-o MODES.csv]
// Summary of the tongue model (nodes, elements, area, muscles with rest lengths) and a drawing
// of the mesh with its muscles' fibres, fixed and hyoid nodes and the vocal-tract walls; or the
// linearised tongue's modes and damping ratios at rest or at a phoneme's held posture.
#include <cstdio>
#include <map>
#include <sstream>

#include "Commands.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueModes.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"

namespace glossa::tools {

namespace {

struct ModelOptions {
    std::string model = biomech::defaultTongueModelPath(), svg;
    bool modes = false;
    std::string posture = "_", targets = scores::defaultTargetTablePath(), output;
};

// mode,frequency_hz,damping_ratio of the tongue held at the phoneme's λ targets (rest: `_`).
std::string modesCsv(const biomech::TongueModel& model, const ModelOptions& opt) {
    const scores::TargetTable table = scores::readTargetTable(opt.targets);
    const std::string posture = scores::canonicalPhoneme(opt.posture);
    if (!table.phonemes.count(posture))
        throw InputError(opt.targets, 0, "no target for the posture '" + opt.posture + "'");
    biomech::SimulationSettings settings;
    settings.frame_s = 0.6;
    biomech::TongueSimulation sim(model, settings);
    biomech::HeldLinearisation held;
    try {
        held = biomech::holdAndLinearise(sim, table.at(posture).lambda_offset_m);
    } catch (const std::invalid_argument& e) { throw InputError(opt.targets, 0, e.what()); }
    const auto modes = biomech::tongueModes(held.lin);
    std::string out = "mode,frequency_hz,damping_ratio\n";
    char line[96];
    for (size_t k = 0; k < modes.size(); ++k) {
        std::snprintf(line, sizeof line, "%zu,%.4f,%.4f\n", k + 1, modes[k].frequency_hz, modes[k].damping_ratio);
        out += line;
    }
    return out;
}

const std::map<std::string, std::string> kMuscleColour = {
    {"GGP", "#d62728"}, {"GGM", "#ff7f0e"}, {"GGA", "#e377c2"},  {"STY", "#2ca02c"}, {"HG", "#17becf"},
    {"IL", "#bcbd22"},  {"SL", "#9467bd"},  {"VERT", "#8c564b"}, {"GH", "#7f7f7f"},  {"MH", "#f7b6d2"}};

std::string svgDrawing(const biomech::TongueModel& m) {
    const auto& x = m.mesh.nodes_m;
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    auto extend = [&](const Eigen::Vector2d& p) {
        x0 = std::min(x0, p.x());
        x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y());
        y1 = std::max(y1, p.y());
    };
    for (const auto& p : x) extend(p);
    for (const auto& w : m.walls)
        for (const auto& p : w.points_m) extend(p);
    for (const auto& w : m.outlines)
        for (const auto& p : w.points_m) extend(p);
    for (const auto& g : m.anatomy.grid) {
        extend(g.inner_m);
        extend(g.outer_m);
    }
    for (const auto& mu : m.muscles)
        for (const auto& f : mu.fibers)
            for (const auto& p : f.points) extend(m.position(p, x));
    const double pad = 0.005, s = 1000;  // mm
    std::ostringstream o;
    o.precision(4);
    auto X = [&](double v) { return (v - x0 + pad) * s; };
    auto Y = [&](double v) { return (y1 - v + pad) * s; };  // SVG y grows downwards
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << (x1 - x0 + 2 * pad) * s << " "
      << (y1 - y0 + 2 * pad) * s << "\" width=\"" << 8 * (x1 - x0 + 2 * pad) * s << "\" height=\""
      << 8 * (y1 - y0 + 2 * pad) * s << "\">\n"
      << "<title>glossa tongue model (mm; x towards the lips, y up)</title>\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"white\"/>\n";
    for (const auto& q : m.mesh.quads) {
        o << "<polygon fill=\"#f4d9d0\" stroke=\"#555\" stroke-width=\"0.1\" points=\"";
        for (int a = 0; a < 4; ++a) o << X(x[q[a]].x()) << "," << Y(x[q[a]].y()) << " ";
        o << "\"/>\n";
    }
    for (const auto& w : m.walls) {
        o << "<path fill=\"none\" stroke=\"#1f3a93\" stroke-width=\"0.6\" d=\"";
        for (size_t i = 0; i < w.points_m.size(); ++i)
            o << (i ? " L" : "M") << X(w.points_m[i].x()) << "," << Y(w.points_m[i].y());
        o << "\"><title>" << w.name << "</title></path>\n";
    }
    for (const auto& ol : m.outlines) {
        o << "<path fill=\"none\" stroke=\"#1f3a93\" stroke-width=\"0.4\" stroke-dasharray=\"1,0.6\" d=\"";
        for (size_t i = 0; i < ol.points_m.size(); ++i)
            o << (i ? " L" : "M") << X(ol.points_m[i].x()) << "," << Y(ol.points_m[i].y());
        o << "\"><title>" << ol.name << "</title></path>\n";
    }
    for (size_t g = 0; g < m.anatomy.grid.size(); ++g)  // the area-function grid (Maeda's semi-polar lines)
        o << "<line x1=\"" << X(m.anatomy.grid[g].inner_m.x()) << "\" y1=\"" << Y(m.anatomy.grid[g].inner_m.y())
          << "\" x2=\"" << X(m.anatomy.grid[g].outer_m.x()) << "\" y2=\"" << Y(m.anatomy.grid[g].outer_m.y())
          << "\" stroke=\"#999\" stroke-width=\"0.15\"><title>grid line " << g + 1 << "</title></line>\n";
    for (const auto& [name, p] : m.landmarks)
        o << "<circle cx=\"" << X(p.x()) << "\" cy=\"" << Y(p.y()) << "\" r=\"0.8\" fill=\"#1f3a93\"><title>" << name
          << "</title></circle>\n";
    for (const auto& mu : m.muscles) {
        const auto it = kMuscleColour.find(mu.name);
        for (const auto& f : mu.fibers) {
            o << "<path fill=\"none\" stroke=\"" << (it == kMuscleColour.end() ? "black" : it->second)
              << "\" stroke-width=\"0.25\" d=\"";
            for (size_t i = 0; i < f.points.size(); ++i) {
                const auto r = m.position(f.points[i], x);
                o << (i ? " L" : "M") << X(r.x()) << "," << Y(r.y());
            }
            o << "\"><title>" << mu.name << "</title></path>\n";
        }
    }
    for (int n : m.fixed_nodes)
        o << "<rect x=\"" << X(x[n].x()) - 0.6 << "\" y=\"" << Y(x[n].y()) - 0.6
          << "\" width=\"1.2\" height=\"1.2\" fill=\"black\"><title>fixed (mandible)</title></rect>\n";
    for (int n : m.hyoid_nodes)
        o << "<circle cx=\"" << X(x[n].x()) << "\" cy=\"" << Y(x[n].y())
          << "\" r=\"0.7\" fill=\"#2ca02c\"><title>hyoid spring</title></circle>\n";
    int k = 0;
    for (const auto& [name, colour] : kMuscleColour)
        o << "<text x=\"1\" y=\"" << 3 + 2.5 * k++ << "\" font-family=\"sans-serif\" font-size=\"2\" fill=\"" << colour
          << "\">" << name << "</text>\n";
    o << "</svg>\n";
    return o.str();
}

}  // namespace

Runner addModelCommand(CLI::App& app) {
    auto opt = std::make_shared<ModelOptions>();
    CLI::App* sub = app.add_subcommand("model", "Summary and drawing of the biomechanical tongue model");
    sub->add_option("--model", opt->model, "model file (glossa-tongue-2d JSON)")->capture_default_str();
    sub->add_option("--svg", opt->svg, "write a drawing of the model: mesh, muscle fibres, walls, area-function grid");
    sub->add_flag("--modes", opt->modes, "print the linearised tongue's modes as CSV mode,frequency_hz,damping_ratio");
    sub->add_option("--posture", opt->posture,
                    "with --modes: the phoneme whose held λ targets the tongue is linearised at")
        ->capture_default_str();
    sub->add_option("--targets", opt->targets, "with --modes: phoneme target table (TOML)")->capture_default_str();
    sub->add_option("-o,--output", opt->output, "with --modes: write the CSV here (default: standard output)");
    sub->footer(
        "Rest lengths are those of each muscle's longest macrofibre. Modes: the undamped modes of K φ = ω² M φ at\n"
        "the held posture (muscles, activation stiffening, hyoid springs and contact included) and each one's\n"
        "damping ratio φᵀCφ/2ω (mass-normalised φ). Model: docs/tongue-model.md.");
    return [opt]() {
        const biomech::TongueModel m = biomech::readTongueModel(opt->model);
        if (opt->modes) {
            const std::string csv = modesCsv(m, *opt);
            if (opt->output.empty())
                std::fwrite(csv.data(), 1, csv.size(), stdout);
            else
                writeTextFileAtomically(opt->output, csv);
            return static_cast<int>(kOk);
        }
        const auto& x = m.mesh.nodes_m;
        const double area = m.mesh.area(x);
        std::printf("model %s\n", opt->model.c_str());
        std::printf("nodes %d, elements %d, mid-sagittal area %.2f cm2, thickness %.0f mm\n", m.mesh.nodeCount(),
                    m.mesh.elementCount(), area * 1e4, m.mesh.thickness_m * 1e3);
        std::printf("fixed nodes (mandible) %zu, hyoid nodes (springs) %zu\n", m.fixed_nodes.size(),
                    m.hyoid_nodes.size());
        std::printf("muscle,fibers,elements,max_force_n,rest_length_mm\n");
        for (const auto& mu : m.muscles) {
            double longest = 0;
            for (const auto& f : mu.fibers) longest = std::max(longest, m.fiberLength(f, x));
            std::printf("%s,%zu,%zu,%.1f,%.1f\n", mu.name.c_str(), mu.fibers.size(), mu.elements.size(), mu.max_force_n,
                        longest * 1e3);
        }
        for (const auto& w : m.walls) std::printf("wall %s: %zu points\n", w.name.c_str(), w.points_m.size());
        for (const auto& w : m.outlines) std::printf("outline %s: %zu points\n", w.name.c_str(), w.points_m.size());
        for (const auto& [name, p] : m.landmarks)
            std::printf("landmark %s: %.1f, %.1f mm\n", name.c_str(), p.x() * 1e3, p.y() * 1e3);
        std::printf("lips: tube %.0f mm, opening %.0f x %.0f mm\n", m.anatomy.lips.length_m * 1e3,
                    m.anatomy.lips.opening_height_m * 1e3, m.anatomy.lips.opening_width_m * 1e3);
        if (!m.anatomy.grid.empty())
            std::printf("area-function grid: %zu lines, A = %.2f*alpha*w^beta; larynx law %.2f*w^%.2f over %.0f mm\n",
                        m.anatomy.grid.size(), m.anatomy.grid_area_scale, m.anatomy.larynx_law.alpha,
                        m.anatomy.larynx_law.beta, m.anatomy.larynx_law.length_m * 1e3);
        if (!opt->svg.empty()) writeTextFileAtomically(opt->svg, svgDrawing(m));
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
