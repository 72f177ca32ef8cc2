// A leak of ours that the sanitizer run must report: ci/sanitize.sh's suppressions name
// only other libraries' modules, and this program checks that they still let a leak
// through whose stack is ours, with PoCL (and its LLVM) loaded and rendering as in every
// kernel test. Registered only in a LeakSanitizer build, where ctest expects the report
// (tests/CMakeLists.txt); it prints nothing of its own, so the report alone can name it.
#include "host/opencl/device.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"

namespace {

constexpr int kFrameSize = 4;
constexpr std::size_t kLeakedInts = 12;

// Allocates and forgets: the stack LeakSanitizer records holds this frame and main.
__attribute__((noinline)) void leakingFunctionOfOurs()
{
    volatile int* lost = new int[kLeakedInts];
    lost[0] = 1;
}

} // namespace

int main()
{
    const rc::DeviceChoice choice = rc::selectDevice(rc::DeviceRequest{});
    rc::Image image;
    rc::Renderer(choice.device, rc::as4Scene()).render(kFrameSize, kFrameSize, image);
    leakingFunctionOfOurs();
    return 0;
}
