// What a running job tells its front end: how far it is, its standard output as it comes, and
// its messages. The program draws progress on stderr (tools/program/Progress.h) and prints the
// rest; the Python module hands progress to the caller's callback (and looks at Ctrl-C there)
// and keeps the text in the result. A job never prints.
#pragma once
#include <string>

namespace glossa::jobs {

class Reporter {
public:
    virtual ~Reporter() = default;
    // `stage` of the job is `fraction` done; `detail` says more ("12 simulations, cost 0.0134").
    // May throw to stop the job (Ctrl-C in Python).
    virtual void progress(const char* /*stage*/, double /*fraction*/, const std::string& /*detail*/ = "") {}
    // The job's standard output, as it comes (`check`'s lines as each case is measured).
    virtual void print(const std::string& /*text*/) {}
    // A line for standard error (a fit's summary, a tube's scaling note, `--stats`).
    virtual void message(const std::string& /*line*/) {}
};

}  // namespace glossa::jobs
