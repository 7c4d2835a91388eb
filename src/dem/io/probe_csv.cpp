// Probe CSV files (see probe_csv.hpp).
#include "io/probe_csv.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "simulation.hpp"
#include "world.hpp"

namespace dem::io {

namespace {
struct File {
  std::FILE* f;
  explicit File(const std::string& path) : f(std::fopen(path.c_str(), "w")) {
    if (!f) throw std::runtime_error("cannot write " + path);
  }
  ~File() { std::fclose(f); }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
};

}  // namespace

std::string probe_file_stem(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
          c == '_' || c == '.'))
      c = '_';
  if (s.empty() || s[0] == '.') s.insert(s.begin(), '_');
  return s;
}

std::vector<double> front_speed(const std::vector<FrontSample>& f, bool main) {
  std::vector<double> v(f.size(), 0.0);
  for (std::size_t k = 1; k < f.size(); ++k) {
    const double dt = f[k].time - f[k - 1].time;
    const double ds = main ? f[k].main_front - f[k - 1].main_front
                           : f[k].percentile_front - f[k - 1].percentile_front;
    v[k] = dt > 0.0 ? ds / dt : 0.0;
  }
  return v;
}

std::vector<std::string> write_probe_csvs(const Simulation& sim, const std::string& dir) {
  std::vector<std::string> out;
  const ProbeSet* P = sim.probes();
  if (!P) return out;
  std::filesystem::create_directories(dir);
  for (const StationProbe& s : P->stations) {
    const std::string base = dir + "/station-" + probe_file_stem(s.spec.name);
    {
      File f(base + ".csv");
      std::fprintf(f.f, "time,depth,count,u,passed_count,passed_area,passed_mass\n");
      for (const StationSample& x : s.samples)
        std::fprintf(f.f, "%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g\n", x.time, x.depth, x.count, x.u,
                     x.passed_count, x.passed_area, x.passed_mass);
    }
    out.push_back(base + ".csv");
    {
      File f(base + "-profile.csv");
      std::fprintf(f.f, "time,layer,z_lo,z_hi,count,mass,u,v\n");
      for (const StationSample& x : s.samples)
        for (std::size_t l = 0; l < x.layers.size(); ++l) {
          const StationLayer& L = x.layers[l];
          std::fprintf(f.f, "%.9g,%zu,%.9g,%.9g,%d,%.9g,%.9g,%.9g\n", x.time, l, L.z_lo, L.z_hi,
                       L.count, L.mass, L.u, L.v);
        }
    }
    out.push_back(base + "-profile.csv");
  }
  for (const TrackProbe& t : P->tracks) {
    const std::string path = dir + "/track-" + std::to_string(t.id) + ".csv";
    File f(path);
    std::fprintf(f.f, "time,x,y,vx,vy,angle,spin\n");
    for (const TrackSample& x : t.samples)
      std::fprintf(f.f, "%.9g,%.12g,%.12g,%.9g,%.9g,%.9g,%.9g\n", x.time, x.x, x.y, x.vx, x.vy,
                   x.angle, x.spin);
    out.push_back(path);
  }
  const World& w = sim.world();
  if (P->has_front) {
    {
      const std::string path = dir + "/front.csv";
      File f(path);
      std::fprintf(f.f,
                   "time,main_front,main_rear,main_count,main_speed,percentile_front,percentile_"
                   "speed,max_front,"
                   "blocks,runout_main,runout_percentile\n");
      const std::vector<double> vm = front_speed(P->fronts, true),
                                vp = front_speed(P->fronts, false);
      for (std::size_t k = 0; k < P->fronts.size(); ++k) {
        const FrontSample& x = P->fronts[k];
        const FrontSample& x0 = P->fronts.front();
        std::fprintf(f.f, "%.9g,%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g\n", x.time,
                     x.main_front, x.main_rear, x.main_count, vm[k], x.percentile_front, vp[k],
                     x.max_front, x.blocks, x.main_front - x0.main_front,
                     x.percentile_front - x0.percentile_front);
      }
      out.push_back(path);
    }
    const std::string path = dir + "/deposit.csv";
    File f(path);
    std::fprintf(f.f, "s_lo,s_hi,count,area,bottom,top,thickness\n");
    for (const DepositBin& b : measure_deposit(w, P->front_spec))
      std::fprintf(f.f, "%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g\n", b.s_lo, b.s_hi, b.count, b.area,
                   b.bottom, b.top, b.thickness);
    out.push_back(path);
  }
  if (P->has_segregation) {
    {
      const std::string path = dir + "/segregation.csv";
      File f(path);
      std::fprintf(f.f,
                   "time,split,large,small,large_y,small_y,difference,index,local_difference\n");
      for (const SegregationSample& x : P->segregations)
        std::fprintf(f.f, "%.9g,%.9g,%d,%d,%.9g,%.9g,%.9g,%.9g\n", x.time, x.split, x.large,
                     x.small, x.large_y, x.small_y, x.difference, x.index);
      out.push_back(path);
    }
    const std::string path = dir + "/strata.csv";
    File f(path);
    std::fprintf(f.f, "band,y0_lo,y0_hi,count,mean_x,mean_y\n");
    for (const BandStat& b : measure_segregation(w, P->segregation_spec).bands)
      std::fprintf(f.f, "%d,%.9g,%.9g,%d,%.9g,%.9g\n", b.band, b.y0_lo, b.y0_hi, b.count, b.mean_x,
                   b.mean_y);
    out.push_back(path);
  }
  return out;
}

}  // namespace dem::io
