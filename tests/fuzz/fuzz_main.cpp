// A libFuzzer executable for one target of targets.hpp, chosen at compile time by
// JAMDEM_FUZZ_TARGET (tests/fuzz/CMakeLists.txt builds one per target).
#include <cstddef>
#include <cstdint>

#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    jamdem::fuzz::JAMDEM_FUZZ_TARGET(data, size);
    return 0;
}
