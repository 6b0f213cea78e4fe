#include "glossa/acoustics/FormantTrack_io.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "glossa/CsvTable.h"
#include "glossa/InputError.h"

namespace glossa::acoustics {

FormantTrack parseFormantTrackCsv(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    std::string line;
    int line_no = 0, width = 0;
    FormantTrack tr;
    while (std::getline(in, line)) {
        ++line_no;
        if (trim(line).empty() || trim(line)[0] == '#') continue;
        const auto f = splitFields(line);
        if (width == 0) {  // the header
            width = static_cast<int>(f.size());
            if (width < 2 || width % 2 != 0 || f[0] != "time_s" || f[1] != "intensity_db")
                throw InputError(name, line_no, "expected the header time_s,intensity_db,F1_hz,B1_hz,...");
            tr.max_formants = (width - 2) / 2;
            continue;
        }
        if (static_cast<int>(f.size()) != width)
            throw InputError(name, line_no, "expected " + std::to_string(width) + " fields");
        std::vector<double> v(width, std::numeric_limits<double>::quiet_NaN());
        for (int j = 0; j < width; ++j)
            if (!f[j].empty() && !parseFiniteDouble(f[j], v[j]))
                throw InputError(name, line_no, "not a number: '" + std::string(f[j]) + "'");
        if (std::isnan(v[0]) || (!tr.frames.empty() && v[0] <= tr.frames.back().time_s))
            throw InputError(name, line_no, "time_s must be given and increase");
        FormantFrame fr;
        fr.time_s = v[0];
        fr.intensity_db = std::isnan(v[1]) ? -std::numeric_limits<double>::infinity() : v[1];
        for (int k = 0; k < tr.max_formants && !std::isnan(v[2 + 2 * k]); ++k)
            fr.formants.push_back({v[2 + 2 * k], std::isnan(v[3 + 2 * k]) ? 0.0 : v[3 + 2 * k]});
        tr.frames.push_back(fr);
    }
    if (width == 0) throw InputError(name, 0, "empty formant file");
    if (!tr.frames.empty()) tr.x1_s = tr.frames.front().time_s;
    if (tr.frames.size() > 1) tr.dx_s = tr.frames[1].time_s - tr.frames[0].time_s;
    return tr;
}

FormantTrack readFormantTrackCsv(const std::string& path) { return parseFormantTrackCsv(readTextFile(path), path); }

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
