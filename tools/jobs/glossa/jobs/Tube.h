// tube: the Kelly–Lochbaum sound of an area function, or of a sequence of them (its own duration).
#pragma once
#include <optional>
#include <string>

#include "glossa/DurationLimit.h"
#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/Waveform.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"

namespace glossa::jobs {

struct TubeRequest {
    std::string areas, output;
    double f0_hz = 90, duration_s = 1.0, fs_hz = 44100, rd = 0.45;
    uint64_t seed = 1;
    bool lossless = false, impulse = false, no_noise = false;
    double peak_dbfs = -1, full_scale_pa = 0;
    bool float_wav = false;
    double max_duration_s = kDefaultMaxDuration_s;
    std::optional<double> nasal_port_cm2, nasal_port_at_cm;  // every frame's port; absent: the file's
};
const Job<TubeRequest>& tubeJob();

// The radiated pressure (Pa at 1 m), written to r.output when named; `seq`'s ports opened as the
// request says. `name`: what a problem with it names (the file, or "areas" for rows given in Python).
acoustics::Waveform tube(const TubeRequest& r, acoustics::AreaFunctionSequence seq, const std::string& name,
                         Reporter& report);
acoustics::Waveform tube(const TubeRequest& r, Reporter& report);

}  // namespace glossa::jobs
