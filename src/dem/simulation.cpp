// Simulation: building the arrays and the pipeline, running steps, the instability guard.
#include "simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "contact/contact_stage.hpp"
#include "effects/damping.hpp"
#include "effects/fluid.hpp"
#include "effects/wall_motion.hpp"
#include "integrate/leapfrog.hpp"
#include "probe/probe_set.hpp"
#include "search/reorder_stage.hpp"
#include "search/search_stage.hpp"
#include "world.hpp"

namespace dem {

namespace {

// The material every disc is of, or -1 when they differ (polygons have their own pair lists, so
// they do not count); 0 without discs.
int shared_disc_material(const BlockArrays& B) {
  int m = -2;
  for (std::size_t k = 0; k < B.size(); ++k) {
    if (B.kind[k] != static_cast<std::uint8_t>(BlockKind::Disc)) continue;
    if (m == -2)
      m = B.material[k];
    else if (B.material[k] != m)
      return -1;
  }
  return m == -2 ? 0 : m;
}

// A polygon block (PBlock): mass properties from its vertices (geometry/polygon.hpp), the
// body-frame vertices into the state's shape store, the bounding radius into `radius` (so the
// search needs nothing else).
void fill_polygon(const Scene& scene, const BlockSpec& b, int k, double rho, State& s) {
  const ConvexPolygon poly = polygon_from_vertices(b.vertices, b.angle, k);
  BlockArrays& B = s.blocks;
  const double m = rho * poly.area * scene.settings.thickness;
  const double inertia = rho * poly.polar * scene.settings.thickness;
  B.x[k] = poly.centroid.x, B.y[k] = poly.centroid.y;
  B.vx[k] = b.velocity.x, B.vy[k] = b.velocity.y;
  B.angle[k] = b.angle, B.spin[k] = b.spin;
  B.fx[k] = B.fy[k] = B.torque[k] = 0.0;
  B.mass[k] = m;
  B.inv_mass[k] = 1.0 / m;
  B.inv_inertia[k] = 1.0 / inertia;
  B.radius[k] = poly.bounding_radius;
  B.x0[k] = poly.centroid.x, B.y0[k] = poly.centroid.y;
  B.material[k] = static_cast<std::uint16_t>(b.material);
  B.kind[k] = static_cast<std::uint8_t>(BlockKind::Polygon);
  B.shape[k] = s.shapes.add(poly.local);
  B.id[k] = k;
}

void fill_blocks(const Scene& scene, State& s) {
  BlockArrays& B = s.blocks;
  const std::size_t n = scene.blocks.size();
  B.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const BlockSpec& b = scene.blocks[k];
    const double rho = b.density > 0.0 ? b.density : scene.materials[b.material].density;
    if (b.kind == BlockKind::Polygon) {
      fill_polygon(scene, b, static_cast<int>(k), rho, s);
      continue;
    }
    const double m = rho * kPi * b.radius * b.radius * scene.settings.thickness;
    B.x[k] = b.position.x, B.y[k] = b.position.y;
    B.vx[k] = b.velocity.x, B.vy[k] = b.velocity.y;
    B.angle[k] = b.angle, B.spin[k] = b.spin;
    B.fx[k] = B.fy[k] = B.torque[k] = 0.0;
    B.mass[k] = m;
    B.inv_mass[k] = 1.0 / m;
    B.inv_inertia[k] = 1.0 / (0.5 * m * b.radius * b.radius);
    B.radius[k] = b.radius;
    B.x0[k] = b.position.x, B.y0[k] = b.position.y;
    B.material[k] = static_cast<std::uint16_t>(b.material);
    B.kind[k] = static_cast<std::uint8_t>(b.kind);
    B.shape[k] = -1;
    B.id[k] = static_cast<std::int32_t>(k);
  }
  s.next_block_id = static_cast<std::int32_t>(n);
}

// Critical step assuming a dense (hexagonal) packing around the lightest block: six
// neighbours of its own mass, at the stiffest pair, normal and tangential modes.
double dense_packing_critical_polygons(const World& w);

double dense_packing_critical(const World& w) {
  const BlockArrays& B = w.s.blocks;
  if (B.size() == 0) return std::numeric_limits<double>::infinity();
  if (w.polygons) return dense_packing_critical_polygons(w);
  std::size_t light = 0;
  for (std::size_t k = 1; k < B.size(); ++k)
    if (B.mass[k] < B.mass[light]) light = k;
  double kn = 0.0, kt = 0.0;
  for (const PairParams& p : w.table.table) kn = std::max(kn, p.kn), kt = std::max(kt, p.kt);
  const double im = B.inv_mass[light];
  const double rot = B.radius[light] * B.radius[light] * B.inv_inertia[light];
  double w2 = 6.0 * (kn * 2.0 * im + (w.friction ? kt * 2.0 * (im + rot) : 0.0));
  if (w.rolling) {  // the rolling springs (contact/rolling.hpp) of six equal neighbours
    double mu_r = 0.0;
    for (const PairParams& p : w.table.table) mu_r = std::max(mu_r, p.rolling);
    const double r_eff = 0.5 * B.radius[light];
    w2 += 6.0 * 2.25 * kn * mu_r * mu_r * r_eff * r_eff * 2.0 * B.inv_inertia[light];
  }
  const double omega = std::sqrt(w2);
  double zeta = w.table.max_zeta();
  if (w.scene.settings.damping == DampingKind::Viscous)
    zeta += w.scene.settings.damping_value / (2.0 * omega);
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

// With polygons: every block's neighbours (six, or as many as a polygon has vertices) at the
// stiffest pair; a polygon's normal force acts off its centroid, so its normal modes carry the
// rotational term r^2/I as its tangential ones do (r: bounding radius), area pairs may be up
// to 1.5 (2 r / L_c)^2 times stiffer than kn, and they carry a rocking spring (as in
// contact_critical_dt).
double dense_packing_critical_polygons(const World& w) {
  const BlockArrays& B = w.s.blocks;
  const ShapeStore& S = w.s.shapes;
  double kn = 0.0, kt = 0.0;
  for (const PairParams& p : w.table.table) kn = std::max(kn, p.kn), kt = std::max(kt, p.kt);
  double w2 = 0.0;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double im = B.inv_mass[k];
    const double rot = B.radius[k] * B.radius[k] * B.inv_inertia[k];
    double wk;
    if (B.shape[k] < 0) {
      wk = 6.0 * (kn * 2.0 * im + (w.friction ? kt * 2.0 * (im + rot) : 0.0));
    } else {
      const int nv = S.count(B.shape[k]);
      const double edge = mean_edge_length(S.vertices(B.shape[k]), nv);
      const double ratio = 2.0 * B.radius[k] / edge;
      const double kp = kn * std::max(1.0, 1.5 * ratio * ratio);
      const double kr =
          w.friction ? kn * edge * edge / 12.0 : 0.0;  // an area pair's rocking spring
      wk = std::max(6, nv) *
           ((kp + (w.friction ? kt : 0.0)) * 2.0 * (im + rot) + kr * 2.0 * B.inv_inertia[k]);
    }
    w2 = std::max(w2, wk);
  }
  const double omega = std::sqrt(w2);
  double zeta = w.table.max_zeta();
  if (w.scene.settings.damping == DampingKind::Viscous)
    zeta += w.scene.settings.damping_value / (2.0 * omega);
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

}  // namespace

Simulation::Simulation(Scene scene, SimulationOptions opt)
    : Simulation(std::move(scene), nullptr, opt) {}

Simulation::Simulation(Scene scene, State* restored, SimulationOptions opt)
    : w_(std::make_unique<World>()), opt_(opt) {
  w_->scene = std::move(scene);
  build(restored);
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::build(State* restored) {
  World& w = *w_;
  const Scene& sc = w.scene;
  sc.validate();
  if (opt_.threads > 0) omp_set_num_threads(opt_.threads);
  w.threads = omp_get_max_threads();
  if (restored)
    w.s = std::move(*restored);
  else
    fill_blocks(sc, w.s);
  const BlockArrays& B = w.s.blocks;
  w.polygons = std::any_of(B.kind.begin(), B.kind.end(), [](std::uint8_t k) {
    return k == static_cast<std::uint8_t>(BlockKind::Polygon);
  });
  w.r_max = 0.0, w.r_min = std::numeric_limits<double>::infinity();
  for (double r : B.radius) w.r_max = std::max(w.r_max, r), w.r_min = std::min(w.r_min, r);
  if (B.size() == 0) w.r_max = w.r_min = 0.01;
  w.margin = sc.settings.margin > 0.0 ? sc.settings.margin : 0.2 * w.r_min;
  try {
    w.table = mix_materials(sc.materials);
  } catch (const std::invalid_argument& e) {
    throw SceneError(e.what(), "restitution");
  }
  // All discs of one material (the walls may be of others): the one-material pair kernels, with
  // that material's parameters hoisted out of the loop, serve every disc pair.
  w.table.disc_material = shared_disc_material(B);
  w.dashpot = w.table.any_damping();
  w.friction = w.table.any_friction();
  // Rolling resistance and cohesion (contact/rolling.hpp, contact/cohesion.hpp): a bond reaches
  // C / kn beyond touching, so the margin covers twice that (a bonded pair stays a candidate).
  w.rolling = w.table.any_rolling();
  w.cohesion = w.table.max_cohesive_range() > 0.0;
  if (w.cohesion) w.margin = std::max(w.margin, 2.0 * w.table.max_cohesive_range());
  w.s.pairs.rolling_history = w.s.wall_contacts.rolling_history = w.rolling;
  if (w.rolling) {  // a restart from a file without rolling history starts its springs at zero
    if (w.s.pairs.mr.size() != w.s.pairs.size()) w.s.pairs.mr.assign(w.s.pairs.size(), 0.0);
    if (w.s.wall_contacts.mr.size() != w.s.wall_contacts.size())
      w.s.wall_contacts.mr.assign(w.s.wall_contacts.size(), 0.0);
  }
  w.walls = compile_walls(sc.walls, 2.0 * w.r_max + w.margin, w.r_min);
  bool moving = false, timed = false;
  for (const WallSpec& ws : sc.walls) {
    moving |= ws.velocity.x != 0.0 || ws.velocity.y != 0.0;
    timed |= std::isfinite(ws.remove_at);
  }
  WallPieces rest_walls;  // moving walls are placed from the walls as compiled
  if (moving) rest_walls = w.walls;
  if (!restored) {
    w.s.wall_offset.assign(sc.walls.size(), Vec2{});
    w.s.wall_alive.assign(sc.walls.size(), 1);
  } else {
    for (std::size_t id = 0; id < sc.walls.size(); ++id) {
      const Vec2 off = w.s.wall_offset[id];
      if (moving)
        place_wall(w.walls, rest_walls, static_cast<int>(id), off);
      else if (off.x != 0.0 || off.y != 0.0)
        translate_wall(w.walls, static_cast<int>(id), off);
    }
  }
  for (std::size_t id = 0; id < sc.walls.size(); ++id) w.walls.wall_alive[id] = w.s.wall_alive[id];
  if (restored) {  // contact entries must refer to the walls as compiled now
    const PolyWallContacts& C = w.s.poly_walls;
    const int ng = static_cast<int>(w.walls.groups.size()),
              np = static_cast<int>(w.walls.pieces.size());
    const int nc = static_cast<int>(w.walls.corners.size());
    for (std::size_t k = 0; k < C.size(); ++k)
      if (C.group[k] < 0 || C.group[k] >= ng || C.lo[k] < 0 || C.hi[k] < C.lo[k] || C.hi[k] >= np ||
          (C.feature[k] >= kCornerFeature && C.feature[k] - kCornerFeature >= nc))
        throw SceneError("checkpoint: a polygon-wall contact does not match the walls",
                         "checkpoint");
    const WallContacts& D = w.s.wall_contacts;  // disc-wall contacts: sorted by (block, group)
    const auto nb = static_cast<std::int32_t>(w.s.blocks.size());
    for (std::size_t k = 0; k < D.size(); ++k)
      if (D.block[k] < 0 || D.block[k] >= nb || D.group[k] < 0 || D.group[k] >= ng ||
          D.piece[k] < -1 || D.piece[k] >= np ||
          (k > 0 && (D.block[k - 1] > D.block[k] ||
                     (D.block[k - 1] == D.block[k] && D.group[k - 1] >= D.group[k]))))
        throw SceneError("checkpoint: a wall contact does not match the walls or the blocks",
                         "checkpoint");
  }
  if (restored)  // the merge copies a kept pair's dashpot: none may come from the file
    refresh_dashpots(w.s.pairs, w.s.blocks.inv_mass, w.s.blocks.material, w.table);
  w.search = make_search(sc.settings.search);
  run_search(w);

  w.critical_dt = std::min(dense_packing_critical(w), w.current_critical_dt);
  if (restored) {
    w.critical_dt = w.s.critical_dt;
    w.dt = w.s.dt;
  } else if (sc.settings.dt > 0.0) {
    if (sc.settings.dt > w.critical_dt) {
      char msg[200];
      std::snprintf(msg, sizeof msg, "dt = %.4g s is above the critical time step %.4g s",
                    sc.settings.dt, w.critical_dt);
      throw SceneError(msg, "dt");
    }
    w.dt = sc.settings.dt;
  } else {
    w.dt = sc.settings.dt_safety * w.critical_dt;
    if (!std::isfinite(w.dt)) w.dt = 1e-4;  // no blocks: nothing constrains the step
  }
  w.s.dt = w.dt;
  w.s.critical_dt = w.critical_dt;

  // The pipeline: only the stages this scene calls for.
  stages_.clear();
  stages_.push_back(std::make_unique<DriftStage>());
  if (moving) stages_.push_back(std::make_unique<MovingWalls>(std::move(rest_walls)));
  if (timed) stages_.push_back(std::make_unique<TimedWalls>());
  // Spatial re-ordering (search/reorder_stage.hpp): right before the search, which it forces.
  if (sc.settings.reorder_every > 0)
    stages_.push_back(std::make_unique<ReorderStage>(sc.settings.reorder_every));
  stages_.push_back(std::make_unique<SearchStage>());
  stages_.push_back(std::make_unique<ContactStage>(w));
  const std::size_t forces_at = stages_.size();
  stages_.push_back(std::make_unique<ForceStage>(w, false));
  if (sc.fluid && sc.fluid->density > 0.0) stages_.push_back(std::make_unique<FluidStage>(w));
  switch (sc.settings.damping) {
    case DampingKind::None:
      break;
    case DampingKind::Local:
      if (sc.settings.damping_value > 0.0)
        stages_.push_back(std::make_unique<LocalDamping>(sc.settings.damping_value));
      break;
    case DampingKind::Viscous:
      if (sc.settings.damping_value > 0.0)
        stages_.push_back(std::make_unique<ViscousDamping>(sc.settings.damping_value));
      break;
    case DampingKind::Adaptive:
      stages_.push_back(std::make_unique<AdaptiveDamping>(sc.settings.damping_value));
      break;
  }
  if (stages_.size() == forces_at + 1)  // no effect between: the force stage kicks in its pass
    stages_[forces_at] = std::make_unique<ForceStage>(w, true);
  else
    stages_.push_back(std::make_unique<KickStage>());
  if (sc.settings.domain) stages_.push_back(std::make_unique<DomainStage>());
  probes_.reset();
  if (sc.probes.any()) {  // measurements: only when the scene declares some
    validate_probes(sc);
    probes_ = std::make_unique<ProbeSet>(sc.probes, w);
    stages_.push_back(std::make_unique<ProbeStage>(*probes_));
  }
  // A run's steps may leave their closing kick to the next step's drift (integrate/kick_drift.hpp)
  // when no stage reads the blocks' velocities or forces between the force stage and the next
  // drift: the stages after the drift (walls, re-ordering, the search) see the kick done; the
  // domain's stage does the kick first when a block leaves (finish_pending_kick). Effects and
  // probes do not take part (an effect stage puts KickStage in the pipeline instead).
  defer_ok_ = std::all_of(stages_.begin(), stages_.end(), [](const std::unique_ptr<Stage>& st) {
    const Stage* p = st.get();
    return dynamic_cast<const DriftStage*>(p) || dynamic_cast<const MovingWalls*>(p) ||
           dynamic_cast<const TimedWalls*>(p) || dynamic_cast<const ReorderStage*>(p) ||
           dynamic_cast<const SearchStage*>(p) || dynamic_cast<const ContactStage*>(p) ||
           dynamic_cast<const ForceStage*>(p) || dynamic_cast<const DomainStage*>(p);
  });

  if (!restored) {
    // Forces at the initial positions, for the first half kick.
    for (auto& st : stages_) {
      const std::string cat = st->category();
      if (cat == "contacts" || cat == "forces") st->prime(w);
    }
  }
  if (!restored) {
    w.s.start_energy = compute_energy(w);
    w.s.peak_mechanical = w.s.start_energy.kinetic + w.s.start_energy.strain;
  }
  if (probes_) probes_->sample(w);  // the first sample: the state at build
  last_good_ = std::make_unique<State>(w.s);
  last_good_walls_ = std::make_unique<WallPieces>(w.walls);
}

void Simulation::step() {
  World& w = *w_;
  try {
    for (auto& st : stages_) {
      const auto t0 = std::chrono::steady_clock::now();
      st->run(w);
      st->seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++st->calls;
    }
    if (opt_.guard_every > 0 && w.s.steps % opt_.guard_every == 0) guard();
  } catch (const UnstableError&) {
    w.defer_kick = w.kick_pending = false;
    w.s = *last_good_;
    w.walls = *last_good_walls_;
    w.need_search = true;
    run_search(w);
    throw;
  }
  if (!w.warned_dt && w.dt > w.current_critical_dt) {
    w.warned_dt = true;
    std::fprintf(
        stderr,
        "warning: at step %llu the contacts make the critical step %.3g s, below dt = %.3g s\n",
        static_cast<unsigned long long>(w.s.steps), w.current_critical_dt, w.dt);
  }
}

void Simulation::guard() {
  World& w = *w_;
  const Energy e = compute_energy(w);
  const double drift = std::abs(e.total() - w.s.start_energy.total());
  // The energy in play: the largest mechanical energy seen so far, what was dissipated, done
  // by walls or removed, and the potential energy released. A runaway creates energy from
  // nothing, so the balance error then grows to a large share of it.
  w.s.peak_mechanical = std::max(w.s.peak_mechanical, e.kinetic + e.strain);
  const double scale = w.s.peak_mechanical + std::abs(e.potential - w.s.start_energy.potential) +
                       e.dissipated + std::abs(e.boundary_work) + e.removed;
  if (!std::isfinite(e.total()) || (drift > 0.5 * scale && drift > 1e-12)) {
    // Name the block with the most kinetic energy: where the energy went.
    const BlockArrays& B = w.s.blocks;
    std::size_t worst = 0;
    double best = -1.0;
    for (std::size_t k = 0; k < B.size(); ++k) {
      const double v2 = B.mass[k] * (B.vx[k] * B.vx[k] + B.vy[k] * B.vy[k]);
      if (!(v2 <= best)) best = v2, worst = k;
    }
    char msg[256];
    std::snprintf(
        msg, sizeof msg,
        "runaway energy: the energy balance is off by %.3g J (%.0f%% of the energy in play)", drift,
        100.0 * drift / std::max(scale, 1e-300));
    throw UnstableError(w.s.steps, B.size() ? B.id[worst] : -1, msg);
  }
  *last_good_ = w.s;
  *last_good_walls_ = w.walls;
}

std::uint64_t Simulation::run(std::uint64_t n, const std::function<bool()>& after) {
  return run(n, after, {});
}

std::uint64_t Simulation::run(std::uint64_t n, const std::function<bool()>& after,
                              const std::function<bool(std::uint64_t)>& looks) {
  World& w = *w_;
  for (std::uint64_t k = 0; k < n; ++k) {
    // A step that the run's next step follows with nothing looking in between (no `after` that
    // reads the state, no energy check at its end) leaves its kick to the next drift: the same
    // bits in one pass over the blocks instead of two (integrate/kick_drift.hpp), where the
    // blocks are out of cache (defer_kick_blocks). The run's last step kicks itself, and a run
    // that `after` stops, or that an exception leaves, does the kick it left: a run always ends
    // with the state whole.
    const std::uint64_t next = w.s.steps + 1;
    const bool looked_at = after && (!looks || looks(next));
    w.defer_kick = defer_ok_ && w.s.blocks.size() >= opt_.defer_kick_blocks && !looked_at &&
                   k + 1 < n && !(opt_.guard_every > 0 && next % opt_.guard_every == 0);
    bool go = true;
    try {
      step();
      w.defer_kick = false;
      go = !after || after();
    } catch (...) {
      w.defer_kick = false;
      finish_pending_kick(w);
      throw;
    }
    if (!go) {
      finish_pending_kick(w);
      return k + 1;
    }
  }
  return n;
}

double Simulation::time() const {
  return w_->s.time;
}
std::uint64_t Simulation::steps() const {
  return w_->s.steps;
}
double Simulation::dt() const {
  return w_->dt;
}
double Simulation::critical_dt() const {
  return w_->critical_dt;
}
double Simulation::current_critical_dt() const {
  return w_->current_critical_dt;
}
double Simulation::margin() const {
  return w_->margin;
}
std::uint64_t Simulation::searches() const {
  return w_->searches;
}
const Scene& Simulation::scene() const {
  return w_->scene;
}
const BlockArrays& Simulation::blocks() const {
  return w_->s.blocks;
}
const WallPieces& Simulation::walls() const {
  return w_->walls;
}
std::vector<std::vector<Vec2>> Simulation::polygon_outlines() const {
  const BlockArrays& B = w_->s.blocks;
  const ShapeStore& S = w_->s.shapes;
  int max_id = -1;
  for (std::size_t k = 0; k < B.size(); ++k) max_id = std::max(max_id, B.id[k]);
  std::vector<std::vector<Vec2>> out(static_cast<std::size_t>(max_id + 1));
  for (std::size_t k = 0; k < B.size(); ++k) {
    if (B.shape[k] < 0) continue;
    const Vec2* v = S.vertices(B.shape[k]);
    out[B.id[k]].assign(v, v + S.count(B.shape[k]));
  }
  return out;
}
bool Simulation::wall_alive(int id) const {
  return id >= 0 && id < static_cast<int>(w_->s.wall_alive.size()) && w_->s.wall_alive[id];
}
World& Simulation::world() {
  return *w_;
}
const World& Simulation::world() const {
  return *w_;
}
const State& Simulation::last_good() const {
  return *last_good_;
}

int Simulation::index_of(int id) const {
  const auto& ids = w_->s.blocks.id;
  const int n = static_cast<int>(ids.size());
  if (id < 0) return -1;
  // Ids equal indices until blocks are removed or re-ordered: try the direct slot first.
  if (id < n && ids[id] == id) return id;
  // Then the id -> index cache, checked against the ids (so it is never wrong, only stale), and
  // rebuilt when stale: ids are in no particular order after a re-ordering.
  auto& slot = slot_of_id_;
  if (static_cast<std::size_t>(id) < slot.size()) {
    const int k = slot[id];
    if (k >= 0 && k < n && ids[k] == id) return k;
  }
  std::int32_t max_id = -1;
  for (const std::int32_t v : ids) max_id = std::max(max_id, v);
  slot.assign(static_cast<std::size_t>(max_id + 1), -1);
  for (int k = 0; k < n; ++k)
    if (ids[k] >= 0) slot[ids[k]] = k;
  return static_cast<std::size_t>(id) < slot.size() ? slot[id] : -1;
}

Energy Simulation::energy() const {
  return compute_energy(*w_);
}
int Simulation::contact_count() const {
  return count_contacts(*w_);
}
double Simulation::max_overlap_ratio() const {
  return dem::max_overlap_ratio(*w_);
}

std::vector<ContactInfo> Simulation::contacts() const {
  const World& w = *w_;
  const BlockArrays& B = w.s.blocks;
  std::vector<ContactInfo> out;
  const BlockPairs& P = w.s.pairs;
  for (std::size_t p = 0; p < P.size(); ++p) {
    if (!P.active[p]) continue;
    const int i = P.i[p], j = P.j[p];
    ContactInfo c;
    c.a = B.id[i], c.b = B.id[j];
    const double dx = B.x[j] - B.x[i], dy = B.y[j] - B.y[i], d = std::hypot(dx, dy);
    c.nx = d > 0 ? dx / d : 1.0, c.ny = d > 0 ? dy / d : 0.0;
    const double delta = B.radius[i] + B.radius[j] - d;
    c.x = B.x[i] + c.nx * (B.radius[i] - 0.5 * delta);
    c.y = B.y[i] + c.ny * (B.radius[i] - 0.5 * delta);
    c.fn = P.fn[p], c.ft = P.ft[p];
    out.push_back(c);
  }
  const WallContacts& C = w.s.wall_contacts;
  for (std::size_t k = 0; k < C.size(); ++k) {
    if (!C.active[k]) continue;
    ContactInfo c;
    const int b = C.block[k];
    c.a = B.id[b], c.b = w.walls.groups[C.group[k]].wall, c.wall = true;
    c.x = C.px[k], c.y = C.py[k];
    const double dx = B.x[b] - c.x, dy = B.y[b] - c.y, d = std::hypot(dx, dy);
    c.nx = d > 0 ? dx / d : 0.0, c.ny = d > 0 ? dy / d : 1.0;
    c.fn = C.fn[k], c.ft = C.ft[k];
    out.push_back(c);
  }
  const PolyPairs& Q = w.s.poly_pairs;
  for (std::size_t p = 0; p < Q.size(); ++p) {
    if (!Q.active[p]) continue;
    ContactInfo c;
    c.a = B.id[Q.i[p]], c.b = B.id[Q.j[p]];
    c.x = Q.px[p], c.y = Q.py[p], c.nx = Q.nx[p], c.ny = Q.ny[p];
    c.fn = Q.fn[p], c.ft = Q.ft[p];
    out.push_back(c);
  }
  const PolyWallContacts& V = w.s.poly_walls;
  for (std::size_t k = 0; k < V.size(); ++k) {
    if (!V.active[k]) continue;
    ContactInfo c;
    c.a = B.id[V.block[k]], c.b = w.walls.groups[V.group[k]].wall, c.wall = true;
    c.x = V.px[k], c.y = V.py[k], c.nx = V.nx[k], c.ny = V.ny[k];
    c.fn = V.fn[k], c.ft = V.ft[k];
    out.push_back(c);
  }
  return out;
}

std::vector<std::string> Simulation::effects() const {
  std::vector<std::string> out;
  for (const auto& st : stages_) out.emplace_back(st->name());
  return out;
}

const ProbeSet* Simulation::probes() const {
  return probes_.get();
}

std::vector<StageProfile> Simulation::profile() const {
  std::vector<StageProfile> out;
  for (const auto& st : stages_)
    out.push_back({st->name(), st->category(), st->seconds, st->calls});
  return out;
}

namespace {
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ c[k]) * 1099511628211ull;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    bytes(v.data(), v.size() * sizeof(T));
  }
};
}  // namespace

