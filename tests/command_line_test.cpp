// The raycaster program as a user runs it: exit statuses, messages, files on disk.
// Exit 0 done, 2 bad arguments (message names flag, value, allowed range), 1 runtime
// failure with one line of explanation; never a file left behind on failure.
#include "host/image/image.h"
#include "host/reference/reference.h"
#include "host/render/conditioning.h"
#include "host/scene/camera_motion.h"
#include "host/scene/scene.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rc {
namespace {

struct Outcome {
    int status = -1;
    std::string out, err;
};

class RaycasterProgram : public ::testing::Test {
protected:
    void SetUp() override
    {
        folder_ = test::freshTestFolder("cli-test");
        fs::create_directories(folder_ / "work");
    }
    void TearDown() override { fs::remove_all(folder_); }

    // Runs `env raycaster args` in folder_/work; `env` is a prefix like "VAR=x".
    Outcome run(const std::string& args, const std::string& env = "") const
    {
        const fs::path out = folder_ / "stdout.txt", err = folder_ / "stderr.txt";
        const std::string command = "cd '" + (folder_ / "work").string() + "' && " + env +
                                    " timeout 120 '" RAYCASTER_EXE "' " + args + " >'" +
                                    out.string() + "' 2>'" + err.string() + "' </dev/null";
        const int raw = std::system(command.c_str());
        Outcome o;
        o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        o.out = test::fileContent(out);
        o.err = test::fileContent(err);
        return o;
    }

    // The environment prefix that makes `cache` the program's cache folder.
    static std::string cacheIn(const fs::path& cache)
    {
        return "XDG_CACHE_HOME='" + cache.string() + "'";
    }

    // One whose cache folder lies below a plain file, so it cannot be made. PoCL follows
    // XDG_CACHE_HOME too: it gets a folder of its own.
    std::string unusableCache() const
    {
        std::ofstream(folder_ / "file") << "x";
        return cacheIn(folder_ / "file") + " POCL_CACHE_DIR='" + (folder_ / "pocl").string() + "'";
    }

    std::vector<fs::path> workFiles() const
    {
        std::vector<fs::path> names;
        for (const auto& e : fs::directory_iterator(folder_ / "work"))
            names.push_back(e.path().filename());
        return names;
    }

    void expectUsageError(const std::string& args, const std::vector<std::string>& mentions)
    {
        const Outcome o = run(args);
        EXPECT_EQ(o.status, 2) << args << "\n" << o.err;
        for (const auto& m : mentions)
            EXPECT_NE(o.err.find(m), std::string::npos)
                << "'" << args << "': message lacks '" << m << "':\n"
                << o.err;
        EXPECT_TRUE(workFiles().empty()) << args << " left a file";
    }

    // Starts the program in folder_/work with its output discarded; returns its pid.
    pid_t start(const std::vector<std::string>& args) const
    {
        const pid_t child = ::fork();
        if (child != 0)
            return child;
        std::vector<char*> argv{const_cast<char*>(RAYCASTER_EXE)};
        for (const auto& a : args)
            argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        const int null = ::open("/dev/null", O_RDWR);
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);
        std::signal(SIGINT, SIG_DFL); // a background shell may have set it to "ignore"
        if (::chdir((folder_ / "work").c_str()) == 0)
            ::execv(RAYCASTER_EXE, argv.data());
        ::_exit(127);
    }

    // Whether folder_/work holds a file whose name starts with a dot (a temporary).
    bool hasHiddenFile() const
    {
        for (const auto& name : workFiles())
            if (name.string().front() == '.')
                return true;
        return false;
    }

    // The env prefix that leaves PoCL as the only OpenCL platform ("" without PoCL):
    // OCL_ICD_VENDORS naming a folder with a copy of the system's pocl.icd.
    std::string onlyPocl() const
    {
        const fs::path icd = "/etc/OpenCL/vendors/pocl.icd";
        if (!fs::is_regular_file(icd))
            return "";
        fs::create_directories(folder_ / "vendors");
        fs::copy_file(icd, folder_ / "vendors" / "pocl.icd", fs::copy_options::overwrite_existing);
        return "OCL_ICD_VENDORS='" + (folder_ / "vendors").string() + "'";
    }

    fs::path folder_;
};

TEST_F(RaycasterProgram, HelpAndVersionExitZero)
{
    const Outcome help = run("--help");
    EXPECT_EQ(help.status, 0);
    for (const char* flag :
         {"--headless", "--output", "--width", "--height", "--edit", "--ksm", "--ksp", "--frames",
          "--platform", "--device", "--type", "--list-devices", "--camera", "--move-budget"})
        EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
    const Outcome version = run("--version");
    EXPECT_EQ(version.status, 0);
    EXPECT_NE(version.out.find("raycaster"), std::string::npos);
}

TEST_F(RaycasterProgram, BadSizesAreRefusedWithTheRange)
{
    expectUsageError("--headless --output a.bmp --width 0", {"--width", "0", "16384"});
    expectUsageError("--headless --output a.bmp --height 16385", {"--height", "16385", "16384"});
    expectUsageError("--headless --output a.bmp --width -3", {"--width"});
    expectUsageError("--headless --output a.bmp --width abc", {"--width", "abc"});
    expectUsageError("--headless --output a.bmp --width 1e3", {"--width", "1e3"});
    expectUsageError("--headless --output a.bmp --height 99999999999999999999", {"--height"});
}

TEST_F(RaycasterProgram, BadMaterialValuesAreRefusedWithTheRange)
{
    expectUsageError("--headless --output a.bmp --ksm 1.5", {"--ksm", "1.5", "[0, 1]"});
    expectUsageError("--headless --output a.bmp --ksm -0.1", {"--ksm", "-0.1"});
    expectUsageError("--headless --output a.bmp --ksm nan", {"--ksm", "nan", "finite"});
    expectUsageError("--headless --output a.bmp --ksp inf", {"--ksp", "inf", "finite"});
    expectUsageError("--headless --output a.bmp --ksp -1", {"--ksp", "-1", ">= 0"});
    expectUsageError("--headless --output a.bmp --ksp NaN", {"--ksp", "NaN"});
}

TEST_F(RaycasterProgram, BadMoveBudgetsAreRefusedWithTheRange)
{
    expectUsageError("--headless --output a.bmp --move-budget -1",
                     {"--move-budget", "-1", "[0, 1000000]"});
    expectUsageError("--headless --output a.bmp --move-budget 1e7", {"--move-budget", "1e7"});
    expectUsageError("--headless --output a.bmp --move-budget nan", {"--move-budget", "nan"});
    expectUsageError("--headless --output a.bmp --move-budget fast", {"--move-budget", "fast"});
}

