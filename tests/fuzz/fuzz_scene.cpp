// libFuzzer target: scene (SAND_FUZZ=ON; see docs/fuzzing.md and fuzz_entries.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sand::fuzz::scene_script(reinterpret_cast<const char*>(data), size);
  return 0;
}
