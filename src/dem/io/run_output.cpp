#include "io/run_output.hpp"

#include <cinttypes>
#include <filesystem>
#include <stdexcept>

#include "simulation.hpp"

namespace dem::io {

RunOutput::RunOutput(std::string dir, int every, bool frames)
    : dir_(std::move(dir)), every_(every > 0 ? every : 1), write_frames_(frames) {
  std::filesystem::create_directories(dir_ + "/frames");
  stats_ = std::fopen((dir_ + "/stats.csv").c_str(), "w");
  if (!stats_) throw std::runtime_error("cannot write " + dir_ + "/stats.csv");
  std::fprintf(stats_,
               "time,steps,kinetic,potential,strain,dissipated,contacts,max_overlap_ratio,"
               "boundary_work,removed,total,blocks\n");
}

RunOutput::~RunOutput() {
  if (stats_) std::fclose(stats_);
}

void RunOutput::after_step(const Simulation& sim) {
  if (writes_at(sim.steps())) write_now(sim);
}

void RunOutput::write_now(const Simulation& sim) {
  if (&sim == last_sim_ && sim.steps() == last_step_) return;
  last_sim_ = &sim;
  last_step_ = sim.steps();
  const Energy e = sim.energy();
  const double ratio = sim.max_overlap_ratio();
  std::fprintf(stats_, "%.9g,%" PRIu64 ",%.9g,%.9g,%.9g,%.9g,%d,%.6g,%.9g,%.9g,%.12g,%zu\n",
               sim.time(), sim.steps(), e.kinetic, e.potential, e.strain, e.dissipated,
               sim.contact_count(), ratio, e.boundary_work, e.removed, e.total(),
               sim.blocks().size());
  std::fflush(stats_);
  if (ratio > 0.05 && !warned_overlap_) {
    warned_overlap_ = true;
    std::fprintf(
        stderr,
        "warning: max overlap reached %.1f%% of a radius at t = %.4g s: the contacts are too "
        "soft for the speeds involved (raise kn)\n",
        100.0 * ratio, sim.time());
  }
  if (!write_frames_) return;
  char name[64];
  std::snprintf(name, sizeof name, "frames/%06d.vtp", frame_);
  char wname[64];
  std::snprintf(wname, sizeof wname, "frames/walls_%06d.vtp", frame_);
  write_blocks_vtp(sim, dir_ + "/" + name);
  write_walls_vtp(sim, dir_ + "/" + wname);
  series_.push_back({sim.time(), name, wname});
  write_pvd(dir_ + "/series.pvd", series_);
  ++frame_;
}

}  // namespace dem::io
