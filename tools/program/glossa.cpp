// glossa — articulatory speech synthesis. One program, one subcommand per job:
//   transfer   exact formants and spectrum of an area function
//   tube       Kelly–Lochbaum audio of an area function or a sequence of them
//   formants   Praat-compatible LPC formant tracking of any recording
//   model      the tongue model: muscles, figure, modes
//   simulate   the FEM tongue under λ commands
//   render     a phoneme score → speech (the main job)
//   check      acoustic regression tests of rendered scores
//   fit        a vowel's λ targets from formant targets, a velar stop's from its closure
//   analyze    kinematic measures of landmark tracks (EMA-style movements)
//   plot       figures of sounds, area functions and motion
//   batch      many of these from a job file, in parallel, resumable, sharded
// The command line is made from the jobs' option tables (tools/jobs); this file runs what it
// parses and turns the library's errors into the exit status and the one-line message.
#include <iostream>
#include <string>
#include <vector>

#include "Commands.h"
#include "glossa/InputError.h"
#include "glossa/jobs/CommandLine.h"
#include "glossa/jobs/Options.h"

int main(int argc, char** argv) {
    using namespace glossa::tools;
    const glossa::jobs::ParsedCommandLine parsed =
        glossa::jobs::parseCommandLine(argv[0], std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
    if (!parsed.request) return parsed.exit_code;
    try {
        return run(*parsed.request);
    } catch (const glossa::InputError& e) {
        std::cerr << e.what() << "\n";
        return kBadInput;
    } catch (const glossa::jobs::OptionError& e) {
        std::cerr << e.what() << "\n";
        return kBadInput;
    } catch (const glossa::SimulationError& e) {
        std::cerr << "simulation failed: " << e.what() << "\n";
        return kSimulationFailed;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kBadInput;
    }
}
