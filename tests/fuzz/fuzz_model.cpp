// The tongue model (JSON).
#include "FuzzReader.h"
#include "glossa/biomech/TongueModel.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(data, size,
                                      [](const std::string& t) { glossa::biomech::parseTongueModel(t, "fuzz.json"); });
}
