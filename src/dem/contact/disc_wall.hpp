// Disc-wall contacts: one contact per (disc, smooth wall group). Among the group's candidate
// pieces the closest one carries the contact, so a disc rolling across a smooth joint keeps one
// contact and its tangential spring (a scalar along the local tangent, hence carried over
// rotated), and never feels the joint twice. On a spline wall discs touch the curve itself (the
// LWall pieces are its search primitives), so a bed has no kinks for them. At sharp joints the
// shared vertex belongs to one piece only (skip_start / skip_end), so a disc on a box's outer
// corner gets one contact.
#pragma once
#include <cmath>

#include "contact/contact_lists.hpp"
#include "contact/disc_disc.hpp"
#include "contact/linear_cundall.hpp"
#include "contact/pair_params.hpp"
#include "geometry/closest_point.hpp"
#include "model/blocks.hpp"
#include "model/piece_distance.hpp"
#include "model/wall_pieces.hpp"

namespace dem {

// Closest point of a group's pieces [lo, hi] to c, honouring vertex ownership.
// Returns false when no piece offers a point (all candidates skipped).
inline bool closest_in_group(const WallPieces& W, int lo, int hi, Vec2 c, Vec2& q, int& piece) {
  double best = INFINITY;
  for (int k = lo; k <= hi; ++k) {
    const WallPiece& p = W.pieces[k];
    if (p.spline >= 0) {  // the curve lies within `pad` of its piece: skip the Newton solve
      const double lower = std::sqrt(norm2(c - closest_on_segment(c, p.a, p.b).point)) - p.pad;
      if (lower > 0.0 && lower * lower > best) continue;
    }
    const ClosestPoint cp = closest_on_piece(W.splines, p, c);
    if ((cp.feature == 1 && p.skip_start) || (cp.feature == 2 && p.skip_end)) continue;
    const double d2 = norm2(c - cp.point);
    if (d2 < best) best = d2, q = cp.point, piece = k;
  }
  return best < INFINITY;
}

template <bool kDashpot, bool kFriction, bool kRolling = false, bool kCohesion = false>
void disc_wall_range(const BlockArrays& B, WallContacts& C, const WallPieces& W,
                     const PairTable& table, double dt, std::size_t begin, std::size_t end,
                     KernelEnergy& e) {
  double diss = 0.0;
  int contacts = 0;
  for (std::size_t k = begin; k < end; ++k) {
    const int b = C.block[k];
    const Vec2 c{B.x[b], B.y[b]};
    const double r = B.radius[b];
    const int wall = W.groups[C.group[k]].wall;
    Vec2 q;
    int piece = -1;
    const bool found = W.wall_alive[wall] && closest_in_group(W, C.lo[k], C.hi[k], c, q, piece);
    const double d2 = found ? norm2(c - q) : INFINITY;
    const Vec2 dv = Vec2{B.vx[b], B.vy[b]} - W.wall_velocity[wall];
    const double reach = r + 0.5 * dt * norm(dv);  // this step's window (linear_cundall.hpp)
    if (!(d2 < reach * reach) && !C.active[k]) continue;
    const PairParams& pp = table(B.material[b], W.wall_material[wall]);
    if (!found) {  // the wall went away: its springs were booked when it was removed
      C.active[k] = 0, C.ft[k] = 0.0, C.fn[k] = 0.0;
      if constexpr (kRolling) C.mr[k] = 0.0;
      continue;
    }
    const double d = std::sqrt(d2);
    Vec2 n;
    if (d > 0.0) {
      n = (c - q) / d;
    } else {  // centre on the wall line: push to the piece's left side
      const WallPiece& p = W.pieces[piece];
      const Vec2 dir = p.kind == PieceKind::Segment ? p.b - p.a : perp(q - p.center);
      n = perp(dir) / norm(dir);
    }
    const double delta = r - d;
    const double vn = dot(dv, n);
    // Contact point velocity of the disc: v + w x (-d n) = v - w d t.
    const double vt = dv.x * -n.y + dv.y * n.x - B.spin[b] * d;
    LinearCundallOut f;
    bool touching;
    bool bonded = false;  // a cohesive bond may pull, up to its strength (cohesion.hpp)
    if constexpr (kCohesion) bonded = C.active[k] && pp.cohesion > 0.0;
    if (bonded) {
      const CohesiveOut c =
          cohesive_law<kDashpot, kFriction>(pp, C.cn[k], delta, vn, vt, C.ft[k], dt);
      f.fn = c.fn, f.ft = c.ft, touching = c.bonded;
      diss += cohesive_dissipation(pp, C.fn[k], f.fn, C.ft[k], f.ft, delta, vn, vt, dt, c.bonded,
                                   kFriction);
    } else {
      f = linear_cundall<kDashpot, kFriction>(pp, C.cn[k], delta, vn, vt, C.ft[k], dt);
      touching = f.fn > 0.0 || delta > 0.0;
      if (!touching) f.fn = 0.0, f.ft = 0.0;  // separated: the tangential spring is released
      diss += contact_dissipation(pp, C.fn[k], f.fn, C.ft[k], f.ft, delta, vn, vt, dt, kFriction);
    }
    [[maybe_unused]] double mr = 0.0;  // rolling moment on the block (rolling.hpp; R* = r)
    if constexpr (kRolling) {
      if (pp.rolling > 0.0) {
        if (touching) {
          const double inertia_r =
              pp.rolling_damping > 0.0 ? 1.0 / B.inv_inertia[b] + B.mass[b] * r * r : 0.0;
          const RollingOut ro = rolling_resistance(pp, r, f.fn, B.spin[b], C.mr[k], inertia_r, dt);
          diss += ro.dissipated;
          C.mr[k] = ro.spring, mr = ro.moment;
        } else {
          diss += rolling_strain(pp, r, C.mr[k]);
          C.mr[k] = 0.0;
        }
      }
    }
    C.active[k] = touching;
    C.ft[k] = f.ft;
    C.fn[k] = f.fn;
    if (!touching) continue;
    ++contacts;
    C.piece[k] = piece;
    C.fx[k] = f.fn * n.x - f.ft * n.y;
    C.fy[k] = f.fn * n.y + f.ft * n.x;
    if constexpr (kRolling)
      C.tq[k] = -d * f.ft + mr;
    else
      C.tq[k] = -d * f.ft;
    C.px[k] = q.x, C.py[k] = q.y;
  }
  e.dissipated += diss;
  e.contacts += contacts;
}

}  // namespace dem
