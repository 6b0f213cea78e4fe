// Reading and writing area functions at the file edge (units in the header: cm, cm²).
//   single shape:  header `length_cm,area_cm2`, one row per section, glottis first
//   sequence:      header `time_s,length_cm,area_cm2`; rows of equal time_s form one frame
// Every problem is an InputError located at FILE:LINE.
#pragma once
#include <string>

#include "glossa/CsvTable.h"
#include "glossa/acoustics/AreaFunction.h"

namespace glossa::acoustics {

// Reads either format; a single shape becomes a one-frame sequence at t = 0.
AreaFunctionSequence readAreaFunctionFile(const std::string& path);
// Same, from text in memory (`name` appears in messages).
AreaFunctionSequence parseAreaFunctionText(const std::string& text, const std::string& name);
// Same, from a table already read (or built from an array: Python's `glossa.AreaFunction`): the
// one place where rows become shapes, cm → m and cm² → m², with every check.
AreaFunctionSequence areaFunctionSequence(const CsvTable& table);
// Reads a file that must hold a single shape (or a one-frame sequence).
AreaFunction readAreaFunction(const std::string& path);

std::string formatAreaFunction(const AreaFunction& af);
std::string formatAreaFunctionSequence(const AreaFunctionSequence& seq);

}  // namespace glossa::acoustics
