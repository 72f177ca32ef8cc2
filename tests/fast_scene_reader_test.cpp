// The fast scene reader (simdjson) against the checked one (nlohmann): where the fast one
// accepts a file, the checked one accepts it too and reads the same bits; where the
// checked one refuses, so does the fast one; and what only the checked one can read still
// loads, through it.
#include "host/errors.h"
#include "host/scene/checked_scene_reader.h"
#include "host/scene/fast_scene_reader.h"
#include "host/scene/scene_file.h"
#include "scene_bits.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace rc {
namespace {

const std::string kCamera = R"("camera": {"eye": [0,0,0], "viewport": {"ll": [-1,-1,-3],
  "ul": [-1,1,-3], "lr": [1,-1,-3], "ur": [1,1,-3]}})";
const std::string kLights = R"("lights": [{"type": "directional", "direction": [0,0,-1],
  "color": [1,1,1]}, {"type": "ambient", "color": [0.1,0.1,0.1]},
  {"type": "point", "position": [1,2,3], "color": [0.5,0.5,0.5]}])";

// A document with one sphere whose centre is (x, y, z), written as given.
std::string sphereAt(const std::string& x, const std::string& y, const std::string& z)
{
    return "{" + kCamera + R"(, "spheres": [{"center": [)" + x + "," + y + "," + z +
           R"(], "radius": 1, "color": [1,1,1], "material": {"ka": 0.1, "kd": 0.5,
           "ks": 0.5, "ksp": 10, "ksm": 0}}], )" +
           kLights + "}";
}

const std::string kMinimal = sphereAt("0", "0", "-10");

// Both readers on `text`: the fast one must read it, and read what the checked one does.
void expectReadAlikeFast(const std::string& text, const std::string& what)
{
    const std::optional<SceneFile> fast = readSceneFast(text);
    ASSERT_TRUE(fast.has_value()) << what << ": the fast reader refused it";
    EXPECT_EQ(test::sceneBits(*fast), test::sceneBits(readSceneChecked(text, what))) << what;
}

TEST(FastSceneReader, ShippedAndHardCaseFilesReadAlike)
{
    int files = 0;
    for (const char* folder :
         {RAYCASTER_SOURCE_DIR "/scenes", RAYCASTER_SOURCE_DIR "/tests/scenes"})
        for (const auto& entry : std::filesystem::directory_iterator(folder))
            if (entry.path().extension() == ".json") {
                expectReadAlikeFast(test::fileContent(entry.path()), entry.path().string());
                ++files;
            }
    EXPECT_GE(files, 10);
}

// Spellings of numbers a scene file may use, each read by simdjson.
const std::vector<std::string> kSpellings = {"0",
                                             "-0",
                                             "0.0",
                                             "-0.0",
                                             "1",
                                             "-1",
                                             "1e5",
                                             "1E-3",
                                             "2.5e+2",
                                             "-7.25E+01",
                                             "0.1",
                                             "123456789012345678901234567890e-20",
                                             "0.30000000000000004",
                                             "4.9e-324",
                                             "-4.9e-324",
                                             "2.2250738585072011e-308",
                                             "2.2250738585072014e-308",
                                             "1.7976931348623157e308",
                                             "9007199254740993",
                                             "-9223372036854775808",
                                             "9223372036854775807",
                                             "9223372036854775808",
                                             "18446744073709551615",
                                             "1e-400",
                                             "-1e-400",
                                             "0e999",
                                             "1.00000000000000011102230246251565"};

TEST(FastSceneReader, ShadowsMirrorsAndDepthReadAlike)
{
    std::string text = kMinimal;
    text.replace(text.find("\"ksm\": 0"), 8, "\"ksm\": 0, \"kr\": [0.5, 1e-3, 0]");
    text.replace(text.find("\"type\": \"point\""), 15, "\"type\": \"point\", \"shadows\": true");
    text.replace(text.find("\"type\": \"directional\""), 21,
                 "\"type\": \"directional\", \"shadows\": false");
    text.replace(text.find("{"), 1, "{\"max_depth\": 16, ");
    expectReadAlikeFast(text, "mirrors.json");
    EXPECT_EQ(readSceneFast(text)->scene.max_depth, 16);
}

TEST(FastSceneReader, EveryNumberSpellingReadsAlike)
{
    for (const std::string& n : kSpellings)
        expectReadAlikeFast(sphereAt(n, "0.5", n), n);
}

// Random doubles of either sign across the whole range, subnormals included, written with 17 digits
// (round trip), 4 and 26 (more than a double holds).
TEST(FastSceneReader, RandomNumbersReadAlike)
{
    std::mt19937_64 random(20261215);
    std::uniform_int_distribution<int> exponent(-323, 307);
    std::uniform_real_distribution<double> mantissa(1, 10);
    constexpr int kDocuments = 400;
    for (int i = 0; i < kDocuments; ++i) {
        std::vector<std::string> xyz;
        for (const char* format : {"%.17g", "%.3e", "%.25e"}) {
            char text[64];
            const double sign = random() % 2 ? -1.0 : 1.0;
            std::snprintf(text, sizeof text, format,
                          sign * mantissa(random) * std::pow(10.0, exponent(random)));
            xyz.push_back(text);
        }
        expectReadAlikeFast(sphereAt(xyz[0], xyz[1], xyz[2]), xyz[0] + " " + xyz[1] + " " + xyz[2]);
    }
}

