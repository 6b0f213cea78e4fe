#include "Progress.h"

#include <unistd.h>

#include <cstdio>

namespace glossa::tools {

Progress::Progress(std::string command, double interval_s)
    : command_(std::move(command)),
      interval_s_(interval_s),
      tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()),
      last_line_(start_) {}

Progress::~Progress() {
    if (drawn_) std::fprintf(stderr, "\n");
}

void Progress::update(const char* stage, double fraction, const std::string& detail) {
    const std::string more = detail.empty() ? "" : " (" + detail + ")";
    if (tty_) {
        std::fprintf(stderr, "\r\033[K%s: %-8s %3.0f %%%s", command_.c_str(), stage, 100 * fraction, more.c_str());
        drawn_ = true;
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_line_).count() < interval_s_) return;
    last_line_ = now;
    std::fprintf(stderr, "%s: %s %.0f %% after %.0f s%s\n", command_.c_str(), stage, 100 * fraction,
                 std::chrono::duration<double>(now - start_).count(), more.c_str());
}

void Progress::clear() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r\033[K");
    drawn_ = false;
}

}  // namespace glossa::tools
