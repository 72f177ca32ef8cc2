// Writes a generated scene (bench/scene_generators.h) as a scene file, for example
//   make_scene field 1000 field.json          (a grid of 1000 spheres)
//   make_scene stack 1000 stack.json          (1000 spheres along the view axis)
//   make_scene sphereflake 4 flake.json       (7381 spheres and a ground)
//   make_scene whitted_sphereflake 4 w.json   (the same, traced: SPD's three lights with
//                                              shadows, kr 0.5, max_depth 5)
//   make_scene clutter 1000 clutter.json --seed 7
// then `build/raycaster --scene field.json` renders it.
#include "bench/raytrace_scenes.h"
#include "bench/scene_generators.h"
#include "bench/scene_json.h"
#include "host/errors.h"
#include "host/image/image_limits.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace {

constexpr int kDefaultImageSide = 512;
constexpr unsigned kDefaultSeed = 1;
constexpr int kMaxCount = 10'000'000;
constexpr int kMaxFlakeLevel = 6; // 597,871 spheres

struct Request {
    std::string kind;
    int count = 0; // spheres, or the sphereflake's level
    std::string output;
    unsigned seed = kDefaultSeed;
    int width = kDefaultImageSide, height = kDefaultImageSide;
};

// The fixed scenes of shadows and mirrors: no count.
bool isFixedScene(const std::string& kind)
{
    return kind == "as4_shadows" || kind == "as4_mirrors" || kind == "hall_of_mirrors";
}

rc::Scene generate(const Request& r)
{
    if (r.kind == "as4_shadows")
        return rc::scenes::as4Shadows();
    if (r.kind == "as4_mirrors")
        return rc::scenes::as4Mirrors();
    if (r.kind == "hall_of_mirrors")
        return rc::scenes::hallOfMirrors();
    if (r.kind == "field")
        return rc::scenes::sphereField(r.count);
    if (r.kind == "stack")
        return rc::scenes::depthStack(r.count);
    if (r.kind == "clutter")
        return rc::scenes::clutter(r.count, r.seed);
    if (r.count > kMaxFlakeLevel)
        throw rc::UsageError("a sphereflake's level is at most " + std::to_string(kMaxFlakeLevel));
    if (r.kind == "whitted_sphereflake")
        return rc::scenes::whittedSphereflake(r.count);
    return rc::scenes::sphereflake(r.count);
}

} // namespace

int main(int argc, char** argv)
{
    CLI::App app{"Writes a generated many-sphere scene as a raycaster scene file"};
    Request r;
    app.add_option("kind", r.kind,
                   "field | stack | sphereflake | whitted_sphereflake | clutter | as4_shadows | "
                   "as4_mirrors | hall_of_mirrors")
        ->required()
        ->check(CLI::IsMember({"field", "stack", "sphereflake", "whitted_sphereflake", "clutter",
                               "as4_shadows", "as4_mirrors", "hall_of_mirrors"}));
    app.add_option(
           "count", r.count,
           "spheres (field, stack, clutter), level (both sphereflakes), 0 (the fixed scenes)")
        ->required()
        ->check(CLI::Range(0, kMaxCount));
    app.add_option("output", r.output, "the scene file to write (JSON)")->required();
    app.add_option("--seed", r.seed, "clutter's random seed")->capture_default_str();
    app.add_option("--width", r.width, "the file's image width")
        ->check(CLI::Range(1, rc::kMaxImageSide))
        ->capture_default_str();
    app.add_option("--height", r.height, "the file's image height")
        ->check(CLI::Range(1, rc::kMaxImageSide))
        ->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int status = app.exit(e); // prints the help or the complaint
        return status == 0 ? rc::kExitOk : rc::kExitUsage;
    }
    try {
        if (isFixedScene(r.kind) && r.count != 0)
            throw rc::UsageError(r.kind + " is one fixed scene: its count must be 0");
        if (!isFixedScene(r.kind) && r.kind != "sphereflake" && r.count < 1)
            throw rc::UsageError("count must be at least 1");
        const rc::Scene scene = generate(r);
        rc::validateScene(scene, r.kind);
        rc::scenes::writeSceneFile(r.output, scene, r.width, r.height);
        std::cout << r.output << ": " << scene.spheres.size() << " spheres\n";
    } catch (const rc::UsageError& e) {
        std::cerr << "make_scene: " << e.what() << "\n";
        return rc::kExitUsage;
    } catch (const rc::RuntimeFailure& e) {
        std::cerr << "make_scene: " << e.what() << "\n";
        return rc::kExitRuntimeFailure;
    }
    return rc::kExitOk;
}
