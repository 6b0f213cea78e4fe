// The options of a `glossa fit` command line that both fits share (private to synth/).
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "glossa/biomech/TongueSimulation.h"

namespace glossa::synth {

// " --muscles A,B,…", " --max-evaluations N", " --tolerance MM", " --contact curve", each only
// when not the default.
inline std::string fitOptionText(const std::vector<std::string>& muscles,
                                 const std::vector<std::string>& default_muscles, int max_evaluations,
                                 int default_max_evaluations, double tolerance_m, bool contact_on_curve) {
    std::string out;
    if (muscles != default_muscles) {
        out += " --muscles ";
        for (size_t k = 0; k < muscles.size(); ++k) out += (k ? "," : "") + muscles[k];
    }
    if (max_evaluations != default_max_evaluations) out += " --max-evaluations " + std::to_string(max_evaluations);
    if (tolerance_m != biomech::SimulationSettings{}.tolerance_m) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " --tolerance %g", tolerance_m * 1e3);
        out += buf;
    }
    if (contact_on_curve) out += " --contact curve";
    return out;
}

}  // namespace glossa::synth
