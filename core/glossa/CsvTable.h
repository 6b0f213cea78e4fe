// CsvTable: a numeric CSV file with a header line, read with every value's line number kept so
// that later checks (monotonic time, positive length …) can report FILE:LINE.
// Format: comma-separated; blank lines and lines starting with '#' are ignored; the first other
// line is the header; every value must be a finite decimal number (NaN and Inf are rejected).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace glossa {

struct CsvTable {
    std::string file;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;  // rows[i][j] = value of columns[j]
    std::vector<int> row_lines;             // 1-based line number of rows[i]
    int header_line = 0;

    // Index of a column, or -1.
    int column(std::string_view name) const;
    // Throws InputError at the header line if a required column is absent.
    int requireColumn(std::string_view name) const;
};

// Reads a CSV file. Throws InputError for a missing/unreadable file, an empty file, a row with a
// different number of fields than the header, or a non-numeric / non-finite value.
CsvTable readCsvTable(const std::string& path);

// Parses from memory; `name` is used in error messages.
CsvTable parseCsvTable(std::string_view text, const std::string& name);

// Requires the header to be exactly `expected` (same names, same order).
void requireHeader(const CsvTable& table, const std::vector<std::string>& expected);

// Reads a whole file into a string; throws FileAccessError(path, …) (line 0) if it cannot be
// opened or read (inputFileProblem) or holds more than 256 MiB.
std::string readTextFile(const std::string& path);

// Splits on `sep`, trimming blanks around each field.
std::vector<std::string_view> splitFields(std::string_view line, char sep = ',');
std::string_view trim(std::string_view s);

// Parses a finite double; false when `s` is not exactly one finite number.
bool parseFiniteDouble(std::string_view s, double& value);

}  // namespace glossa
