// formants: Praat-compatible formant tracking (To Formant (burg)) of any sound libsndfile reads.
#pragma once
#include <string>

#include "glossa/acoustics/FormantTrack.h"
#include "glossa/acoustics/Sound_to_Formant.h"
#include "glossa/acoustics/Waveform.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"

namespace glossa::jobs {

struct FormantsRequest {
    std::string sound, output, format = "csv";
    double ceiling_hz = acoustics::FormantAnalysis{}.ceiling_hz, step_s = acoustics::FormantAnalysis{}.step_s,
           window_s = acoustics::FormantAnalysis{}.window_s, formants = acoustics::FormantAnalysis{}.formants;
};
const Job<FormantsRequest>& formantsJob();

// A sound file as the job reads it (one without samples is bad input).
acoustics::Waveform readSound(const std::string& path);
// The track, written to r.output or printed. `name`: what a problem with the sound names (the
// file, or "samples" for an array given in Python).
acoustics::FormantTrack formants(const FormantsRequest& r, const acoustics::Waveform& sound, const std::string& name,
                                 Reporter& report);
acoustics::FormantTrack formants(const FormantsRequest& r, Reporter& report);

}  // namespace glossa::jobs
