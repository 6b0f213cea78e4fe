// Viewer_html: `glossa render --html`, one self-contained page that plays the utterance and
// animates the tongue mesh, the walls and the area function in step with it, over a spectrogram
// with the formant track and the segments under a moving cursor. Everything is inside the page
// (the WAV as a data: URI, the data as JSON, the script and style inline; a Content-Security-
// Policy that forbids any fetch), so it works offline and from any directory.
#pragma once
#include <string>
#include <vector>

#include "Figures.h"

namespace glossa::tools {

struct ViewerInput {
    std::string title;
    std::string wav_bytes;  // the WAV file as written
    double duration_s = 0;
    const biomech::TongueModel* model = nullptr;
    const std::vector<biomech::TongueFrame>* frames = nullptr;
    const acoustics::AreaFunctionSequence* areas = nullptr;
    const std::vector<std::vector<acoustics::Formant>>* formants = nullptr;  // per frame; empty when closed
    acoustics::Spectrogram spectrogram;
    std::vector<Interval> segments;
};

std::string viewerHtml(const ViewerInput& in);

}  // namespace glossa::tools
