#include "io/checkpoint.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <tuple>

#include "io/binary_io.hpp"
#include "model/effects_check.hpp"
#include "simulation.hpp"
#include "world.hpp"

namespace dem::io {

std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k < n; ++k) h = (h ^ static_cast<unsigned char>(p[k])) * 1099511628211ull;
  return h;
}

namespace {
const char kMagic[8] = {'S', 'A', 'N', 'D', 'C', 'K', 0, 0};

void put_scene(Writer& o, const Scene& sc) {
  const Settings& s = sc.settings;
  o.pod(s.gravity), o.pod(s.dt), o.pod(s.dt_safety), o.pod(s.thickness), o.pod(s.damping);
  o.pod(s.damping_value), o.pod(s.search), o.pod<std::uint8_t>(s.domain.has_value());
  o.pod(s.domain.value_or(Box{})), o.pod(s.seed), o.pod(s.margin), o.pod(s.reorder_every);
  o.pod<std::uint64_t>(sc.materials.size());
  for (const Material& m : sc.materials) {
    o.str(m.name);
    o.pod(m.density), o.pod(m.kn), o.pod(m.kt), o.pod(m.friction), o.pod(m.restitution);
    o.pod(m.rolling), o.pod(m.cohesion);
  }
  o.pod<std::uint64_t>(sc.walls.size());
  for (const WallSpec& w : sc.walls) {
    o.pod(w.kind), o.vec(w.points), o.pod<std::uint8_t>(w.closed), o.pod(w.center), o.pod(w.radius);
    o.pod(w.from_deg), o.pod(w.to_deg), o.pod<std::uint8_t>(w.boundary.natural);
    o.pod(w.boundary.start_angle_deg), o.pod(w.boundary.end_angle_deg), o.pod(w.max_curvature);
    o.pod(w.material), o.pod(w.velocity), o.pod(w.remove_at), o.pod(w.source_line);
  }
}

template <class E>
E get_enum(Reader& in, int max_value, const char* what) {
  const auto v = in.pod<std::uint8_t>();
  if (v > max_value) throw FormatError(std::string("bad ") + what);
  return static_cast<E>(v);
}

void get_scene(Reader& in, Scene& sc) {
  Settings& s = sc.settings;
  s.gravity = in.pod<Vec2>(), s.dt = in.pod<double>(), s.dt_safety = in.pod<double>();
  s.thickness = in.pod<double>();
  s.damping = get_enum<DampingKind>(in, 3, "damping kind");
  s.damping_value = in.pod<double>();
  s.search = get_enum<SearchMethod>(in, 2, "search method");
  const bool has_domain = in.pod<std::uint8_t>() != 0;
  const Box box = in.pod<Box>();
  if (has_domain) s.domain = box;
  s.seed = in.pod<std::uint64_t>(), s.margin = in.pod<double>(), s.reorder_every = in.pod<int>();
  const auto nm = in.pod<std::uint64_t>();
  if (nm > 65535) throw FormatError("too many materials");
  for (std::uint64_t k = 0; k < nm; ++k) {
    Material m;
    m.name = in.str();
    m.density = in.pod<double>(), m.kn = in.pod<double>(), m.kt = in.pod<double>();
    m.friction = in.pod<double>(), m.restitution = in.pod<double>(), m.rolling = in.pod<double>();
    m.cohesion = in.pod<double>();
    sc.add_material(m);  // validates
  }
  const auto nw = in.pod<std::uint64_t>();
  if (nw > (1u << 30)) throw FormatError("too many walls");
  for (std::uint64_t k = 0; k < nw; ++k) {
    WallSpec w;
    w.kind = get_enum<WallKind>(in, 3, "wall kind");
    in.vec(w.points);
    w.closed = in.pod<std::uint8_t>() != 0, w.center = in.pod<Vec2>(), w.radius = in.pod<double>();
    w.from_deg = in.pod<double>(), w.to_deg = in.pod<double>();
    w.boundary.natural = in.pod<std::uint8_t>() != 0;
    w.boundary.start_angle_deg = in.pod<double>(), w.boundary.end_angle_deg = in.pod<double>();
    w.max_curvature = in.pod<double>(), w.material = in.pod<int>(), w.velocity = in.pod<Vec2>();
    w.remove_at = in.pod<double>(), w.source_line = in.pod<int>();
    sc.add_wall(w);  // validates
  }
}

void put_state(Writer& o, const State& s) {
  o.pod(s.time), o.pod(s.steps);
  const_cast<BlockArrays&>(s.blocks).for_each_array([&](auto& a) { o.vec(a); });
  const BlockPairs& P = s.pairs;
  o.vec(P.i), o.vec(P.j), o.vec(P.ft), o.vec(P.cn), o.vec(P.active), o.vec(P.fn);
  o.vec(std::vector<PairForce>{});  // versions 1-3 kept each disc pair's force record here
  const WallContacts& C = s.wall_contacts;
  o.vec(C.block), o.vec(C.group), o.vec(C.lo), o.vec(C.hi), o.vec(C.piece), o.vec(C.ft);
  o.vec(C.cn), o.vec(C.active), o.vec(C.fn), o.vec(C.fx), o.vec(C.fy), o.vec(C.tq), o.vec(C.px);
  o.vec(C.py);
  o.vec(s.wall_offset), o.vec(s.wall_alive);
  o.pod(s.energy), o.pod(s.adaptive_c), o.pod(s.last_kinetic), o.pod(s.next_block_id);
  o.pod(s.removed_blocks), o.pod(s.dt), o.pod(s.critical_dt), o.pod(s.start_energy),
      o.pod(s.peak_mechanical);
  // Version 2: polygon shapes and their contact lists.
  o.vec(s.shapes.offset), o.vec(s.shapes.local);
  const PolyPairs& Q = s.poly_pairs;
  o.vec(Q.i), o.vec(Q.j), o.vec(Q.lc), o.vec(Q.ft), o.vec(Q.cn), o.vec(Q.active), o.vec(Q.fn);
  o.vec(Q.strain), o.vec(Q.mr), o.vec(Q.depth), o.vec(Q.force), o.vec(Q.px), o.vec(Q.py),
      o.vec(Q.nx), o.vec(Q.ny);
  const PolyWallContacts& V = s.poly_walls;
  o.vec(V.block), o.vec(V.group), o.vec(V.feature), o.vec(V.lo), o.vec(V.hi), o.vec(V.ft),
      o.vec(V.cn);
  o.vec(V.active), o.vec(V.fn), o.vec(V.strain), o.vec(V.depth), o.vec(V.fx), o.vec(V.fy),
      o.vec(V.tq);
  o.vec(V.px), o.vec(V.py), o.vec(V.nx), o.vec(V.ny);
}

// Version 3, after everything else (so a version 2 file is this file's prefix): the effects
// (rolling damping per material, the pore fluid if any) and the rolling springs.
void put_effects(Writer& o, const Scene& sc, const State& s) {
  for (const Material& m : sc.materials) o.pod(m.rolling_damping);
  o.pod<std::uint8_t>(sc.fluid.has_value());
  if (sc.fluid) {
    const FluidSpec& f = *sc.fluid;
    o.pod(f.level), o.pod(f.density), o.pod(f.viscosity), o.pod(f.velocity), o.pod(f.drag);
    o.pod(f.cd), o.pod(f.linear), o.pod(f.source_line);
  }
  o.vec(s.pairs.mr), o.vec(s.wall_contacts.mr);
}

void get_effects(Reader& in, Scene& sc, State& s) {
  try {
    for (Material& m : sc.materials) {
      m.rolling_damping = in.pod<double>();
      check_material_effects(m);
    }
    if (in.pod<std::uint8_t>() != 0) {
      FluidSpec f;
      f.level = in.pod<double>(), f.density = in.pod<double>(), f.viscosity = in.pod<double>();
      f.velocity = in.pod<Vec2>(), f.drag = get_enum<DragLaw>(in, 2, "drag law");
      f.cd = in.pod<double>(), f.linear = in.pod<double>(), f.source_line = in.pod<int>();
      sc.set_fluid(f);  // validates
    }
  } catch (const SceneError& e) {
    throw FormatError(std::string("invalid scene in checkpoint: ") + e.what());
  }
  in.vec(s.pairs.mr), in.vec(s.wall_contacts.mr);
  if ((!s.pairs.mr.empty() && s.pairs.mr.size() != s.pairs.size()) ||
      (!s.wall_contacts.mr.empty() && s.wall_contacts.mr.size() != s.wall_contacts.size()))
    throw FormatError("rolling history arrays differ in length from the contacts");
}

template <class... V>
bool same_size(std::size_t n, const V&... v) {
  return ((v.size() == n) && ...);
}

void check_block_kinds(const State& s) {
  const BlockArrays& B = s.blocks;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const int shape = B.shape[k];
    if (B.kind[k] == static_cast<std::uint8_t>(BlockKind::Disc)) {
      if (shape != -1) throw FormatError("a disc block refers to a shape");
    } else if (B.kind[k] == static_cast<std::uint8_t>(BlockKind::Polygon)) {
      if (shape < 0 || static_cast<std::size_t>(shape) >= s.shapes.size())
        throw FormatError("a polygon block refers to a missing shape");
    } else {
      throw FormatError("unsupported block kind");
    }
  }
}

