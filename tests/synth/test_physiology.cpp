// The tongue's physiology: damping near or above critical over the 1–20 Hz band of speech
// movements at rest and at the held vowel and /k/ postures (Payan & Perrier 1997; Buchaillard
// et al. 2009), the planned /k/'s held closure on the velum (contact 0.5–5 N, penetration
// ≤ 0.5 mm, every muscle within its maximal force), the closure fit's and the stop plan's choice
// of a candidate that meets the constraints, and muscle forces within their maxima in the
// rendered /kVk/ examples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SpeechChecks.h"
#include "glossa/acoustics/AreaFunction.h"
#include "glossa/biomech/TongueModes.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Closure_to_Targets.h"
#include "glossa/synth/Utterances_to_StopTarget.h"
#include "glossa/synth/VocalTract.h"

using namespace glossa;
using namespace glossa::test;

namespace {

const biomech::TongueModel& model() { return glossa::test::shippedModel(); }

const scores::TargetTable& table() { return glossa::test::shippedTargets(); }

using Held = biomech::HeldLinearisation;

Held hold(const biomech::TongueModel& m, const std::map<std::string, double>& targets,
          const biomech::SimulationSettings& settings = {}) {
    biomech::TongueSimulation sim(m, settings);
    return biomech::holdAndLinearise(sim, targets);
}

}  // namespace

// At rest without the hyoid springs the damping is exactly Rayleigh's, C = αM + βK, so each
// mode's ratio is α/2ω + βω/2 and the state-space eigenvalues give the same ratios.
TEST(TongueModes, RestModesHaveTheRayleighRatios) {
    biomech::TongueModel m = model();
    m.hyoid_stiffness_n_m = 0;
    const auto modes = biomech::tongueModes(hold(m, {}).lin);
    const double a = m.material.rayleigh_mass_per_s, b = m.material.rayleigh_stiffness_s;
    ASSERT_GT(modes.size(), 10u);
    for (const auto& md : modes) {
        const double w = 2 * M_PI * md.frequency_hz;
        EXPECT_NEAR(md.damping_ratio, a / (2 * w) + b * w / 2, 1e-6 * (1 + md.damping_ratio))
            << md.frequency_hz << " Hz";
    }
    // With √(αβ) ≈ 1.1 every mode is over-damped (real eigenvalues); with a tenth of β the
    // state-space eigenvalues of the under-damped ones carry the same ratios.
    m.material.rayleigh_stiffness_s = 0.1 * b;
    const auto exact = biomech::underdampedModes(hold(m, {}).lin);
    ASSERT_FALSE(exact.empty());
    for (const auto& md : exact) {
        const double w = 2 * M_PI * md.frequency_hz;  // |s| = ω for a proportionally damped mode
        EXPECT_NEAR(md.damping_ratio, a / (2 * w) + 0.1 * b * w / 2, 1e-4) << md.frequency_hz << " Hz";
    }
}

// The criterion of the papers: no mode between 1 and 20 Hz below a damping ratio of 0.9, at
// rest and held at /a/, /i/, /u/ and /k/ (contact, stiffening and the muscles included).
TEST(TongueModes, SpeechBandIsNearOrAboveCriticalAtEveryPosture) {
    for (const char* p : {"_", "a", "i", "u", "k"}) {
        const Held h = hold(model(), table().at(p).lambda_offset_m);
        double lowest = INFINITY;
        for (const auto& md : biomech::tongueModes(h.lin))
            if (md.frequency_hz >= 1 && md.frequency_hz <= 20) lowest = std::min(lowest, md.damping_ratio);
        for (const auto& md : biomech::underdampedModes(h.lin))
            if (md.frequency_hz >= 1 && md.frequency_hz <= 20) lowest = std::min(lowest, md.damping_ratio);
        std::printf("posture %s: smallest damping ratio in 1-20 Hz %s\n", p,
                    std::isfinite(lowest) ? std::to_string(lowest).c_str() : "(no mode below 20 Hz)");
        EXPECT_GE(lowest, 0.9) << "posture " << p;
    }
}

// The guard can fail: Rayleigh damping with β = 0.005 s (the tongue's former value) leaves the
// band under-damped at rest (√(αβ) ≈ 0.45 near 14 Hz).
TEST(TongueModes, LowStiffnessDampingIsUnderDamped) {
    biomech::TongueModel m = model();
    m.material.rayleigh_stiffness_s = 0.005;
    double lowest = INFINITY;
    for (const auto& md : biomech::tongueModes(hold(m, {}).lin))
        if (md.frequency_hz >= 1 && md.frequency_hz <= 20) lowest = std::min(lowest, md.damping_ratio);
    EXPECT_LT(lowest, 0.9);
}

