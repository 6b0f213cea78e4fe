#include "glossa/InputError.h"

namespace glossa {

InputError::InputError(std::string file, int line, const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + problem), file_(std::move(file)), line_(line) {}

InputError::InputError(std::string file, int line, int column, const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + problem),
      file_(std::move(file)),
      line_(line) {}

}  // namespace glossa
