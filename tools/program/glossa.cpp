// glossa — articulatory speech synthesis. One program, one subcommand per job:
//   transfer   exact formants and spectrum of an area function
//   tube       Kelly–Lochbaum audio of an area function or a sequence of them
//   formants   Praat-compatible LPC formant tracking of any recording
//   model      the tongue model: muscles, figure
//   simulate   the FEM tongue under λ commands
//   render     a phoneme score → speech (the main job)
//   check      acoustic regression tests of rendered scores
//   fit        a vowel's λ targets from formant targets (minimal effort)
//   analyze    kinematic measures of landmark tracks (EMA-style movements)
//   batch      many of these from a job file, in parallel, resumable, sharded
#include <iostream>
#include <map>

#include "Commands.h"
#include "glossa/InputError.h"

void glossa::tools::registerCommands(CLI::App& app, std::map<CLI::App*, Runner>& runners) {
    auto add = [&](Runner (*factory)(CLI::App&)) {
        const size_t before = app.get_subcommands({}).size();
        Runner r = factory(app);
        runners[app.get_subcommands({})[before]] = std::move(r);
    };
    add(addTransferCommand);
    add(addTubeCommand);
    add(addFormantsCommand);
    add(addModelCommand);
    add(addSimulateCommand);
    add(addRenderCommand);
    add(addCheckCommand);
    add(addFitCommand);
    add(addAnalyzeCommand);
    add(addPlotCommand);
    add(addBatchCommand);
}

int main(int argc, char** argv) {
    using namespace glossa::tools;
    CLI::App app{"glossa: articulatory speech synthesis (tongue FEM → area function → sound)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "glossa " GLOSSA_VERSION);  // project(VERSION) in CMakeLists.txt
    std::map<CLI::App*, Runner> runners;
    registerCommands(app, runners);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) { return app.exit(e); } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) { return app.exit(e); } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kBadInput;
    }
    try {
        for (auto& [sub, run] : runners)
            if (sub->parsed()) return run();
    } catch (const glossa::InputError& e) {
        std::cerr << e.what() << "\n";
        return kBadInput;
    } catch (const glossa::SimulationError& e) {
        std::cerr << "simulation failed: " << e.what() << "\n";
        return kSimulationFailed;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kBadInput;
    }
    return kBadInput;
}
