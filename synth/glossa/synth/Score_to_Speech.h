// Score_to_Speech: glossa's main job, a phoneme score → speech, in five steps:
//   1. score → articulation: λ ramps, lip ramps, glottal plan (scores/, Perrier et al. 2003);
//   2. λ → tongue motion: the FEM tongue in its vocal tract, frames every 5 ms (biomech/);
//   3. each frame → the mid-sagittal outline → the area function (Maeda's grid and α-β law, lip
//      tube; VocalTract, acoustics/MidSagittal_to_AreaFunction);
//   4. the area-function sequence (interpolated between frames) + the glottal plan → sound
//      (Kelly–Lochbaum waveguide, LF source, frication and release bursts; acoustics/);
//   5. optionally, each frame's exact formants (poles of the transfer function).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/acoustics/FormantTrack.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/scores/Score_to_Articulation.h"

namespace glossa::synth {

struct SpeechSettings {
    scores::ArticulationSettings articulation;
    biomech::SimulationSettings simulation;  // frame_s: the area-function frame period
    acoustics::RenderSettings render;
    bool sound = true;      // step 4 (off: the articulation and area functions only, as the planning fits need)
    bool formants = false;  // step 5
    acoustics::FormantSearch formant_search;
    void validate() const;  // throws std::invalid_argument
};

struct Speech {
    scores::Articulation articulation;
    std::vector<biomech::TongueFrame> frames;
    acoustics::AreaFunctionSequence areas;                  // one per tongue frame
    std::vector<std::vector<acoustics::Formant>> formants;  // per frame (step 5), else empty
    acoustics::Waveform sound;                              // radiated pressure, Pa at 1 m
    biomech::SimulationStats tongue_stats;
    double tongue_s = 0, areas_s = 0, sound_s = 0, formants_s = 0;  // compute time per stage
};

// The glottal plan as the renderer's source controls (voicing, aspiration, F0 on one time axis).
acoustics::SourceControls sourceControls(const scores::Articulation& a);

// `progress(stage, fraction)`: stage is "tongue", "areas", "sound" or "formants".
// Throws SimulationError (naming the time) when the tongue or the waveguide fails.
Speech scoreToSpeech(const scores::Score& score, const scores::TargetTable& targets, const biomech::TongueModel& model,
                     const SpeechSettings& settings, const std::function<void(const char*, double)>& progress = {});

// The exact formants of each frame (step 5), none where the tract is closed (an area below the
// occlusion threshold): what a track shows.
std::vector<std::vector<acoustics::Formant>> openTractFormants(const Speech& speech);

// The exact formants of each frame (step 5) as a track with `glossa formants`'s columns: the
// frame times, the intensity of the sound within ±12.5 ms (dB re (20 µPa)²), no formants where
// the tract is closed (an area below the occlusion threshold). `glossa render --formants`.
acoustics::FormantTrack exactFormantTrack(const Speech& speech, const SpeechSettings& settings);

}  // namespace glossa::synth
