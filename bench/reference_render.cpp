// reference_render SCENE OUTPUT [--width W] [--height H]: the scene file rendered by the
// double-precision reference (host/reference), every sphere for every ray, shadows and
// mirror reflections included, rows shared among the machine's threads. Slow by design:
// it is the oracle, for looking at what the model says and for images beside a kernel's.
#include "host/errors.h"
#include "host/image/image.h"
#include "host/image/image_limits.h"
#include "host/reference/reference.h"
#include "host/scene/scene_file.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <iostream>
#include <thread>
#include <vector>

namespace {

// Every row of `image`, taken one at a time by each of the machine's threads.
void renderRows(const rc::Scene& scene, rc::Image& image)
{
    std::atomic<int> next_row{0};
    const auto work = [&] {
        for (int j = next_row++; j < image.height; j = next_row++)
            for (int i = 0; i < image.width; ++i)
                rc::writeReferencePixel(scene, i, j, image);
    };
    std::vector<std::jthread> threads(std::max(1u, std::thread::hardware_concurrency()));
    for (auto& t : threads)
        t = std::jthread(work);
}

} // namespace

int main(int argc, char** argv)
{
    CLI::App app{"Renders a scene file with the double-precision reference"};
    std::string scene_path, output;
    int width = 0, height = 0;
    app.add_option("scene", scene_path, "scene file (JSON)")->required();
    app.add_option("output", output, "image to write (.bmp or .png)")->required();
    app.add_option("--width", width, "image width (default: the file's, else 512)")
        ->check(CLI::Range(1, rc::kMaxImageSide));
    app.add_option("--height", height, "image height (default: the file's, else 512)")
        ->check(CLI::Range(1, rc::kMaxImageSide));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int status = app.exit(e);
        return status == 0 ? rc::kExitOk : rc::kExitUsage;
    }
    try {
        rc::imageFormatFor(output); // refused before the render, not after
        const rc::SceneFile file = rc::loadSceneFile(scene_path);
        rc::Image image(width ? width : file.width.value_or(rc::kAs4ImageSize),
                        height ? height : file.height.value_or(rc::kAs4ImageSize));
        renderRows(file.scene, image);
        rc::writeImage(output, image);
    } catch (const rc::UsageError& e) {
        std::cerr << "reference_render: " << e.what() << "\n";
        return rc::kExitUsage;
    } catch (const rc::RuntimeFailure& e) {
        std::cerr << "reference_render: " << e.what() << "\n";
        return rc::kExitRuntimeFailure;
    }
    return rc::kExitOk;
}
