// batch: many glossa jobs from a JSON-lines file, each run as its own `glossa` process in the job
// file's folder, in parallel, resumable and sharded (docs/batch.md).
#pragma once
#include <string>
#include <thread>
#include <vector>

#include "glossa/jobs/Options.h"
#include "glossa/jobs/Reporter.h"

namespace glossa::jobs {

struct BatchRequest {
    std::string jobs_file;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::string shard = "1/1";
    bool resume = false, dry_run = false;
    std::string program;  // not an option: the `glossa` program each job runs
};
const Job<BatchRequest>& batchJob();

struct BatchOutcome {
    size_t jobs = 0, ok = 0, skipped = 0;
    std::vector<int> failed_lines;  // of the job file
};
// Checks the whole job file first (a bad line is an InputError JOBS:LINE, nothing run); prints
// a status line per job and a summary (with --dry-run, each job's command and outputs instead).
// Some job failing is status 1 in the program.
BatchOutcome batch(const BatchRequest& r, Reporter& report);

}  // namespace glossa::jobs
