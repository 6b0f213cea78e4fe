#include "glossa/acoustics/AreaFunction_io.h"

#include <cstdio>

#include "glossa/CsvTable.h"
#include "glossa/InputError.h"

namespace glossa::acoustics {
namespace {

constexpr double kCm = 1e-2, kCm2 = 1e-4;

void checkSection(const CsvTable& t, size_t row, double length_cm, double area_cm2) {
    const int line = t.row_lines[row];
    if (length_cm <= 0) throw InputError(t.file, line, "section length must be > 0 cm");
    if (area_cm2 < 0) throw InputError(t.file, line, "area must be >= 0 cm2");
    if (area_cm2 > 100) throw InputError(t.file, line, "area above 100 cm2 is not a vocal tract (units are cm2)");
    if (length_cm > 30) throw InputError(t.file, line, "section longer than 30 cm (units are cm)");
}

void finishFrame(const CsvTable& t, AreaFunctionSequence& seq, AreaFunction& frame, int first_line) {
    if (frame.sections() < 2)
        throw InputError(t.file, first_line,
                         "an area function needs at least 2 sections, found " + std::to_string(frame.sections()));
    seq.frames.push_back(std::move(frame));
    frame = AreaFunction{};
}

}  // namespace

AreaFunctionSequence parseAreaFunctionText(const std::string& text, const std::string& name) {
    return areaFunctionSequence(parseCsvTable(text, name));
}

AreaFunctionSequence areaFunctionSequence(const CsvTable& t) {
    const std::string& name = t.file;
    const bool timed = t.column("time_s") >= 0;
    if (timed)
        requireHeader(t, {"time_s", "length_cm", "area_cm2"});
    else
        requireHeader(t, {"length_cm", "area_cm2"});
    const int jl = t.column("length_cm"), ja = t.column("area_cm2"), jt = t.column("time_s");
    if (t.rows.empty()) throw InputError(name, t.header_line, "no sections after the header");

    AreaFunctionSequence seq;
    AreaFunction frame;
    int frame_line = t.row_lines[0];
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const double time = timed ? t.rows[r][jt] : 0.0;
        if (timed && time < 0) throw InputError(name, t.row_lines[r], "time must be >= 0 s");
        if (timed && frame.sections() > 0 && time != seq.time_s.back()) {
            if (time < seq.time_s.back()) throw InputError(name, t.row_lines[r], "time decreases");
            finishFrame(t, seq, frame, frame_line);
            frame_line = t.row_lines[r];
        }
        if (frame.sections() == 0) seq.time_s.push_back(time);
        checkSection(t, r, t.rows[r][jl], t.rows[r][ja]);
        frame.length_m.push_back(t.rows[r][jl] * kCm);
        frame.area_m2.push_back(t.rows[r][ja] * kCm2);
    }
    finishFrame(t, seq, frame, frame_line);
    return seq;
}

AreaFunctionSequence readAreaFunctionFile(const std::string& path) {
    return parseAreaFunctionText(readTextFile(path), path);
}

AreaFunction readAreaFunction(const std::string& path) {
    AreaFunctionSequence seq = readAreaFunctionFile(path);
    if (seq.frames.size() != 1)
        throw InputError(
            path, 0,
            "expected a single area function, found a sequence of " + std::to_string(seq.frames.size()) + " frames");
    return seq.frames[0];
}

std::string formatAreaFunction(const AreaFunction& af) {
    std::string out = "length_cm,area_cm2\n";
    char buf[64];
    for (int i = 0; i < af.sections(); ++i) {
        std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", af.length_m[i] / kCm, af.area_m2[i] / kCm2);
        out += buf;
    }
    return out;
}

std::string formatAreaFunctionSequence(const AreaFunctionSequence& seq) {
    std::string out = "time_s,length_cm,area_cm2\n";
    char buf[96];
    for (size_t f = 0; f < seq.frames.size(); ++f)
        for (int i = 0; i < seq.frames[f].sections(); ++i) {
            std::snprintf(buf, sizeof buf, "%.6f,%.6g,%.6g\n", seq.time_s[f], seq.frames[f].length_m[i] / kCm,
                          seq.frames[f].area_m2[i] / kCm2);
            out += buf;
        }
    return out;
}

}  // namespace glossa::acoustics
