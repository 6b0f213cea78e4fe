// The `glossa` program's subcommands: each registers itself on the CLI11 app and returns the
// function that runs it. Exit status: 0 done, 1 a check failed, 2 bad input (one line
// FILE:LINE: problem on stderr, no output written), 3 the simulation failed.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <map>

namespace glossa::tools {

enum ExitCode { kOk = 0, kCheckFailed = 1, kBadInput = 2, kSimulationFailed = 3 };

using Runner = std::function<int()>;

// `--tolerance MM`: the tongue integrator's absolute position tolerance (simulate, render, fit,
// check), into `tolerance_mm`, which holds the default.
inline void addToleranceOption(CLI::App* sub, double& tolerance_mm) {
    sub->add_option("--tolerance", tolerance_mm,
                    "tongue integrator's absolute position tolerance, mm (velocities scaled consistently)")
        ->check(CLI::Range(1e-5, 1.0))
        ->capture_default_str();
}
// `--contact nodes|curve`: where wall contact acts (simulate, render, fit): at the tongue's
// surface nodes, or also at the surface curve's points between them — the curve the area function
// reads (biomech/WallContact.h).
inline void addContactOption(CLI::App* sub, std::string& contact) {
    sub->add_option("--contact", contact,
                    "where the palate stops the tongue: 'nodes' (its surface nodes) or 'curve' (also the surface "
                    "curve between them, which the area function reads)")
        ->check(CLI::IsMember({"nodes", "curve"}))
        ->capture_default_str();
}
Runner addTransferCommand(CLI::App& app);
Runner addTubeCommand(CLI::App& app);
Runner addFormantsCommand(CLI::App& app);
Runner addModelCommand(CLI::App& app);
Runner addSimulateCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addCheckCommand(CLI::App& app);
Runner addFitCommand(CLI::App& app);
Runner addAnalyzeCommand(CLI::App& app);
Runner addBatchCommand(CLI::App& app);
Runner addPlotCommand(CLI::App& app);

// Registers every subcommand on `app`, with the function that runs each.
void registerCommands(CLI::App& app, std::map<CLI::App*, Runner>& runners);

}  // namespace glossa::tools
