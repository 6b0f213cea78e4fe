// glossa model [--model FILE] [--svg OUT.svg]
// glossa model --modes [--posture PHONEME] [--targets FILE] [-o MODES.csv]
// Summary of the tongue model (nodes, elements, area, muscles with rest lengths) and a drawing
// of the mesh with its muscles' fibres, fixed and hyoid nodes and the vocal-tract walls; or the
// linearised tongue's modes and damping ratios at rest or at a phoneme's held posture.
#include <cstdio>

#include "Commands.h"
#include "Figures.h"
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

}  // namespace

Runner addModelCommand(CLI::App& app) {
    auto opt = std::make_shared<ModelOptions>();
    CLI::App* sub = app.add_subcommand("model", "Summary and drawing of the biomechanical tongue model");
    sub->add_option("--model", opt->model, "model file (glossa-tongue-2d JSON)")->capture_default_str();
    sub->add_option(
        "--svg", opt->svg,
        "write a drawing of the model: mesh, muscle fibres, walls, area-function grid (axes in mm, scale bar)");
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
        if (!opt->svg.empty()) writeTextFileAtomically(opt->svg, modelFigureSvg(m));
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
