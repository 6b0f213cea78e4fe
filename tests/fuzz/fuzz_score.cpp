// The score reader: text scores and Praat TextGrids, long and short formats.
#include "FuzzReader.h"
#include "glossa/scores/Score.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(data, size,
                                      [](const std::string& t) { glossa::scores::parseScore(t, "fuzz.score"); });
}