void get_polygons(Reader& in, State& s) {
  ShapeStore& S = s.shapes;
  in.vec(S.offset), in.vec(S.local);
  if (S.offset.empty() || S.offset[0] != 0 ||
      static_cast<std::size_t>(S.offset.back()) != S.local.size())
    throw FormatError("polygon shapes are malformed");
  for (std::size_t k = 0; k + 1 < S.offset.size(); ++k) {
    const int c = S.offset[k + 1] - S.offset[k];
    if (c < 3 || c > kMaxPolygonVertices)
      throw FormatError("a polygon shape has a bad vertex count");
  }
  for (const Vec2& v : S.local)
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      throw FormatError("a polygon vertex is not finite");
  check_block_kinds(s);
  PolyPairs& Q = s.poly_pairs;
  in.vec(Q.i), in.vec(Q.j), in.vec(Q.lc), in.vec(Q.ft), in.vec(Q.cn), in.vec(Q.active),
      in.vec(Q.fn);
  in.vec(Q.strain), in.vec(Q.mr), in.vec(Q.depth), in.vec(Q.force), in.vec(Q.px), in.vec(Q.py),
      in.vec(Q.nx), in.vec(Q.ny);
  const std::size_t nq = Q.i.size();
  if (!same_size(nq, Q.j, Q.lc, Q.ft, Q.cn, Q.active, Q.fn, Q.strain, Q.mr, Q.depth, Q.force, Q.px,
                 Q.py, Q.nx, Q.ny))
    throw FormatError("polygon contact arrays differ in length");
  const std::size_t n = s.blocks.size();
  constexpr auto kPoly = static_cast<std::uint8_t>(BlockKind::Polygon);
  for (std::size_t p = 0; p < nq; ++p) {
    if (Q.i[p] < 0 || Q.j[p] <= Q.i[p] || static_cast<std::size_t>(Q.j[p]) >= n ||
        (p > 0 && !(Q.i[p - 1] < Q.i[p] || (Q.i[p - 1] == Q.i[p] && Q.j[p - 1] < Q.j[p]))))
      throw FormatError("polygon contact list is not a sorted list of valid pairs");
    if (s.blocks.kind[Q.i[p]] != kPoly && s.blocks.kind[Q.j[p]] != kPoly)
      throw FormatError("polygon contact list holds a disc pair");
  }
  PolyWallContacts& V = s.poly_walls;
  in.vec(V.block), in.vec(V.group), in.vec(V.feature), in.vec(V.lo), in.vec(V.hi), in.vec(V.ft),
      in.vec(V.cn);
  in.vec(V.active), in.vec(V.fn), in.vec(V.strain), in.vec(V.depth), in.vec(V.fx), in.vec(V.fy),
      in.vec(V.tq);
  in.vec(V.px), in.vec(V.py), in.vec(V.nx), in.vec(V.ny);
  const std::size_t nv = V.block.size();
  if (!same_size(nv, V.group, V.feature, V.lo, V.hi, V.ft, V.cn, V.active, V.fn, V.strain, V.depth,
                 V.fx, V.fy, V.tq, V.px, V.py, V.nx, V.ny))
    throw FormatError("polygon wall contact arrays differ in length");
  for (std::size_t k = 0; k < nv; ++k) {
    const int b = V.block[k];
    if (b < 0 || static_cast<std::size_t>(b) >= n || s.blocks.kind[b] != kPoly ||
        V.feature[k] < 0 ||
        (V.feature[k] < kBulgeFeature && V.feature[k] >= s.shapes.count(s.blocks.shape[b])) ||
        (k > 0 && !(std::make_tuple(V.block[k - 1], V.group[k - 1], V.feature[k - 1]) <
                    std::make_tuple(V.block[k], V.group[k], V.feature[k]))))
      throw FormatError("polygon wall contact list is not a sorted list of valid entries");
  }
}