std::uint64_t Simulation::state_hash() const {
  const State& s = w_->s;
  Fnv f;
  f.bytes(&s.time, sizeof s.time);
  f.bytes(&s.steps, sizeof s.steps);
  const BlockArrays& B = s.blocks;
  f.vec(B.x), f.vec(B.y), f.vec(B.vx), f.vec(B.vy), f.vec(B.angle), f.vec(B.spin);
  f.vec(B.fx), f.vec(B.fy), f.vec(B.torque), f.vec(B.id);
  // Contact history of touching pairs only (the candidate lists depend on the margin).
  for (std::size_t p = 0; p < s.pairs.size(); ++p)
    if (s.pairs.active[p]) {
      const std::int32_t k[2] = {B.id[s.pairs.i[p]], B.id[s.pairs.j[p]]};
      f.bytes(k, sizeof k), f.bytes(&s.pairs.ft[p], sizeof(double));
    }
  for (std::size_t q = 0; q < s.wall_contacts.size(); ++q)
    if (s.wall_contacts.active[q]) f.bytes(&s.wall_contacts.ft[q], sizeof(double));
  if (s.pairs.rolling_history) {  // rolling springs (only in scenes with rolling resistance)
    for (std::size_t p = 0; p < s.pairs.size(); ++p)
      if (s.pairs.active[p]) f.bytes(&s.pairs.mr[p], sizeof(double));
    for (std::size_t q = 0; q < s.wall_contacts.size(); ++q)
      if (s.wall_contacts.active[q]) f.bytes(&s.wall_contacts.mr[q], sizeof(double));
  }
  for (std::size_t p = 0; p < s.poly_pairs.size(); ++p)  // polygon contacts (none without polygons)
    if (s.poly_pairs.active[p]) {
      const std::int32_t k[2] = {B.id[s.poly_pairs.i[p]], B.id[s.poly_pairs.j[p]]};
      f.bytes(k, sizeof k), f.bytes(&s.poly_pairs.ft[p], sizeof(double));
    }
  for (std::size_t q = 0; q < s.poly_walls.size(); ++q)
    if (s.poly_walls.active[q]) f.bytes(&s.poly_walls.ft[q], sizeof(double));
  return f.h;
}

