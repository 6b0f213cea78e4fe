// Where the tongue's resistance to a velar closure comes from: build/tests/probe_closure
//
// Holds a /k/-like command (every fibre of the named muscles far beyond its threshold, so with
// the λ-model's saturation each muscle pulls with its maximal force) for 0.6 s and reports the
// posture reached, for the shipped model and for variants that each remove or change one source
// of resistance: activation stiffening, the hyoid springs, the tissue's incompressibility, the
// tissue's stiffness, the force of paired muscles (the shipped slice stands for the whole tongue,
// so both sides of a paired muscle pull on it: "one side's forces" halves them), the damping
// (Rayleigh on the rest tangent instead of the current material tangent). One CSV row per variant:
//   variant,muscles,gap_mm,min_area_cm2,place_x_mm,place_y_mm,contact_n,penetration_mm,<muscle>_n…,hyoid_n,drift_mm
// gap_mm: the smallest distance from a tongue-surface node to the palate–velum wall (negative:
// in contact); min_area_cm2: the narrowest section of the area function (0: occluded);
// drift_mm: how far the surface still moved over the last 0.1 s (≈ 0 at rest). A hold the
// integrator cannot carry on gives the row variant,muscles,failed,<the error, which names time and place>.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "glossa/InputError.h"
#include "glossa/biomech/Polyline.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/synth/VocalTract.h"

using namespace glossa;
using namespace glossa::biomech;

namespace {

struct Variant {
    std::string name;
    std::function<void(TongueModel&, SimulationSettings&)> apply;
};

// The muscles as a row names them: STY+GGP.
std::string joined(const std::vector<std::string>& muscles) {
    std::string names;
    for (const auto& m : muscles) names += (names.empty() ? "" : "+") + m;
    return names;
}

double wallDistance(const std::vector<Eigen::Vector2d>& wall, const Eigen::Vector2d& p) {
    return std::sqrt(nearestOnPolyline(wall, p).distance2);
}

void run(const Variant& v, const std::vector<std::string>& muscles, const std::vector<double>& lambda_m) {
    TongueModel model = readTongueModel(defaultTongueModelPath());
    SimulationSettings settings;
    settings.forces.muscle.saturate = true;
    settings.forces.contact.surface = biomech::ContactSurface::curve;  // contact on the surface the area function reads
    v.apply(model, settings);
    TongueSimulation sim(model, settings);
    MotorCommands c;
    c.muscles = muscles;
    c.time_s = {0.0, 0.1, 0.6};
    c.offset_m = {std::vector<double>(muscles.size(), 0.0), lambda_m, lambda_m};
    const auto frames = sim.run(c, 0.0, 0.6);
    const TongueFrame& f = frames.back();
    const TongueFrame& before = frames[frames.size() - 21];
    const TongueFrame& at35 = frames[70];  // 0.35 s: 0.25 s after the ramp
    const TongueSurface surf = findTongueSurface(model.mesh);
    const auto& wall = model.walls.front().points_m;
    double gap = 1e9, drift = 0, left35 = 0;
    for (int n : surf.contour) {
        gap = std::min(gap, wallDistance(wall, f.x[n]));
        drift = std::max(drift, (f.x[n] - before.x[n]).norm());
        left35 = std::max(left35, (f.x[n] - at35.x[n]).norm());
    }
    if (f.penetration_m > 0) gap = -f.penetration_m;
    const synth::VocalTract tract(model);
    std::vector<acoustics::SagittalCut> cuts;
    const double area = tract.areaFunction(f.x, LipTube{}, &cuts).minArea_m2();
    // Where the tract is narrowest: the wall end of that cut (x towards the lips, y up).
    const auto narrowest =
        std::min_element(cuts.begin(), cuts.end(), [](const auto& a, const auto& b) { return a.area_m2 < b.area_m2; });
    double hyoid = 0;
    for (int n : model.hyoid_nodes) hyoid += model.hyoid_stiffness_n_m * (f.x[n] - model.mesh.nodes_m[n]).norm();
    std::printf("%s,%s,%.2f,%.3f,%.0f,%.0f,%.2f,%.3f", v.name.c_str(), joined(muscles).c_str(), gap * 1e3, area * 1e4,
                narrowest->outer.x_m * 1e3, narrowest->outer.y_m * 1e3, f.contact_force_n, f.penetration_m * 1e3);
    for (const auto& m : muscles) std::printf(",%.1f", f.muscle_force_n[sim.forces().muscleIndex(m)]);
    std::printf(",%.2f,%.3f,%.3f\n", hyoid, drift * 1e3, left35 * 1e3);
    std::fflush(stdout);
}

}  // namespace

