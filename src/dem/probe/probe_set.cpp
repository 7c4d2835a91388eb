// ProbeSet sampling and the probe stage (see probe_set.hpp).
#include "probe/probe_set.hpp"

#include <algorithm>
#include <cmath>

#include "world.hpp"

namespace dem {

namespace {
constexpr double kDefaultPeriod = 2e-3;  // s between samples when the scene does not say
}

ProbeSet::ProbeSet(const ProbeSpecs& specs, const World& w) {
  const double rm = mean_radius(w);
  for (const StationSpec& s : specs.stations) {
    StationProbe p;
    p.spec = s;
    p.frame = station_frame(s, rm);
    stations.push_back(std::move(p));
  }
  for (int id : specs.tracked) {
    if (std::any_of(tracks.begin(), tracks.end(), [id](const TrackProbe& t) { return t.id == id; }))
      continue;
    TrackProbe t;
    t.id = id;
    t.slot = static_cast<std::size_t>(id);
    tracks.push_back(std::move(t));
  }
  has_front = specs.front;
  front_spec = resolve_front(specs.front_spec, rm);
  has_segregation = specs.segregation;
  segregation_spec = specs.segregation_spec;
  if (specs.every > 0)
    every_ = specs.every;
  else
    every_ = std::max(1, static_cast<int>(std::lround(kDefaultPeriod / std::max(w.dt, 1e-300))));
}

void validate_probes(const Scene& sc) {
  const ProbeSpecs& P = sc.probes;
  for (std::size_t i = 0; i < P.stations.size(); ++i) {
    const StationSpec& s = P.stations[i];
    const std::string at = s.source_line > 0 ? " (line " + std::to_string(s.source_line) + ")" : "";
    if (!(norm(s.to - s.from) > 0.0))
      throw SceneError("station '" + s.name + "'" + at + ": from and to are the same point", "to");
    for (std::size_t j = 0; j < i; ++j)
      if (P.stations[j].name == s.name)
        throw SceneError("two stations are named '" + s.name + "'" + at, "name");
  }
  for (int id : P.tracked)
    if (id < 0 || id >= static_cast<int>(sc.blocks.size()))
      throw SceneError("track: no block with id " + std::to_string(id) + " (the scene has " +
                           std::to_string(sc.blocks.size()) + ")",
                       "id");
  if (P.front && !(norm(P.front_spec.direction) > 0.0))
    throw SceneError("front: the direction is zero", "direction");
  if (P.front && !(P.front_spec.percentile >= 0.0 && P.front_spec.percentile <= 1.0))
    throw SceneError("front: the percentile must be in [0, 1]", "percentile");
}

bool track_now(const World& w, int id, TrackSample& out, std::size_t* slot) {
  const BlockArrays& B = w.s.blocks;
  const auto& ids = B.id;
  if (id < 0) return false;
  std::size_t k = slot ? *slot : static_cast<std::size_t>(id);
  if (k >= ids.size() || ids[k] != id) k = static_cast<std::size_t>(id);
  if (k >= ids.size() || ids[k] != id) {
    const auto it = std::find(ids.begin(), ids.end(), id);
    if (it == ids.end()) return false;
    k = static_cast<std::size_t>(it - ids.begin());
  }
  if (slot) *slot = k;
  out = {w.s.time, B.x[k], B.y[k], B.vx[k], B.vy[k], B.angle[k], B.spin[k]};
  return true;
}

void ProbeSet::sample(const World& w) {
  for (StationProbe& p : stations) {
    StationSample s = measure_station(w, p.frame);
    p.crossings.update(w, p.frame);
    s.passed_count = p.crossings.count, s.passed_area = p.crossings.area,
    s.passed_mass = p.crossings.mass;
    p.samples.push_back(std::move(s));
  }
  for (TrackProbe& t : tracks) {
    if (!t.present) continue;
    TrackSample s;
    if (track_now(w, t.id, s, &t.slot))
      t.samples.push_back(s);
    else
      t.present = false;
  }
  if (has_front) fronts.push_back(measure_front(w, front_spec));
  if (has_segregation) segregations.push_back(measure_segregation(w, segregation_spec));
}

const StationProbe* ProbeSet::station(const std::string& name) const {
  for (const StationProbe& p : stations)
    if (p.spec.name == name) return &p;
  return nullptr;
}

const TrackProbe* ProbeSet::track(int id) const {
  for (const TrackProbe& t : tracks)
    if (t.id == id) return &t;
  return nullptr;
}

void ProbeStage::run(World& w) {
  if (w.s.steps % static_cast<std::uint64_t>(p_.every()) == 0) p_.sample(w);
}

}  // namespace dem
