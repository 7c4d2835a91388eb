// Fuzz entry functions (see fuzz_entries.hpp).
// Rationale: the limits make every input cheap (a few million Lua instructions, 64 MiB of Lua
// heap, kMaxSteps steps) so the fuzzer explores instead of waiting; anything the entries catch
// is a clean refusal; anything else (a crash, a sanitizer report, an uncaught exception) is a
// finding.
#include "fuzz_entries.hpp"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "io/binary_io.hpp"
#include "io/checkpoint.hpp"
#include "script_runner.hpp"
#include "simulation.hpp"
#include "world.hpp"

namespace sand::fuzz {

namespace {

namespace fs = std::filesystem;

// Checkpoints the scripts write go to a scratch folder of this process.
const std::string& scratch() {
  static const std::string dir = [] {
    const fs::path p = fs::temp_directory_path() / ("sand_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p.string();
  }();
  return dir;
}

// Steps a simulation a little and exercises what the outputs read.
void exercise(dem::Simulation& sim, std::uint64_t steps) {
  try {
    sim.run(steps);
  } catch (const dem::UnstableError&) {
    // a clean outcome: the guard restored the last good state
  }
  (void)sim.energy(), (void)sim.contacts(), (void)sim.state_hash(), (void)sim.max_overlap_ratio();
}

Outcome refused(const std::string& msg) {
  return {false, msg.empty() ? "(no message)" : msg};
}

}  // namespace

Outcome scene_script(const char* data, std::size_t size) {
  lua::ScriptOptions opt;
  opt.out_dir = scratch();
  opt.instruction_limit = 5'000'000;
  opt.memory_limit = 64u << 20;
  opt.print = [](const std::string&) {};
  std::uint64_t left = kMaxSteps;
  opt.steps_left = [&](const dem::Simulation&) { return left; };
  opt.after_step = [&](dem::Simulation&) {
    if (left > 0) --left;
    return true;
  };
  try {
    lua::ScriptResult r = lua::run_string(std::string(data, size), "=fuzz", opt);
    if (r.kind == lua::ScriptResult::Kind::Scene && r.scene) {
      dem::Simulation sim(*r.scene);
      exercise(sim, left);
    }
    return {true, {}};
  } catch (const lua::ScriptError& e) {
    return refused(e.what());
  } catch (const dem::SceneError& e) {
    return refused(e.what());
  }
}

Outcome checkpoint(const char* data, std::size_t size) {
  static const char kMagic[8] = {'S', 'A', 'N', 'D', 'C', 'K', 0, 0};
  std::vector<char> bytes(data, data + size);
  if (size < 8 || std::memcmp(data, kMagic, 8) != 0) {  // the bytes as a body, well wrapped
    dem::io::Writer w;
    for (char c : kMagic) w.pod(c);
    w.pod<std::uint32_t>(dem::io::kCheckpointVersion);
    w.vec(bytes);
    w.pod<std::uint64_t>(dem::io::fnv1a(bytes.data(), bytes.size()));
    bytes = w.data();
  }
  try {
    dem::Simulation sim = dem::Simulation::read_checkpoint_bytes(bytes, "fuzz");
    exercise(sim, 20);
    // What it writes back reads back the same.
    dem::Scene sc = sim.scene();
    sc.blocks.clear();
    const std::vector<char> again = dem::io::encode_checkpoint(sc, sim.world().s);
    dem::Simulation back = dem::Simulation::read_checkpoint_bytes(again, "fuzz (written back)");
    if (back.state_hash() != sim.state_hash()) __builtin_trap();
    return {true, {}};
  } catch (const dem::io::FormatError& e) {
    return refused(e.what());
  } catch (const dem::SceneError& e) {
    return refused(e.what());
  }
}

}  // namespace sand::fuzz
