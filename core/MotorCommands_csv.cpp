#include "glossa/MotorCommands_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "glossa/CsvTable.h"
#include "glossa/InputError.h"

namespace glossa {

namespace {

constexpr double kMaxOffset_mm = 100;  // beyond any muscle's range (the model's fibres are 20–80 mm)

MotorCommands commandsFromTable(const CsvTable& t, const std::vector<std::string>& known) {
    if (t.columns.empty() || t.columns[0] != "time_s")
        throw InputError(t.file, t.header_line, "the first column must be time_s");
    MotorCommands c;
    for (size_t j = 1; j < t.columns.size(); ++j) {
        if (std::find(known.begin(), known.end(), t.columns[j]) == known.end()) {
            std::string names;
            for (const auto& n : known) names += (names.empty() ? "" : " ") + n;
            throw InputError(t.file, t.header_line, "unknown muscle '" + t.columns[j] + "' (known: " + names + ")");
        }
        if (std::find(c.muscles.begin(), c.muscles.end(), t.columns[j]) != c.muscles.end())
            throw InputError(t.file, t.header_line, "muscle '" + t.columns[j] + "' given twice");
        c.muscles.push_back(t.columns[j]);
    }
    if (t.rows.empty()) throw InputError(t.file, t.header_line, "no command rows");
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const double time = t.rows[r][0];
        if (time < 0) throw InputError(t.file, t.row_lines[r], "time must be >= 0 s");
        if (!c.time_s.empty() && time <= c.time_s.back())
            throw InputError(t.file, t.row_lines[r], "time must increase");
        c.time_s.push_back(time);
        std::vector<double> row;
        for (size_t j = 1; j < t.columns.size(); ++j) {
            const double mm = t.rows[r][j];
            if (std::abs(mm) > kMaxOffset_mm) throw InputError(t.file, t.row_lines[r], "λ offset beyond ±100 mm");
            row.push_back(mm * 1e-3);
        }
        c.offset_m.push_back(row);
    }
    return c;
}

}  // namespace

MotorCommands readMotorCommands(const std::string& path, const std::vector<std::string>& known_muscles) {
    return commandsFromTable(readCsvTable(path), known_muscles);
}

MotorCommands parseMotorCommands(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& known_muscles) {
    return commandsFromTable(parseCsvTable(text, name), known_muscles);
}

std::string motorCommandsCsv(const MotorCommands& c) {
    std::string out = "time_s";
    for (const auto& m : c.muscles) out += "," + m;
    out += "\n";
    char buf[48];
    for (size_t r = 0; r < c.time_s.size(); ++r) {
        std::snprintf(buf, sizeof buf, "%.6f", c.time_s[r]);
        out += buf;
        for (const double v : c.offset_m[r]) {
            std::snprintf(buf, sizeof buf, ",%.3f", v * 1e3);
            out += buf;
        }
        out += "\n";
    }
    return out;
}

}  // namespace glossa