// --edit names a sphere of the scene, counted from 1; the scene bounds it, so its range is
// known only once the scene is read.
TEST_F(RaycasterProgram, BadEditedSpheresAreRefusedWithTheRange)
{
    expectUsageError("--headless --output a.bmp --edit 0", {"--edit", "0", "[1, "});
    expectUsageError("--headless --output a.bmp --edit -2", {"--edit", "-2"});
    expectUsageError("--headless --output a.bmp --edit 1.5", {"--edit", "1.5"});
    expectUsageError("--headless --output a.bmp --edit two", {"--edit", "two"});
    expectUsageError("--headless --output a.bmp --edit 4",
                     {"--edit 4", "the built-in AS4 scene has 3 spheres", "allowed: 1 to 3"});
}

TEST_F(RaycasterProgram, OtherBadArgumentsAreUsageErrors)
{
    expectUsageError("--headless --output a.bmp --no-such-flag", {"--no-such-flag"});
    expectUsageError("--headless --output a.bmp --frames 0", {"--frames", "0"});
    expectUsageError("--headless --output a.bmp -t fpga", {"fpga", "cpu"});
    expectUsageError("--headless --output a.jpg", {"a.jpg", ".bmp", ".png"});
    expectUsageError("--headless --output a.bmp --precision half", {"--precision", "half"});
    expectUsageError("--output a.bmp", {"--output", "--headless"});
    expectUsageError("--headless --output a.bmp extra", {"extra"});
    expectUsageError("--headless --tune-only --output a.bmp", {"--tune-only", "--output"});
    expectUsageError("--headless --tune-only --frames 3", {"--tune-only", "--frames"});
    expectUsageError("--no-tune --tune", {"--no-tune", "--tune"});
    expectUsageError("--no-tune --tune-only", {"--no-tune", "--tune-only"});
}

// --camera replaces the scene's camera, given as JSON text or a file: the AS4 camera itself
// gives the default frame's bytes, a moved one another frame, the same from text and file.
TEST_F(RaycasterProgram, CameraFlagRendersThatCamera)
{
    RC_REQUIRE_DEVICE(device);
    (void)device; // the program picks its own: this only skips where there is none
    ASSERT_EQ(run("--headless --output plain.bmp").status, 0);
    const Outcome same =
        run("--headless --output same.bmp --camera '" + cameraJson(as4Scene().camera) + "'");
    ASSERT_EQ(same.status, 0) << same.err;
    const fs::path work = folder_ / "work";
    EXPECT_EQ(test::fileContent(work / "same.bmp"), test::fileContent(work / "plain.bmp"));

    const Camera moved = orbit(as4Scene().camera, {1.5, -1.5, -10}, {0, 1, 0}, 0.3, 0.1);
    std::ofstream(folder_ / "camera.json") << cameraJson(moved);
    const Outcome from_file =
        run("--headless --output file.bmp --camera '" + (folder_ / "camera.json").string() + "'");
    ASSERT_EQ(from_file.status, 0) << from_file.err;
    const Outcome from_text =
        run("--headless --output text.bmp --camera '" + cameraJson(moved) + "'");
    ASSERT_EQ(from_text.status, 0) << from_text.err;
    EXPECT_EQ(test::fileContent(work / "file.bmp"), test::fileContent(work / "text.bmp"));
    EXPECT_NE(test::fileContent(work / "file.bmp"), test::fileContent(work / "plain.bmp"));
}

TEST_F(RaycasterProgram, MalformedCamerasAreRefusedLikeSceneFiles)
{
    const std::string viewport =
        R"("viewport": {"ll": [-1, -1, -3], "ul": [-1, 1, -3], "lr": [1, -1, -3], "ur": [1, 1, -3]})";
    const auto camera = [](const std::string& json) {
        return "--headless --output a.bmp --camera '" + json + "'";
    };
    expectUsageError(camera(R"({"eye": [0, 0, "x"], )" + viewport + "}"),
                     {"--camera", "camera.eye[2]", "\"x\"", "a number"});
    expectUsageError(camera(R"({"eye": [0, 0, 0], "viewport": {"ll": [-1, -1, -3]}})"),
                     {"--camera", "camera.viewport", "\"ul\"", "required"});
    expectUsageError(camera(R"({"eye": [0, 0, -3], )" + viewport + "}"),
                     {"--camera", "camera.eye", "viewport's plane"});
    expectUsageError(camera(R"({"eye": [0, 0, 0], "lens": 1, )" + viewport + "}"),
                     {"--camera", "\"lens\"", "allowed keys: eye, viewport"});
    expectUsageError(camera(R"({"eye": [0, 0, 1e999], )" + viewport + "}"),
                     {"--camera", "1e999", "finite"});
    expectUsageError(camera("{\"eye\": "), {"--camera", "not valid JSON"});
    expectUsageError("--headless --output a.bmp --camera no-such-camera.json",
                     {"--camera", "no-such-camera.json", "cannot be read"});
}

// Whatever the user typed comes back quoted, with control characters escaped and long
// values cut, in every message: flag values, unknown flags (in the order given), paths.
TEST_F(RaycasterProgram, EchoedTextIsEscapedAndCut)
{
    const std::string escape = "\x1b[31m";
    for (const char* flag : {"--ksp", "--ksm", "--width", "--precision", "--tiles", "-t"}) {
        const Outcome o =
            run(std::string("--headless --output a.bmp ") + flag + " '" + escape + "'");
        EXPECT_EQ(o.status, 2) << flag << "\n" << o.err;
        EXPECT_EQ(o.err.find('\x1b'), std::string::npos) << flag << " echoed raw: " << o.err;
        EXPECT_NE(o.err.find("\"\\u001b[31m\""), std::string::npos) << flag << ": " << o.err;
    }
    const Outcome long_value = run("--headless --output a.bmp --width " + std::string(300, '7'));
    EXPECT_EQ(long_value.status, 2) << long_value.err;
    EXPECT_NE(long_value.err.find("... (300 bytes)"), std::string::npos) << long_value.err;
    EXPECT_LT(long_value.err.size(), 300u) << long_value.err;

    const Outcome extras = run("--headless --output a.bmp first '" + escape + "' third");
    EXPECT_EQ(extras.status, 2) << extras.err;
    EXPECT_NE(extras.err.find("unexpected arguments: \"first\", \"\\u001b[31m\", \"third\""),
              std::string::npos)
        << extras.err;

    const Outcome scene = run("--headless --output a.bmp --scene 'no\nsuch.json'");
    EXPECT_EQ(scene.status, 2) << scene.err;
    EXPECT_NE(scene.err.find("--scene \"no\\nsuch.json\" cannot be read"), std::string::npos)
        << scene.err;
    const Outcome folder = run("--headless --output 'no" + escape + "/a.bmp'");
    EXPECT_EQ(folder.status, 1) << folder.err;
    EXPECT_EQ(folder.err.find('\x1b'), std::string::npos) << folder.err;
    EXPECT_TRUE(workFiles().empty());
}

