// libFuzzer target: see fuzz_entries.h and tools/fuzz.sh.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  return herdbench::fuzz::FuzzMerge(data, size);
}
