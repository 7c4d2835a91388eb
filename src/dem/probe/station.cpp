// Station measurements and crossings (see station.hpp).
#include "probe/station.hpp"

#include <algorithm>
#include <cmath>

#include "world.hpp"

namespace dem {

StationFrame station_frame(const StationSpec& s, double mean_radius) {
  StationFrame f;
  const Vec2 d = s.to - s.from;
  f.length = norm(d);
  f.a = s.from;
  f.n = f.length > 0.0 ? d / f.length : Vec2{0.0, 1.0};
  f.t = Vec2{f.n.y, -f.n.x};
  f.width = s.width > 0.0 ? s.width : 4.0 * mean_radius;
  f.layer = s.layer > 0.0 ? s.layer : 2.0 * mean_radius;
  if (!(f.layer > 0.0)) f.layer = f.length > 0.0 ? f.length : 1.0;
  return f;
}

double block_area(const World& w, std::size_t k) {
  const BlockArrays& B = w.s.blocks;
  const int id = B.id[k];
  const Scene& sc = w.scene;
  double rho = 0.0;
  if (id >= 0 && id < static_cast<int>(sc.blocks.size())) {
    rho = sc.blocks[id].density;
    if (!(rho > 0.0)) rho = sc.materials[sc.blocks[id].material].density;
  } else if (B.material[k] < sc.materials.size()) {
    rho = sc.materials[B.material[k]].density;
  }
  if (rho > 0.0) return B.mass[k] / (rho * sc.settings.thickness);
  return kPi * B.radius[k] * B.radius[k];
}

StationSample measure_station(const World& w, const StationFrame& f) {
  StationSample out;
  out.time = w.s.time;
  const int nl = std::max(1, static_cast<int>(std::ceil(f.length / f.layer - 1e-9)));
  out.layers.resize(static_cast<std::size_t>(nl));
  for (int l = 0; l < nl; ++l) {
    out.layers[l].z_lo = l * f.layer;
    out.layers[l].z_hi = std::min(f.length, (l + 1) * f.layer);
  }
  const BlockArrays& B = w.s.blocks;
  const double half = 0.5 * f.width;
  double m_all = 0.0, p_all = 0.0;
  std::vector<double> pu(out.layers.size(), 0.0), pv(out.layers.size(), 0.0);
  for (std::size_t k = 0; k < B.size(); ++k) {
    const Vec2 r{B.x[k] - f.a.x, B.y[k] - f.a.y};
    const double along = dot(r, f.t), s = dot(r, f.n);
    if (std::abs(along) > half || s < 0.0 || s > f.length) continue;
    const double m = B.mass[k];
    const double u = B.vx[k] * f.t.x + B.vy[k] * f.t.y, v = B.vx[k] * f.n.x + B.vy[k] * f.n.y;
    out.depth = std::max(out.depth, s + B.radius[k]);
    ++out.count;
    m_all += m, p_all += m * u;
    const std::size_t l = std::min(out.layers.size() - 1, static_cast<std::size_t>(s / f.layer));
    StationLayer& L = out.layers[l];
    ++L.count, L.mass += m, pu[l] += m * u, pv[l] += m * v;
  }
  out.u = m_all > 0.0 ? p_all / m_all : 0.0;
  for (std::size_t l = 0; l < out.layers.size(); ++l)
    if (out.layers[l].mass > 0.0)
      out.layers[l].u = pu[l] / out.layers[l].mass, out.layers[l].v = pv[l] / out.layers[l].mass;
  return out;
}

void StationCrossings::update(const World& w, const StationFrame& f) {
  const BlockArrays& B = w.s.blocks;
  const std::size_t ids = static_cast<std::size_t>(std::max<std::int32_t>(w.s.next_block_id, 0));
  if (d_.size() < ids) d_.resize(ids, 0.0), s_.resize(ids, 0.0), seen_.resize(ids, 0);
  std::vector<std::uint8_t> now(d_.size(), 0);
  for (std::size_t k = 0; k < B.size(); ++k) {
    const int id = B.id[k];
    if (id < 0 || static_cast<std::size_t>(id) >= d_.size()) continue;
    const Vec2 r{B.x[k] - f.a.x, B.y[k] - f.a.y};
    const double d = dot(r, f.t), s = dot(r, f.n);
    if (seen_[id]) {
      const double d0 = d_[id], s0 = s_[id];
      const int from = d0 < 0.0 ? -1 : 1, to = d < 0.0 ? -1 : 1;  // on the line counts downstream
      if (from != to) {
        const double q = d0 / (d0 - d);  // where the straight path meets the line
        const double sc = s0 + q * (s - s0);
        if (sc >= 0.0 && sc <= f.length) {
          const double sign = to > from ? 1.0 : -1.0;
          count += sign, area += sign * block_area(w, k), mass += sign * B.mass[k];
        }
      }
    }
    d_[id] = d, s_[id] = s, now[id] = 1;
  }
  seen_.swap(now);  // a removed block is forgotten
}

}  // namespace dem