void get_state(Reader& in, State& s, const Scene& sc, unsigned version) {
  s.time = in.pod<double>(), s.steps = in.pod<std::uint64_t>();
  s.blocks.for_each_array([&](auto& a) { in.vec(a); });
  const std::size_t n = s.blocks.size();
  bool same = true;
  s.blocks.for_each_array([&](auto& a) { same &= a.size() == n; });
  if (!same) throw FormatError("block arrays differ in length");
  BlockPairs& P = s.pairs;
  in.vec(P.i), in.vec(P.j), in.vec(P.ft), in.vec(P.cn), in.vec(P.active), in.vec(P.fn);
  std::vector<PairForce> old_force;  // versions 1-3: each disc pair's force record; 4: empty
  in.vec(old_force);
  const std::size_t np = P.i.size();
  for (auto* v : {&P.ft, &P.cn, &P.fn})
    if (v->size() != np) throw FormatError("contact arrays differ in length");
  if (!old_force.empty() && old_force.size() != np)
    throw FormatError("contact arrays differ in length");
  if (P.j.size() != np || P.active.size() != np)
    throw FormatError("contact arrays differ in length");
  for (std::size_t p = 0; p < np; ++p)
    if (P.i[p] < 0 || P.j[p] <= P.i[p] || static_cast<std::size_t>(P.j[p]) >= n ||
        (p > 0 && !(P.i[p - 1] < P.i[p] || (P.i[p - 1] == P.i[p] && P.j[p - 1] < P.j[p]))))
      throw FormatError("contact list is not a sorted list of valid pairs");
  WallContacts& C = s.wall_contacts;
  in.vec(C.block), in.vec(C.group), in.vec(C.lo), in.vec(C.hi), in.vec(C.piece), in.vec(C.ft);
  in.vec(C.cn), in.vec(C.active), in.vec(C.fn), in.vec(C.fx), in.vec(C.fy), in.vec(C.tq);
  in.vec(C.px), in.vec(C.py);
  const std::size_t nc = C.block.size();
  for (auto* v : {&C.group, &C.lo, &C.hi, &C.piece})
    if (v->size() != nc) throw FormatError("wall contact arrays differ in length");
  for (auto* v : {&C.ft, &C.cn, &C.fn, &C.fx, &C.fy, &C.tq, &C.px, &C.py})
    if (v->size() != nc) throw FormatError("wall contact arrays differ in length");
  if (C.active.size() != nc) throw FormatError("wall contact arrays differ in length");
  in.vec(s.wall_offset), in.vec(s.wall_alive);
  if (s.wall_offset.size() != sc.walls.size() || s.wall_alive.size() != sc.walls.size())
    throw FormatError("wall state does not match the walls");
  s.energy = in.pod<EnergyAccount>(), s.adaptive_c = in.pod<double>();
  s.last_kinetic = in.pod<double>(), s.next_block_id = in.pod<std::int32_t>();
  s.removed_blocks = in.pod<std::uint64_t>();
  s.dt = in.pod<double>(), s.critical_dt = in.pod<double>(), s.start_energy = in.pod<Energy>();
  s.peak_mechanical = in.pod<double>();
  if (!(s.dt > 0.0) || !std::isfinite(s.dt)) throw FormatError("bad time step");
  for (std::size_t k = 0; k < n; ++k) {
    if (s.blocks.material[k] >= sc.materials.size())
      throw FormatError("block material out of range");
    if (!(s.blocks.radius[k] > 0.0) || !(s.blocks.inv_mass[k] > 0.0) ||
        !(s.blocks.inv_inertia[k] > 0.0))
      throw FormatError("block with a non-positive radius or mass");
    const BlockArrays& B = s.blocks;
    for (const double v : {B.x[k], B.y[k], B.vx[k], B.vy[k], B.angle[k], B.spin[k], B.radius[k],
                           B.inv_mass[k], B.inv_inertia[k]})
      if (!std::isfinite(v))
        throw FormatError("block " + std::to_string(k) + " has a non-finite state");
  }
  if (version >= 2)
    get_polygons(in, s);  // shapes, block kinds, polygon contact lists
  else
    check_block_kinds(s);  // version 1: discs only (no shapes)
}
}  // namespace

