// Progress of a long computation on stderr. On a terminal one line redrawn in place; otherwise
// (a log, a batch job, a cluster) one plain line every `interval_s` of wall time, so that a
// long run is never silent and a short one prints nothing.
#pragma once
#include <chrono>
#include <string>

namespace glossa::tools {

constexpr double kDefaultProgressInterval_s = 10;

class Progress {
public:
    Progress(std::string command, double interval_s);
    ~Progress();  // ends the terminal line
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void update(const char* stage, double fraction, const std::string& detail = "");
    // Clears the terminal line, so that a message can be printed (the next update redraws it).
    void clear();

private:
    std::string command_;
    double interval_s_;
    bool tty_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_, last_line_;
};

}  // namespace glossa::tools