// Each of these breaks the schema or JSON: both readers refuse it, the checked one for the
// reason given (a part of its message).
TEST(FastSceneReader, RefusesWhatTheCheckedReaderRefuses)
{
    auto edited = [](const std::string& from, const std::string& to) {
        std::string text = kMinimal;
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    };
    const std::string image = "{\"image\": ";
    struct Refused {
        std::string text, reason;
    };
    const std::vector<Refused> refused = {
        {edited("{\"center\"", "{\"radius\": 2, \"center\""),
         "spheres[0] has the key \"radius\" twice"},
        {edited("\"ka\": 0.1", "\"ka\": 0.1, \"ka\": 0.2"), "material has the key \"ka\" twice"},
        {edited("\"ll\": [-1,-1,-3]", "\"ll\": [-1,-1,-3], \"ll\": [0,0,0]"), "key \"ll\" twice"},
        {edited("{" + kCamera, "{" + kCamera + ", " + kCamera),
         "the document has the key \"camera\" twice"},
        {edited("\"type\": \"ambient\"", "\"type\": \"ambient\", \"type\": \"ambient\""),
         "key \"type\" twice"},
        {edited("\"radius\"", "\"radius \""), "spheres[0] has unknown key \"radius \""},
        {edited("\"ksm\": 0", "\"ksm\": 0, \"glow\": 1"), "material has unknown key \"glow\""},
        {edited("\"radius\": 1, ", ""), "spheres[0] has no \"radius\""},
        {edited("\"radius\": 1", "\"radius\": \"1\""), "radius is a string"},
        {edited("\"radius\": 1", "\"radius\": [1]"), "radius is an array"},
        {edited("\"radius\": 1", "\"radius\": null"), "radius is null"},
        {edited("\"radius\": 1", "\"radius\": true"), "radius is a boolean"},
        {edited("[0,0,-10]", "[0,-10]"), "center is [0,-10]; allowed: an array of 3 numbers"},
        {edited("[0,0,-10]", "[0,0,-10,1]"), "center is [0,0,-10,1]; allowed: an array of 3"},
        {edited("\"type\": \"point\"", "\"type\": \"spot\""), "lights[2].type is \"spot\""},
        {edited("\"type\": \"point\"", "\"type\": 1"), "lights[2].type is a number"},
        {edited("\"type\": \"point\", ", ""), "lights[2] has no \"type\""},
        {"{" + kCamera + ", \"spheres\": {}, " + kLights + "}",
         "spheres is an object; allowed: an array"},
        {edited("{" + kCamera, image + "{\"width\": 512.5, \"height\": 512}, " + kCamera),
         "image.width is 512.5"},
        {edited("{" + kCamera, image + "{\"width\": 0, \"height\": 512}, " + kCamera),
         "image.width is 0"},
        {edited("{" + kCamera, image + "{\"width\": 16385, \"height\": 512}, " + kCamera),
         "image.width is 16385"},
        {edited("{" + kCamera,
                image + "{\"width\": 18446744073709551615, \"height\": 1}, " + kCamera),
         "image.width is 18446744073709551615"},
        {edited("{" + kCamera, image + "{\"width\": 512}, " + kCamera), "image has no \"height\""},
        {kMinimal + " x", "not valid JSON"},
        {kMinimal.substr(0, kMinimal.size() / 2), "not valid JSON"},
        {edited("[0,0,-10]", "[0,0,-10,]"), "not valid JSON"},
        {edited("[0,0,-10]", "[0,0,-010]"), "not valid JSON"},
        {edited("[0,0,-10]", "[0,0,1e999]"), "number overflow"},
        {"", "not valid JSON"},
        {"[]", "the document is an array"},
        {std::string(100, '[') + std::string(100, ']'), "nests arrays/objects deeper than 64"},
        {edited("\"ksm\": 0", "\"ksm\": 0, \"kr\": [1,1]"), "kr is [1,1]; allowed: an array of 3"},
        {edited("\"ksm\": 0", "\"ksm\": 0, \"kr\": [1,1,1], \"kr\": [0,0,0]"),
         "material has the key \"kr\" twice"},
        {edited("\"type\": \"point\"", "\"type\": \"point\", \"shadows\": \"yes\""),
         "lights[2].shadows is a string"},
        {edited("\"type\": \"point\"", "\"type\": \"point\", \"shadows\": null"),
         "lights[2].shadows is null"},
        {edited("\"type\": \"ambient\"", "\"type\": \"ambient\", \"shadows\": false"),
         "lights[1].shadows is given for an ambient light"},
        {edited("{" + kCamera, "{\"max_depth\": 1.5, " + kCamera), "max_depth is 1.5"},
        {edited("{" + kCamera, "{\"max_depth\": 17, " + kCamera), "max_depth is 17"},
        {edited("{" + kCamera, "{\"max_depth\": -1, " + kCamera), "max_depth is -1"},
    };
    for (const Refused& r : refused) {
        EXPECT_FALSE(readSceneFast(r.text).has_value()) << r.text;
        try {
            readSceneChecked(r.text, "bad.json");
            ADD_FAILURE() << "the checked reader accepted " << r.text;
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(r.reason), std::string::npos)
                << e.what() << "\nwanted: " << r.reason;
        }
    }
}

// simdjson refuses a byte-order mark and integers beyond 64 bits, which nlohmann reads:
// such a file still loads, through the checked reader.
TEST(FastSceneReader, WhatOnlyTheCheckedReaderReadsStillLoads)
{
    const std::string with_mark = "\xEF\xBB\xBF" + kMinimal;
    const std::string huge = sphereAt("18446744073709551616", "0", "-10");
    for (const std::string& text : {with_mark, huge}) {
        EXPECT_FALSE(readSceneFast(text).has_value());
        const SceneFile file = parseSceneFile(text, "loads.json");
        EXPECT_EQ(test::sceneBits(file), test::sceneBits(readSceneChecked(text, "loads.json")));
    }
    EXPECT_EQ(parseSceneFile(huge, "huge.json").scene.spheres[0].center.x, 0x1p64);
}

} // namespace
} // namespace rc