// The image's name is the run's result: where standard output cannot take it (a full
// device, a closed pipe) the run fails and says so, with the image kept.
TEST_F(RaycasterProgram, FailedStandardOutputIsAFailure)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const std::string args = "--headless --width 4 --height 4 --output a.bmp";
    const fs::path err = folder_ / "full.err";
    const std::string work = "cd '" + (folder_ / "work").string() + "' && ";
    const int full = std::system(
        (work + "'" RAYCASTER_EXE "' " + args + " >/dev/full 2>'" + err.string() + "'").c_str());
    EXPECT_EQ(WEXITSTATUS(full), 1);
    EXPECT_NE(
        test::fileContent(err).find("standard output could not be written; the image is a.bmp"),
        std::string::npos)
        << test::fileContent(err);
    // bash, for PIPESTATUS: the program's own status, not the reader's
    const int closed = std::system(("bash -c \"" + work + "'" RAYCASTER_EXE "' " + args + " 2>'" +
                                    err.string() + "' | true; exit \\${PIPESTATUS[0]}\"")
                                       .c_str());
    EXPECT_TRUE(WIFEXITED(closed)) << "killed by a signal";
    EXPECT_EQ(WEXITSTATUS(closed), 1) << test::fileContent(err);
    EXPECT_TRUE(fs::exists(folder_ / "work" / "a.bmp"));
}

// A cold build (every cache empty) prints only the program's own lines: on a CPU without AVX-512
// PoCL's compiler would print "N warnings generated." (kernels/lanes.cl says why).
TEST_F(RaycasterProgram, ColdBuildPrintsNoCompilerWarnings)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    // (in the sanitizer build, LeakSanitizer's table of the suppressions it used is not ours
    // to judge either)
    const std::string env = cacheIn(folder_ / "cache") + " POCL_CACHE_DIR='" +
                            (folder_ / "pocl").string() +
                            "' LSAN_OPTIONS=\"$LSAN_OPTIONS:print_suppressions=0\"";
    const Outcome o = run("--headless --width 16 --height 16 --output a.bmp", env);
    ASSERT_EQ(o.status, 0) << o.err;
    std::istringstream lines(o.err);
    for (std::string line; std::getline(lines, line);)
        EXPECT_EQ(line.rfind("raycaster: ", 0), 0u) << "not the program's: " << line;
}

// Every number is decimal, as integers are: no hex floats, no spaces before or after.
TEST_F(RaycasterProgram, NumbersHaveOneDecimalGrammar)
{
    for (const char* bad : {"0x1p4", "' 16'", "'16 '", "1e999", "nan", "16x"})
        expectUsageError(std::string("--headless --output a.bmp --ksp ") + bad, {"--ksp"});
    RC_REQUIRE_DEVICE(device);
    (void)device;
    for (const char* good : {"16", "+16", "1.6e1", "16.", "0.5e+2"}) {
        const Outcome o =
            run(std::string("--headless --width 4 --height 4 --output a.bmp --ksp ") + good);
        EXPECT_EQ(o.status, 0) << good << "\n" << o.err;
    }
}

// The written file's name on standard output is as it is when plain, else quoted and
// escaped, so a name with a newline in it is still one line.
TEST_F(RaycasterProgram, OutputNameWithANewlineIsPrintedOnOneLine)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const Outcome o = run("--headless --width 4 --height 4 --output 'a\nb.bmp'");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(o.out, "\"a\\nb.bmp\"\n");
    EXPECT_TRUE(fs::exists(folder_ / "work" / "a\nb.bmp"));
}

// --tune-only measures and keeps the launch shape, renders and writes nothing else, and a
// later run launches with it. Where the choice cannot be kept it fails, saying why.
TEST_F(RaycasterProgram, TuneOnlyKeepsTheShapeAndWritesNoImage)
{
    const fs::path cache = folder_ / "cache";
    const std::string env = cacheIn(cache);
    const Outcome tuned = run("--tune-only --headless --width 32 --height 24", env);
    ASSERT_EQ(tuned.status, 0) << tuned.err;
    EXPECT_NE(tuned.err.find("launch tuning:"), std::string::npos) << tuned.err;
    EXPECT_EQ(tuned.out, "");
    EXPECT_TRUE(workFiles().empty()) << "an image was written";
    ASSERT_TRUE(fs::is_directory(cache / "raycaster" / "launch"));
    EXPECT_EQ(std::distance(fs::directory_iterator(cache / "raycaster" / "launch"), {}), 1);
    const Outcome after = run("--headless --width 32 --height 24 --output a.bmp", env);
    EXPECT_NE(after.err.find("(measured by --tune)"), std::string::npos) << after.err;

    const Outcome unkept = run("--tune-only --headless --width 32 --height 24", unusableCache());
    EXPECT_EQ(unkept.status, 1) << unkept.err;
    EXPECT_NE(unkept.err.find("none can be used: cache folder"), std::string::npos) << unkept.err;
    EXPECT_NE(unkept.err.find("is not writable"), std::string::npos) << unkept.err;
    EXPECT_EQ(unkept.err.find("launch tuning:"), std::string::npos) << "tuned first";
}

// CLI11's own conversion reads 0512 as octal (330 pixels), 010 frames as 8, and refuses 09: the
// program's takes decimal only.
TEST_F(RaycasterProgram, IntegersAreDecimalOnly)
{
    expectUsageError("--headless --output a.bmp --width 0x10", {"--width", "0x10", "decimal"});
    expectUsageError("--headless --output a.bmp --lanes 010", {"--lanes", "010", "8 or 16"});
    expectUsageError("--headless --output a.bmp --lanes -1",
                     {"--lanes", "-1",
                      "allowed: 0 (measured, else a guess), 1, 2, 4, 8 or "
                      "16"});
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const Outcome o = run("--headless --output a.bmp --width 010 --height 09 --frames 010");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("10 frames, median"), std::string::npos) << o.err;
    const Image image = readImage(folder_ / "work" / "a.bmp");
    EXPECT_EQ(image.width, 10);
    EXPECT_EQ(image.height, 9);
}

// "--precision=" and "--scene=" are refused, not given the next word as their value.
TEST_F(RaycasterProgram, EmptyValuesAfterAnEqualsSignAreRefused)
{
    expectUsageError("--precision= --headless --output a.bmp",
                     {"\"--precision=\" has an empty value", "\"--precision=VALUE\""});
    expectUsageError("--headless --scene= --output a.bmp", {"\"--scene=\" has an empty value"});
    expectUsageError("--headless --\x1b[2J= --output a.bmp",
                     {"\"--\\u001b[2J=\" has an empty value"});
}

TEST_F(RaycasterProgram, NoOpenClGivesOneClearLine)
{
    fs::create_directories(folder_ / "no-vendors");
    const std::string env = "OCL_ICD_VENDORS='" + (folder_ / "no-vendors").string() + "'";
    const Outcome o = run("--headless --output a.bmp", env);
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("no OpenCL platform"), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_TRUE(workFiles().empty());
    EXPECT_EQ(run("--list-devices", env).status, 1);
}

