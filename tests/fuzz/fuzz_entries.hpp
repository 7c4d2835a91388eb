// The entry functions of the fuzz targets, shared by the libFuzzer programs (SAND_FUZZ, clang)
// and by the corpus regression test (test_fuzz_corpus, any compiler): whatever the bytes, an
// entry returns a clean outcome (accepted, or refused with a message) and never crashes,
// hangs or grows without bound.
#pragma once
#include <cstddef>
#include <string>

namespace sand::fuzz {

struct Outcome {
  bool accepted = false;
  std::string message;  // why it was refused (never empty when refused)
};

// Lua scene script text -> scene (sandboxed, small instruction and memory limits, at most
// kMaxSteps simulation steps), and a returned scene is built and stepped as sand-run would.
Outcome scene_script(const char* data, std::size_t size);

// Checkpoint file bytes -> simulation, stepped a little and written back. Bytes that do not
// start with the checkpoint magic are also tried as the body of a well-formed file (a valid
// header and checksum around them), so the decoder's checks behind the checksum get fuzzed.
Outcome checkpoint(const char* data, std::size_t size);

inline constexpr int kMaxSteps = 200;

}  // namespace sand::fuzz
