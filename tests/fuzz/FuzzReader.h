// What every fuzz target checks: a reader given any bytes either returns or throws
// InputError (the FILE:LINE message the program prints, exit 2). Any other exception, a crash,
// a sanitizer report, a hang or a huge allocation is a finding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "glossa/InputError.h"

namespace glossa::fuzz {

template <class Read>
int readAnything(const uint8_t* data, size_t size, Read read) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        read(text);
    } catch (const InputError&) {}
    return 0;
}

}  // namespace glossa::fuzz
