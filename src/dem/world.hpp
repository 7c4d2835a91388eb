// World: everything a running simulation owns, shared by the stages of the step (internal).
// Rationale: one explicit struct instead of a blackboard of globals, so the engine stays free
// of global state (several simulations may run side by side, and a later MPI decomposition can
// own one World per sub-domain). Stages receive the World and touch only what they declare.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "contact/contact_lists.hpp"
#include "contact/pair_params.hpp"
#include "contact/pair_scatter.hpp"
#include "contact/poly_lists.hpp"
#include "model/blocks.hpp"
#include "model/scene.hpp"
#include "model/shapes.hpp"
#include "model/wall_pieces.hpp"
#include "probe/energy.hpp"
#include "search/search.hpp"

namespace dem {

struct EnergyAccount {
  double dissipated = 0.0;     // J, by contacts, damping and broken springs
  double boundary_work = 0.0;  // J, work done on the blocks by moving walls
  double removed = 0.0;        // J, energy carried away by removed blocks
};

// The mutable state that a checkpoint saves and the instability guard restores.
struct State {
  double time = 0.0;  // s
  std::uint64_t steps = 0;
  BlockArrays blocks;
  BlockPairs pairs;
  WallContacts wall_contacts;
  std::vector<Vec2> wall_offset;  // m, displacement of each wall since the start
  std::vector<std::uint8_t> wall_alive;
  EnergyAccount energy;
  double adaptive_c = 0.0;     // 1/s, current servo-controlled global damping
  double last_kinetic = -1.0;  // J, kinetic energy at the previous adaptive-damping update
  std::int32_t next_block_id = 0;
  std::uint64_t removed_blocks = 0;
  double dt = 0.0;               // s, fixed at build (kept so a restart is exact)
  double critical_dt = 0.0;      // s
  Energy start_energy;           // J, at build (the instability guard's reference)
  double peak_mechanical = 0.0;  // J, largest kinetic + strain energy seen by the guard
  // Polygon blocks (empty in a disc-only scene): shapes and their contact lists.
  ShapeStore shapes;
  PolyPairs poly_pairs;
  PolyWallContacts poly_walls;
};

struct World {
  Scene scene;  // the description (materials, settings, initial specs)
  PairTable table;
  WallPieces walls;  // compiled walls (positions follow wall_offset)
  State s;
  double dt = 0.0;                   // s
  double critical_dt = 0.0;          // s, at build
  double current_critical_dt = 0.0;  // s, from the contacts at the last search
  double margin = 0.0;               // m
  double r_max = 0.0, r_min = 0.0;   // m
  std::unique_ptr<Search> search;
  Candidates candidates;
  BlockPairs spare_pairs;             // the merge's scratch (contact_lists.hpp), reused
  std::vector<double> stiffness_sum;  // contact_critical_dt's scratch, reused
  Incidence incidence;
  bool need_search = true;
  // Set by Simulation::run for a step that another step of the run follows unobserved: the force
  // stage then leaves its kick (and the gather into fx, fy, torque) to the next drift, which does
  // both in its own pass (integrate/kick_drift.hpp); kick_pending says it is left (its half step
  // is the drift's: dt is fixed at build).
  bool defer_kick = false, kick_pending = false;
  std::uint64_t deferred_kicks = 0;  // kicks done by the next drift, since the build (tests)
  std::uint64_t early_kicks = 0;     // left kicks done by a later stage (finish_pending_kick)
  // Since the last search: the walls' travel (m, the fastest moving wall's speed times the time)
  // and a bound on the largest displacement of a block from its position then (search_x,
  // search_y; leapfrog.cpp measures it when the bound reaches half the margin).
  double travel = 0.0, moved = 0.0;
  std::vector<double> search_x, search_y;  // m, the blocks' positions at the last search
  std::uint64_t searches = 0;
  int threads = 1;
  double step_dissipated = 0.0;  // J, this step (adaptive damping reads it)
  int step_contacts = 0;
  std::vector<HotBlock> hot;  // packed copy of what the pair loop reads (contact stage)
  // The step whose drift wrote `hot` as it moved the blocks (leapfrog.cpp); the contact stage
  // copies the blocks itself unless it is this step, and then marks it used (~0: none).
  std::uint64_t hot_step = ~std::uint64_t{0};
  // Each thread's blocks in the per-block loops (block_ranges.hpp): count + 1 indices, set by
  // the contact stage.
  std::vector<std::size_t> block_cut;
  // The threads the contact stage ran its last pass on (0 before the first): the per-block
  // loops take as many (block_ranges.hpp).
  int contact_team = 0;
  std::vector<std::size_t> chunk_cut,
      wall_cut;  // each thread's block / wall chunks (contact stage)
  // Seconds each block chunk's contacts took (smoothed over steps; the chunks' times this step
  // and the cut's prefix sums: scratch), for the contact stage's cut with several threads.
  std::vector<double> chunk_cost, chunk_time, cut_prefix;
  std::vector<BlockForce>
      pair_sums;  // this step's disc-pair force on each block (pair_scatter.hpp)
  std::vector<std::size_t> pair_chunk;  // first pair of each block chunk (+ the end)
  std::vector<ForeignList> foreign;     // per block chunk
  std::vector<double> chunk_diss;       // per fixed chunk of pairs
  std::vector<int> chunk_contacts;
  bool dashpot = false, friction = false;
  bool rolling = false, cohesion = false;  // some pair has rolling resistance / cohesion
  bool warned_dt = false;
  // Polygons: set at build when the scene has any; the stages run no polygon code otherwise.
  bool polygons = false;
  Candidates poly_candidates;  // the search's candidates that involve a polygon
  PolyIncidence poly_incidence;
  std::vector<Vec2> poly_world;  // m, world vertices of the shapes (contact stage, per step)
};

}  // namespace dem
