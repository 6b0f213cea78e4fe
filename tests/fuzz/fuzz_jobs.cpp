// Job files of `glossa batch` (JSON lines). The command-line check is left out (it is CLI11's
// parser); every other rule of the job file is exercised.
#include "BatchJobs.h"
#include "FuzzReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(data, size, [](const std::string& t) {
        glossa::jobs::parseBatchJobs(t, "fuzz.jsonl", [](const std::vector<std::string>&) { return std::string(); });
    });
}
