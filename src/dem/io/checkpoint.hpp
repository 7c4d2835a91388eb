// Checkpoints (.sandck): the scene description (less its initial block list) and the whole
// mutable state, contact history included, so a run restarts bit-identically.
// Format: "SANDCK\0\0", u32 version, u64 payload size, payload, u64 FNV-1a of the payload.
// Written atomically: to PATH.tmp, flushed, then renamed over PATH, so a crash mid-write
// leaves the previous checkpoint intact.
#pragma once
#include <string>
#include <vector>

#include "model/scene.hpp"

namespace dem {
struct State;
namespace io {

// Version 2 adds polygon shapes and contact lists; version 3 adds the effects (rolling damping,
// the pore fluid, rolling springs) at the end; version 4 drops the disc pairs' force records (the
// disc kernel adds forces straight into the blocks' sums; an empty array keeps the layout).
// Versions 1 (discs only) to 3 still load.
inline constexpr unsigned kCheckpointVersion = 4;

std::vector<char> encode_checkpoint(const Scene& scene, const State& s);
// Throws FormatError (with a message) on anything malformed.
void decode_checkpoint(const std::vector<char>& bytes, Scene& scene, State& s);
void write_file_atomic(const std::string& path, const std::vector<char>& bytes);
std::vector<char> read_file(const std::string& path);

}  // namespace io
}  // namespace dem