// The planned /k/ held: the tract occluded on the velum, 0.5–5 N against the palate wall, at
// most 0.5 mm of penetration, every muscle within its maximal force. (Planned on utterances, its
// target is virtual: held, the occlusion runs on from the velum onto the uvula's underside.)
// Without its targets the tract stays open; with a contact stiffness divided by 100 the tongue
// sinks into the velum.
TEST(VelarClosure, PlannedKClosesTheTractOnTheVelum) {
    const synth::VocalTract tract(model());
    const Held k = hold(model(), table().at("k").lambda_offset_m);
    const synth::VelarClosure c = synth::velarClosure(model(), tract, k.frame);
    std::printf(
        "/k/ held: velar area %.5f cm2 at (%.1f, %.1f) mm, %.0f occluded lines beyond the velum, contact "
        "%.2f N, penetration %.3f mm\n",
        c.velar_area_m2 * 1e4, c.place_x_m * 1e3, c.place_y_m * 1e3, c.other_occlusions, c.contact_force_n,
        k.frame.penetration_m * 1e3);
    EXPECT_LT(c.velar_area_m2, acoustics::kOcclusionArea_m2);
    EXPECT_GE(c.contact_force_n, 0.5);
    EXPECT_LE(c.contact_force_n, 5.0);
    EXPECT_LE(k.frame.penetration_m, 0.0005);
    for (size_t m = 0; m < model().muscles.size(); ++m)
        EXPECT_LE(k.frame.muscle_force_n[m], model().muscles[m].max_force_n) << model().muscles[m].name;
    const Held rest = hold(model(), {});
    EXPECT_FALSE(synth::velarClosure(model(), tract, rest.frame).occluded) << "without the /k/ targets";
    biomech::SimulationSettings soft;
    soft.forces.contact.stiffness_n_m /= 100;
    EXPECT_GT(hold(model(), table().at("k").lambda_offset_m, soft).frame.penetration_m, 0.0005)
        << "a contact 100 times softer must let the tongue sink in";
}

// Every muscle's force stays within its maximum through the rendered /kVk/ examples.
TEST(MuscleForces, RendersStayWithinTheMaximalForces) {
    for (const char* name : {"kak", "kik", "kuk"}) {
        const RenderedExample r = renderExample(scores::readScore(exampleScore(name)), false);
        for (size_t m = 0; m < model().muscles.size(); ++m) {
            double peak = 0;
            for (const auto& f : r.speech.frames) peak = std::max(peak, f.muscle_force_n[m]);
            EXPECT_LE(peak, model().muscles[m].max_force_n) << name << ": " << model().muscles[m].name;
        }
    }
}

// The closure fit returns the least effort among the candidates that meet every constraint,
// not the penalised optimum: with a penalty too weak to hold them, BOBYQA wanders to relaxed
// tongues that no longer close, and the fit must still return a closing one (here the start,
// the shipped /k/, is such a candidate).
TEST(ClosureFit, ReturnsAFeasibleCandidateWhenThePenaltyIsTooWeakToHoldTheConstraints) {
    synth::ClosureFitSettings s;
    s.penalty_weight = 1e-6;
    s.max_evaluations = 20;
    const synth::ClosureFit r = synth::fitClosure(table().at("k"), model(), s);
    EXPECT_EQ(r.violation, 0.0);
    EXPECT_TRUE(r.closure.occluded);
    EXPECT_GE(r.closure.contact_force_n, s.contact_min_n);
    EXPECT_LE(r.closure.contact_force_n, s.contact_max_n);
}

// The stop planned on utterances keeps the same rule: whatever BOBYQA's penalised cost prefers,
// a candidate that meets every constraint is returned when one was met. Planned on /iki/ only,
// where the shipped /k/ meets them all (targets.toml), from the shipped /k/, with a penalty too
// weak to hold the constraints; a few evaluations, so that BOBYQA's first steps (±10 mm of λ,
// ±10 ms of lead) are the candidates, and the start the only one known to close.
TEST(StopPlan, ReturnsACandidateThatMeetsEveryConstraintWhenThePenaltyIsTooWeakToHoldThem) {
    synth::StopPlanSettings s;
    s.contexts = {"i"};
    s.closure.penalty_weight = 1e-6;
    s.closure.max_evaluations = 3;
    const synth::StopPlan p = synth::planStop("k", table().at("k"), table(), model(), s);
    EXPECT_LE(p.evaluations, s.closure.max_evaluations);
    EXPECT_EQ(p.violation, 0.0);
    ASSERT_EQ(p.closures.size(), 1u);
    const synth::StopClosure& c = p.closures.front();
    std::printf(
        "plan: cost %.4f, effort %.4f, %d evaluations; /iki/ occluded %.0f %%, onset %+.1f ms, release %+.1f ms, "
        "contact %.2f/%.2f N\n",
        p.cost, p.effort, p.evaluations, 100 * c.occludedFraction(), 1e3 * (c.onset_s - c.start_s),
        1e3 * (c.release_s - c.end_s), c.median_contact_n, c.peak_contact_n);
    EXPECT_TRUE(c.occluded);
    EXPECT_GE(c.occludedFraction(), s.min_occluded_fraction);
    EXPECT_GE(c.median_contact_n, s.closure.contact_min_n);
    EXPECT_LE(c.peak_contact_n, s.closure.contact_max_n);
    // The plan reports what its own target does: evaluated again, the same closure.
    const synth::StopCandidate again = synth::evaluateStop("k", p.target, table(), model(), s);
    ASSERT_EQ(again.closures.size(), 1u);
    EXPECT_EQ(again.violation, p.violation);
    EXPECT_EQ(again.closures.front().occluded_s, c.occluded_s);
    EXPECT_EQ(again.closures.front().median_contact_n, c.median_contact_n);
}
