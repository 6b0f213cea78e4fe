#include "glossa/CsvTable.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "glossa/InputError.h"

namespace glossa {

int CsvTable::column(std::string_view name) const {
    for (size_t j = 0; j < columns.size(); ++j)
        if (columns[j] == name) return static_cast<int>(j);
    return -1;
}

int CsvTable::requireColumn(std::string_view name) const {
    int j = column(name);
    if (j < 0) throw InputError(file, header_line, "missing column '" + std::string(name) + "'");
    return j;
}

std::string_view trim(std::string_view s) {
    const char* blanks = " \t\r\n";
    size_t b = s.find_first_not_of(blanks);
    if (b == std::string_view::npos) return {};
    size_t e = s.find_last_not_of(blanks);
    return s.substr(b, e - b + 1);
}

std::vector<std::string_view> splitFields(std::string_view line, char sep) {
    std::vector<std::string_view> out;
    size_t start = 0;
    while (true) {
        size_t pos = line.find(sep, start);
        out.push_back(trim(line.substr(start, pos == std::string_view::npos ? pos : pos - start)));
        if (pos == std::string_view::npos) break;
        start = pos + 1;
    }
    return out;
}

bool parseFiniteDouble(std::string_view s, double& value) {
    if (s.empty()) return false;
    if (s.front() == '+') s.remove_prefix(1);
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(value);
}

std::string readTextFile(const std::string& path) {
    if (const std::string problem = inputFileProblem(path); !problem.empty()) throw FileAccessError(path, problem);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileAccessError(path, std::string("cannot open file (") + std::strerror(errno) + ")");
    // Read in blocks up to a bound, so that a device or pipe that never ends (/dev/zero) is
    // refused as input instead of exhausting memory; every glossa text input is far smaller.
    constexpr std::size_t kMaxBytes = std::size_t{1} << 28;
    std::string text;
    char block[1 << 16];
    while (in.read(block, sizeof block) || in.gcount() > 0) {
        text.append(block, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxBytes) throw FileAccessError(path, "larger than 256 MiB: not a glossa input file");
    }
    if (in.bad()) throw FileAccessError(path, "read error");
    return text;
}

static bool looksBinary(std::string_view text) { return text.find('\0') != std::string_view::npos; }

CsvTable parseCsvTable(std::string_view text, const std::string& name) {
    CsvTable t;
    t.file = name;
    if (looksBinary(text)) throw InputError(name, 1, "not a text file (contains NUL bytes)");
    int line_no = 0;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find('\n', start);
        std::string_view line = text.substr(start, end == std::string_view::npos ? end : end - start);
        start = (end == std::string_view::npos) ? text.size() + 1 : end + 1;
        ++line_no;
        std::string_view tl = trim(line);
        if (tl.empty() || tl.front() == '#') continue;
        auto fields = splitFields(tl);
        if (t.columns.empty()) {
            for (auto f : fields) {
                if (f.empty()) throw InputError(name, line_no, "empty column name in header");
                t.columns.emplace_back(f);
            }
            t.header_line = line_no;
            continue;
        }
        if (fields.size() != t.columns.size())
            throw InputError(
                name, line_no,
                "expected " + std::to_string(t.columns.size()) + " fields, found " + std::to_string(fields.size()));
        std::vector<double> row(fields.size());
        for (size_t j = 0; j < fields.size(); ++j)
            if (!parseFiniteDouble(fields[j], row[j]))
                throw InputError(
                    name, line_no,
                    "'" + std::string(fields[j]) + "' in column '" + t.columns[j] + "' is not a finite number");
        t.rows.push_back(std::move(row));
        t.row_lines.push_back(line_no);
    }
    if (t.columns.empty()) throw InputError(name, 0, "empty file: no header line");
    return t;
}

CsvTable readCsvTable(const std::string& path) { return parseCsvTable(readTextFile(path), path); }

void requireHeader(const CsvTable& table, const std::vector<std::string>& expected) {
    std::string want;
    for (size_t i = 0; i < expected.size(); ++i) want += (i ? "," : "") + expected[i];
    if (table.columns != expected) {
        std::string got;
        for (size_t i = 0; i < table.columns.size(); ++i) got += (i ? "," : "") + table.columns[i];
        throw InputError(table.file, table.header_line, "header is '" + got + "', expected '" + want + "'");
    }
}

}  // namespace glossa
