// The `glossa` program's run of each job: the request parsed from the command line (tools/jobs)
// run with progress on stderr and its text on stdout. Exit status: 0 done, 1 a check (or a
// batch's job) failed, 2 bad input (one line FILE:LINE: problem on stderr, no output written),
// 3 the simulation failed (or a closure fit did not close the tract).
#pragma once
#include "glossa/jobs/Jobs.h"

namespace glossa::tools {

enum ExitCode { kOk = 0, kCheckFailed = 1, kBadInput = 2, kSimulationFailed = 3 };

// Runs the request; the exit status of its result.
int run(const jobs::Request& request);

}  // namespace glossa::tools