std::vector<char> encode_checkpoint(const Scene& scene, const State& s) {
  Writer body;
  put_scene(body, scene);
  put_state(body, s);
  put_effects(body, scene, s);
  Writer out;
  for (char c : kMagic) out.pod(c);
  out.pod<std::uint32_t>(kCheckpointVersion);
  out.vec(body.data());
  out.pod<std::uint64_t>(fnv1a(body.data().data(), body.data().size()));
  return out.data();
}

void decode_checkpoint(const std::vector<char>& bytes, Scene& scene, State& s) {
  Reader in(bytes.data(), bytes.size());
  for (char c : kMagic)
    if (in.pod<char>() != c) throw FormatError("not a SAND checkpoint (bad magic)");
  const auto version = in.pod<std::uint32_t>();
  if (version != kCheckpointVersion && (version < 1 || version > 3))
    throw FormatError("checkpoint version " + std::to_string(version) +
                      " is not supported (expected " + std::to_string(kCheckpointVersion) + ")");
  std::vector<char> body;
  in.vec(body);
  const auto sum = in.pod<std::uint64_t>();
  if (!in.done()) throw FormatError("trailing bytes after the checksum");
  if (sum != fnv1a(body.data(), body.size()))
    throw FormatError("checksum mismatch: the file is corrupted");
  Reader b(body.data(), body.size());
  try {
    get_scene(b, scene);
  } catch (const SceneError& e) {
    throw FormatError(std::string("invalid scene in checkpoint: ") + e.what());
  }
  get_state(b, s, scene, version);
  if (version >= 3) get_effects(b, scene, s);
  if (!b.done()) throw FormatError("unexpected bytes at the end of the state");
}

