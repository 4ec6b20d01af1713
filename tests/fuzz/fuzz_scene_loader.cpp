// libFuzzer target: the scene loader (binary glTF, glTF JSON, scene descriptor) and the scene tables
// built from what it accepts (fuzz_harness.h). Crashes, sanitizer reports, hangs and out-of-memory are
// what the fuzzer looks for.
#include "fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    hollow::fuzz::sceneLoaderInput(data, size);
    return 0;
}
