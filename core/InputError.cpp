#include "glossa/InputError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace glossa {

InputError::InputError(std::string file, int line, const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + problem), file_(std::move(file)), line_(line) {}

InputError::InputError(std::string file, int line, int column, const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + problem),
      file_(std::move(file)),
      line_(line) {}

std::string inputFileProblem(const std::string& path) {
    std::error_code ec;  // the non-throwing overloads: a refused name is an answer, not an exception
    if (std::filesystem::is_directory(path, ec)) return "is a directory, not a file";
    errno = 0;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return std::string("cannot open file (") + std::strerror(errno != 0 ? errno : ENOENT) + ")";
    std::fclose(f);
    return "";
}

}  // namespace glossa
