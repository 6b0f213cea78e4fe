// The `glossa` command line, made from the jobs' tables: one CLI11 subcommand per job, one
// option per row, with the row's check (the same function validate() runs), default and help.
// The program parses with it; `glossa batch` checks every job of a job file with it.
#pragma once
#include <iosfwd>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "glossa/jobs/Jobs.h"

namespace glossa::jobs {

struct ParsedCommandLine {
    std::optional<Request> request;  // none when help, the version or a usage error was printed
    int exit_code = 0;               // then: 0 for help and the version, 2 for a usage error
};
// `args`: without the program's name (`program`, as the usage line shows it). Help, the version
// and usage errors are written as CLI11 writes them (help and the version to `out`, errors to
// `err`).
ParsedCommandLine parseCommandLine(const std::string& program, const std::vector<std::string>& args, std::ostream& out,
                                   std::ostream& err);

// "" or why the program would refuse `glossa ARGS…` (CLI11's words; "--help is not a job").
std::string commandLineProblem(const std::vector<std::string>& args);

}  // namespace glossa::jobs
