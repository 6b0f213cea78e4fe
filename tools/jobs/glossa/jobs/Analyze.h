// analyze: the kinematic measures of speech-motor studies (amplitude, duration, peak speed,
// c index …), one row per movement of each landmark, from glossa's motion files or EMA data.
#pragma once
#include <string>
#include <vector>

#include "glossa/biomech/Trajectory_to_Movements.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"

namespace glossa::jobs {

struct AnalyzeRequest {
    std::string motion, textgrid, tier, output;
    double lowpass_hz = 20, min_speed_cm_s = 1;
};
const Job<AnalyzeRequest>& analyzeJob();

struct AnalyzeResult {
    struct Row {
        std::string landmark, segment;  // segment: "" without a TextGrid
        biomech::Movement movement;
    };
    std::vector<Row> movements;
    std::string csv;  // what the program writes
};
// Writes the CSV to r.output, or prints it.
AnalyzeResult analyze(const AnalyzeRequest& r, Reporter& report);

}  // namespace glossa::jobs
