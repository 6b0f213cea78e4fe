// plot: figures (SVG, optionally PNG through rsvg-convert) of sounds, formant tracks, area
// functions, landmark tracks and two renders side by side.
#pragma once
#include <string>
#include <vector>

#include "glossa/biomech/TongueModel.h"
#include "glossa/jobs/Options.h"

namespace glossa::jobs {

struct PlotRequest {
    std::string output, png, wav, formants;
    std::vector<std::string> textgrids;
    std::string areas, motion;
    std::vector<std::string> compare, labels;
    std::string model = biomech::defaultTongueModelPath(), title;
};
const Job<PlotRequest>& plotJob();

// The figure (SVG), written to r.output when named, and its PNG to r.png.
std::string plot(const PlotRequest& r);

}  // namespace glossa::jobs
