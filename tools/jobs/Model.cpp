#include "glossa/jobs/Model.h"

#include <algorithm>
#include <cstdio>

#include "Figures.h"
#include "Rows.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/scores/Score.h"

namespace glossa::jobs {

const Job<ModelRequest>& modelJob() {
    using R = ModelRequest;
    static const Job<R> job{
        "model",
        "Summary and drawing of the biomechanical tongue model",
        "Rest lengths are those of each muscle's longest macrofibre. Modes: the undamped modes of K φ = ω² M φ at\n"
        "the held posture (muscles, activation stiffening, hyoid springs and contact included) and each one's\n"
        "damping ratio φᵀCφ/2ω (mass-normalised φ). Model: docs/tongue-model.md.",
        {
            modelRow(&R::model, "model file (glossa-tongue-2d JSON)", "path"),
            {.names = "--svg",
             .field = &R::svg,
             .help = "write a drawing of the model: mesh, muscle fibres, walls, area-function grid (axes in mm, scale "
                     "bar)",
             .flags = kOutput},
            {.names = "--modes",
             .field = &R::modes,
             .help = "print the linearised tongue's modes as CSV mode,frequency_hz,damping_ratio"},
            {.names = "--posture",
             .field = &R::posture,
             .help = "with --modes: the phoneme whose held λ targets the tongue is linearised at"},
            targetsRow(&R::targets, "with --modes: phoneme target table (TOML)"),
            {.names = "-o,--output",
             .field = &R::output,
             .help = "with --modes: write the CSV here (default: standard output)",
             .flags = kOutput,
             .needs = "--modes"},
            toleranceRow(&R::tolerance_mm),
            contactRow(&R::contact),
        }};
    return job;
}

namespace {

std::string summaryOf(const biomech::TongueModel& m, const std::string& path) {
    std::string out;
    char line[256];
    auto add = [&](int n) { out.append(line, static_cast<size_t>(std::min<int>(n, sizeof line - 1))); };
    const auto& x = m.mesh.nodes_m;
    out += "model " + path + "\n";
    add(std::snprintf(line, sizeof line, "nodes %d, elements %d, mid-sagittal area %.2f cm2, thickness %.0f mm\n",
                      m.mesh.nodeCount(), m.mesh.elementCount(), m.mesh.area(x) * 1e4, m.mesh.thickness_m * 1e3));
    add(std::snprintf(line, sizeof line, "fixed nodes (mandible) %zu, hyoid nodes (springs) %zu\n",
                      m.fixed_nodes.size(), m.hyoid_nodes.size()));
    out += "muscle,fibers,elements,max_force_n,rest_length_mm\n";
    for (const auto& mu : m.muscles) {
        double longest = 0;
        for (const auto& f : mu.fibers) longest = std::max(longest, m.fiberLength(f, x));
        add(std::snprintf(line, sizeof line, "%s,%zu,%zu,%.1f,%.1f\n", mu.name.c_str(), mu.fibers.size(),
                          mu.elements.size(), mu.max_force_n, longest * 1e3));
    }
    for (const auto& w : m.walls)
        add(std::snprintf(line, sizeof line, "wall %s: %zu points\n", w.name.c_str(), w.points_m.size()));
    for (const auto& w : m.outlines)
        add(std::snprintf(line, sizeof line, "outline %s: %zu points\n", w.name.c_str(), w.points_m.size()));
    for (const auto& [name, p] : m.landmarks)
        add(std::snprintf(line, sizeof line, "landmark %s: %.1f, %.1f mm\n", name.c_str(), p.x() * 1e3, p.y() * 1e3));
    add(std::snprintf(line, sizeof line, "lips: tube %.0f mm, opening %.0f x %.0f mm\n", m.anatomy.lips.length_m * 1e3,
                      m.anatomy.lips.opening_height_m * 1e3, m.anatomy.lips.opening_width_m * 1e3));
    const SagittalGrid& g = m.anatomy.grid;
    if (!g.lines.empty())
        add(std::snprintf(line, sizeof line,
                          "area-function grid: %zu lines, A = %.2f*alpha*w^beta; larynx law %.2f*w^%.2f over %.0f mm\n",
                          g.lines.size(), g.area_scale, g.larynx_alpha, g.larynx_beta, g.larynx_length_m * 1e3));
    return out;
}

// The tongue held at the phoneme's λ targets (rest: `_`), linearised.
std::vector<biomech::TongueMode> modesOf(const biomech::TongueModel& model, const ModelRequest& r) {
    const scores::TargetTable table = scores::readTargetTable(r.targets);
    const std::string posture = scores::canonicalPhoneme(r.posture);
    if (!table.phonemes.count(posture)) throw InputError(r.targets, 0, "no target for the posture '" + r.posture + "'");
    biomech::SimulationSettings settings;
    settings.frame_s = 0.6;
    settings.tolerance_m = 1e-3 * r.tolerance_mm;
    settings.forces.contact.surface = r.contact;
    biomech::TongueSimulation sim(model, settings);
    biomech::HeldLinearisation held;
    try {
        held = biomech::holdAndLinearise(sim, table.at(posture).lambda_offset_m);
    } catch (const std::invalid_argument& e) { throw InputError(r.targets, 0, e.what()); }
    return biomech::tongueModes(held.lin);
}

std::string modesCsv(const std::vector<biomech::TongueMode>& modes) {
    std::string out = "mode,frequency_hz,damping_ratio\n";
    char line[96];
    for (size_t k = 0; k < modes.size(); ++k) {
        std::snprintf(line, sizeof line, "%zu,%.4f,%.4f\n", k + 1, modes[k].frequency_hz, modes[k].damping_ratio);
        out += line;
    }
    return out;
}

}  // namespace

ModelResult model(const ModelRequest& r, Reporter& report, std::shared_ptr<const biomech::TongueModel> given) {
    validate(modelJob(), r);
    ModelResult res;
    res.model =
        given ? std::move(given) : std::make_shared<const biomech::TongueModel>(biomech::readTongueModel(r.model));
    if (r.modes) {
        res.modes = modesOf(*res.model, r);
        res.modes_csv = modesCsv(res.modes);
        if (r.output.empty())
            report.print(res.modes_csv);
        else
            writeTextFileAtomically(r.output, res.modes_csv);
    } else {
        res.summary = summaryOf(*res.model, r.model);
        report.print(res.summary);
    }
    if (!r.svg.empty()) writeTextFileAtomically(r.svg, tools::modelFigureSvg(*res.model));
    return res;
}

}  // namespace glossa::jobs
