// Formant tracks read back from CSV (`glossa plot --formants`).
#include "FuzzReader.h"
#include "glossa/acoustics/FormantTrack_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(
        data, size, [](const std::string& t) { glossa::acoustics::parseFormantTrackCsv(t, "fuzz.csv"); });
}
