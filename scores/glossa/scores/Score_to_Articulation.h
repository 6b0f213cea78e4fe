// Score_to_Articulation: a phoneme score → the articulators' commands (Perrier et al. 2003):
//   λ: each segment's target takes over `lead` before the segment starts, and every muscle's λ
//      moves from where it is to the new target at a constant rate, arriving `transition` later
//      (a switch that comes before the ramp's end starts the next ramp from where λ then is);
//   lips: the lip tube's opening and length follow the same ramps (the lips are kinematic);
//   glottis: voicing 1 in voiced segments, 0 otherwise, ramped over `voicing_ramp` centred on
//      the boundaries; after a voiceless stop, aspiration for its `aspiration` time and voicing
//      only after it; F0 from the score's pitch points (linear between, held outside), or the
//      default declining contour.
// Times count from the score's first boundary (which becomes 0 s).
// `rate` R makes the utterance R times faster by dividing every time — segment boundaries,
// ramps, aspiration, pitch points, and with `transitions = scaled` (the default) the λ
// transitions and the commands' leads — by R; with `transitions = fixed` the transitions and
// leads keep their durations (docs/pipeline.md, "Speaking rate"). The targets never change, so
// any reduction comes from the tongue's dynamics (Perrier et al. 2003 §3.2).
// A command's lead is its phoneme's own (`lead_ms`) or the table's; after a stop with a
// `release_lead_ms`, the next command switches that long before the stop's segment ends.
#pragma once
#include <string>
#include <vector>

#include "glossa/MotorCommands.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"

namespace glossa::scores {

struct LipPoint {
    double time_s = 0;
    LipTube tube;
};

struct GlottalPoint {
    double time_s = 0, voicing = 0, aspiration = 0;  // 0..1
};

struct Articulation {
    double start_s = 0, end_s = 0;
    std::vector<Segment> segments;      // as rendered (times after the rate)
    MotorCommands lambda;               // every muscle of the table
    std::vector<double> switch_s;       // when each segment's targets take over (one per segment)
    std::vector<LipPoint> lips;         // piecewise-linear, held outside
    std::vector<GlottalPoint> glottis;  // piecewise-linear, held outside
    std::vector<PitchPoint> pitch;      // piecewise-linear, held outside; never empty
    LipTube lipsAt(double t) const;     // the lip tube at time t
};

// What the speaking rate does to the λ commands' timing (docs/pipeline.md): their transitions
// and leads shrink with the segments (scaled), or keep their durations (fixed).
enum class Transitions { scaled, fixed };

struct ArticulationSettings {
    static constexpr double kMinRate = 0.1, kMaxRate = 10;  // the speaking rates accepted
    double rate = 1;                                        // 2 = twice as fast
    Transitions transitions = Transitions::scaled;
    double default_f0_start_hz = 100, default_f0_end_hz = 85;
    void validate() const;  // throws std::invalid_argument
};

// Throws std::out_of_range when a segment's phoneme has no target in the table (readers check
// first: requireTargets), std::invalid_argument for bad settings.
Articulation scoreToArticulation(const Score& score, const TargetTable& table, const ArticulationSettings& settings);

// The glottal plan of `segments` (times as in Articulation; `scale` = 1 / rate). A voiceless
// stop's voice returns its `aspiration` after its release: release_s[i] for segment i when
// given and finite (the release the tongue made, synth::scoreToSpeech), else the segment's end.
std::vector<GlottalPoint> glottalPlan(const std::vector<Segment>& segments, const TargetTable& table, double scale,
                                      const std::vector<double>& release_s = {});

}  // namespace glossa::scores
