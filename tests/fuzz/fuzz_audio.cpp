// Sound files through libsndfile (WAV, FLAC, AIFF, … from memory).
#include "FuzzReader.h"
#include "glossa/acoustics/Waveform_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(data, size,
                                      [](const std::string& t) { glossa::acoustics::readSoundBytes(t, "fuzz.wav"); });
}
