// The job file of `glossa batch`: one JSON object per line, the first key naming the command
// and holding its positional arguments, the other keys its options, e.g.
//   {"render": "kak.score", "rate": 2, "o": "out/kak2.wav"}
//   {"transfer": "a.csv", "lossless": true, "stdout": "out/a_formants.csv"}
// A one-letter key is `-k`, a longer one `--key`; true is a flag, false leaves it out, an array
// gives several values. "stdout" names a file that receives the command's standard output.
// Relative paths are relative to the job file's folder (each job runs there). The files a job
// writes are the values of its command's output options, and the defaults of those not given
// (render's out.wav), from the command's table (glossa/jobs/Options.h).
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace glossa::jobs {

struct BatchJob {
    int line = 0;                      // in the job file
    std::string canonical;             // the job's JSON, normalised (its identity for --resume)
    std::vector<std::string> argv;     // command and arguments, without the program name
    std::vector<std::string> outputs;  // files it writes, as given (relative to the job folder)
    std::string stdout_file;           // "" = discarded
    std::string summary;               // short text for status lines: command and first argument
};

// Checks a job's arguments as the command line would; returns "" or the problem.
using ArgumentCheck = std::function<std::string(const std::vector<std::string>& argv)>;

// Parses a job file. Every problem (not JSON, not an object, unknown command, a value that is
// no option value, arguments the command refuses, two jobs writing one file, no jobs) is an
// InputError at FILE:LINE (FILE:LINE:COL for JSON syntax).
std::vector<BatchJob> parseBatchJobs(const std::string& text, const std::string& name, const ArgumentCheck& check);

}  // namespace glossa::jobs
