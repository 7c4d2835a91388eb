// dem::Scene: the plain description of a simulation (materials, blocks, walls, settings).
// Rationale: a scene is data only. Lua scripts, the workbench and checkpoints all produce a
// Scene; dem::Simulation compiles it once into arrays and a pipeline of stages. Nothing here
// runs physics. Units are SI throughout.
#pragma once
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/vec2.hpp"
#include "model/fluid_spec.hpp"
#include "probe/probe_spec.hpp"

namespace dem {

// An error in a scene description; `key` names the offending field when there is one.
struct SceneError : std::runtime_error {
  std::string key;
  SceneError(const std::string& what, std::string key_ = {})
      : std::runtime_error(what), key(std::move(key_)) {}
};

struct Material {
  std::string name;
  double density = 0.0;          // kg/m^3
  double kn = 0.0;               // N/m, normal contact stiffness of a pair of this material
  double kt = -1.0;              // N/m, tangential stiffness; < 0 means kn / 2
  double friction = 0.5;         // Coulomb coefficient
  double restitution = 1.0;      // normal coefficient of restitution (1: no dashpot)
  double rolling = 0.0;          // rolling resistance coefficient (0: effect off)
  double cohesion = 0.0;         // N, normal tensile strength (0: effect off)
  double rolling_damping = 0.0;  // viscous part of rolling resistance, fraction of critical
  double tangential_stiffness() const { return kt < 0.0 ? 0.5 * kn : kt; }
};

enum class BlockKind : std::uint8_t { Disc = 0, Polygon = 1 };

struct BlockSpec {
  BlockKind kind = BlockKind::Disc;
  Vec2 position;               // m: disc centre (polygons: computed centroid)
  double radius = 0.0;         // m: disc radius (polygons: bounding radius, computed)
  std::vector<Vec2> vertices;  // m, world coordinates (polygons only)
  int material = 0;            // index into Scene::materials
  double density = -1.0;       // kg/m^3; < 0: the material's density
  Vec2 velocity;               // m/s
  double spin = 0.0;           // rad/s, counter-clockwise
  double angle = 0.0;          // rad
  int source_line = 0;         // script line that created it (for error messages)
};

enum class WallKind : std::uint8_t { Segment, Polyline, Arc, Spline };

struct SplineBoundary {
  bool natural = true;
  double start_angle_deg = 0.0;  // clamped ends: tangent directions
  double end_angle_deg = 0.0;
};

struct WallSpec {
  WallKind kind = WallKind::Segment;
  std::vector<Vec2> points;     // segment: 2 points; polyline/spline: control points
  bool closed = false;          // polyline: closed polygon wall
  Vec2 center;                  // arc centre (m)
  double radius = 0.0;          // arc radius (m)
  double from_deg = 0.0;        // arc start angle (degrees, ccw from +x)
  double to_deg = 0.0;          // arc end angle (degrees)
  SplineBoundary boundary;      // spline end conditions
  double max_curvature = 0.25;  // spline: radians turned per piece at most
  int material = 0;
  Vec2 velocity;  // m/s, prescribed wall velocity (0: fixed)
  double remove_at = std::numeric_limits<double>::infinity();  // s
  int source_line = 0;
};

enum class DampingKind : std::uint8_t { None, Local, Viscous, Adaptive };
enum class SearchMethod : std::uint8_t { Nbs, AllPairs, Grid };

struct Settings {
  Vec2 gravity{0.0, -9.81};  // m/s^2
  double dt = 0.0;           // s; 0: dt_safety * critical step
  double dt_safety = 0.2;
  double thickness = 1.0;  // m, discs are cylinders of this length
  DampingKind damping = DampingKind::None;
  double damping_value = 0.0;  // local: alpha; viscous: c (1/s); adaptive: ratio
  SearchMethod search = SearchMethod::Nbs;
  std::optional<Box> domain;  // blocks leaving it are removed and counted
  std::uint64_t seed = 0;
  double margin = -1.0;   // m, search margin (buffer); < 0: automatic
  int reorder_every = 0;  // steps between spatial re-orderings of blocks (0: never)
};

struct Scene {
  Settings settings;
  std::vector<Material> materials;
  std::vector<BlockSpec> blocks;   // block id = index
  std::vector<WallSpec> walls;     // wall id = index
  std::optional<FluidSpec> fluid;  // pore fluid (effects/fluid.hpp); absent: none
  ProbeSpecs probes;               // measurements (probe/probe_spec.hpp); none: no probe stage

  int add_material(Material m);
  int add_block(BlockSpec b);
  int add_wall(WallSpec w);
  void set_fluid(FluidSpec f);                       // validates (model/effects_check.cpp)
  int find_material(const std::string& name) const;  // -1 if absent
  // Throws SceneError naming the offending key when the description is inconsistent.
  void validate() const;
};

std::string to_string(DampingKind k);
std::string to_string(SearchMethod m);

}  // namespace dem
