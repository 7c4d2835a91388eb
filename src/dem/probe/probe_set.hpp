// ProbeSet: the probes a scene declares, their memory and their time series; ProbeStage: the
// step's last stage, which samples them every `every` steps.
// Rationale: the stage is in the pipeline only when the scene declares a probe (a scene without
// probes runs exactly the same stages as before: bit-identical results, no cost). Samples are
// kept in memory as plain structs; sand-run writes them as CSV (io/probe_csv.hpp), the Lua
// layer reads them (sim:probe), the workbench copies them into frames.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "probe/front.hpp"
#include "probe/probe_spec.hpp"
#include "probe/station.hpp"
#include "stage.hpp"

namespace dem {

struct TrackSample {
  double time = 0.0;                            // s
  double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;  // m, m/s
  double angle = 0.0, spin = 0.0;               // rad, rad/s
};

struct StationProbe {
  StationSpec spec;
  StationFrame frame;
  StationCrossings crossings;
  std::vector<StationSample> samples;
};

struct TrackProbe {
  int id = -1;
  bool present = true;   // false once the block has been removed
  std::size_t slot = 0;  // its index at the last sample (a hint: indices change on re-ordering)
  std::vector<TrackSample> samples;
};

class ProbeSet {
 public:
  ProbeSet(const ProbeSpecs& specs, const World& w);
  void sample(const World& w);  // one sample of every probe now
  int every() const { return every_; }

  std::vector<StationProbe> stations;
  std::vector<TrackProbe> tracks;
  bool has_front = false, has_segregation = false;
  FrontSpec front_spec;
  SegregationSpec segregation_spec;
  std::vector<FrontSample> fronts;
  std::vector<SegregationSample> segregations;

  const StationProbe* station(const std::string& name) const;  // nullptr if absent
  const TrackProbe* track(int id) const;

 private:
  int every_ = 1;
};

struct Scene;
// Throws SceneError (naming the key) for a probe that cannot be measured.
void validate_probes(const Scene& sc);

// A tracked block's state now (false when the block is not there). `slot`, when given, is a
// hint of the block's index, tried first and updated (blocks move in memory when re-ordered).
bool track_now(const World& w, int id, TrackSample& out, std::size_t* slot = nullptr);

class ProbeStage final : public Stage {
 public:
  explicit ProbeStage(ProbeSet& p) : p_(p) {}
  const char* name() const override { return "probes"; }
  const char* category() const override { return "probes"; }
  void run(World& w) override;

 private:
  ProbeSet& p_;
};

}  // namespace dem
