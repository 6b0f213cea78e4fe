// The phoneme target table (TOML).
#include "FuzzReader.h"
#include "glossa/scores/PhonemeTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(data, size,
                                      [](const std::string& t) { glossa::scores::parseTargetTable(t, "fuzz.toml"); });
}
