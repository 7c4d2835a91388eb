// Probe CSV files: what `sand-run --out DIR` writes for a scene's probes at the end of a run.
// Rationale: one file per probe, long format (one row per sample, or per sample and layer), so
// a spreadsheet, pandas or gnuplot reads them without parsing nested columns:
//   station-NAME.csv          time,depth,count,u,passed_count,passed_area,passed_mass
//   station-NAME-profile.csv  time,layer,z_lo,z_hi,count,mass,u,v
//   track-ID.csv              time,x,y,vx,vy,angle,spin
//   front.csv                 time,main_front,main_rear,main_count,main_speed,percentile_front,
//                             percentile_speed,max_front,blocks,runout_main,runout_percentile
//   deposit.csv               s_lo,s_hi,count,area,bottom,top,thickness       (the final state)
//   segregation.csv time,split,large,small,large_y,small_y,difference,index,local_difference
//   strata.csv                band,y0_lo,y0_hi,count,mean_x,mean_y            (the final state)
#pragma once
#include <string>
#include <vector>

#include "probe/probe_set.hpp"

namespace dem {
class Simulation;
namespace io {

// Writes the files above for `sim`'s probes into `dir`; returns the paths written (none when
// the scene declares no probes). Throws std::runtime_error when a file cannot be written.
std::vector<std::string> write_probe_csvs(const Simulation& sim, const std::string& dir);

// A station's name as used in its file names (letters, digits, '-', '_', '.'; others become '_').
std::string probe_file_stem(const std::string& name);

// Front speed by finite differences of consecutive samples (m/s; the first is 0).
std::vector<double> front_speed(const std::vector<FrontSample>& f, bool main);

}  // namespace io
}  // namespace dem
