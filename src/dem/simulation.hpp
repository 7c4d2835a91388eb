// dem::Simulation: owns the state of one run and executes its step pipeline.
// Rationale: built once from a Scene, it compiles blocks into arrays, walls into pieces, mixes
// the materials, finds the critical time step, and assembles only the stages the scene calls
// for. It is the engine's public face: the Lua layer, `sand-run` and the workbench use this
// header (and the model headers) only. Not thread-safe: one thread drives it; the workbench
// talks to it through its worker thread.
#pragma once
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "model/blocks.hpp"
#include "model/scene.hpp"
#include "model/wall_pieces.hpp"
#include "probe/energy.hpp"
#include "unstable.hpp"

namespace dem {

struct World;
struct State;
class Stage;
class ProbeSet;

struct ContactInfo {
  int a = -1, b = -1;  // block ids; for a wall contact, b is the wall id
  bool wall = false;
  double x = 0, y = 0;    // m, contact point
  double fn = 0, ft = 0;  // N
  double nx = 0, ny = 0;  // normal (from a to b, or from the wall to the block)
};

struct StageProfile {
  std::string name, category;
  double seconds = 0.0;
  std::uint64_t calls = 0;
};

// From this many blocks on, a run leaves a step's kick to the next drift (Simulation::run).
// Measured (docs/performance.md, Scaling with N): an 800-disc debris flow, in a core's caches,
// ran 2 % slower with the one pass than with the two; the 10,000-disc pile 0 to 5 % faster on one
// thread and 8 % on two, the 40,000-disc pile -2 to +8 %, and piles of 100,000 discs and up 4 to
// 12 % faster. Between 800 and 10,000 blocks it was not measured.
inline constexpr std::size_t kDeferKickBlocks = 4096;

struct SimulationOptions {
  int threads = 0;        // 0: leave OpenMP's default
  int guard_every = 200;  // steps between energy checks (and last-good snapshots)
  // Runs defer a step's kick from this many blocks on (kDeferKickBlocks; 0: always; tests).
  std::size_t defer_kick_blocks = kDeferKickBlocks;
};

class Simulation {
 public:
  explicit Simulation(Scene scene, SimulationOptions opt = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // One step of the pipeline. Throws UnstableError after restoring the last good state.
  void step();
  // Runs n steps; `after` (if set) is called after every step and may return false to stop.
  std::uint64_t run(std::uint64_t n, const std::function<bool()>& after = {});
  // The same, where `looks(s)` says whether `after`, called once the run has made step s, reads
  // the state (positions, velocities, forces, energies, contacts) or only the step count, the
  // time, dt and the block count. Between two steps that nothing reads, a step's closing kick
  // waits for the next step's drift, which does both in one pass (the same bits; see
  // integrate/kick_drift.hpp). Without `looks`, `after` is taken to read every step.
  std::uint64_t run(std::uint64_t n, const std::function<bool()>& after,
                    const std::function<bool(std::uint64_t)>& looks);

  double time() const;
  std::uint64_t steps() const;
  double dt() const;
  double critical_dt() const;          // s, at build (dense packing + initial contacts)
  double current_critical_dt() const;  // s, from the contacts at the last search
  double margin() const;
  std::uint64_t searches() const;

  const Scene& scene() const;
  const BlockArrays& blocks() const;
  const WallPieces& walls() const;
  bool wall_alive(int id) const;
  int index_of(int block_id) const;  // -1 if absent
  // Polygon outlines by block id: body-frame vertices (counter-clockwise, about the centroid, at
  // angle 0; world = centre + R(angle) v), as the engine uses them; empty for discs and for ids
  // no longer present.
  std::vector<std::vector<Vec2>> polygon_outlines() const;

  Energy energy() const;
  int contact_count() const;
  double max_overlap_ratio() const;
  std::vector<ContactInfo> contacts() const;
  std::vector<std::string> effects() const;  // the stages this step runs, in order
  std::vector<StageProfile> profile() const;
  // The scene's probes and their samples (probe/probe_set.hpp); nullptr when it declares none.
  const ProbeSet* probes() const;
  std::uint64_t state_hash() const;
  std::size_t memory_bytes() const;  // state + contact lists + search

  // Edits between steps.
  void remove_wall(int id);
  void remove_block(int id);

  // The state last checked good (written when the run goes unstable).
  const State& last_good() const;
  // Checkpoints (binary, versioned, checksummed); see io/checkpoint.hpp.
  void write_checkpoint(const std::string& path) const;
  void write_checkpoint(const std::string& path, const State& s) const;
  static Simulation read_checkpoint(const std::string& path, SimulationOptions opt = {});
  // The same from the bytes of a checkpoint file; `name` prefixes the messages.
  static Simulation read_checkpoint_bytes(const std::vector<char>& bytes, const std::string& name,
                                          SimulationOptions opt = {});

  World& world();  // internals, for tests and benchmarks
  const World& world() const;

 private:
  Simulation(Scene scene, State* state, SimulationOptions opt);
  void build(State* restored);
  void guard();
  std::unique_ptr<World> w_;
  std::vector<std::unique_ptr<Stage>> stages_;
  std::unique_ptr<State> last_good_;
  std::unique_ptr<WallPieces> last_good_walls_;
  SimulationOptions opt_;
  bool defer_ok_ = false;  // run may leave a step's kick to the next drift (run, in the .cpp)
  std::unique_ptr<ProbeSet> probes_;
  mutable std::vector<std::int32_t> slot_of_id_;  // index_of's cache: id -> index (may be stale)
};

}  // namespace dem
