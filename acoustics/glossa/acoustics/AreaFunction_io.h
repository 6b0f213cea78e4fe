// Reading and writing area functions at the file edge (units in the header: cm, cm²).
//   single shape:  header `length_cm,area_cm2`, one row per section, glottis first
//   sequence:      header `time_s,length_cm,area_cm2`; rows of equal time_s form one frame
//   nasal port:    either header may end with `nasal_port_cm2`: the velopharyngeal port's area
//                  on the row of the section at whose lip end the nasal tract branches off, 0 on
//                  every other row (at most one non-zero row per frame, never the last); a frame
//                  whose rows are all 0 has its port closed. Without the column every port is
//                  closed: files without it read as they always have.
// Every problem is an InputError located at FILE:LINE. The writers add the column only when a
// port is open (splitting a section where the port falls inside it).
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
