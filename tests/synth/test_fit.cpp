// Formants_to_Targets (`glossa fit`): recovering a posture the model itself made. The formants of
// HG at −20 mm are the target; a fit of HG and GGP from rest must reach them within 3 %, and the
// effort term must pull a fit towards less force.
#include <gtest/gtest.h>

#include "SpeechChecks.h"

#include <cmath>

#include "glossa/synth/Formants_to_Targets.h"

using namespace glossa;
using namespace glossa::synth;

namespace {

const biomech::TongueModel& model() { return glossa::test::shippedModel(); }

VowelFitSettings twoMuscles(int evaluations, double effort) {
    VowelFitSettings s;
    s.muscles = {"HG", "GGP"};
    s.fit_lips = false;
    s.effort_weight = effort;
    s.max_evaluations = evaluations;
    return s;
}

}  // namespace

TEST(VowelFit, RecoversTheFormantsOfAPostureTheModelMade) {
    scores::PhonemeTarget made;
    made.lambda_offset_m = {{"HG", -0.020}};
    const VowelFit reference =
        fitVowel({500, 1500, 2500}, made, model(), twoMuscles(1, 0));  // one evaluation: the posture itself
    ASSERT_EQ(reference.evaluations, 1);
    ASSERT_GE(reference.formants.size(), 3u);
    const std::array<double, 3> target{reference.formants[0].frequency_hz, reference.formants[1].frequency_hz,
                                       reference.formants[2].frequency_hz};
    const VowelFit rest = fitVowel(target, scores::PhonemeTarget{}, model(), twoMuscles(1, 0));
    const VowelFit fit = fitVowel(target, scores::PhonemeTarget{}, model(), twoMuscles(60, 0));
    EXPECT_LT(fit.cost, 0.1 * rest.cost) << "the fit must improve on its start";
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(fit.formants[i].frequency_hz / target[i], 1.0, 0.03) << "F" << i + 1;
    EXPECT_LT(fit.target.lambda_offset_m.at("HG"), -0.005);  // HG found as the muscle that does it
}

TEST(VowelFit, EffortWeightLowersTheForce) {
    scores::PhonemeTarget start;
    start.lambda_offset_m = {{"HG", -0.030}, {"GGP", -0.010}};
    const std::array<double, 3> target{520, 1200, 2600};
    const VowelFit cheap = fitVowel(target, start, model(), twoMuscles(12, 0.2));
    const VowelFit free = fitVowel(target, start, model(), twoMuscles(12, 0));
    EXPECT_LT(cheap.effort, free.effort);
}