TEST_F(RaycasterProgram, UnwritableOutputFailsBeforeRenderingAndWritesNothing)
{
    {
        std::ofstream(folder_ / "work" / "file") << "x";
    }
    for (const char* target : {"missing-folder/a.bmp", "file/a.bmp", "/proc/a.bmp"}) {
        const Outcome o = run(std::string("--headless --output ") + target);
        EXPECT_EQ(o.status, 1) << target << "\n" << o.err;
        EXPECT_NE(o.err.find(target), std::string::npos) << o.err;
        // found before a device is even chosen: as root too, which access(W_OK) let through
        EXPECT_EQ(o.err.find("raycaster: device:"), std::string::npos) << target << "\n" << o.err;
    }
    EXPECT_EQ(workFiles(), std::vector<fs::path>{"file"});
}

// The messages say what is wrong: "/etc/passwd/a.bmp" names a file where a folder should be, not a
// folder that does not exist, and "-o .bmp" a name missing, not "has extension ''".
TEST_F(RaycasterProgram, OutputPathMessagesSayWhatIsWrong)
{
    expectUsageError("--headless --output .bmp", {"\".bmp\" has no name before its extension"});
    expectUsageError("--headless --output sub/", {"\"sub/\" has no file name"});
    {
        std::ofstream(folder_ / "work" / "file") << "x";
    }
    Outcome o = run("--headless --output file/deeper/a.bmp");
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("cannot write file/deeper/a.bmp: file is not a folder"), std::string::npos)
        << o.err;
    o = run("--headless --output a.jpg");
    EXPECT_NE(o.err.find("output file \"a.jpg\" has extension \".jpg\"; allowed: .bmp or .png"),
              std::string::npos)
        << o.err;
}

// Without --output, a folder that cannot be written is named as it is: not "./raycaster", nor left
// out ("cannot write ./raycaster-0001.bmp: No such file or directory").
TEST_F(RaycasterProgram, UnwritableCurrentFolderIsNamed)
{
    const Outcome o = run("--width 4 --height 4 --headless", "cd /proc &&");
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("/proc"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("raycaster-"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("it is not writable ("), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("raycaster: device:"), std::string::npos) << "rendered first:\n" << o.err;
}

// A name over the folder's limit (255 bytes here) fails before rendering, not after it;
// one of exactly 255 bytes is written (tests/image_test.cpp).
TEST_F(RaycasterProgram, OverlongOutputNameFailsBeforeRendering)
{
    const std::string name = std::string(256 - 4, 'n') + ".bmp";
    const Outcome o = run("--headless --output " + name, "OCL_ICD_VENDORS=/nonexistent");
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("its name is 256 bytes; allowed: at most 255"), std::string::npos)
        << o.err;
    EXPECT_TRUE(workFiles().empty());
}

// With every numbered name taken the run is refused before it renders (here: before it
// even looks for a device, which does not exist).
TEST_F(RaycasterProgram, NoFreeNumberedNameFailsBeforeRendering)
{
    for (int n = 1; n <= 9999; ++n) {
        char name[32];
        std::snprintf(name, sizeof name, "raycaster-%04d.bmp", n);
        std::ofstream(folder_ / "work" / name);
    }
    const Outcome o = run("--headless --width 4 --height 4", "OCL_ICD_VENDORS=/nonexistent");
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("no free file name raycaster-0001.bmp .. raycaster-9999.bmp"),
              std::string::npos)
        << o.err;
}

TEST_F(RaycasterProgram, DeviceIndicesOutOfRangeAreRuntimeFailures)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    Outcome o = run("--headless --output a.bmp -p 99");
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("platform index 99"), std::string::npos) << o.err;
    o = run("--headless --output a.bmp -p 0 -d 99");
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("device index 99"), std::string::npos) << o.err;
    EXPECT_TRUE(workFiles().empty());
}

TEST_F(RaycasterProgram, MissingDeviceTypeIsARuntimeFailure)
{
    RC_REQUIRE_DEVICE(device);
    const bool is_gpu = device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU;
    std::vector<cl::Device> gpus;
    for (const auto& platform : findPlatforms()) {
        std::vector<cl::Device> found;
        try {
            platform.getDevices(CL_DEVICE_TYPE_GPU, &found);
        } catch (const cl::Error&) { // CL_DEVICE_NOT_FOUND
        }
        gpus.insert(gpus.end(), found.begin(), found.end());
    }
    if (is_gpu || !gpus.empty())
        GTEST_SKIP() << "this machine has a GPU";
    const Outcome o = run("--headless --output a.bmp -t gpu");
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("no OpenCL GPU device"), std::string::npos) << o.err;
    EXPECT_TRUE(workFiles().empty());
}

// The message names the device type and the platforms found: not "no OpenCL gpu device on any of
// the 1 platform(s)", nor for -t all "no OpenCL any device".
TEST_F(RaycasterProgram, NoDeviceMessageNamesTheTypeAndThePlatforms)
{
    const std::string env = onlyPocl();
    if (env.empty())
        GTEST_SKIP() << "no PoCL here";
    const Outcome o = run("--headless --output a.bmp --width 4 --height 4 -t gpu", env);
    if (o.status == 0)
        GTEST_SKIP() << "PoCL has a GPU device here";
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("no OpenCL GPU device on any of the 1 platform(s): Portable Computing "
                         "Language (see --list-devices)"),
              std::string::npos)
        << o.err;
    EXPECT_TRUE(workFiles().empty());
}

// The messages name the platform and use no kind word: not "device index 99 is out of range:
// platform 0 has 1 any device(s)" or "platform 0 has no gpu device".
TEST_F(RaycasterProgram, DeviceIndexMessagesNameThePlatformAndNoKindWord)
{
    const std::string env = onlyPocl();
    if (env.empty())
        GTEST_SKIP() << "no PoCL here";
    Outcome o = run("--headless --output a.bmp -d 99", env);
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("device index 99 is out of range: platform 0 (Portable Computing "
                         "Language) has "),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find(" device(s), indices 0.."), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find(" any device"), std::string::npos) << o.err;
    o = run("--headless --output a.bmp -p 0 -t gpu", env);
    if (o.status != 0) { // unless PoCL has a GPU device here
        EXPECT_EQ(o.status, 1) << o.err;
        EXPECT_NE(o.err.find("platform 0 (Portable Computing Language) has no GPU device (see "
                             "--list-devices)"),
                  std::string::npos)
            << o.err;
    }
    EXPECT_TRUE(workFiles().empty());
}

// The program's own cache (built kernels, launch shapes): a second run finds what the
// first stored; a folder that cannot be written is one note, and the frame still renders.
TEST_F(RaycasterProgram, CacheFolderIsUsedOrNotedOnce)
{
    const fs::path cache = folder_ / "cache";
    // PoCL's programs are left to PoCL's own cache unless that is off (programCacheKeeps
    // in host/opencl/program.h): off here, so that the program comes to the cache folder.
    const std::string env = cacheIn(cache) + " POCL_KERNEL_CACHE=0";
    const Outcome first = run("--headless --width 8 --height 8 --output a.bmp", env);
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_EQ(first.err.find("note: cache folder"), std::string::npos) << first.err;
    ASSERT_TRUE(fs::is_directory(cache / "raycaster" / "programs"));
    EXPECT_FALSE(fs::is_empty(cache / "raycaster" / "programs"));

    const Outcome noted = run("--headless --width 8 --height 8 --output b.bmp", unusableCache());
    const std::string below_a_file = (folder_ / "file").string();
    EXPECT_EQ(noted.status, 0) << noted.err;
    const std::string note =
        "note: cache folder \"" + below_a_file + "/raycaster\" is not writable";
    const auto at = noted.err.find(note);
    EXPECT_NE(at, std::string::npos) << noted.err;
    EXPECT_EQ(noted.err.find(note, at + 1), std::string::npos) << "noted more than once";
    EXPECT_EQ(test::fileContent(folder_ / "work" / "a.bmp"),
              test::fileContent(folder_ / "work" / "b.bmp"));
}

