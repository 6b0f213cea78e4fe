// `--nasal-port CM2` and `--nasal-port-at CM` (tube, transfer): the velopharyngeal port of every
// frame of an area-function file, overriding the file's own nasal_port_cm2 column
// (acoustics/glossa/acoustics/AreaFunction_io.h). The port's area (0 closes it), and where it
// opens, in cm from the glottis along the tract. A port needs a place: the one given, else the
// file's (the first frame that opens one). Private to the jobs layer.
#pragma once
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunction.h"
#include "glossa/jobs/Options.h"

namespace glossa::jobs {

template <class R>
Option<R> nasalPortRow(std::optional<double> R::*m) {
    return {.names = "--nasal-port",
            .field = m,
            .help =
                "velopharyngeal port area of every frame (0 closes it; overrides the file's nasal_port_cm2 "
                "column)",
            .unit = "cm2",
            .check = inRange(0, 10)};
}

template <class R>
Option<R> nasalPortAtRow(std::optional<double> R::*m) {
    return {.names = "--nasal-port-at",
            .field = m,
            .help = "where the nasal tract branches off, from the glottis (default: where the file opens its port)",
            .unit = "cm",
            .check = positive()};
}

// Opens (or closes) the port of every frame; throws InputError(file, 0, …) when a port has no
// place or lies outside a frame's tract.
inline void applyNasalPort(std::vector<acoustics::AreaFunction>& frames, const std::string& file,
                           std::optional<double> area_cm2, std::optional<double> position_cm) {
    if (!area_cm2 && !position_cm) return;
    double file_at_m = 0;  // where the file opens its first port (0: nowhere)
    for (const acoustics::AreaFunction& f : frames)
        if (f.nasalPortOpen()) {
            file_at_m = f.nasal_port_position_m;
            break;
        }
    if (!area_cm2 && file_at_m == 0)
        throw InputError(file, 0, "--nasal-port-at without --nasal-port: the file opens no port to move");
    const double at_m = position_cm ? *position_cm * 1e-2 : file_at_m;
    if (area_cm2 && *area_cm2 > 0 && !(at_m > 0))
        throw InputError(file, 0, "--nasal-port needs --nasal-port-at CM: the file opens no port to say where");
    for (acoustics::AreaFunction& f : frames) {
        if (area_cm2) f.nasal_port_area_m2 = *area_cm2 * 1e-4;
        if (!f.nasalPortOpen()) continue;
        if (position_cm || !(f.nasal_port_position_m > 0)) f.nasal_port_position_m = at_m;
        if (!(f.nasal_port_position_m < f.totalLength_m())) {
            char msg[160];
            std::snprintf(msg, sizeof msg, "the nasal port at %.4g cm lies beyond the tract's end (%.4g cm)",
                          f.nasal_port_position_m * 1e2, f.totalLength_m() * 1e2);
            throw InputError(file, 0, msg);
        }
    }
}

}  // namespace glossa::jobs
