#include "glossa/synth/Closure_to_Targets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "Bobyqa.h"
#include "glossa/InputError.h"
#include "glossa/biomech/Polyline.h"
#include "glossa/biomech/TongueModes.h"
#include "glossa/synth/VocalTract.h"

namespace glossa::synth {

namespace {

const biomech::Wall& palateWall(const biomech::TongueModel& model) {
    if (model.walls.empty()) throw std::invalid_argument("the tongue model has no palate wall");
    return model.walls.front();  // incisor–palate–velum–pharynx (docs/tongue-model.md)
}

Eigen::Vector2d landmark(const biomech::TongueModel& model, const std::string& name) {
    const auto it = model.landmarks.find(name);
    if (it == model.landmarks.end()) throw std::invalid_argument("the tongue model has no landmark '" + name + "'");
    return it->second;
}

}  // namespace

void ClosureFitSettings::validate() const {
    if (muscles.empty()) throw std::invalid_argument("fit: no muscles to fit");
    if (!(lambda_min_m < lambda_max_m)) throw std::invalid_argument("fit: λ bounds must increase");
    if (!(0 < contact_min_n && contact_min_n < contact_max_n))
        throw std::invalid_argument("fit: 0 < contact min < max");
    if (!(occlusion_area_m2 > 0) || !(penalty_weight > 0) || max_evaluations < 1)
        throw std::invalid_argument("fit: occlusion area, penalty weight and evaluations must be positive");
    if (!(ramp_s > 0 && hold_s > ramp_s)) throw std::invalid_argument("fit: 0 < ramp < hold");
}

VelarClosure velarClosure(const biomech::TongueModel& model, const VocalTract& tract, const biomech::TongueFrame& frame,
                          double occlusion_area_m2) {
    const auto& wall = palateWall(model).points_m;
    const double from = biomech::arcPositionOnPolyline(wall, landmark(model, "hard_palate_end"));
    const double to = biomech::arcPositionOnPolyline(wall, landmark(model, "velum_end"));
    std::vector<acoustics::SagittalCut> cuts;
    tract.areaFunction(frame.x, LipTube{}, &cuts);
    VelarClosure c;
    c.velar_area_m2 = INFINITY;
    for (const auto& cut : cuts) {
        if (cut.line < 0) continue;  // the glottis
        const double arc = biomech::arcPositionOnPolyline(wall, {cut.outer.x_m, cut.outer.y_m});
        if (arc >= from && arc <= to) {
            if (cut.area_m2 < c.velar_area_m2) {
                c.velar_area_m2 = cut.area_m2;
                c.place_x_m = cut.outer.x_m;
                c.place_y_m = cut.outer.y_m;
            }
        } else if (cut.area_m2 <= occlusion_area_m2) {
            c.other_occlusions += 1;
        }
    }
    c.contact_force_n = frame.wall_contact_force_n.empty() ? frame.contact_force_n : frame.wall_contact_force_n.front();
    c.occluded = c.velar_area_m2 <= occlusion_area_m2 && c.other_occlusions == 0;
    return c;
}

ClosureFit fitClosure(const scores::PhonemeTarget& start, const biomech::TongueModel& model,
                      const ClosureFitSettings& s, const std::function<void(int, double)>& progress) {
    s.validate();
    for (const auto& m : s.muscles)
        if (!model.muscle(m)) throw std::invalid_argument("fit: the tongue model has no muscle '" + m + "'");
    std::vector<double> p, lo(s.muscles.size(), s.lambda_min_m), hi(s.muscles.size(), s.lambda_max_m);
    for (const auto& m : s.muscles) {
        const auto it = start.lambda_offset_m.find(m);
        p.push_back(std::clamp(it == start.lambda_offset_m.end() ? 0.0 : it->second, s.lambda_min_m, s.lambda_max_m));
    }
    biomech::SimulationSettings ss = s.simulation;
    ss.frame_s = s.hold_s;  // only the held posture is needed
    biomech::TongueSimulation sim(model, ss);
    const VocalTract tract(model);
    // The penalised cost is what BOBYQA minimises; the fit returns the least effort among the
    // candidates that meet every constraint (a penalty's optimum may violate one slightly), and
    // the least cost only when none does.
    ClosureFit best, feasible;
    best.cost = feasible.cost = INFINITY;
    int n = 0;
    auto cost = [&](const std::vector<double>& q) {
        ++n;
        biomech::TongueFrame f;
        try {
            f = biomech::heldPosture(sim, s.muscles, q, s.ramp_s, s.hold_s);
        } catch (const SimulationError&) { return 1e3; }
        const VelarClosure c = velarClosure(model, tract, f, s.occlusion_area_m2);
        double effort = 0;
        for (size_t m = 0; m < model.muscles.size(); ++m) effort += f.muscle_force_n[m] / model.muscles[m].max_force_n;
        const double area = std::max(c.velar_area_m2, s.occlusion_area_m2) / s.occlusion_area_m2;
        const double force = std::max(c.contact_force_n, 0.01);
        double violation = std::pow(std::log(area), 2) + c.other_occlusions * std::pow(std::log(100.0), 2);
        if (force < s.contact_min_n) violation += std::pow(std::log(force / s.contact_min_n), 2);
        if (force > s.contact_max_n) violation += std::pow(std::log(force / s.contact_max_n), 2);
        const double value = effort + s.penalty_weight * violation;
        auto keep = [&](ClosureFit& into) {
            into.cost = value;
            into.effort = effort;
            into.violation = violation;
            into.closure = c;
            into.muscle_force_n = f.muscle_force_n;
            into.target = start;
            into.target.lambda_offset_m.clear();
            for (size_t m = 0; m < s.muscles.size(); ++m)
                if (q[m] < -1e-4) into.target.lambda_offset_m[s.muscles[m]] = std::round(q[m] * 1e4) / 1e4;  // 0.1 mm
        };
        if (value < best.cost) keep(best);
        if (violation == 0 && value < feasible.cost) keep(feasible);
        if (progress) progress(n, best.cost);
        return value;
    };
    minimiseBobyqa(p, lo, hi, 0.010, s.max_evaluations, cost);  // initial step: 10 mm of λ
    ClosureFit out = feasible.cost < INFINITY ? feasible : best;
    out.evaluations = n;
    return out;
}

std::string closureFitEntry(const std::string& stop, const ClosureFit& r, const scores::PhonemeTarget& stop_start,
                            const std::string& command) {
    scores::PhonemeTarget target = r.target;
    target.stop = true;
    target.glottis = stop_start.glottis;
    target.aspiration_s = stop_start.aspiration_s;
    target.lips = stop_start.lips;
    char result[160];
    std::snprintf(result, sizeof result, " → velar occlusion at (%.1f, %.1f) mm, contact %.2f N, effort %.3f",
                  r.closure.place_x_m * 1e3, r.closure.place_y_m * 1e3, r.closure.contact_force_n, r.effort);
    target.source = command + result;
    return scores::formatTargetEntry(stop, target);
}

}  // namespace glossa::synth