// The cache folder is trusted as ssh trusts its files (host/opencl/cache_folder.h): a
// linked one is not used, nothing is written where the link points, and the run says so.
TEST_F(RaycasterProgram, LinkedOrSharedCacheFolderIsNotUsed)
{
    const fs::path cache = folder_ / "cache", elsewhere = folder_ / "elsewhere";
    fs::create_directories(cache);
    fs::create_directories(elsewhere);
    fs::create_directory_symlink(elsewhere, cache / "raycaster");
    const std::string env = cacheIn(cache) + " POCL_KERNEL_CACHE=0";
    const Outcome linked = run("--headless --width 8 --height 8 --output a.bmp", env);
    ASSERT_EQ(linked.status, 0) << linked.err;
    EXPECT_NE(linked.err.find("/raycaster\" is a symbolic link; kernels are built"),
              std::string::npos)
        << linked.err;
    EXPECT_TRUE(fs::is_empty(elsewhere)) << "wrote through the link";

    fs::remove(cache / "raycaster");
    fs::create_directories(cache / "raycaster" / "launch");
    fs::permissions(cache / "raycaster" / "launch", fs::perms::all);
    const Outcome shared = run("--headless --width 8 --height 8 --output b.bmp", env);
    ASSERT_EQ(shared.status, 0) << shared.err;
    EXPECT_NE(shared.err.find("/launch\" is writable by others (mode 0777)"), std::string::npos)
        << shared.err;
    EXPECT_FALSE(fs::exists(cache / "raycaster" / "programs")) << "used a shared folder";
}

// A launch-cache entry that is a FIFO (or a link to /dev/zero) is a miss with a note, not
// a run that waits forever or reads without end.
TEST_F(RaycasterProgram, CacheEntryThatIsNoRegularFileIsAMissWithANote)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const fs::path cache = folder_ / "cache";
    const std::string env = cacheIn(cache);
    const Outcome tuned = run("--tune-only --width 16 --height 16", env);
    ASSERT_EQ(tuned.status, 0) << tuned.err;
    std::vector<fs::path> entries;
    for (const auto& file : fs::directory_iterator(cache / "raycaster" / "launch"))
        entries.push_back(file.path());
    ASSERT_EQ(entries.size(), 1u);
    fs::remove(entries[0]);
    ASSERT_EQ(::mkfifo(entries[0].c_str(), 0600), 0);
    const Outcome fifo = run("--headless --width 16 --height 16 --output a.bmp", env);
    ASSERT_EQ(fifo.status, 0) << fifo.err; // run() gives up after 120 s: a hang fails here
    EXPECT_NE(fifo.err.find("is not used (it is not a regular file)"), std::string::npos)
        << fifo.err;
    EXPECT_NE(fifo.err.find("lanes: 16 (a guess; --tune measures)"), std::string::npos) << fifo.err;
    fs::remove(entries[0]);
    fs::create_symlink("/dev/zero", entries[0]);
    const Outcome zero = run("--headless --width 16 --height 16 --output b.bmp", env);
    ASSERT_EQ(zero.status, 0) << zero.err;
    EXPECT_NE(zero.err.find("is not used (it is a symbolic link)"), std::string::npos) << zero.err;
}

// --tune-only finds that nothing could keep its choice before it spends seconds tuning.
TEST_F(RaycasterProgram, TuneOnlyWithoutACacheFolderSaysWhyBeforeTuning)
{
    const Outcome no_home = run("--tune-only", "env -u HOME -u XDG_CACHE_HOME");
    EXPECT_EQ(no_home.status, 1) << no_home.err;
    EXPECT_NE(no_home.err.find("neither XDG_CACHE_HOME nor HOME is set to an absolute path"),
              std::string::npos)
        << no_home.err;
    EXPECT_EQ(no_home.err.find("see the note above"), std::string::npos) << no_home.err;
    const fs::path cache = folder_ / "cache";
    fs::create_directories(cache / "raycaster");
    std::ofstream(cache / "raycaster" / "launch") << "x";
    const Outcome launch_file = run("--tune-only", cacheIn(cache));
    EXPECT_EQ(launch_file.status, 1) << launch_file.err;
    EXPECT_NE(launch_file.err.find("/launch\" is not a folder"), std::string::npos)
        << launch_file.err;
    EXPECT_EQ(launch_file.err.find("lanes"), std::string::npos) << "tuned first:\n"
                                                                << launch_file.err;
}

// PoCL aborts as it loads with POCL_CACHE_DIR set but empty; the program says so first.
TEST_F(RaycasterProgram, EmptyPoclCacheDirIsARuntimeFailureNotAnAbort)
{
    const Outcome o = run("--headless --width 8 --height 8 --output a.bmp", "POCL_CACHE_DIR=");
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("POCL_CACHE_DIR is set but empty"), std::string::npos) << o.err;
    EXPECT_TRUE(workFiles().empty());
}

// --tune times every lane count, then work-group shapes, and keeps the choice; the next run
// says it launches with it, and --lanes still overrides it.
TEST_F(RaycasterProgram, TuneMeasuresOnceAndLaterRunsUseIt)
{
    const std::string env = cacheIn(folder_ / "cache");
    const Outcome before = run("--headless --width 32 --height 24 --output a.bmp", env);
    ASSERT_EQ(before.status, 0) << before.err;
    EXPECT_NE(before.err.find("(a guess; --tune measures)"), std::string::npos) << before.err;

    const Outcome tuned = run("--headless --tune --width 32 --height 24 --output b.bmp", env);
    ASSERT_EQ(tuned.status, 0) << tuned.err;
    for (const char* lanes : {" 1 lanes ", " 2 lanes ", " 4 lanes ", " 8 lanes ", " 16 lanes "})
        EXPECT_NE(tuned.err.find(lanes), std::string::npos) << lanes << "\n" << tuned.err;
    const auto chosen_at = tuned.err.find(" chosen ");
    ASSERT_NE(chosen_at, std::string::npos) << tuned.err;
    std::istringstream choice(tuned.err.substr(chosen_at));
    std::string chosen_word, lanes, lanes_word, group_word, group;
    choice >> chosen_word >> lanes >> lanes_word >> group_word >> group;
    ASSERT_EQ(lanes_word + group_word, "lanes,group") << tuned.err;
    const std::string measured = "lanes: " + lanes +
                                 (group == "default" ? "" : ", work-group " + group) +
                                 " (measured by --tune)";
    EXPECT_NE(tuned.err.find(measured), std::string::npos) << tuned.err;

    const Outcome after = run("--headless --width 32 --height 24 --output c.bmp", env);
    EXPECT_NE(after.err.find(measured), std::string::npos) << after.err;
    const Outcome asked = run("--headless --lanes 2 --width 32 --height 24 --output d.bmp", env);
    EXPECT_NE(asked.err.find("lanes: 2 (asked with --lanes)"), std::string::npos) << asked.err;
    for (const char* image : {"b.bmp", "c.bmp", "d.bmp"})
        EXPECT_EQ(test::fileContent(folder_ / "work" / "a.bmp"),
                  test::fileContent(folder_ / "work" / image))
            << image;
}

