// model: the tongue model's summary and drawing, or the linearised tongue's modes and damping
// ratios at a phoneme's held posture.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueModes.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"
#include "glossa/scores/PhonemeTargets.h"

namespace glossa::jobs {

struct ModelRequest {
    std::string model = biomech::defaultTongueModelPath(), svg;
    bool modes = false;
    std::string posture = "_", targets = scores::defaultTargetTablePath(), output;
    double tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
    biomech::ContactSurface contact = biomech::ContactLaw{}.surface;  // the tongue's own
};
const Job<ModelRequest>& modelJob();

struct ModelResult {
    std::shared_ptr<const biomech::TongueModel> model;
    std::string summary;                     // what `glossa model` prints (without --modes)
    std::vector<biomech::TongueMode> modes;  // with --modes
    std::string modes_csv;                   // mode,frequency_hz,damping_ratio
};
// Prints the summary, or the modes (or writes them to r.output); writes the drawing when asked.
// `model`, when given, is used instead of r.model.
ModelResult model(const ModelRequest& r, Reporter& report, std::shared_ptr<const biomech::TongueModel> model = nullptr);

}  // namespace glossa::jobs
