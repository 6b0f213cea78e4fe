// The rows several jobs share, each written once: the tongue model, the target table, the
// integrator's tolerance, the contact surface, the commands' timing policy, the duration limit,
// --no-noise (private to the jobs layer).
#pragma once
#include "glossa/DurationLimit.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/jobs/Options.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score_to_Articulation.h"

namespace glossa::jobs {

// The shipped files by default (Python: None).
template <class R>
Option<R> modelRow(std::string R::*m, const char* help = "tongue model file", const char* python = "") {
    return {.names = "--model", .field = m, .help = help, .flags = kShippedData, .python = python};
}

template <class R>
Option<R> targetsRow(std::string R::*m, const char* help = "phoneme target table (TOML)") {
    return {.names = "--targets", .field = m, .help = help, .flags = kShippedData};
}

// The one accuracy setting of the tongue's integrator (biomech::SimulationSettings::tolerance_m).
template <class R>
Option<R> toleranceRow(double R::*m) {
    return {.names = "--tolerance",
            .field = m,
            .help = "tongue integrator's absolute position tolerance (velocities scaled consistently)",
            .unit = "mm",
            .check = inRange(1e-5, 1.0),
            .flags = kRecorded};
}

// Where the walls stop the tongue (biomech::ContactSurface).
template <class R>
Option<R> contactRow(biomech::ContactSurface R::*m) {
    return {.names = "--contact",
            .field = m,
            .help =
                "where the palate stops the tongue: 'nodes' (its surface nodes) or 'curve' (also the surface curve "
                "between them, which the area function reads)",
            .check = oneOf(contactSurfaceNames()),
            .flags = kRecorded};
}

template <class R>
Option<R> maxDurationRow(double R::*m, const char* help) {
    return {.names = "--max-duration", .field = m, .help = help, .unit = "s", .check = positive()};
}

// --no-noise, one meaning for every job: no jitter, shimmer, aspiration, frication or bursts.
inline void removeNoise(acoustics::RenderSettings& s) {
    s.voice.jitter = s.voice.shimmer = s.voice.aspiration_flow_m3_s = 0;
    s.noise.frication = s.noise.bursts = false;
}
template <class R>
Option<R> noNoiseRow(bool R::*m) {
    return {.names = "--no-noise", .field = m, .help = "no jitter, shimmer, aspiration, frication or bursts"};
}

// What the speaking rate does to the λ commands' timing (scores::Transitions): their transitions
// and leads shrink with the segments ('scaled'), or keep their durations ('fixed').
inline std::vector<std::string> transitionsNames() { return {"scaled", "fixed"}; }
inline scores::Transitions transitionsOf(const std::string& name) {
    return name == "fixed" ? scores::Transitions::fixed : scores::Transitions::scaled;
}
template <class R>
Option<R> transitionsRow(std::string R::*m) {
    return {.names = "--transitions",
            .field = m,
            .help =
                "what --rate does to the λ commands: 'scaled' (their transitions and leads shrink with the "
                "segments) or 'fixed' (they keep their durations, transition_ms and the leads)",
            .check = oneOf(transitionsNames())};
}

// The name the duration limit's message gives (core/DurationLimit.h).
inline constexpr const char* kMaxDurationOption = "--max-duration";

}  // namespace glossa::jobs
