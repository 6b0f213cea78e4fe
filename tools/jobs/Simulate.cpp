#include "glossa/jobs/Simulate.h"

#include "Rows.h"
#include "glossa/AtomicFile.h"
#include "glossa/InputError.h"
#include "glossa/MotorCommands_csv.h"
#include "glossa/biomech/TongueFrames_csv.h"

namespace glossa::jobs {

const Job<SimulateRequest>& simulateJob() {
    using R = SimulateRequest;
    static const Job<R> job{
        "simulate",
        "Move the FEM tongue under λ motor commands",
        "MOTION: "
        "time_s,TT_x_mm,TT_y_mm,TB_x_mm,TB_y_mm,TD_x_mm,TD_y_mm,TR_x_mm,TR_y_mm,area_cm2,penetration_mm,contact_force_"
        "n\n"
        "Frame: x towards the lips, y up (glossa head frame, docs/tongue-model.md). Muscles not named stay at rest.\n"
        "The simulation runs from 0 s to the last command time. Exit 3 if it fails (time and element named).",
        {
            {.names = "COMMANDS",
             .field = &R::commands,
             .help = "CSV: time_s,<muscle>,… with λ offsets from rest in mm (negative = activation), linear between "
                     "rows",
             .flags = kRequired},
            {.names = "-o,--output",
             .field = &R::motion,
             .help = "landmark tracks (default: standard output)",
             .flags = kOutput},
            {.names = "--frame",
             .field = &R::frame_s,
             .help = "output frame step",
             .unit = "s",
             .check = inRange(0.0001, 1)},
            {.names = "--contours",
             .field = &R::contours,
             .help = "tongue surface contours, root → tip: time_s,point,x_mm,y_mm",
             .flags = kOutput},
            modelRow(&R::model),
            toleranceRow(&R::tolerance_mm),
            contactRow(&R::contact),
            {.names = "--stats",
             .field = &R::stats,
             .help = "print the integrator's counters (SUNDIALS IDA) on standard error"},
            maxDurationRow(&R::max_duration_s, "a later last command time is refused before any work"),
        }};
    return job;
}

SimulateResult simulate(const SimulateRequest& r, Reporter& report, std::shared_ptr<const biomech::TongueModel> model) {
    validate(simulateJob(), r);
    SimulateResult res;
    res.model =
        model ? std::move(model) : std::make_shared<const biomech::TongueModel>(biomech::readTongueModel(r.model));
    biomech::SimulationSettings settings;
    settings.frame_s = r.frame_s;
    settings.tolerance_m = 1e-3 * r.tolerance_mm;
    settings.forces.contact.surface = r.contact;
    biomech::TongueSimulation sim(*res.model, settings);
    const MotorCommands commands = readMotorCommands(r.commands, sim.forces().muscleNames());
    const double t_end = commands.time_s.back();
    if (!(t_end > 0)) throw InputError(r.commands, 0, "the last command time must be > 0 s");
    requireDuration(r.commands, 0, t_end, r.max_duration_s, "the movement", kMaxDurationOption);
    res.frames = sim.run(commands, 0.0, t_end, [&](double f) { report.progress("tongue", f); });
    res.stats = sim.stats();
    if (r.stats) report.message("simulate: IDA: " + biomech::statsLine(res.stats));
    res.surface = biomech::findTongueSurface(res.model->mesh);
    const std::string motion = biomech::motionCsv(res.frames, res.surface, res.model->mesh);
    if (!r.contours.empty()) writeTextFileAtomically(r.contours, biomech::contoursCsv(res.frames, res.surface));
    if (r.motion.empty())
        report.print(motion);
    else
        writeTextFileAtomically(r.motion, motion);
    return res;
}

}  // namespace glossa::jobs
