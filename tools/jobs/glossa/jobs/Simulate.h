// simulate: the FEM tongue under λ motor commands; landmark tracks (EMA-like) and contours.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "glossa/DurationLimit.h"
#include "glossa/MotorCommands.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"

namespace glossa::jobs {

struct SimulateRequest {
    std::string commands, motion, contours, model = biomech::defaultTongueModelPath();
    double frame_s = 0.005;
    double tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
    biomech::ContactSurface contact = biomech::ContactLaw{}.surface;  // the tongue's own
    bool stats = false;
    double max_duration_s = kDefaultMaxDuration_s;
};
const Job<SimulateRequest>& simulateJob();

struct SimulateResult {
    std::shared_ptr<const biomech::TongueModel> model;
    biomech::TongueSurface surface;
    std::vector<biomech::TongueFrame> frames;
    biomech::SimulationStats stats;
};
// Moves the tongue from rest from 0 s to the last command time; writes or prints the landmark
// tracks and writes the contours when asked. `model`, when given, is used instead of r.model.
SimulateResult simulate(const SimulateRequest& r, Reporter& report,
                        std::shared_ptr<const biomech::TongueModel> model = nullptr);

}  // namespace glossa::jobs
