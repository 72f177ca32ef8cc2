// libFuzzer target for the scene loader: any byte string is a possible --scene file.
// The loader's contract is "valid scene or UsageError", so UsageError is the only
// exception caught here; anything else escaping (nlohmann's own exceptions, bad_alloc,
// std::out_of_range ...), a crash, or a sanitizer report is a finding.
#include "host/errors.h"
#include "host/scene/scene_file.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        rc::parseSceneFile(text, "fuzz.json");
    } catch (const rc::UsageError&) {
        // A refusal is the expected outcome for almost every input.
    }
    return 0; // libFuzzer reserves non-zero return values
}