std::size_t Simulation::memory_bytes() const {
  const World& w = *w_;
  std::size_t bytes = 0;
  const_cast<BlockArrays&>(w.s.blocks).for_each_array([&](auto& a) {
    bytes += a.capacity() * sizeof(a[0]);
  });
  const BlockPairs& P = w.s.pairs;
  bytes += P.i.capacity() * (4 + 4 + 8 * 3 + 1) + P.mr.capacity() * 8;
  const BlockPairs& S = w.spare_pairs;  // the merge's scratch: the previous search's list
  bytes += S.i.capacity() * (4 + 4 + 8 * 3 + 1) + S.mr.capacity() * 8;
  bytes += (w.stiffness_sum.capacity() + w.search_x.capacity() + w.search_y.capacity()) * 8;
  bytes += w.hot.capacity() * sizeof(HotBlock);
  bytes += w.s.wall_contacts.block.capacity() * (5 * 4 + 10 * 8 + 1);
  bytes += w.incidence.wall_offset.capacity() * 4;
  bytes +=
      w.pair_sums.capacity() * sizeof(BlockForce) + w.pair_chunk.capacity() * sizeof(std::size_t);
  for (const auto& f : w.foreign)
    bytes += (f.v.capacity() + f.later.capacity()) * sizeof(ForeignForce);
  bytes += (w.candidates.block_pairs.capacity() + w.candidates.wall_pairs.capacity() +
            w.candidates.scratch.capacity()) *
           8;
  bytes += w.s.poly_pairs.i.capacity() * (4 + 4 + 8 * 13 + 1) +
           w.s.poly_walls.block.capacity() * (5 * 4 + 13 * 8 + 1);
  bytes += w.s.shapes.local.capacity() * sizeof(Vec2) + w.s.shapes.offset.capacity() * 4;
  bytes += w.poly_world.capacity() * sizeof(Vec2);
  bytes += (w.poly_incidence.offset.capacity() + w.poly_incidence.entry.capacity() +
            w.poly_incidence.wall_offset.capacity()) *
           4;
  bytes += w.search->memory_bytes();
  return bytes;
}

void Simulation::remove_wall(int id) {
  World& w = *w_;
  if (id < 0 || id >= static_cast<int>(w.s.wall_alive.size()) || !w.s.wall_alive[id])
    throw SceneError("no wall with id " + std::to_string(id), "id");
  kill_wall(w, id);
}

void Simulation::remove_block(int id) {
  const int k = index_of(id);
  if (k < 0) throw SceneError("no block with id " + std::to_string(id), "id");
  remove_block_at(*w_, static_cast<std::size_t>(k));
}

}  // namespace dem
