// libFuzzer target: the skeleton cache reader (fuzz_harness.h).
#include "fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (!hollow::fuzz::skeletonCacheInput(data, size)) __builtin_trap();  // accepted an inconsistent cache
    return 0;
}
