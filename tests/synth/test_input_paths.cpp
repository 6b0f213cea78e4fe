// Every reader, given a path the system refuses — a name too long, a folder, a path through a
// file, a missing file — raises an InputError naming that path at line 0 in one line, and
// nothing else (no std::filesystem_error, no runtime_error): the program prints it as
// FILE:LINE: problem with exit 2, Python as OSError. A check suite naming such a score is an
// error at the suite's line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "glossa/CsvTable.h"
#include "glossa/InputError.h"
#include "glossa/MotorCommands_csv.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/FormantTrack_io.h"
#include "glossa/acoustics/Waveform_io.h"
#include "glossa/biomech/LandmarkTracks.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/scores/TextGrid.h"
#include "glossa/synth/CheckSuite.h"

namespace fs = std::filesystem;
using namespace glossa;

namespace {

struct Reader {
    const char* name;
    std::function<void(const std::string&)> read;
};

const std::vector<Reader>& readers() {
    static const std::vector<Reader> r = {
        {"text", [](const std::string& p) { readTextFile(p); }},
        {"csv", [](const std::string& p) { readCsvTable(p); }},
        {"score", [](const std::string& p) { scores::readScore(p); }},
        {"textgrid", [](const std::string& p) { scores::readIntervalTier(p); }},
        {"targets", [](const std::string& p) { scores::readTargetTable(p); }},
        {"model", [](const std::string& p) { biomech::readTongueModel(p); }},
        {"suite", [](const std::string& p) { synth::readCheckSuite(p); }},
        {"area sequence", [](const std::string& p) { acoustics::readAreaFunctionFile(p); }},
        {"area function", [](const std::string& p) { acoustics::readAreaFunction(p); }},
        {"commands", [](const std::string& p) { readMotorCommands(p, {"GGP"}); }},
        {"motion", [](const std::string& p) { biomech::readLandmarkTracks(p); }},
        {"formant track", [](const std::string& p) { acoustics::readFormantTrackCsv(p); }},
        {"sound", [](const std::string& p) { acoustics::readSoundFile(p); }},
    };
    return r;
}

class RefusedPaths : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("glossa_paths_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        std::ofstream(dir_ / "file") << "0 0.1 _\n";
    }
    void TearDown() override { fs::remove_all(dir_); }
    // Paths the system refuses or that name no file: each must be an InputError at line 0.
    std::vector<std::string> refused() const {
        std::string deep = dir_.string();  // beyond PATH_MAX (4096) in components of 200
        while (deep.size() < 5000) deep += "/" + std::string(200, 'd');
        return {(dir_ / std::string(300, 'x')).string() + ".score",  // one name beyond NAME_MAX (255)
                deep + "/a.score",
                (dir_ / "file" / "a.score").string(),  // through a regular file
                dir_.string(),                         // a folder
                (dir_ / "missing.score").string(),
                ""};
    }
    fs::path dir_;
};

TEST_F(RefusedPaths, EveryReaderRaisesAFileAccessErrorNamingThePathAtLineZero) {
    for (const Reader& r : readers())
        for (const std::string& path : refused()) {
            SCOPED_TRACE(std::string(r.name) + " reading '" + path.substr(0, 80) + "…' (" +
                         std::to_string(path.size()) + " characters)");
            try {
                r.read(path);
                ADD_FAILURE() << "no error";
            } catch (const FileAccessError& e) {
                EXPECT_EQ(e.file(), path);
                EXPECT_EQ(e.line(), 0);
                const std::string what = e.what();
                EXPECT_EQ(what.rfind(path + ":0: ", 0), 0u) << what.substr(0, 200);
                EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
            } catch (const std::exception& e) { ADD_FAILURE() << "not a FileAccessError: " << e.what(); }
        }
}

TEST_F(RefusedPaths, AnEndlessInputIsRefusedNotReadIntoMemory) {
    try {
        readTextFile("/dev/zero");
        ADD_FAILURE() << "no error";
    } catch (const FileAccessError& e) {
        EXPECT_EQ(std::string(e.what()), "/dev/zero:0: larger than 256 MiB: not a glossa input file");
    }
}

TEST_F(RefusedPaths, ASuiteNamingARefusedScoreIsAnErrorAtItsLine) {
    const std::string suite = (dir_ / "suite.toml").string();
    for (const std::string& path : refused()) {
        if (path.empty()) continue;  // an empty name is the suite's own "must be a file name"
        const std::string text =
            "[[case]]\nname = \"a\"\nscore = \"" + path + "\"\n[[case.expect]]\nsegment = \"a\"\nclosure = false\n";
        SCOPED_TRACE(path.substr(0, 80));
        try {
            synth::parseCheckSuite(text, suite);
            ADD_FAILURE() << "no error";
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), suite);
            EXPECT_EQ(e.line(), 3);
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        } catch (const std::exception& e) { ADD_FAILURE() << "not an InputError: " << e.what(); }
    }
}

}  // namespace
