// The numeric CSV table under the area files, and the two formats read from it: the λ-command
// files of `glossa simulate` (some GIPSA muscles as the known names) and the motion files of
// `glossa analyze`.
#include "FuzzReader.h"
#include "glossa/CsvTable.h"
#include "glossa/MotorCommands_csv.h"
#include "glossa/biomech/LandmarkTracks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glossa::fuzz::readAnything(data, size, [](const std::string& t) {
        const glossa::CsvTable table = glossa::parseCsvTable(t, "fuzz.csv");
        try {
            (void)glossa::biomech::parseLandmarkTracks(t, "fuzz.csv");
        } catch (const glossa::InputError&) {}
        table.requireColumn("time_s");
        const glossa::MotorCommands c = glossa::parseMotorCommands(t, "fuzz.csv", {"GGP", "GGM", "STY", "HG"});
        (void)c.at(c.time_s.back() * 0.5);
    });
}
