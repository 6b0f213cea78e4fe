// render: a phoneme score → λ commands → FEM tongue → area functions → sound (synth::scoreToSpeech),
// with every intermediate written on request, a figure and a viewer.
#pragma once
#include <memory>
#include <string>

#include "glossa/DurationLimit.h"
#include "glossa/acoustics/FormantTrack.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Score_to_Speech.h"

namespace glossa::jobs {

struct RenderRequest {
    std::string score;
    std::string wav = "out.wav", formants, areas, motion, contours, forces, commands, textgrid, svg, html;
    double rate = 1, fs_hz = 44100, frame_s = 0.005;
    std::string transitions = "scaled";  // scores::Transitions
    uint64_t seed = 1;
    std::string model = biomech::defaultTongueModelPath();
    double tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
    biomech::ContactSurface contact = biomech::ContactLaw{}.surface;  // the tongue's own
    std::string targets = scores::defaultTargetTablePath();
    double full_scale_pa = 0;
    bool float_wav = false, no_noise = false;
    double max_duration_s = kDefaultMaxDuration_s, progress_s = 10;
    bool stats = false;
    // Not an option: the exact formants computed even when no file is asked for (Python's
    // formants=True).
    bool exact_formants = false;
};
const Job<RenderRequest>& renderJob();

// What a render reads: the score, the target table, the tongue model.
struct RenderInputs {
    scores::Score score;
    scores::TargetTable targets;
    std::shared_ptr<const biomech::TongueModel> model;
};
// Reads them in the program's order — score (and its duration after --rate), targets, model —
// each problem an InputError; `score` and `model` when given are used instead of the files.
RenderInputs readRenderInputs(const RenderRequest& r, const scores::Score* score = nullptr,
                              std::shared_ptr<const biomech::TongueModel> model = nullptr);

struct RenderResult {
    synth::Speech speech;
    synth::SpeechSettings settings;
    std::shared_ptr<const biomech::TongueModel> model;
    biomech::TongueSurface surface;
    acoustics::FormantTrack formants;  // the exact formants per frame, when computed
    bool has_formants = false;
};

// Validates the request, renders, and writes every file it names (each atomically).
RenderResult render(const RenderRequest& r, const RenderInputs& in, Reporter& report);
RenderResult render(const RenderRequest& r, Reporter& report);

}  // namespace glossa::jobs
