#include "glossa/acoustics/AreaFunction_io.h"

#include <cmath>
#include <cstdio>

#include "glossa/CsvTable.h"
#include "glossa/InputError.h"

namespace glossa::acoustics {
namespace {

constexpr double kCm = 1e-2, kCm2 = 1e-4;
constexpr const char* kPortColumn = "nasal_port_cm2";

void checkSection(const CsvTable& t, size_t row, double length_cm, double area_cm2) {
    const int line = t.row_lines[row];
    if (length_cm <= 0) throw InputError(t.file, line, "section length must be > 0 cm");
    if (area_cm2 < 0) throw InputError(t.file, line, "area must be >= 0 cm2");
    if (area_cm2 > 100) throw InputError(t.file, line, "area above 100 cm2 is not a vocal tract (units are cm2)");
    if (length_cm > 30) throw InputError(t.file, line, "section longer than 30 cm (units are cm)");
}

void checkPort(const CsvTable& t, size_t row, double port_cm2) {
    const int line = t.row_lines[row];
    if (port_cm2 < 0) throw InputError(t.file, line, "nasal port area must be >= 0 cm2");
    if (port_cm2 > 10)
        throw InputError(t.file, line, "nasal port above 10 cm2 is not a velopharyngeal port (units are cm2)");
}

// A frame being read: its sections, and the line of the row that carries its port (0: none).
struct FrameReader {
    AreaFunction frame;
    int first_line = 0, port_line = 0;

    void addPort(const CsvTable& t, size_t row, double port_cm2) {
        if (port_cm2 == 0) return;
        if (port_line > 0)
            throw InputError(t.file, t.row_lines[row],
                             "a second nasal port in one frame (the first is at line " + std::to_string(port_line) +
                                 "); give the port's area on the one row at whose lip end it opens");
        port_line = t.row_lines[row];
        frame.nasal_port_area_m2 = port_cm2 * kCm2;
        frame.nasal_port_position_m = frame.totalLength_m();  // this row's section is already added
    }

    void finish(const CsvTable& t, AreaFunctionSequence& seq, int last_line) {
        if (frame.sections() < 2)
            throw InputError(t.file, first_line,
                             "an area function needs at least 2 sections, found " + std::to_string(frame.sections()));
        if (port_line > 0 && port_line == last_line)
            throw InputError(t.file, port_line,
                             "the nasal port opens at the lips (the frame's last section); it opens between two "
                             "sections");
        seq.frames.push_back(std::move(frame));
        *this = FrameReader{};
    }
};

}  // namespace

AreaFunctionSequence parseAreaFunctionText(const std::string& text, const std::string& name) {
    return areaFunctionSequence(parseCsvTable(text, name));
}

AreaFunctionSequence areaFunctionSequence(const CsvTable& t) {
    const std::string& name = t.file;
    const bool timed = t.column("time_s") >= 0, nasal = t.column(kPortColumn) >= 0;
    std::vector<std::string> header = {"length_cm", "area_cm2"};
    if (timed) header.insert(header.begin(), "time_s");
    if (nasal) header.push_back(kPortColumn);
    requireHeader(t, header);
    const int jl = t.column("length_cm"), ja = t.column("area_cm2"), jt = t.column("time_s"),
              jp = t.column(kPortColumn);
    if (t.rows.empty()) throw InputError(name, t.header_line, "no sections after the header");

    AreaFunctionSequence seq;
    FrameReader f;
    f.first_line = t.row_lines[0];
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const double time = timed ? t.rows[r][jt] : 0.0;
        if (timed && time < 0) throw InputError(name, t.row_lines[r], "time must be >= 0 s");
        if (timed && f.frame.sections() > 0 && time != seq.time_s.back()) {
            if (time < seq.time_s.back()) throw InputError(name, t.row_lines[r], "time decreases");
            f.finish(t, seq, t.row_lines[r - 1]);
            f.first_line = t.row_lines[r];
        }
        if (f.frame.sections() == 0) seq.time_s.push_back(time);
        checkSection(t, r, t.rows[r][jl], t.rows[r][ja]);
        f.frame.length_m.push_back(t.rows[r][jl] * kCm);
        f.frame.area_m2.push_back(t.rows[r][ja] * kCm2);
        if (nasal) {
            checkPort(t, r, t.rows[r][jp]);
            f.addPort(t, r, t.rows[r][jp]);
        }
    }
    f.finish(t, seq, t.row_lines.back());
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

namespace {

// The sections as the file has them: a section that the port falls inside is split there, so the
// port lies at the lip end of a row; `port_row` is that row (-1: the port is closed).
AreaFunction withPortAtRowEnd(const AreaFunction& af, int& port_row) {
    port_row = -1;
    if (!af.nasalPortOpen()) return af;
    AreaFunction out = af;
    double end = 0;
    for (int i = 0; i < out.sections(); ++i) {
        end += out.length_m[i];
        const double gap = end - af.nasal_port_position_m;
        if (std::abs(gap) <= 1e-9) {
            port_row = i;
            break;
        }
        if (gap > 0) {  // split section i at the port
            out.length_m.insert(out.length_m.begin() + i + 1, gap);
            out.length_m[i] -= gap;
            out.area_m2.insert(out.area_m2.begin() + i + 1, out.area_m2[i]);
            port_row = i;
            break;
        }
    }
    return out;
}

void appendRows(std::string& out, const AreaFunction& af, const char* time, bool port_column) {
    int port_row = -1;
    const AreaFunction rows = withPortAtRowEnd(af, port_row);
    char buf[128];
    for (int i = 0; i < rows.sections(); ++i) {
        int n = std::snprintf(buf, sizeof buf, "%s%.6g,%.6g", time, rows.length_m[i] / kCm, rows.area_m2[i] / kCm2);
        if (port_column)
            n += std::snprintf(buf + n, sizeof buf - n, ",%.6g", i == port_row ? af.nasal_port_area_m2 / kCm2 : 0.0);
        std::snprintf(buf + n, sizeof buf - n, "\n");
        out += buf;
    }
}

}  // namespace

std::string formatAreaFunction(const AreaFunction& af) {
    const bool port = af.nasalPortOpen();
    std::string out = port ? "length_cm,area_cm2,nasal_port_cm2\n" : "length_cm,area_cm2\n";
    appendRows(out, af, "", port);
    return out;
}

std::string formatAreaFunctionSequence(const AreaFunctionSequence& seq) {
    bool port = false;
    for (const AreaFunction& f : seq.frames) port = port || f.nasalPortOpen();
    std::string out = port ? "time_s,length_cm,area_cm2,nasal_port_cm2\n" : "time_s,length_cm,area_cm2\n";
    char time[32];
    for (size_t f = 0; f < seq.frames.size(); ++f) {
        std::snprintf(time, sizeof time, "%.6f,", seq.time_s[f]);
        appendRows(out, seq.frames[f], time, port);
    }
    return out;
}

}  // namespace glossa::acoustics
