// The longest sound or movement a command computes unless told otherwise (`--max-duration`).
// A score ending at 1e308 s, or a time with a few zeros too many, is refused before any work
// instead of computing for hours (the pipeline runs at ≈ 0.2 × real time: 10 minutes of
// speech take ≈ 2 minutes, and as many samples as 600 s × the output rate).
#pragma once
#include <string>

namespace glossa {

constexpr double kDefaultMaxDuration_s = 600;

// Throws InputError(file, line, …) unless 0 ≤ duration_s ≤ max_s; `what` names the quantity
// ("the score, after the rate,"), `limit` the setting that sets max_s, if any ("--max-duration").
void requireDuration(const std::string& file, int line, double duration_s, double max_s, const std::string& what,
                     const std::string& limit = "");

}  // namespace glossa