// With every implementation registered, PoCL listed last, the default is still PoCL's
// CPU device, and the log says which device it took.
TEST_F(RaycasterProgram, DefaultCpuDeviceIsTheFastestPlatformsNotTheFirst)
{
    if (!fs::is_directory(RAYCASTER_OPENCL_VENDOR_FOLDERS))
        GTEST_SKIP() << "CMake found no OpenCL implementation to register";
    const fs::path vendors = folder_ / "all-vendors";
    fs::create_directories(vendors);
    std::vector<std::string> names;
    for (const auto& implementation : fs::directory_iterator(RAYCASTER_OPENCL_VENDOR_FOLDERS))
        for (const auto& icd : fs::directory_iterator(implementation.path())) {
            names.push_back(icd.path().stem().string());
            // "z-" puts PoCL last in the loader's (alphabetical) order
            const std::string order = names.back() == "pocl" ? "z-" : "a-";
            fs::copy_file(icd.path(), vendors / (order + icd.path().filename().string()));
        }
    if (names.size() < 2 || std::find(names.begin(), names.end(), "pocl") == names.end())
        GTEST_SKIP() << "needs PoCL and another implementation";
    const std::string env = "OCL_ICD_VENDORS='" + vendors.string() + "' RUSTICL_ENABLE=llvmpipe";
    const Outcome listed = run("--list-devices", env);
    ASSERT_EQ(listed.status, 0) << listed.err;
    EXPECT_EQ(listed.out.find("platform 0: Portable Computing Language"), std::string::npos)
        << "PoCL is listed first, so the test would not tell:\n"
        << listed.out;
    for (const char* kind : {"", "-t cpu"}) {
        const Outcome o =
            run(std::string("--headless --width 4 --height 4 --output a.bmp ") + kind, env);
        ASSERT_EQ(o.status, 0) << kind << "\n" << o.err;
        EXPECT_NE(o.err.find("(Portable Computing Language), CPU, platform"), std::string::npos)
            << kind << "\n"
            << o.err;
    }
}

// A PoCL kernel cache folder that cannot be made (read-only HOME, POCL_CACHE_DIR somewhere
// unwritable) is named as the likely cause, not "no OpenCL any device on any of the 1 platform(s)":
// PoCL's clGetDeviceIDs then answers CL_DEVICE_NOT_FOUND.
TEST_F(RaycasterProgram, UncreatableKernelCacheIsNamedAsTheLikelyCause)
{
    const std::string env = onlyPocl();
    if (env.empty())
        GTEST_SKIP() << "no PoCL here";
    {
        std::ofstream(folder_ / "file") << "x";
    }
    // Below a file cannot be made by anyone, root included.
    const std::string cache = (folder_ / "file" / "cache").string();
    for (const char* kind : {"", "-t all", "-t cpu"}) {
        const Outcome o = run(std::string("--headless --output a.bmp ") + kind,
                              env + " POCL_CACHE_DIR='" + cache + "'");
        EXPECT_EQ(o.status, 1) << kind << "\n" << o.err;
        EXPECT_NE(o.err.find("on any of the 1 platform(s): Portable Computing Language"),
                  std::string::npos)
            << o.err;
        EXPECT_NE(o.err.find("PoCL's kernel cache folder \"" + cache + "\" is not writable"),
                  std::string::npos)
            << o.err;
        EXPECT_NE(o.err.find("set POCL_CACHE_DIR to a writable folder"), std::string::npos)
            << o.err;
        EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    }
    EXPECT_TRUE(workFiles().empty());
}

// A PoCL kernel cache that exists but cannot be written to (a read-only mount; here a file in its
// place) is named when the build fails with an empty log: PoCL's clBuildProgram answers
// CL_BUILD_PROGRAM_FAILURE when it cannot write the source there.
TEST_F(RaycasterProgram, UnwritableKernelCacheIsNamedWhenTheBuildFails)
{
    const std::string env = onlyPocl();
    if (env.empty())
        GTEST_SKIP() << "no PoCL here";
    {
        std::ofstream(folder_ / "file") << "x";
    }
    const std::string cache = (folder_ / "file").string();
    const Outcome o = run("--headless --output a.bmp --width 4 --height 4",
                          env + " POCL_CACHE_DIR='" + cache + "'");
    if (o.status == 0)
        GTEST_SKIP() << "this PoCL builds without writing to its cache";
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("kernel build failed"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("PoCL's kernel cache folder \"" + cache + "\" is not writable"),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("set POCL_CACHE_DIR to a writable folder"), std::string::npos) << o.err;
    EXPECT_TRUE(workFiles().empty());
}

TEST_F(RaycasterProgram, HeadlessRenderMatchesReferenceAndReportsDevice)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const Outcome o = run("--headless --output frame.bmp --width 40 --height 30 --ksm 0.3 --ksp 7");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("raycaster: device: "), std::string::npos) << o.err;
    EXPECT_EQ(o.out, "frame.bmp\n");
    EXPECT_EQ(workFiles(), std::vector<fs::path>{"frame.bmp"});

    Scene scene = as4Scene();
    scene.spheres[0].material.ksm = 0.3;
    scene.spheres[0].material.ksp = 7;
    const Image written = readImage(folder_ / "work" / "frame.bmp");
    const auto cmp = test::compareImages(written, renderReference(scene, 40, 30), 1);
    EXPECT_LE(cmp.max_delta, 1);
}

