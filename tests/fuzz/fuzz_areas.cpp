// Area functions and area-function sequences (CSV).
#include "FuzzReader.h"
#include "glossa/acoustics/AreaFunction_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(
        data, size, [](const std::string& t) { glossa::acoustics::parseAreaFunctionText(t, "fuzz.csv"); });
}
