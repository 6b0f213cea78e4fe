#include "glossa/acoustics/NasalTract.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "glossa/acoustics/AreaFunction_io.h"

namespace glossa::acoustics {

// acoustics/data/nasal_tract_dang1994.csv, built in by CMake (NasalTract_data.cpp.in).
extern const char* const kNasalTractDang1994Csv;

NasalTract NasalTract::dang1994() {
    static const NasalTract shipped = [] {
        NasalTract t;
        t.cavity = parseAreaFunctionText(kNasalTractDang1994Csv, "nasal_tract_dang1994.csv").frames.at(0);
        double circle_wall_m2 = 0;  // the sections' wall if they were circular
        for (int i = 0; i < t.cavity.sections(); ++i)
            circle_wall_m2 += 2 * std::sqrt(std::numbers::pi * t.cavity.area_m2[i]) * t.cavity.length_m[i];
        t.perimeter_factor = kNasalMucosaArea_m2 / circle_wall_m2;
        return t;
    }();
    return shipped;
}

AreaFunction NasalTract::withPort(double port_area_m2) const {
    AreaFunction a = cavity;
    a.area_m2.at(0) = port_area_m2;
    return a;
}

void NasalTract::validate() const {
    if (cavity.sections() < 2) throw std::invalid_argument("nasal tract: needs at least 2 sections");
    for (int i = 0; i < cavity.sections(); ++i)
        if (!(cavity.length_m[i] > 0) || !(cavity.area_m2[i] > 0))
            throw std::invalid_argument("nasal tract: every section needs a length and an area > 0");
    if (!(perimeter_factor >= 1 && perimeter_factor <= 10))
        throw std::invalid_argument("nasal tract: perimeter_factor must be within 1..10");
}

}  // namespace glossa::acoustics