// --edit N --ksm --ksp: sphere N with those values, and the others as the scene has them;
// byte for byte what a scene file with sphere N's material changed renders.
TEST_F(RaycasterProgram, EditedSphereTakesKsmAndKsp)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    Scene scene = as4Scene();
    scene.spheres[2].material.ksm = 0.4;
    scene.spheres[2].material.ksp = 3;
    std::string text = test::fileContent(fs::path(RAYCASTER_SOURCE_DIR) / "scenes" / "as4.json");
    const std::string third = "\"ksp\": 4, \"ksm\": 0.5";
    ASSERT_NE(text.find(third), std::string::npos) << "scenes/as4.json's sphere 3 changed";
    text.replace(text.find(third), third.size(), "\"ksp\": 3, \"ksm\": 0.4");
    std::ofstream(folder_ / "edited.json") << text;
    const Outcome edited =
        run("--headless --output edit.bmp --width 40 --height 30 --edit 3 --ksm 0.4 --ksp 3");
    ASSERT_EQ(edited.status, 0) << edited.err;
    const Outcome file = run("--headless --output file.bmp --width 40 --height 30 --scene " +
                             (folder_ / "edited.json").string());
    ASSERT_EQ(file.status, 0) << file.err;
    const Image by_edit = readImage(folder_ / "work" / "edit.bmp");
    EXPECT_EQ(by_edit.rgba, readImage(folder_ / "work" / "file.bmp").rgba);
    EXPECT_LE(test::compareImages(by_edit, renderReference(scene, 40, 30), 1).max_delta, 1);
    EXPECT_GT(test::compareImages(by_edit, renderReference(as4Scene(), 40, 30), 1).max_delta, 2)
        << "sphere 3's new values show nowhere";
}

// The run says which kernel code path it took; RAYCASTER_AVX512=0 is the portable one, and
// a value the switch does not know is refused before anything is built or written.
TEST_F(RaycasterProgram, KernelPathIsLoggedAndItsSwitchChecked)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const Outcome chosen = run("--headless --output a.bmp --width 16 --height 8");
    ASSERT_EQ(chosen.status, 0) << chosen.err;
    EXPECT_NE(chosen.err.find("raycaster: kernel path: "), std::string::npos) << chosen.err;
    const Outcome portable =
        run("--headless --output b.bmp --width 16 --height 8", "RAYCASTER_AVX512=0");
    ASSERT_EQ(portable.status, 0) << portable.err;
    EXPECT_NE(portable.err.find("raycaster: kernel path: portable\n"), std::string::npos)
        << portable.err;
    const Outcome bad =
        run("--headless --output c.bmp --width 16 --height 8", "RAYCASTER_AVX512=sometimes");
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_NE(bad.err.find("RAYCASTER_AVX512 is \"sometimes\"; allowed: 0 or off"),
              std::string::npos)
        << bad.err;
    EXPECT_FALSE(fs::exists(folder_ / "work" / "c.bmp"));
}

TEST_F(RaycasterProgram, DefaultOutputIsTheFirstFreeNumberedBmp)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    {
        std::ofstream(folder_ / "work" / "raycaster-0001.bmp") << "keep me";
    }
    const Outcome o = run("--headless --width 8 --height 8");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(o.out, "./raycaster-0002.bmp\n");
    EXPECT_EQ(test::fileContent(folder_ / "work" / "raycaster-0001.bmp"), "keep me");
    EXPECT_EQ(readImage(folder_ / "work" / "raycaster-0002.bmp").width, 8);
}

TEST_F(RaycasterProgram, FramesReportsTheMedian)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const Outcome o = run("--headless --output f.png --width 64 --height 64 --frames 5");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("5 frames, median "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(" ms/frame"), std::string::npos) << o.err;
    EXPECT_EQ(readImage(folder_ / "work" / "f.png").height, 64);
}

TEST_F(RaycasterProgram, SceneFileAs4RendersLikeTheBuiltInScene)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    ASSERT_EQ(run("--headless --output builtin.bmp").status, 0);
    const Outcome o =
        run("--headless --output file.bmp --scene '" RAYCASTER_SOURCE_DIR "/scenes/as4.json'");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(test::fileContent(folder_ / "work" / "builtin.bmp"),
              test::fileContent(folder_ / "work" / "file.bmp"));
}

// --tiles picks the kernel: the lists and the all-spheres loop give the same file, a
// timing run says which ran, and a bad value is a usage error.
TEST_F(RaycasterProgram, TilesOnAndOffRenderTheSameImage)
{
    expectUsageError("--headless --tiles sometimes", {"--tiles", "sometimes", "auto, off, on"});
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const Outcome on = run("--headless --output on.bmp --width 200 --height 120 --tiles on "
                           "--frames 2");
    ASSERT_EQ(on.status, 0) << on.err;
    EXPECT_NE(on.err.find("tile lists: 104 tiles"), std::string::npos) << on.err;
    const Outcome off = run("--headless --output off.bmp --width 200 --height 120 --tiles off "
                            "--frames 2");
    ASSERT_EQ(off.status, 0) << off.err;
    EXPECT_NE(off.err.find("every sphere at every pixel"), std::string::npos) << off.err;
    EXPECT_EQ(test::fileContent(folder_ / "work" / "on.bmp"),
              test::fileContent(folder_ / "work" / "off.bmp"));
}

TEST_F(RaycasterProgram, SceneFileImageSizeAndFlagsOverrideIt)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    {
        std::ofstream f(folder_ / "work" / "small.json");
        f << test::fileContent(RAYCASTER_SOURCE_DIR "/scenes/as4.json");
    }
    std::string text = test::fileContent(folder_ / "work" / "small.json");
    const std::string width = "\"width\": 512";
    text.replace(text.find(width), width.size(), "\"width\": 40");
    {
        std::ofstream(folder_ / "work" / "small.json") << text;
    }
    ASSERT_EQ(run("--headless --output a.bmp --scene small.json").status, 0);
    EXPECT_EQ(readImage(folder_ / "work" / "a.bmp").width, 40);
    ASSERT_EQ(run("--headless --output b.bmp --scene small.json --width 24").status, 0);
    EXPECT_EQ(readImage(folder_ / "work" / "b.bmp").width, 24);
}

TEST_F(RaycasterProgram, BadSceneFilesAreRefusedAndNothingIsWritten)
{
    const std::pair<std::string, std::vector<std::string>> cases[] = {
        {"{\"camera\": ", {"bad.json", "not valid JSON", "line 1"}},
        {"[]", {"bad.json", "an array", "an object"}},
        {test::fileContent(RAYCASTER_SOURCE_DIR "/scenes/as4.json")
             .replace(
                 test::fileContent(RAYCASTER_SOURCE_DIR "/scenes/as4.json").find("\"radius\": 2.5"),
                 13, "\"radius\": -1"),
         {"bad.json", "spheres[1].radius", "-1", "> 0"}},
    };
    for (const auto& [text, mentions] : cases) {
        {
            std::ofstream(folder_ / "work" / "bad.json") << text;
        }
        const Outcome o = run("--headless --output out.bmp --scene bad.json");
        EXPECT_EQ(o.status, 2) << o.err;
        for (const auto& m : mentions)
            EXPECT_NE(o.err.find(m), std::string::npos) << "lacks '" << m << "': " << o.err;
        EXPECT_FALSE(fs::exists(folder_ / "work" / "out.bmp"));
    }
    const Outcome missing = run("--headless --output out.bmp --scene no-such.json");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("no-such.json"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(folder_ / "work" / "out.bmp"));
}

// --scene /dev/zero is refused at once, not read until memory runs out.
TEST_F(RaycasterProgram, SceneThatIsNotARegularFileIsABadArgument)
{
    expectUsageError("--headless --output out.bmp --scene /dev/zero",
                     {"--scene /dev/zero is not a regular file"});
}

