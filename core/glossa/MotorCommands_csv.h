// The λ-command files of `glossa simulate` and `glossa render --commands` (one format):
//   COMMANDS: time_s,<MUSCLE>,…   one row per breakpoint, λ offsets from rest in mm
//             (negative = activation), piecewise-linear in time between rows.
#pragma once
#include <string>
#include <vector>

#include "glossa/MotorCommands.h"

namespace glossa {

// Reads a command file; every column after time_s must name one of `known_muscles`. Bad input
// (unknown muscle, no rows, times not increasing or negative, |λ| > 100 mm) is an InputError at
// FILE:LINE.
MotorCommands readMotorCommands(const std::string& path, const std::vector<std::string>& known_muscles);
MotorCommands parseMotorCommands(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& known_muscles);

// The commands in that format (times to 1 µs, λ to 1 µm), read back by readMotorCommands.
std::string motorCommandsCsv(const MotorCommands& commands);

}  // namespace glossa
