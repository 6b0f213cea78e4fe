#include "glossa/synth/Utterances_to_StopTarget.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Bobyqa.h"
#include "glossa/InputError.h"
#include "glossa/biomech/Polyline.h"
#include "glossa/biomech/TongueModes.h"

namespace glossa::synth {

namespace {

double sq(double x) { return x * x; }

// ln² of how far v lies beyond [lo, hi] (0 within).
double outside(double v, double lo, double hi) {
    v = std::max(v, 1e-6);
    return v < lo ? sq(std::log(v / lo)) : v > hi ? sq(std::log(v / hi)) : 0.0;
}

// A timing offset beyond the tolerance, in units of the tolerance, squared.
double late(double offset_s, double tolerance_s) {
    return sq(std::max(0.0, std::abs(offset_s) - tolerance_s) / tolerance_s);
}

// The velum's stretch of the palate wall, as arc positions from the incisor tip (m).
struct VelarRange {
    double from_m, to_m;
};
VelarRange velarRange(const biomech::TongueModel& model) {
    auto arc = [&](const char* name) {
        const auto it = model.landmarks.find(name);
        if (it == model.landmarks.end() || model.walls.empty())
            throw std::invalid_argument(std::string("the tongue model has no landmark '") + name +
                                        "' or no palate wall");
        return biomech::arcPositionOnPolyline(model.walls.front().points_m, it->second);
    };
    return {arc("hard_palate_end"), arc("velum_end")};
}

// The violation of one context's closure: no occlusion costs as much as an occlusion of 1 % of
// the segment, so that the penalty still points the way from an open tract; a closure off the
// velum costs the square of its distance from it in units of 5 mm.
double violationOf(const StopClosure& c, const StopPlanSettings& s, const VelarRange& velum) {
    if (!c.occluded) return sq(std::log(0.01 / s.min_occluded_fraction)) + 4;
    double v = outside(c.occludedFraction(), s.min_occluded_fraction, 1e9);
    v += late(c.onset_s - c.start_s, s.timing_tolerance_s) + late(c.release_s - c.end_s, s.timing_tolerance_s);
    v += outside(c.median_contact_n, s.closure.contact_min_n, 1e9) +
         outside(c.peak_contact_n, 0, s.closure.contact_max_n);
    v += outside(c.peak_penetration_m, 0, s.max_penetration_m);
    v += sq(std::max({0.0, velum.from_m - c.place_arc_m, c.place_arc_m - velum.to_m}) / 0.005);
    return v;
}

biomech::SimulationSettings simulationOf(const StopPlanSettings& s) {
    biomech::SimulationSettings ss = s.closure.simulation;  // the integrator, the contact surface
    const biomech::ContactSurface surface = ss.forces.contact.surface;
    ss.forces = s.forces;
    ss.forces.contact.surface = surface;
    return ss;
}

}  // namespace

void StopPlanSettings::validate() const {
    closure.validate();
    if (contexts.empty()) throw std::invalid_argument("fit: no context vowels");
    if (!(silence_s > 0 && vowel_s > 0 && stop_s > 0))
        throw std::invalid_argument("fit: segment durations must be > 0");
    if (!(min_occluded_fraction > 0 && min_occluded_fraction <= 1))
        throw std::invalid_argument("fit: the occluded fraction must be in (0, 1]");
    if (!(timing_tolerance_s > 0 && max_penetration_m > 0 && timing_weight >= 0 && lead_max_s > 0))
        throw std::invalid_argument("fit: timing tolerance, penetration and lead bound must be positive");
}

scores::Score planningUtterance(const std::string& stop, const std::string& vowel, const StopPlanSettings& s) {
    double t = 0;
    std::vector<scores::Segment> segs;
    int line = 1;
    for (const auto& [ph, d] : {std::pair{std::string("_"), s.silence_s},
                                {vowel, s.vowel_s},
                                {stop, s.stop_s},
                                {vowel, s.vowel_s},
                                {std::string("_"), s.silence_s}}) {
        segs.push_back({t, t + d, ph, line++});
        t += d;
    }
    return scores::scoreFromSegments(segs, {}, vowel + stop + vowel);
}

StopCandidate evaluateStop(const std::string& stop, const scores::PhonemeTarget& candidate,
                           const scores::TargetTable& table, const biomech::TongueModel& model,
                           const StopPlanSettings& s) {
    scores::TargetTable t = table;
    t.phonemes[stop] = candidate;
    SpeechSettings speech;
    speech.simulation = simulationOf(s);
    speech.sound = false;
    const VelarRange velum = velarRange(model);
    StopCandidate out;
    for (const std::string& v : s.contexts) {
        const Speech sp = scoreToSpeech(planningUtterance(stop, v, s), t, model, speech);
        const std::vector<StopClosure> c = stopClosures(sp, t, model);
        if (c.size() != 1) throw std::logic_error("a planning utterance has one stop");
        out.violation += violationOf(c.front(), s, velum);
        if (c.front().occluded)
            out.timing_error += sq((c.front().onset_s - c.front().start_s) / s.timing_tolerance_s) +
                                sq((c.front().release_s - c.front().end_s) / s.timing_tolerance_s);
        else
            out.timing_error += 2 * sq(s.stop_s / s.timing_tolerance_s);
        out.closures.push_back(c.front());
    }
    out.timing_error /= static_cast<double>(s.contexts.size());
    return out;
}

StopPlan planStop(const std::string& stop, const scores::PhonemeTarget& start, const scores::TargetTable& table,
                  const biomech::TongueModel& model, const StopPlanSettings& s,
                  const std::function<void(int, double)>& progress) {
    s.validate();
    const ClosureFitSettings& c = s.closure;
    for (const auto& m : c.muscles)
        if (!model.muscle(m)) throw std::invalid_argument("fit: the tongue model has no muscle '" + m + "'");
    for (const auto& v : s.contexts)
        if (!table.phonemes.count(v)) throw std::invalid_argument("fit: no target for the context '" + v + "'");
    // Parameters: λ per fitted muscle (m), then the lead and the release lead (s).
    const size_t nm = c.muscles.size();
    std::vector<double> p, lo(nm, c.lambda_min_m), hi(nm, c.lambda_max_m);
    for (const auto& m : c.muscles) {
        const auto it = start.lambda_offset_m.find(m);
        p.push_back(std::clamp(it == start.lambda_offset_m.end() ? 0.0 : it->second, c.lambda_min_m, c.lambda_max_m));
    }
    p.push_back(std::clamp(start.lead_s.value_or(table.timing.lead_s), 0.0, s.lead_max_s));
    p.push_back(std::clamp(start.release_lead_s.value_or(table.timing.lead_s), 0.0, s.lead_max_s));
    lo.insert(lo.end(), {0.0, 0.0});
    hi.insert(hi.end(), {s.lead_max_s, s.lead_max_s});
    biomech::TongueSimulation held(model, [&] {
        biomech::SimulationSettings ss = simulationOf(s);
        ss.frame_s = c.hold_s;  // only the held posture is needed
        return ss;
    }());
    auto targetOf = [&](const std::vector<double>& q) {
        scores::PhonemeTarget t = start;
        t.stop = true;
        t.lambda_offset_m.clear();
        for (size_t m = 0; m < nm; ++m)
            if (q[m] < -1e-4) t.lambda_offset_m[c.muscles[m]] = std::round(q[m] * 1e4) / 1e4;  // 0.1 mm
        t.lead_s = std::round(q[nm] * 1e3) / 1e3;  // 1 ms, as the table writes them
        t.release_lead_s = std::round(q[nm + 1] * 1e3) / 1e3;
        return t;
    };
    StopPlan best, feasible;
    best.cost = feasible.cost = INFINITY;
    std::vector<double> best_q = p;
    int n = 0;
    auto cost = [&](const std::vector<double>& q) {
        ++n;
        const scores::PhonemeTarget t = targetOf(q);
        biomech::TongueFrame f;
        StopCandidate e;
        try {
            const std::vector<double> lambda(q.begin(), q.begin() + static_cast<long>(nm));
            f = biomech::heldPosture(held, c.muscles, lambda, c.ramp_s, c.hold_s);
            e = evaluateStop(stop, t, table, model, s);
        } catch (const SimulationError&) { return 1e3; }
        double effort = 0;
        for (size_t m = 0; m < model.muscles.size(); ++m) effort += f.muscle_force_n[m] / model.muscles[m].max_force_n;
        const double value = effort + c.penalty_weight * e.violation + s.timing_weight * e.timing_error;
        auto keep = [&](StopPlan& into) {
            into = {t, e.closures, f.muscle_force_n, value, effort, e.violation, e.timing_error, 0};
        };
        if (value < best.cost) {
            keep(best);
            best_q = q;
        }
        if (e.violation == 0 && value < feasible.cost) keep(feasible);
        if (progress) progress(n, best.cost);
        return value;
    };
    // The closure's onset and release move in steps with the lead and λ (the occlusion is read
    // per frame), so BOBYQA's quadratic model can stall away from the optimum: restart it from
    // the best point with a fresh trust region while that still improves and the budget lasts
    // (a restarted local search).
    double before = INFINITY;
    do {
        before = best.cost;
        minimiseBobyqa(best_q, lo, hi, 0.010, c.max_evaluations - n, cost);  // 10 mm of λ, 10 ms of lead
    } while (n < c.max_evaluations && best.cost < before - 1e-6);
    StopPlan out = feasible.cost < INFINITY ? feasible : best;
    out.evaluations = n;
    return out;
}

std::string stopPlanEntry(const std::string& stop, const StopPlan& plan, const std::vector<std::string>& contexts,
                          const std::string& command) {
    scores::PhonemeTarget target = plan.target;
    std::string occluded, onset, release, contact, names;
    char b[64];
    for (size_t i = 0; i < plan.closures.size() && i < contexts.size(); ++i) {
        const StopClosure& c = plan.closures[i];
        const char* sep = i ? "/" : "";
        names += sep + contexts[i];
        std::snprintf(b, sizeof b, "%s%.0f", sep, 100 * c.occludedFraction());
        occluded += b;
        std::snprintf(b, sizeof b, "%s%+.0f", sep, (c.onset_s - c.start_s) * 1e3);
        onset += b;
        std::snprintf(b, sizeof b, "%s%+.0f", sep, (c.release_s - c.end_s) * 1e3);
        release += b;
        std::snprintf(b, sizeof b, "%s%.2f", sep, c.median_contact_n);
        contact += b;
    }
    std::snprintf(b, sizeof b, "%.3f", plan.effort);
    target.source = command + " → in " + names + ": occluded " + occluded + " % of the segment, onset " + onset +
                    " ms, release " + release + " ms, contact " + contact + " N, effort " + b +
                    (plan.violation > 0 ? " (constraints NOT met)" : "");
    return scores::formatTargetEntry(stop, target);
}

}  // namespace glossa::synth