// On every device, fp64 or not: the one sphere beyond float takes the extended path, and
// the log says which and why; the AS4 scene stays in float without a word about it.
TEST_F(RaycasterProgram, SceneBeyondFloatTakesTheExtendedPathWithANote)
{
    RC_REQUIRE_DEVICE(device);
    const Outcome o = run("--headless --output far.bmp --scene '" RAYCASTER_SOURCE_DIR
                          "/tests/scenes/far_sphere_1e5_oblique.json'");
    ASSERT_EQ(o.status, 0) << o.err;
    const std::string path = extendedPathName(preferredExtendedPath(device));
    EXPECT_NE(o.err.find("1 of 1 sphere(s) beyond float at 256x256"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("they take the " + path + " path"), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("warning"), std::string::npos) << o.err;
    EXPECT_EQ(run("--headless --output as4.bmp").err.find("beyond float"), std::string::npos);
}

// --precision float-float has float's range: a value beyond it is refused, naming it.
TEST_F(RaycasterProgram, FloatFloatModeRefusesValuesBeyondFloatsRange)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const Outcome o =
        run("--headless --output ff.bmp --precision float-float --ksp 1e-46 --width 8 --height 8");
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find("float-float has float's range"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("spheres[0].material.ksp"), std::string::npos) << o.err;
    EXPECT_FALSE(std::filesystem::exists(folder_ / "work" / "ff.bmp"));
    EXPECT_EQ(run("--headless --output ff.bmp --precision float-float --width 8 --height 8").status,
              0);
}

// The fp64 note prints no NaN or absurd value: not "normal error inf, silhouette error -nan px" for
// a radius of 1e200 at 2e200, nor "normal error 4.8e+13" for a ksp of 1e38.
TEST_F(RaycasterProgram, PrecisionNotesPrintNoNanOrAbsurdValues)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const std::string as4 = test::fileContent(RAYCASTER_SOURCE_DIR "/scenes/as4.json");
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"\"center\": [0, 4, -25], \"radius\": 2.5",
                                              "\"center\": [0, 0, -2e200], \"radius\": 1e200"},
          {"\"ksp\": 20", "\"ksp\": 1e38"}}) {
        std::string text = as4;
        text.replace(text.find(from), from.size(), to);
        {
            std::ofstream(folder_ / "work" / "odd.json") << text;
        }
        const Outcome o = run("--headless --output odd.bmp --width 8 --height 8 --scene odd.json");
        ASSERT_EQ(o.status, 0) << o.err;
        EXPECT_NE(o.err.find("beyond float"), std::string::npos) << to << "\n" << o.err;
        for (const char* absurd : {"nan", "inf", "e+"})
            EXPECT_EQ(o.err.find(absurd), std::string::npos) << absurd << " in " << o.err;
    }
}

TEST_F(RaycasterProgram, FastPrecisionRendersTheDefaultSceneClosely)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    const Outcome o = run("--headless --output fast.bmp --precision fast --width 64 --height 64");
    ASSERT_EQ(o.status, 0) << o.err;
    const auto cmp = test::compareImages(readImage(folder_ / "work" / "fast.bmp"),
                                         renderReference(as4Scene(), 64, 64), 2);
    EXPECT_LE(cmp.beyond.size(), 64u * 64u / 100) << "fast mode is more than 1% off";
}

TEST_F(RaycasterProgram, ListDevicesNamesThePlatform)
{
    RC_REQUIRE_DEVICE(device);
    const Outcome o = run("--list-devices");
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.out.find("platform 0: "), std::string::npos) << o.out;
    EXPECT_NE(o.out.find(device.getInfo<CL_DEVICE_NAME>()), std::string::npos) << o.out;
}

// Ctrl-C or SIGTERM while the image is being written leaves no temporary file behind. A 8192x8192
// PNG takes seconds to encode, with the temporary file open.
// Whether `child` has an unnamed file (O_TMPFILE, host/image/temporary_file.h) open in
// folder_/work: its /proc entry reads "FOLDER/#INODE (deleted)".
bool writesUnnamedFile(pid_t child, const fs::path& folder)
{
    std::error_code error;
    const fs::path fds = "/proc/" + std::to_string(child) + "/fd";
    for (fs::directory_iterator fd(fds, error), end; !error && fd != end; fd.increment(error)) {
        std::error_code ignored;
        const std::string target = fs::read_symlink(fd->path(), ignored).string();
        if (target.rfind((folder / "#").string(), 0) == 0)
            return true;
    }
    return false;
}

// A signal at any moment of the write leaves nothing: the image is an unnamed file until
// it is complete (or, where the file system has no O_TMPFILE, a named one the handler
// removes), on every OpenCL implementation, whose libraries install signal handlers of
// their own (LLVM's). Each run is signalled once the write has begun, at once or later.
TEST_F(RaycasterProgram, SignalDuringTheWriteLeavesNothing)
{
    RC_REQUIRE_DEVICE(device);
    (void)device;
    std::vector<std::pair<std::string, std::string>> implementations{{"default", ""}};
    if (fs::is_directory(RAYCASTER_OPENCL_VENDOR_FOLDERS))
        for (const auto& folder : fs::directory_iterator(RAYCASTER_OPENCL_VENDOR_FOLDERS))
            implementations.emplace_back(folder.path().filename().string(), folder.path().string());
    const fs::path work = folder_ / "work";
    for (const auto& [name, vendors] : implementations)
        for (int signal_number : {SIGINT, SIGTERM})
            for (const int later_ms : {0, 300}) {
                SCOPED_TRACE(name + ", signal " + std::to_string(signal_number) + ", " +
                             std::to_string(later_ms) + " ms into the write");
                if (!vendors.empty()) {
                    ::setenv("OCL_ICD_VENDORS", vendors.c_str(), 1);
                    ::setenv("RUSTICL_ENABLE", "llvmpipe", 1);
                }
                const pid_t child =
                    start({"--headless", "--width", "8192", "--height", "8192", "-o", "big.png"});
                ::unsetenv("OCL_ICD_VENDORS");
                ::unsetenv("RUSTICL_ENABLE");
                ASSERT_GT(child, 0);
                const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
                while (!hasHiddenFile() && !writesUnnamedFile(child, work) &&
                       std::chrono::steady_clock::now() < deadline &&
                       ::waitpid(child, nullptr, WNOHANG) == 0)
                    std::this_thread::sleep_for(std::chrono::milliseconds(2));
                ASSERT_TRUE(hasHiddenFile() || writesUnnamedFile(child, work))
                    << "the write never started";
                std::this_thread::sleep_for(std::chrono::milliseconds(later_ms));
                ::kill(child, signal_number);
                int status = 0;
                ASSERT_EQ(::waitpid(child, &status, 0), child);
                EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << status;
                EXPECT_TRUE(workFiles().empty()) << "left " << workFiles().front();
                fs::remove_all(work);
                fs::create_directories(work);
            }
}

} // namespace
} // namespace rc
