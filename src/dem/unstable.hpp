// UnstableError: thrown by a stage when the run went unstable; the simulation rolls back to
// its last good state before passing it on.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace dem {

struct UnstableError : std::runtime_error {
  std::uint64_t step = 0;
  int block = -1;  // block id, -1 if not one block
  std::string reason;
  UnstableError(std::uint64_t step_, int block_, std::string reason_)
      : std::runtime_error("unstable: at step " + std::to_string(step_) +
                           (block_ >= 0 ? ", block " + std::to_string(block_) : std::string()) +
                           ": " + reason_),
        step(step_),
        block(block_),
        reason(std::move(reason_)) {}
};

}  // namespace dem
