// glossa simulate COMMANDS.csv [-o MOTION.csv] [--frame S] [--contours CONTOURS.csv]
// Moves the FEM tongue under λ commands and writes EMA-like landmark tracks and contours.
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "glossa/AtomicFile.h"
#include "glossa/DurationLimit.h"
#include "glossa/InputError.h"
#include "glossa/MotorCommands_csv.h"
#include "glossa/biomech/TongueFrames_csv.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/biomech/TongueSurface.h"

namespace glossa::tools {

namespace {

struct SimulateOptions {
    std::string commands, motion, contours, model = biomech::defaultTongueModelPath();
    double frame_s = 0.005, max_duration_s = kDefaultMaxDuration_s;
    double tolerance_mm = biomech::SimulationSettings{}.tolerance_m * 1e3;
    std::string contact = "nodes";
    bool stats = false;
};

}  // namespace

Runner addSimulateCommand(CLI::App& app) {
    auto opt = std::make_shared<SimulateOptions>();
    CLI::App* sub = app.add_subcommand("simulate", "Move the FEM tongue under λ motor commands");
    sub->add_option(
           "COMMANDS", opt->commands,
           "CSV: time_s,<muscle>,… with λ offsets from rest in mm (negative = activation), linear between rows")
        ->required();
    sub->add_option("-o,--output", opt->motion, "landmark tracks (default: standard output)");
    sub->add_option("--frame", opt->frame_s, "output frame step, s")
        ->capture_default_str()
        ->check(CLI::Range(0.0001, 1.0));
    sub->add_option("--contours", opt->contours, "tongue surface contours, root → tip: time_s,point,x_mm,y_mm");
    sub->add_option("--model", opt->model, "tongue model file")->capture_default_str();
    addToleranceOption(sub, opt->tolerance_mm);
    addContactOption(sub, opt->contact);
    sub->add_flag("--stats", opt->stats, "print the integrator's counters (SUNDIALS IDA) on standard error");
    sub->add_option("--max-duration", opt->max_duration_s, "latest command time accepted, s (refused before any work)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    sub->footer(
        "MOTION: "
        "time_s,TT_x_mm,TT_y_mm,TB_x_mm,TB_y_mm,TD_x_mm,TD_y_mm,TR_x_mm,TR_y_mm,area_cm2,penetration_mm,contact_force_"
        "n\n"
        "Frame: x towards the lips, y up (glossa head frame, docs/tongue-model.md). Muscles not named stay at rest.\n"
        "The simulation runs from 0 s to the last command time. Exit 3 if it fails (time and element named).");
    return [opt]() {
        const biomech::TongueModel model = biomech::readTongueModel(opt->model);
        biomech::SimulationSettings settings;
        settings.frame_s = opt->frame_s;
        settings.tolerance_m = 1e-3 * opt->tolerance_mm;
        settings.forces.contact.surface =
            opt->contact == "curve" ? biomech::ContactSurface::curve : biomech::ContactSurface::nodes;
        biomech::TongueSimulation sim(model, settings);
        const MotorCommands commands = readMotorCommands(opt->commands, sim.forces().muscleNames());
        const double t_end = commands.time_s.back();
        if (!(t_end > 0)) throw InputError(opt->commands, 0, "the last command time must be > 0 s");
        requireDuration(opt->commands, 0, t_end, opt->max_duration_s, "the movement", "--max-duration");
        const bool tty = ::isatty(2);
        const auto frames = sim.run(commands, 0.0, t_end, [&](double f) {
            if (tty) std::fprintf(stderr, "\rsimulate: %3.0f %%", 100 * f);
        });
        if (tty) std::fprintf(stderr, "\n");
        if (opt->stats) std::fprintf(stderr, "simulate: IDA: %s\n", biomech::statsLine(sim.stats()).c_str());
        const biomech::TongueSurface surf = biomech::findTongueSurface(model.mesh);
        const std::string motion = biomech::motionCsv(frames, surf, model.mesh);
        if (!opt->contours.empty()) writeTextFileAtomically(opt->contours, biomech::contoursCsv(frames, surf));
        if (opt->motion.empty())
            std::fwrite(motion.data(), 1, motion.size(), stdout);
        else
            writeTextFileAtomically(opt->motion, motion);
        return static_cast<int>(kOk);
    };
}

}  // namespace glossa::tools
