// ProbeValues from a simulation (see probe_values.hpp).
#include "probe_values.hpp"

#include "simulation.hpp"
#include "world.hpp"

namespace sand::gui {

std::shared_ptr<const ProbeValues> capture_probes(const dem::Simulation& sim) {
  auto v = std::make_shared<ProbeValues>();
  const dem::World& w = sim.world();
  const dem::ProbeSet* P = sim.probes();
  const dem::FrontSpec f =
      P && P->has_front ? P->front_spec : dem::resolve_front(dem::FrontSpec{}, dem::mean_radius(w));
  v->front = dem::measure_front(w, f);
  v->front_percentile = f.percentile;
  if (!P) return v;
  for (const dem::StationProbe& s : P->stations) {
    v->station_names.push_back(s.spec.name);
    dem::StationSample now = dem::measure_station(w, s.frame);
    if (!s.samples.empty()) {
      now.passed_count = s.samples.back().passed_count,
      now.passed_area = s.samples.back().passed_area;
      now.passed_mass = s.samples.back().passed_mass;
    }
    v->stations.push_back(std::move(now));
  }
  for (const dem::TrackProbe& t : P->tracks) {
    dem::TrackSample s;
    const bool here = dem::track_now(w, t.id, s);
    v->track_ids.push_back(t.id), v->tracks.push_back(s), v->track_present.push_back(here);
  }
  return v;
}

}  // namespace sand::gui
