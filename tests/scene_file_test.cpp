// Scene files: the shipped AS4 file equals the built-in scene, and malformed files are
// refused with one message naming the file, the JSON path, the value and what is allowed.
#include "host/errors.h"
#include "host/scene/scene_file.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sys/stat.h>
#include <unistd.h>

namespace rc {
namespace {

using Json = nlohmann::json;

const char* const kMinimal = R"({
  "camera": {"eye": [0,0,0], "viewport": {"ll": [-1,-1,-3], "ul": [-1,1,-3], "lr": [1,-1,-3], "ur": [1,1,-3]}},
  "spheres": [{"center": [0,0,-10], "radius": 1, "color": [1,1,1],
               "material": {"ka": 0.1, "kd": 0.5, "ks": 0.5, "ksp": 10, "ksm": 0}}],
  "lights": [{"type": "directional", "direction": [0,0,-1], "color": [1,1,1]}]
})";

bool sameVec(Vec3 a, Vec3 b)
{
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

TEST(SceneFile, ShippedAs4FileIsTheBuiltInScene)
{
    const SceneFile f = loadSceneFile(RAYCASTER_SOURCE_DIR "/scenes/as4.json");
    const Scene built_in = as4Scene();
    EXPECT_EQ(f.width, 512);
    EXPECT_EQ(f.height, 512);
    ASSERT_EQ(f.scene.spheres.size(), built_in.spheres.size());
    for (std::size_t i = 0; i < built_in.spheres.size(); ++i) {
        const Sphere &a = f.scene.spheres[i], &b = built_in.spheres[i];
        EXPECT_TRUE(sameVec(a.center, b.center) && a.radius == b.radius &&
                    sameVec(a.color, b.color));
        EXPECT_TRUE(a.material.ka == b.material.ka && a.material.kd == b.material.kd &&
                    a.material.ks == b.material.ks && a.material.ksp == b.material.ksp &&
                    a.material.ksm == b.material.ksm)
            << "sphere " << i;
    }
    ASSERT_EQ(f.scene.lights.size(), built_in.lights.size());
    for (std::size_t i = 0; i < built_in.lights.size(); ++i)
        EXPECT_EQ(f.scene.lights[i].index(), built_in.lights[i].index()) << "light " << i;
    EXPECT_TRUE(sameVec(std::get<PointLight>(f.scene.lights[2]).position,
                        std::get<PointLight>(built_in.lights[2]).position));
    EXPECT_TRUE(sameVec(f.scene.camera.upper_right, built_in.camera.upper_right));
}

TEST(SceneFile, OptionalPartsTakeTheirDefaults)
{
    const SceneFile f = parseSceneFile(kMinimal, "min.json");
    EXPECT_FALSE(f.width.has_value());
    EXPECT_TRUE(sameVec(f.scene.background, {0, 0, 0}));
    EXPECT_EQ(f.scene.lights.size(), 1u);
}

// The message for `kMinimal` with `edit` applied.
std::string refusal(const std::function<void(Json&)>& edit)
{
    Json j = Json::parse(kMinimal);
    edit(j);
    try {
        parseSceneFile(j.dump(), "bad.json");
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(accepted)";
}

// The message for `text` as a file called twice.json.
std::string refusalOf(const std::string& text)
{
    try {
        parseSceneFile(text, "twice.json");
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(SceneFile, RefusalsNameFilePathValueAndAllowed)
{
    EXPECT_EQ(refusal([](Json& j) { j["spheres"][0]["radius"] = -2; }),
              "bad.json: spheres[0].radius is -2; allowed: > 0");
    EXPECT_EQ(refusal([](Json& j) { j["spheres"][0]["radius"] = "big"; }),
              "bad.json: spheres[0].radius is a string (\"big\"); allowed: a number");
    EXPECT_EQ(refusal([](Json& j) { j["spheres"][0]["material"]["ksm"] = 2; }),
              "bad.json: spheres[0].material.ksm is 2; allowed: in [0, 1]");
    EXPECT_EQ(refusal([](Json& j) {
                  j["spheres"][0]["colour"] = {1, 1, 1};
              }),
              "bad.json: spheres[0] has unknown key \"colour\"; allowed keys: center, color, "
              "material, radius");
    EXPECT_EQ(refusal([](Json& j) { j["lights"][0]["type"] = "spot"; }),
              "bad.json: lights[0].type is \"spot\"; allowed: \"ambient\", \"directional\" or "
              "\"point\"");
    EXPECT_EQ(refusal([](Json& j) {
                  j["lights"][0]["direction"] = {0, 0, 0};
              }),
              "bad.json: lights[0].direction is [0, 0, 0]; allowed: a non-zero vector");
    EXPECT_EQ(refusal([](Json& j) {
                  j["camera"]["eye"] = {0, 0};
              }),
              "bad.json: camera.eye is [0,0]; allowed: an array of 3 numbers");
    EXPECT_EQ(refusal([](Json& j) {
                  j["image"] = {{"width", 0}, {"height", 10}};
              }),
              "bad.json: image.width is 0; allowed: an integer in [1, 16384]");
    EXPECT_EQ(refusal([](Json& j) {
                  j["image"] = {{"width", 10.5}, {"height", 10}};
              }),
              "bad.json: image.width is 10.5; allowed: an integer in [1, 16384]");
    EXPECT_EQ(refusal([](Json& j) { j.erase("camera"); }),
              "bad.json: the document has no \"camera\"; it is required");
    EXPECT_EQ(refusal([](Json& j) { j["spheres"] = Json::array(); }),
              "bad.json: spheres is empty; allowed: at least one sphere");
    EXPECT_EQ(refusal([](Json& j) { j["spheres"] = 3; }),
              "bad.json: spheres is a number; allowed: an array");
    EXPECT_EQ(refusal([](Json& j) { j = Json::array(); }),
              "bad.json: the document is an array ([]); allowed: an object");
    EXPECT_NE(refusal([](Json& j) {
                  j["camera"]["viewport"]["ul"] = {1, -1, -3}; // = lr: flat
              }).find("camera.viewport is degenerate"),
              std::string::npos);
}

// Shadows, mirrors and the depth (docs/spec.md, "Shadows and mirrors"): defaults that render as
// AS4, the keys read where given, by the fast reader and the checked one alike.
TEST(SceneFile, ShadowsMirrorsAndDepthTakeDefaultsAndAreRead)
{
    const Scene plain = parseSceneFile(kMinimal, "min.json").scene;
    EXPECT_EQ(plain.max_depth, kDefaultMaxDepth);
    EXPECT_TRUE(sameVec(plain.spheres[0].material.kr, {0, 0, 0}));
    EXPECT_FALSE(std::get<DirectionalLight>(plain.lights[0]).shadows);
    EXPECT_FALSE(castsShadows(plain));
    EXPECT_FALSE(reflects(plain));

    Json j = Json::parse(kMinimal);
    j["spheres"][0]["material"]["kr"] = {0.5, 0.25, 0};
    j["lights"][0]["shadows"] = true;
    j["lights"].push_back(
        {{"type", "point"}, {"position", {0, 5, 0}}, {"color", {1, 1, 1}}, {"shadows", false}});
    j["max_depth"] = 16;
    for (const std::string& text : {j.dump(), j.dump(2) + " "}) {  // fast reader, and with a
        const Scene s = parseSceneFile(text, "mirror.json").scene; // space after: the same
        EXPECT_TRUE(sameVec(s.spheres[0].material.kr, {0.5, 0.25, 0}));
        EXPECT_TRUE(std::get<DirectionalLight>(s.lights[0]).shadows);
        EXPECT_FALSE(std::get<PointLight>(s.lights[1]).shadows);
        EXPECT_EQ(s.max_depth, 16);
        EXPECT_TRUE(castsShadows(s));
        EXPECT_TRUE(reflects(s));
    }
    j["max_depth"] = 0; // no reflection at all, whatever kr says
    EXPECT_FALSE(reflects(parseSceneFile(j.dump(), "flat.json").scene));
}

TEST(SceneFile, BadShadowsMirrorsAndDepthAreRefusedWithPathValueAndAllowed)
{
    EXPECT_EQ(refusal([](Json& j) {
                  j["spheres"][0]["material"]["kr"] = {0.5, -0.5, 0};
              }),
              "bad.json: spheres[0].material.kr[1] is -0.5; allowed: >= 0");
    EXPECT_EQ(refusal([](Json& j) {
                  j["spheres"][0]["material"]["kr"] = {0.5, 0.5};
              }),
              "bad.json: spheres[0].material.kr is [0.5,0.5]; allowed: an array of 3 numbers");
    EXPECT_EQ(refusal([](Json& j) { j["spheres"][0]["material"]["kr"] = 0.5; }),
              "bad.json: spheres[0].material.kr is 0.5; allowed: an array of 3 numbers");
    EXPECT_EQ(refusal([](Json& j) { j["max_depth"] = -1; }),
              "bad.json: max_depth is -1; allowed: an integer in [0, 16]");
    EXPECT_EQ(refusal([](Json& j) { j["max_depth"] = 17; }),
              "bad.json: max_depth is 17; allowed: an integer in [0, 16]");
    EXPECT_EQ(refusal([](Json& j) { j["max_depth"] = 1.5; }),
              "bad.json: max_depth is 1.5; allowed: an integer in [0, 16]");
    EXPECT_EQ(refusal([](Json& j) { j["max_depth"] = "5"; }),
              "bad.json: max_depth is \"5\"; allowed: an integer in [0, 16]");
    EXPECT_EQ(refusal([](Json& j) { j["lights"][0]["shadows"] = "yes"; }),
              "bad.json: lights[0].shadows is a string (\"yes\"); allowed: true or false");
    EXPECT_EQ(refusal([](Json& j) { j["lights"][0]["shadows"] = 1; }),
              "bad.json: lights[0].shadows is a number (1); allowed: true or false");
    EXPECT_EQ(
        refusal([](Json& j) {
            j["lights"].push_back({{"type", "ambient"}, {"color", {1, 1, 1}}, {"shadows", true}});
        }),
        "bad.json: lights[1].shadows is given for an ambient light; allowed: \"shadows\" "
        "on directional and point lights only");
    std::string text = kMinimal;
    text.replace(text.find("\"ksm\": 0"), 8, "\"ksm\": 0, \"kr\": [1e999, 0, 0]");
    EXPECT_NE(refusalOf(text).find("number overflow parsing '1e999'"), std::string::npos)
        << refusalOf(text);
}

TEST(SceneFile, NonFiniteNumbersAreRefused)
{
    // JSON has no NaN or infinity literals; a number too large for a double is refused
    // while parsing, before any path is known, so the message names the number.
    std::string text = kMinimal;
    text.replace(text.find("\"radius\": 1"), 11, "\"radius\": 1e999");
    try {
        parseSceneFile(text, "huge.json");
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("huge.json: number overflow parsing '1e999'"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parseSceneFile(R"({"spheres": [NaN]})", "nan.json"), UsageError);
}

// A literal too small for a double reads as 0. Where that 0 is refused, the message
// names the literal and its underflow, as an overflow names its literal; where 0 is
// allowed (a centre), the literal is taken.
TEST(SceneFile, RefusedUnderflowsNameTheirLiteral)
{
    const auto refusalOf = [](const std::string& from, const std::string& to) {
        std::string text = kMinimal;
        text.replace(text.find(from), from.size(), to);
        try {
            parseSceneFile(text, "tiny.json");
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(refusalOf("\"radius\": 1", "\"radius\": 1e-400"),
              "tiny.json: spheres[0].radius is 1e-400, which underflows to 0 in double; "
              "allowed: > 0");
    EXPECT_EQ(refusalOf("\"radius\": 1", "\"radius\": -0.5E-999"),
              "tiny.json: spheres[0].radius is -0.5E-999, which underflows to 0 in double; "
              "allowed: > 0");
    EXPECT_EQ(refusalOf("\"direction\": [0,0,-1]", "\"direction\": [0,2e-400,0.0]"),
              "tiny.json: lights[0].direction is [0, 2e-400, 0], which underflows to [0, 0, 0] "
              "in double; allowed: a non-zero vector");
    // A zero written as zero is named as before, even beside an underflowed centre.
    EXPECT_EQ(refusalOf("\"center\": [0,0,-10], \"radius\": 1",
                        "\"center\": [1e-400,0,-10], \"radius\": 0e7"),
              "tiny.json: spheres[0].radius is 0; allowed: > 0");
    EXPECT_EQ(refusalOf("\"center\": [0,0,-10]", "\"center\": [1e-400,0,-10]"), "accepted");
}

TEST(SceneFile, SyntaxErrorsGiveLineAndColumn)
{
    try {
        parseSceneFile("{\n  \"camera\": {\n    \"eye\": [0, 0,, 0]\n", "broken.json");
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("broken.json: not valid JSON: ", 0), 0u) << m;
        EXPECT_NE(m.find("line 3, column 18"), std::string::npos) << m; // the second comma
    }
    EXPECT_THROW(parseSceneFile("", "empty.json"), UsageError);
    std::string truncated = kMinimal;
    truncated.resize(truncated.size() / 2);
    EXPECT_THROW(parseSceneFile(truncated, "half.json"), UsageError);
}

// A document nested thousands of levels deep (found by fuzz/scene_file_fuzzer) is refused while
// parsing: parsed, the message for "camera is an array" would dump it recursively and overflow the
// stack.
TEST(SceneFile, DeepNestingIsRefusedNotAStackOverflow)
{
    constexpr std::size_t kDepth = 200000; // far past any stack's recursion budget
    const std::string deep = std::string(kDepth, '[') + std::string(kDepth, ']');
    for (const std::string& text : {deep, "{\"camera\": " + deep + "}"}) {
        try {
            parseSceneFile(text, "deep.json");
            FAIL() << "accepted";
        } catch (const UsageError& e) {
            EXPECT_EQ(std::string(e.what()), "deep.json: nests arrays/objects deeper than 64 "
                                             "levels; allowed: at most 64 (a scene needs 4)");
        }
    }
    // The document plus 63 nested arrays is 64 levels: still the schema's complaint only.
    const std::string limit = std::string(63, '[') + std::string(63, ']');
    EXPECT_EQ(refusal([&](Json& j) { j["camera"] = Json::parse(limit); }).find("nests"),
              std::string::npos);
}

// An integer above INT64_MAX (stored as uint64) is named as written, not wrapped to a negative
// number ("image.width is -1").
TEST(SceneFile, HugeUnsignedIntegersAreNamedAsWritten)
{
    EXPECT_EQ(refusal([](Json& j) {
                  j["image"] = {{"width", 18446744073709551615ull}, {"height", 10}};
              }),
              "bad.json: image.width is 18446744073709551615; allowed: an integer in [1, 16384]");
    EXPECT_EQ(refusal([](Json& j) {
                  j["image"] = {{"width", 20}, {"height", -5}};
              }),
              "bad.json: image.height is -5; allowed: an integer in [1, 16384]");
}

TEST(SceneFile, MissingFileIsAUsageErrorNamingIt)
{
    try {
        loadSceneFile("/no/such/scene.json");
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("/no/such/scene.json"), std::string::npos);
    }
}

// The message loadSceneFile gives for `path`, and how long it took.
std::pair<std::string, double> loadRefusal(const std::string& path)
{
    const auto start = std::chrono::steady_clock::now();
    std::string message = "(accepted)";
    try {
        loadSceneFile(path);
    } catch (const UsageError& e) {
        message = e.what();
    }
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    return {message, took.count()};
}

// Seconds that `parse` takes, the best of a few runs.
double bestSeconds(const std::function<void()>& parse)
{
    constexpr int kRuns = 2;
    double best = HUGE_VAL;
    for (int i = 0; i < kRuns; ++i) {
        const auto start = std::chrono::steady_clock::now();
        parse();
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        best = std::min(best, took.count());
    }
    return best;
}

// The parse is linear in the file, as a depth-limiting callback parse is not. Compared with
// nlohmann's plain DOM parse of the same text, which is linear, so the bound holds in Debug and
// sanitizer builds too.
TEST(SceneFile, LargeArrayParsesInLinearTime)
{
    constexpr int kLights = 100000;
    std::string text = kMinimal;
    std::string lights;
    for (int i = 0; i < kLights; ++i)
        lights += R"({"type": "ambient", "color": [0.1, 0.2, 0.3]},)";
    const std::string anchor = "\"lights\": [";
    text.insert(text.find(anchor) + anchor.size(), lights);
    std::size_t parsed_lights = 0;
    const double ours =
        bestSeconds([&] { parsed_lights = parseSceneFile(text, "many.json").scene.lights.size(); });
    const double plain = bestSeconds([&] { EXPECT_TRUE(Json::parse(text).is_object()); });
    EXPECT_EQ(parsed_lights, std::size_t(kLights) + 1);
    constexpr double kMaxRatio = 10;
    EXPECT_LT(ours, kMaxRatio * plain) << "ours " << ours << " s, plain parse " << plain << " s";
    std::cout << "parse of " << text.size() << " bytes: " << ours << " s (plain " << plain
              << " s)\n";
}

// --scene /dev/zero is refused, not read until memory runs out; a FIFO with no writer, not waited
// on forever.
TEST(SceneFile, FifosAndDevicesAreRefusedAtOnce)
{
    const auto folder = test::freshTestFolder("scene-file-test");
    const std::string fifo = (folder / "scene.fifo").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& path : {std::string("/dev/zero"), fifo}) {
        const auto [message, seconds] = loadRefusal(path);
        EXPECT_EQ(message, "--scene " + path +
                               " is not a regular file (a FIFO, socket or device); allowed: a "
                               "JSON file");
        EXPECT_LT(seconds, 1.0) << path;
    }
    std::filesystem::remove_all(folder);
}

// A procfs file reports 0 bytes and has content: it is read to its end, so the refusal is
// about what it holds, not an empty document.
TEST(SceneFile, ProcfsFilesAreReadToTheirEnd)
{
    const std::string message = loadRefusal("/proc/self/status").first;
    EXPECT_NE(message.find("not valid JSON"), std::string::npos) << message;
    EXPECT_EQ(message.find("end of input"), std::string::npos) << message;
}

TEST(SceneFile, FilesOverTheSizeLimitAreRefusedUnread)
{
    const auto folder = test::freshTestFolder("scene-file-test");
    const auto big = folder / "big.json";
    std::ofstream(big) << kMinimal;
    std::filesystem::resize_file(big, kMaxSceneFileBytes + 1); // sparse: no 64 MiB written
    EXPECT_EQ(loadRefusal(big.string()).first,
              "--scene " + big.string() + " is 67108865 bytes; allowed: at most 67108864 (64 MiB)");
    std::filesystem::resize_file(big, std::string(kMinimal).size());
    EXPECT_EQ(loadRefusal(big.string()).first, "(accepted)");
    std::filesystem::remove_all(folder);
}

// {"radius": 1, "radius": -1} is refused, not taken with the last value winning.
TEST(SceneFile, RepeatedKeysAreRefusedWithThePath)
{
    std::string text = kMinimal;
    text.replace(text.find("\"radius\": 1"), 11, "\"radius\": 1, \"radius\": 2");
    EXPECT_EQ(refusalOf(text), "twice.json: spheres[0] has the key \"radius\" twice; allowed: "
                               "each key once");
    text = kMinimal;
    text.replace(text.find("\"ksm\": 0"), 9, "\"ksm\": 0, \"ksm\": 0");
    EXPECT_EQ(refusalOf(text), "twice.json: spheres[0].material has the key \"ksm\" twice; "
                               "allowed: each key once");
    EXPECT_EQ(refusalOf(R"({"camera": 1, "camera": 2})"),
              "twice.json: the document has the key \"camera\" twice; allowed: each key once");
}

// Unknown keys and light types are echoed quoted, escaped and cut: echoed whole and raw, a 5 MB key
// would give a 5 MB message, and a newline in a key could forge a "raycaster:" line.
TEST(SceneFile, EchoedTextIsQuotedEscapedAndCut)
{
    EXPECT_EQ(refusal([](Json& j) { j["spheres"][0]["x\nraycaster: \x1b[2J"] = 1; }),
              "bad.json: spheres[0] has unknown key \"x\\nraycaster: \\u001b[2J\"; allowed "
              "keys: center, color, material, radius");
    const std::string huge(5000000, 'k');
    const std::string message = refusal([&](Json& j) { j["lights"][0]["type"] = huge; });
    EXPECT_EQ(message, "bad.json: lights[0].type is \"" + std::string(40, 'k') +
                           "\"... (5000000 bytes); allowed: \"ambient\", \"directional\" or "
                           "\"point\"");
    EXPECT_EQ(refusal([](Json& j) { j["spheres"][0]["radius"] = "\xc2\x9b"; }), // C1 CSI
              "bad.json: spheres[0].radius is a string (\"\\u009b\"); allowed: a number");
}

} // namespace
} // namespace rc
