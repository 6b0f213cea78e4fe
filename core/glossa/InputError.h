// InputError: a problem in a user's input file, located as FILE:LINE.
// Every reader in glossa throws this; the `glossa` program prints what() as one line on stderr
// and exits with status 2 (see ExitCode in tools/program/Commands.h).
#pragma once
#include <stdexcept>
#include <string>

namespace glossa {

class InputError : public std::runtime_error {
public:
    // line = 0 when the problem is with the file as a whole (missing, unreadable, empty).
    InputError(std::string file, int line, const std::string& problem);
    // FILE:LINE:COLUMN: problem (column 1-based), for syntax errors located within a line.
    InputError(std::string file, int line, int column, const std::string& problem);
    const std::string& file() const { return file_; }
    int line() const { return line_; }

private:
    std::string file_;
    int line_;
};

// A file that cannot be opened, read or written at all (missing, a directory, no permission, a
// name the system refuses): an InputError at line 0 for the program (exit 2, same message), told
// apart so that the Python module can raise OSError for it (the other input errors are ValueError).
class FileAccessError : public InputError {
public:
    FileAccessError(std::string file, const std::string& problem) : InputError(std::move(file), 0, problem) {}
};

// What keeps `path` from being opened as an input file, in the words of glossa's messages ("is a
// directory, not a file", "cannot open file (File name too long)", …), or "" when it opens. Never
// throws: a name the system refuses (too long, through a file, no permission) is a problem like a
// missing file. Every reader and every check of a file name inside an input uses it.
std::string inputFileProblem(const std::string& path);

// A simulation that cannot go on (diverged, inverted element, NaN); names time and place.
class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace glossa