void write_file_atomic(const std::string& path, const std::vector<char>& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + tmp);
    // Flushed to the disk before the rename, so a power cut cannot leave a renamed but empty file.
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() &&
                    std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    std::fclose(f);
    if (!ok) throw std::runtime_error("cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

std::vector<char> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + path);
  return std::vector<char>(std::istreambuf_iterator<char>(f), {});
}

}  // namespace dem::io

namespace dem {

void Simulation::write_checkpoint(const std::string& path) const {
  write_checkpoint(path, w_->s);
}

void Simulation::write_checkpoint(const std::string& path, const State& s) const {
  Scene sc = w_->scene;
  sc.blocks.clear();
  io::write_file_atomic(path, io::encode_checkpoint(sc, s));
}

Simulation Simulation::read_checkpoint(const std::string& path, SimulationOptions opt) {
  return read_checkpoint_bytes(io::read_file(path), path, opt);
}

Simulation Simulation::read_checkpoint_bytes(const std::vector<char>& bytes,
                                             const std::string& name, SimulationOptions opt) {
  Scene sc;
  State s;
  try {
    io::decode_checkpoint(bytes, sc, s);
  } catch (const io::FormatError& e) {
    throw io::FormatError(name + ": " + e.what());
  }
  try {
    return Simulation(std::move(sc), &s, opt);
  } catch (const SceneError& e) {  // the state does not fit the scene it carries
    throw io::FormatError(name + ": invalid checkpoint: " + e.what());
  }
}

}  // namespace dem
