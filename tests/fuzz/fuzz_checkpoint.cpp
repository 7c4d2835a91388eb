// libFuzzer target: checkpoint (SAND_FUZZ=ON; see docs/fuzzing.md and fuzz_entries.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sand::fuzz::checkpoint(reinterpret_cast<const char*>(data), size);
  return 0;
}
