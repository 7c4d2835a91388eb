#include "effects/fluid.hpp"

#include <cmath>
#include <limits>

#include "geometry/polygon.hpp"
#include "parallel.hpp"
#include "world.hpp"

namespace dem {

double submerged_disc_area(double r, double h) {
  if (h <= 0.0) return 0.0;
  if (h >= 2.0 * r) return kPi * r * r;
  const double c = r - h;  // centre height above the level
  return r * r * std::acos(c / r) - c * std::sqrt(h * (2.0 * r - h));
}

namespace {
// Area and centroid of a convex polygon's part below y = level (Sutherland-Hodgman).
struct Clipped {
  double area = 0.0;
  Vec2 centroid;
};
Clipped clip_below(const Vec2* v, int n, double level) {
  Vec2 out[2 * kMaxPolygonVertices + 2];
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const Vec2 p = v[k], q = v[(k + 1) % n];
    const bool pin = p.y < level, qin = q.y < level;
    if (pin) out[m++] = p;
    if (pin != qin) {
      const double t = (level - p.y) / (q.y - p.y);
      out[m++] = {p.x + t * (q.x - p.x), level};
    }
  }
  Clipped c;
  if (m < 3) return c;
  double a2 = 0.0;
  Vec2 s{};
  for (int k = 0; k < m; ++k) {
    const Vec2 p = out[k], q = out[(k + 1) % m];
    const double cr = cross(p, q);
    a2 += cr;
    s += (p + q) * cr;
  }
  if (a2 == 0.0) return c;
  c.area = std::abs(0.5 * a2);
  c.centroid = s / (3.0 * a2);
  return c;
}
}  // namespace

FluidStage::FluidStage(const World& w) : f_(*w.scene.fluid) {
  name_ = std::string("pore fluid (") + to_string(f_.drag) + " drag)";
}

void FluidStage::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(B.size());
  diss_.assign(B.size(), 0.0);
  work_.assign(B.size(), 0.0);
  const double L = w.scene.settings.thickness, dt = w.dt;
  const Vec2 g = w.scene.settings.gravity, vf = f_.velocity;
  const double rho = f_.density, level = f_.level;
  const double quad = f_.drag == DragLaw::Linear ? 0.0 : 0.5 * rho * f_.cd * L;  // times D |u|
  const double lin = f_.drag == DragLaw::Quadratic ? 0.0 : f_.linear * f_.viscosity * L;
  const ShapeStore& S = w.s.shapes;
  const Vec2* world_vertices = w.poly_world.data();
  // The arrays as locals: the loop stores doubles, and members read through `B` were read again.
  const double *rad = B.radius.data(), *xs = B.x.data(), *ys = B.y.data();
  const double *vxs = B.vx.data(), *vys = B.vy.data(), *spin = B.spin.data();
  const std::int32_t* shape = B.shape.data();
  double *fx = B.fx.data(), *fy = B.fy.data(), *torque = B.torque.data();
  double *diss_k = diss_.data(), *work_k = work_.data();
#pragma omp parallel for schedule(static) if (n > kParallelBlocks)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const double r = rad[k];
    if (ys[k] - r >= level) continue;  // above the surface (a polygon's bounding circle too)
    double area, sub;
    Vec2 lever{};  // from the centre of mass to the centre of buoyancy
    if (shape[k] < 0) {
      area = kPi * r * r;
      sub = submerged_disc_area(r, level - (ys[k] - r));
    } else {
      const Vec2* v = world_vertices + S.offset[shape[k]];
      const int nv = S.count(shape[k]);
      area = clip_below(v, nv, std::numeric_limits<double>::infinity()).area;
      const Clipped c = clip_below(v, nv, level);
      sub = c.area;
      lever = c.centroid - Vec2{xs[k], ys[k]};
    }
    if (!(sub > 0.0)) continue;
    const double frac = sub / area;
    const Vec2 fb = g * (-rho * sub * L);
    const Vec2 v{vxs[k], vys[k]};
    const Vec2 u = v - vf;
    const double speed = norm(u);
    const double diameter = shape[k] < 0 ? 2.0 * r : 2.0 * std::sqrt(area / kPi);
    const double c = (quad * diameter * speed + lin) * frac;
    const Vec2 fd = u * -c;
    fx[k] += fb.x + fd.x;
    fy[k] += fb.y + fd.y;
    const double tq = cross(lever, fb);
    torque[k] += tq;
    diss_k[k] = c * speed * speed * dt;
    work_k[k] = (dot(fb, v) + tq * spin[k] + dot(fd, vf)) * dt;
  }
  double diss = 0.0, work = 0.0;
  for (std::ptrdiff_t k = 0; k < n; ++k) diss += diss_[k], work += work_[k];
  w.s.energy.dissipated += diss;
  w.s.energy.boundary_work += work;
}

}  // namespace dem
