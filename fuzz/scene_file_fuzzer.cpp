// libFuzzer target for the scene loader: any byte string is a possible --scene file, and a
// possible --camera text.
// The loader's contract is "valid scene or UsageError", so UsageError is the only
// exception caught here; anything else escaping (nlohmann's own exceptions, bad_alloc,
// std::out_of_range ...), a crash, or a sanitizer report is a finding. So is a file the
// fast reader (simdjson) reads that the checked reader (nlohmann) refuses or reads as other
// bits: the loader trusts the fast reader's yes.
#include "host/errors.h"
#include "host/scene/checked_scene_reader.h"
#include "host/scene/fast_scene_reader.h"
#include "host/scene/scene_file.h"
#include "tests/scene_bits.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

// Aborts (a finding) where the checked reader disagrees with the fast one's reading.
void expectCheckedReadsTheSame(const std::string& text, const rc::SceneFile& fast)
{
    try {
        if (rc::test::sceneBits(rc::readSceneChecked(text, "fuzz.json")) ==
            rc::test::sceneBits(fast))
            return;
        std::fputs("the fast and the checked reader read different scenes\n", stderr);
    } catch (const rc::UsageError& e) {
        std::fprintf(stderr, "the fast reader read what the checked one refuses: %s\n", e.what());
    }
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    if (const auto fast = rc::readSceneFast(text))
        expectCheckedReadsTheSame(text, *fast);
    try {
        rc::parseSceneFile(text, "fuzz.json");
    } catch (const rc::UsageError&) {
        // A refusal is the expected outcome for almost every input.
    }
    try { // the same bytes as --camera's JSON text
        rc::validateCamera(rc::readCameraChecked(text, "--camera"), "--camera");
    } catch (const rc::UsageError&) {
    }
    return 0; // libFuzzer reserves non-zero return values
}
