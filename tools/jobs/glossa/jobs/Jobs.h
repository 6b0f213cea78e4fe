// glossa's jobs: one request type, one option table and one run function per job. The front
// ends — the `glossa` program (tools/program), the Python module (tools/python) and `glossa
// batch` — are made from the tables and call the run functions (docs/architecture.md, "Jobs").
#pragma once
#include <variant>

#include "glossa/jobs/Analyze.h"
#include "glossa/jobs/Batch.h"
#include "glossa/jobs/Check.h"
#include "glossa/jobs/Fit.h"
#include "glossa/jobs/Formants.h"
#include "glossa/jobs/Model.h"
#include "glossa/jobs/Plot.h"
#include "glossa/jobs/Render.h"
#include "glossa/jobs/Simulate.h"
#include "glossa/jobs/Transfer.h"
#include "glossa/jobs/Tube.h"

namespace glossa::jobs {

// A request for any job, in the program's order of subcommands.
using Request = std::variant<TransferRequest, TubeRequest, FormantsRequest, ModelRequest, SimulateRequest,
                             RenderRequest, CheckRequest, FitRequest, AnalyzeRequest, PlotRequest, BatchRequest>;

// The table of each request type.
inline const Job<TransferRequest>& jobOf(const TransferRequest*) { return transferJob(); }
inline const Job<TubeRequest>& jobOf(const TubeRequest*) { return tubeJob(); }
inline const Job<FormantsRequest>& jobOf(const FormantsRequest*) { return formantsJob(); }
inline const Job<ModelRequest>& jobOf(const ModelRequest*) { return modelJob(); }
inline const Job<SimulateRequest>& jobOf(const SimulateRequest*) { return simulateJob(); }
inline const Job<RenderRequest>& jobOf(const RenderRequest*) { return renderJob(); }
inline const Job<CheckRequest>& jobOf(const CheckRequest*) { return checkJob(); }
inline const Job<FitRequest>& jobOf(const FitRequest*) { return fitJob(); }
inline const Job<AnalyzeRequest>& jobOf(const AnalyzeRequest*) { return analyzeJob(); }
inline const Job<PlotRequest>& jobOf(const PlotRequest*) { return plotJob(); }
inline const Job<BatchRequest>& jobOf(const BatchRequest*) { return batchJob(); }

}  // namespace glossa::jobs
