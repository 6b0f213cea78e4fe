// Check suites (TOML); score files are looked for beside the (non-existent) suite.
#include "FuzzReader.h"
#include "glossa/synth/CheckSuite.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(
        data, size, [](const std::string& t) { glossa::synth::parseCheckSuite(t, "/nonexistent/fuzz.toml"); });
}