// probe_closure [--x2] [--nostiff] [--isotropic] [--stiffening=S] [--rest-damping] [--beta=S] [--vmax=L0_PER_S] MUSCLE=LAMBDA_MM …:
// one hold of the given command instead (--x2: paired muscles twice again).
int main(int argc, char** argv) {
    if (argc > 1) {
        bool x2 = false, nostiff = false, restdamp = false, isotropic = false;
        double stiffening = -1;
        double beta = -1, vmax = -1;
        std::vector<std::string> muscles;
        std::vector<double> lambda;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--x2") {
                x2 = true;
                continue;
            }
            if (a == "--nostiff") {
                nostiff = true;
                continue;
            }
            if (a == "--isotropic") {
                isotropic = true;
                continue;
            }
            if (a.rfind("--stiffening=", 0) == 0) {
                stiffening = std::stod(a.substr(13));
                continue;
            }
            if (a == "--rest-damping") {
                restdamp = true;
                continue;
            }
            if (a.rfind("--beta=", 0) == 0) {
                beta = std::stod(a.substr(7));
                continue;
            }
            if (a.rfind("--vmax=", 0) == 0) {
                vmax = std::stod(a.substr(7));
                continue;
            }
            const auto eq = a.find('=');
            muscles.push_back(a.substr(0, eq));
            lambda.push_back(std::stod(a.substr(eq + 1)) * 1e-3);
        }
        const Variant v{"command", [&](TongueModel& m, SimulationSettings& s) {
                            if (x2)
                                for (auto& mu : m.muscles)
                                    if (mu.name != "SL") mu.max_force_n *= 2;
                            if (nostiff) s.forces.muscle.max_stiffening = 1;
                            if (stiffening > 0) s.forces.muscle.max_stiffening = stiffening;
                            if (isotropic) s.forces.muscle.stiffening = MuscleLaw::Stiffening::isotropic;
                            if (restdamp) s.tissue_damping = SimulationSettings::TissueDamping::rest;
                            if (beta >= 0) m.material.rayleigh_stiffness_s = beta;
                            if (vmax > 0) s.forces.muscle.shortening_speed_max_per_s = vmax;
                        }};
        run(v, muscles, lambda);
        return 0;
    }
    const std::vector<Variant> variants = {
        {"shipped (saturated)", [](TongueModel&, SimulationSettings&) {}},
        {"one side's forces",
         [](TongueModel& m, SimulationSettings&) {  // the shipped model sums both sides
             for (auto& mu : m.muscles)
                 if (mu.name != "SL") mu.max_force_n /= 2;
         }},
        {"rest-tangent damping",
         [](TongueModel&, SimulationSettings& s) { s.tissue_damping = SimulationSettings::TissueDamping::rest; }},
        {"no stiffening", [](TongueModel&, SimulationSettings& s) { s.forces.muscle.max_stiffening = 1; }},
        {"rest modulus 15 kPa (2D original)",
         [](TongueModel& m, SimulationSettings&) {
             const double k = 15e3 / (6 * m.material.c10_pa);  // E = 6·C10 at small strain
             m.material.c10_pa *= k;
             m.material.c20_pa *= k;
         }},
        {"mass 150 g (2D original)",
         [](TongueModel& m, SimulationSettings&) { m.material.density_kg_m3 *= 150.0 / 103.0; }},
        {"hyoid springs x4", [](TongueModel& m, SimulationSettings&) { m.hyoid_stiffness_n_m *= 4; }},
        {"no hyoid springs", [](TongueModel& m, SimulationSettings&) { m.hyoid_stiffness_n_m = 0; }},
        {"poisson 0.45", [](TongueModel& m, SimulationSettings&) { m.material.poisson = 0.45; }},
        {"poisson 0.3", [](TongueModel& m, SimulationSettings&) { m.material.poisson = 0.3; }},
        {"tissue /2",
         [](TongueModel& m, SimulationSettings&) {
             m.material.c10_pa /= 2;
             m.material.c20_pa /= 2;
         }},
    };
    std::printf(
        "variant,muscles,gap_mm,min_area_cm2,place_x_mm,place_y_mm,contact_n,penetration_mm,forces_n...,hyoid_n,drift_"
        "mm,moved_after_350ms_mm\n");
    // A hold that the integrator cannot carry on (IDA's step at its minimum) is a measurement too:
    // its row says where it stopped instead of the posture, and the other variants still run.
    const auto hold = [](const Variant& v, const std::vector<std::string>& muscles, const std::vector<double>& lambda) {
        try {
            run(v, muscles, lambda);
        } catch (const SimulationError& e) {
            std::string what = e.what();
            std::replace(what.begin(), what.end(), ',', ';');
            std::printf("%s,%s,failed,%s\n", v.name.c_str(), joined(muscles).c_str(), what.c_str());
            std::fflush(stdout);
        }
    };
    for (const auto& v : variants) {
        hold(v, {"STY", "GGP"}, {-0.100, -0.100});
        hold(v, {"STY"}, {-0.100});
    }
}
