#include "glossa/DurationLimit.h"

#include <cmath>
#include <cstdio>

#include "glossa/InputError.h"

namespace glossa {

void requireDuration(const std::string& file, int line, double duration_s, double max_s, const std::string& what,
                     const std::string& limit) {
    if (std::isfinite(duration_s) && duration_s >= 0 && duration_s <= max_s) return;
    char text[160];
    std::snprintf(text, sizeof text, " lasts %.6g s, more than the maximum %.6g s", duration_s, max_s);
    throw InputError(file, line, what + text + (limit.empty() ? "" : " (" + limit + ")"));
}

}  // namespace glossa
