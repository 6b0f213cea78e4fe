#include "glossa/acoustics/FormantTrack_io.h"

#include <cmath>
#include <cstdio>

namespace glossa::acoustics {

std::string formatFormantTrackCsv(const FormantTrack& track) {
    std::string out = "time_s,intensity_db";
    for (int k = 1; k <= track.max_formants; ++k) out += ",F" + std::to_string(k) + "_hz,B" + std::to_string(k) + "_hz";
    out += "\n";
    char buf[64];
    for (const auto& fr : track.frames) {
        std::snprintf(buf, sizeof buf, "%.6f,", fr.time_s);
        out += buf;
        if (std::isfinite(fr.intensity_db)) {
            std::snprintf(buf, sizeof buf, "%.2f", fr.intensity_db);
            out += buf;
        }
        for (int k = 0; k < track.max_formants; ++k) {
            if (k < static_cast<int>(fr.formants.size())) {
                std::snprintf(buf, sizeof buf, ",%.2f,%.2f", fr.formants[k].frequency_hz, fr.formants[k].bandwidth_hz);
                out += buf;
            } else {
                out += ",,";
            }
        }
        out += "\n";
    }
    return out;
}

std::string formatPraatFormant(const FormantTrack& track) {
    std::string out;
    char buf[128];
    auto line = [&](const char* fmt, auto... v) {
        std::snprintf(buf, sizeof buf, fmt, v...);
        out += buf;
        out += "\n";
    };
    out += "File type = \"ooTextFile\"\nObject class = \"Formant 2\"\n\n";
    line("xmin = %.17g ", track.xmin_s);
    line("xmax = %.17g ", track.xmax_s);
    line("nx = %zu ", track.frames.size());
    line("dx = %.17g ", track.dx_s);
    line("x1 = %.17g ", track.x1_s);
    line("maxnFormants = %d ", track.max_formants);
    out += "frames []: \n";
    for (size_t i = 0; i < track.frames.size(); ++i) {
        const auto& fr = track.frames[i];
        line("    frames [%zu]:", i + 1);
        line("        intensity = %.17g ", fr.praat_intensity);
        line("        numberOfFormants = %zu ", fr.formants.size());
        out += "        formant []: \n";
        for (size_t k = 0; k < fr.formants.size(); ++k) {
            line("            formant [%zu]:", k + 1);
            line("                frequency = %.17g ", fr.formants[k].frequency_hz);
            line("                bandwidth = %.17g ", fr.formants[k].bandwidth_hz);
        }
    }
    return out;
}

}  // namespace glossa::acoustics
