// core/: the file-edge utilities every stage shares — CsvTable (values with their line numbers,
// FILE:LINE errors), AtomicFile (no output file unless complete), PiecewiseLinear (the one
// interpolation rule), findDataFile (installed data before the source tree), the λ-command files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "glossa/AtomicFile.h"
#include "glossa/CsvTable.h"
#include "glossa/DataFiles.h"
#include "glossa/InputError.h"
#include "glossa/MotorCommands_csv.h"
#include "glossa/PiecewiseLinear.h"

namespace fs = std::filesystem;
using namespace glossa;

namespace {

// A folder of the running test's own, removed at its end.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::path(::testing::TempDir()) / ("glossa-" + std::string(info->test_suite_name()) + "-" +
                                                  info->name() + "-" + std::to_string(::getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The line an InputError names, or -1 when `f` throws nothing.
template <class F>
int errorLine(F f) {
    try {
        f();
    } catch (const InputError& e) { return e.line(); }
    return -1;
}

}  // namespace

TEST(CsvTable, KeepsEachRowsLineAndSkipsCommentsAndBlankLines) {
    const CsvTable t = parseCsvTable("# a comment\n\ntime_s, x\n0,1.5\n# another\n\n0.5 , -2e-3\n", "t.csv");
    EXPECT_EQ(t.file, "t.csv");
    EXPECT_EQ(t.header_line, 3);
    ASSERT_EQ(t.columns, (std::vector<std::string>{"time_s", "x"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0], (std::vector<double>{0, 1.5}));
    EXPECT_EQ(t.rows[1], (std::vector<double>{0.5, -2e-3}));
    EXPECT_EQ(t.row_lines, (std::vector<int>{4, 7}));
    EXPECT_EQ(t.column("x"), 1);
    EXPECT_EQ(t.column("y"), -1);
}

TEST(CsvTable, EveryProblemNamesItsLine) {
    EXPECT_EQ(errorLine([] { parseCsvTable("a,b\n1,2\n3\n", "t"); }), 3);      // field count
    EXPECT_EQ(errorLine([] { parseCsvTable("a,b\n1,2\n3,nan\n", "t"); }), 3);  // not finite
    EXPECT_EQ(errorLine([] { parseCsvTable("a,b\n1,inf\n", "t"); }), 2);
    EXPECT_EQ(errorLine([] { parseCsvTable("a,b\n1,2x\n", "t"); }), 2);              // not a number
    EXPECT_EQ(errorLine([] { parseCsvTable("a,,b\n", "t"); }), 1);                   // empty name
    EXPECT_EQ(errorLine([] { parseCsvTable("# only a comment\n\n", "t"); }), 0);     // no header
    EXPECT_EQ(errorLine([] { parseCsvTable(std::string("a\n\0\n", 4), "t"); }), 1);  // binary
    const CsvTable t = parseCsvTable("\na,b\n1,2\n", "t");
    EXPECT_EQ(errorLine([&] { t.requireColumn("c"); }), 2);
    EXPECT_EQ(errorLine([&] { requireHeader(t, {"b", "a"}); }), 2);
    EXPECT_EQ(errorLine([&] { requireHeader(t, {"a", "b"}); }), -1);
    EXPECT_EQ(errorLine([] { readCsvTable("/nonexistent/glossa.csv"); }), 0);
}

TEST(CsvTable, ReadsAFileUnderItsPath) {
    const TempDir d;
    const std::string path = d / "t.csv";
    std::ofstream(path) << "a\n1\n2\n";
    const CsvTable t = readCsvTable(path);
    EXPECT_EQ(t.file, path);
    EXPECT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.row_lines, (std::vector<int>{2, 3}));
}

// A file that cannot be opened is a FileAccessError (Python: OSError), a bad one a plain InputError.
TEST(CsvTable, AFileThatCannotBeOpenedIsAFileAccessError) {
    const TempDir d;
    EXPECT_THROW(readTextFile(d / "missing.csv"), FileAccessError);
    EXPECT_THROW(readTextFile(d.path().string()), FileAccessError);  // a directory
    const std::string bad = d / "bad.csv";
    std::ofstream(bad) << "a\nx\n";
    try {
        readCsvTable(bad);
        ADD_FAILURE() << "no error";
    } catch (const FileAccessError&) {
        ADD_FAILURE() << "a readable file is not a FileAccessError";
    } catch (const InputError& e) { EXPECT_EQ(e.line(), 2); }
}

TEST(AtomicFile, TheFileAppearsOnlyOnCommit) {
    const TempDir d;
    const std::string path = d / "out.txt";
    {
        AtomicFile f(path);
        EXPECT_EQ(f.finalPath(), path);
        EXPECT_EQ(fs::path(f.temporaryPath()).parent_path(), d.path());  // same folder: rename is atomic
        std::ofstream(f.temporaryPath()) << "complete";
        EXPECT_FALSE(fs::exists(path));
        f.commit();
        EXPECT_FALSE(fs::exists(f.temporaryPath()));
    }
    EXPECT_EQ(slurp(path), "complete");
}

TEST(AtomicFile, WithoutCommitNothingIsLeftAndAnOldFileIsKept) {
    const TempDir d;
    const std::string path = d / "out.txt";
    std::ofstream(path) << "old";
    std::string temp;
    {
        AtomicFile f(path);
        temp = f.temporaryPath();
        std::ofstream(temp) << "half-writ";
    }  // e.g. an exception: never committed
    EXPECT_FALSE(fs::exists(temp));
    EXPECT_EQ(slurp(path), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(d.path()), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, WriteTextReplacesAndFailsLoudly) {
    const TempDir d;
    const std::string path = d / "out.txt";
    std::ofstream(path) << "old";
    writeTextFileAtomically(path, "new text\n");
    EXPECT_EQ(slurp(path), "new text\n");
    EXPECT_THROW(writeTextFileAtomically(d / "no/such/folder/out.txt", "x"), std::runtime_error);
    EXPECT_EQ(std::distance(fs::directory_iterator(d.path()), fs::directory_iterator{}), 1);
}

TEST(PiecewiseLinear, LinearBetweenBreakpointsAndHeldOutside) {
    const std::vector<double> t{0.0, 1.0, 3.0}, v{10.0, 20.0, -20.0};
    EXPECT_EQ(PiecewiseLinear::at(t, -5).of(v), 10.0);
    EXPECT_EQ(PiecewiseLinear::at(t, 0.0).of(v), 10.0);
    EXPECT_DOUBLE_EQ(PiecewiseLinear::at(t, 0.25).of(v), 12.5);
    EXPECT_EQ(PiecewiseLinear::at(t, 1.0).of(v), 20.0);  // a breakpoint exactly
    EXPECT_DOUBLE_EQ(PiecewiseLinear::at(t, 2.0).of(v), 0.0);
    EXPECT_EQ(PiecewiseLinear::at(t, 3.0).of(v), -20.0);
    EXPECT_EQ(PiecewiseLinear::at(t, 9.0).of(v), -20.0);
    const PiecewiseLinear p = PiecewiseLinear::at(t, 2.5);
    EXPECT_EQ(p.lo, 1u);
    EXPECT_EQ(p.hi, 2u);
    EXPECT_DOUBLE_EQ(p.w, 0.75);
    // One breakpoint: a constant.
    const PiecewiseLinear one = PiecewiseLinear::at(std::vector<double>{2.0}, 7.0);
    EXPECT_EQ(one.lo, 0u);
    EXPECT_EQ(one.hi, 0u);
    EXPECT_EQ(one.of(std::vector<double>{4.0}), 4.0);
}

TEST(PiecewiseLinear, PointsCarryingTheirTimeAndRows) {
    struct Point {
        double time_s, value;
    };
    const std::vector<Point> pts{{0.0, 1.0}, {2.0, 3.0}};
    const PiecewiseLinear p = PiecewiseLinear::at(pts, 0.5, &Point::time_s);
    EXPECT_DOUBLE_EQ(p.mix(pts[p.lo].value, pts[p.hi].value), 1.5);
    const std::vector<std::vector<double>> rows{{0.0, 10.0}, {4.0, 30.0}};
    EXPECT_EQ(interpolateRows({0.0, 2.0}, rows, 1.0), (std::vector<double>{2.0, 20.0}));
    EXPECT_EQ(interpolateRows({0.0, 2.0}, rows, -1.0), rows[0]);
    EXPECT_EQ(interpolateRows({0.0, 2.0}, rows, 5.0), rows[1]);
}

TEST(DataFiles, EnvironmentThenInstalledThenSourceTree) {
    const TempDir d;
    fs::create_directories(d.path() / "env");
    fs::create_directories(d.path() / "src");
    std::ofstream(d / "env/x.txt") << "env";
    std::ofstream(d / "src/x.txt") << "src";
    ASSERT_EQ(::setenv("GLOSSA_DATA_DIR", (d / "env").c_str(), 1), 0);
    EXPECT_EQ(findDataFile("x.txt", d / "src"), d / "env/x.txt");
    EXPECT_EQ(findDataFile("y.txt", d / "src"), d / "src/y.txt");  // not in the variable's folder
    ASSERT_EQ(::unsetenv("GLOSSA_DATA_DIR"), 0);
    EXPECT_EQ(findDataFile("x.txt", d / "src"), d / "src/x.txt");
    EXPECT_FALSE(executableDirectory().empty());
}

// The λ-command files (`glossa simulate` reads them, `glossa render --commands` writes them):
// what is written reads back to its 1-µm resolution; bad files fail at their line.
TEST(MotorCommandsCsv, WrittenCommandsReadBackAndBadOnesFailAtTheirLine) {
    MotorCommands c;
    c.muscles = {"GGP", "STY"};
    c.time_s = {0, 0.065, 0.1155};
    c.offset_m = {{0, 0}, {-0.0108123, -0.0459}, {-0.003, 0.0004}};
    const std::string text = motorCommandsCsv(c);
    const MotorCommands r = parseMotorCommands(text, "c.csv", {"GGP", "HG", "STY"});
    ASSERT_EQ(r.muscles, c.muscles);
    ASSERT_EQ(r.time_s.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(r.time_s[i], c.time_s[i], 1e-9);
        for (size_t m = 0; m < 2; ++m) EXPECT_NEAR(r.offset_m[i][m], c.offset_m[i][m], 0.6e-6);
    }
    EXPECT_NEAR(r.at(0.09)[1], c.at(0.09)[1], 1e-6);  // the same piecewise-linear commands
    auto lineOf = [](const std::string& bad) {
        try {
            parseMotorCommands(bad, "bad.csv", {"GGP", "STY"});
        } catch (const InputError& e) { return e.line(); }
        return -1;
    };
    EXPECT_EQ(lineOf("time_s,GGP\n0,0\n0.1,-5\n0.1,-6\n"), 4);  // time not increasing
    EXPECT_EQ(lineOf("time_s,GGP\n0,0\n0.1,-150\n"), 3);        // beyond ±100 mm
    EXPECT_EQ(lineOf("time_s,XYZ\n0,0\n"), 1);                  // unknown muscle
    EXPECT_EQ(lineOf("time_s,GGP,GGP\n0,0,0\n"), 1);            // a muscle twice
    EXPECT_EQ(lineOf("t,GGP\n0,0\n"), 1);                       // first column not time_s
    EXPECT_EQ(lineOf("time_s,GGP\n-1,0\n"), 2);                 // negative time
    EXPECT_EQ(lineOf("time_s,GGP\n"), 1);                       // no rows
}
