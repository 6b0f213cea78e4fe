// Speech_to_StopClosures: what each stop of a rendered utterance did — when the tract was
// occluded (its narrowest section below the waveguide's occlusion threshold,
// acoustics::kOcclusionArea_m2 = 0.001 cm²), for how much of the stop's segment, where, and with
// what contact force against the palate–velum–pharynx wall. A score's segments mean what a
// phonetician's TextGrid means: a stop's segment is its closure, from the occlusion to the
// release (docs/pipeline.md), so a stop is measured against its own segment.
// Occlusion times are interpolated between frames on the narrowest section's area (the
// renderer interpolates the shapes linearly between frames too).
#pragma once
#include <string>
#include <vector>

#include "glossa/biomech/TongueModel.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/synth/Score_to_Speech.h"

namespace glossa::synth {

struct StopClosure {
    std::string phoneme;
    int segment = 0;                                  // its index in the articulation's segments
    double start_s = 0, end_s = 0;                    // the segment
    bool occluded = false;                            // an occlusion overlaps the segment
    double onset_s = 0, release_s = 0;                // of the occlusions that overlap it (first start, last end)
    double occluded_s = 0;                            // occluded time within the segment
    double longest_s = 0;                             // the longest single occlusion overlapping the segment
    double peak_contact_n = 0, median_contact_n = 0;  // palate-wall contact over the occluded frames
    double peak_penetration_m = 0;                    // over the segment
    // Where: at the frame nearest the occlusion's middle, the middle of the longest run of occluded
    // grid lines along the palate–velum–pharynx wall (their wall ends), as a point and as its arc
    // position from the upper incisor's tip (the shipped model: the hard palate's vault ends at
    // 75 mm, the uvula's tip is at 105 mm).
    double place_x_m = 0, place_y_m = 0, place_arc_m = 0;
    std::vector<double> peak_muscle_force_n;  // per model muscle, over the segment
    double occludedFraction() const { return end_s > start_s ? occluded_s / (end_s - start_s) : 0; }
};

// Every stop segment of `speech` (its phoneme's target has `stop = true`), in order.
std::vector<StopClosure> stopClosures(const Speech& speech, const scores::TargetTable& targets,
                                      const biomech::TongueModel& model);

// Frames of `speech` whose area function is exactly closed (a zero section) while no wall
// pushes on the tongue: a closure the surface does not make. Should be none.
int closedFramesWithoutContact(const Speech& speech);

}  // namespace glossa::synth
