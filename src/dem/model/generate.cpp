// Disc generation (see generate.hpp): lattice layouts and deposition ("drop and roll").
// Rationale: a uniform grid of linked lists (cell = 2*r_max, as in NBS) holds the discs placed
// so far, the blocks already in the scene and the wall pieces, so each placement looks at a
// few cells only. Contact positions are computed at (r1 + r2)*kGap, a relative gap of 1e-9
// that absorbs rounding: the final check then asks for no overlap at all, exactly. Lattices
// use exact multiples of 2*r_max instead (a region n cells wide holds n discs), so lattice
// neighbours of radius r_max touch, to rounding.
// Only + - * / and sqrt are used on the placement path (no trigonometry), so the generated
// scene is bit-identical across machines and C libraries.
#include "model/generate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "geometry/closest_point.hpp"
#include "model/piece_distance.hpp"
#include "model/wall_pieces.hpp"

namespace dem {

namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

constexpr double kGap = 1.0 + 1e-9;  // placement distance factor (see the rationale)
constexpr double kMaxDiscs = 5e7;    // refuse regions that would hold more discs than this
constexpr int kMaxMoves = 200;       // drop/roll moves per disc before giving up on it
constexpr int kMaxFails = 300;       // consecutive failed placements: the region is full

struct Circle {
  double x, y, r;
};

// Discs and wall pieces binned in a uniform grid over the region (plus a border).
class Packer {
 public:
  Packer(const Scene& scene, const Box& region, double r_max, double r_min)
      : region_(region), h_(2.0 * r_max) {
    const double border = 2.0 * h_;
    origin_ = region.lo - Vec2{border, border};
    nx_ = std::max(1, static_cast<int>(std::ceil((region.hi.x - region.lo.x + 2 * border) / h_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((region.hi.y - region.lo.y + 2 * border) / h_)));
    head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
    phead_.assign(head_.size(), -1);
    const Box near{origin_, region.hi + Vec2{border, border}};
    for (const BlockSpec& b : scene.blocks) {
      Circle c = bounding_circle(b);
      if (c.x + c.r < near.lo.x || c.x - c.r > near.hi.x || c.y + c.r < near.lo.y ||
          c.y - c.r > near.hi.y)
        continue;
      add(c);
    }
    if (!scene.walls.empty()) {
      WallPieces wp = compile_walls(scene.walls, h_, r_min);
      splines_ = std::move(wp.splines);
      for (const WallPiece& p : wp.pieces) {
        const Box b = p.bounds();
        if (b.hi.x < near.lo.x || b.lo.x > near.hi.x || b.hi.y < near.lo.y || b.lo.y > near.hi.y)
          continue;
        const int k = static_cast<int>(pieces_.size());
        pieces_.push_back(p);
        for (int iy = cy(b.lo.y); iy <= cy(b.hi.y); ++iy)
          for (int ix = cx(b.lo.x); ix <= cx(b.hi.x); ++ix) {
            int& head = phead_[cell(ix, iy)];
            pentry_.push_back({k, head});
            head = static_cast<int>(pentry_.size()) - 1;
          }
      }
    }
  }

  const Circle& disc(int k) const { return discs_[k]; }
  void mark_first_new() { first_new_ = static_cast<int>(discs_.size()); }

  void add(Circle c) {
    const int k = static_cast<int>(discs_.size());
    discs_.push_back(c);
    next_.push_back(-1);
    if (c.r > 0.5 * h_) {
      big_.push_back(k);  // larger than a cell allows: every query looks at it
      return;
    }
    int& head = head_[cell(cx(c.x), cy(c.y))];
    next_[k] = head;
    head = k;
  }

  // Calls f(k) for every disc that may come within `reach` of the box [lo, hi] (and big ones).
  template <class F>
  void for_discs(Vec2 lo, Vec2 hi, double reach, F&& f) const {
    reach += 0.5 * h_ * kGap;
    for (int iy = cy(lo.y - reach); iy <= cy(hi.y + reach); ++iy)
      for (int ix = cx(lo.x - reach); ix <= cx(hi.x + reach); ++ix)
        for (int k = head_[cell(ix, iy)]; k >= 0; k = next_[k]) f(k);
    for (int k : big_) f(k);
  }

  // No overlap with the region's outside, any disc, or any wall piece. `lattice`: the caller
  // guarantees the region and the new discs (exact lattice positions), check the rest only.
  bool fits(Vec2 p, double r, bool lattice = false) const {
    if (!lattice && (p.x - r < region_.lo.x || p.x + r > region_.hi.x || p.y - r < region_.lo.y ||
                     p.y + r > region_.hi.y))
      return false;
    bool ok = true;
    for_discs(p, p, r, [&](int k) {
      if (lattice && k >= first_new_) return;
      const Circle& c = discs_[k];
      const double dx = p.x - c.x, dy = p.y - c.y, s = r + c.r;
      if (dx * dx + dy * dy < s * s) ok = false;
    });
    if (!ok) return false;
    for (int iy = cy(p.y - r); iy <= cy(p.y + r); ++iy)
      for (int ix = cx(p.x - r); ix <= cx(p.x + r); ++ix)
        for (int e = phead_[cell(ix, iy)]; e >= 0; e = pentry_[e].next) {
          const WallPiece& w = pieces_[pentry_[e].piece];
          const ClosestPoint q = closest_on_piece(splines_, w, p);
          if (norm2(p - q.point) < r * r) return false;
        }
    return true;
  }

  // A disc of radius r falls straight down at x from height y_from (its centre): the height
  // where it first rests, and on which disc (-1: the floor). `skip` is not looked at.
  double drop(double x, double y_from, double r, int skip, int& support) const {
    double best = region_.lo.y + r * kGap;
    support = -1;
    auto consider = [&](int k) {
      if (k == skip) return;
      const Circle& c = discs_[k];
      const double R = (r + c.r) * kGap, dx = x - c.x;
      if (std::abs(dx) >= R) return;
      const double top = c.y + std::sqrt(R * R - dx * dx);
      if (top > y_from + 1e-12 * R) return;  // above the falling disc: not in its way
      // Touching at the start height (rounding either way) counts as resting there.
      const double land = std::min(top, y_from);
      if (land <= best) return;
      best = land, support = k;
    };
    const double reach = (r + 0.5 * h_) * kGap;
    const int x0 = cx(x - reach), x1 = cx(x + reach);
    const int top = std::isfinite(y_from) ? cy(y_from) : ny_ - 1;
    for (int iy = top; iy >= 0; --iy) {
      // Discs of rows at or below iy rest the falling one no higher than this.
      if (best >= origin_.y + (iy + 1) * h_ + reach) break;
      for (int ix = x0; ix <= x1; ++ix)
        for (int k = head_[cell(ix, iy)]; k >= 0; k = next_[k]) consider(k);
    }
    for (int k : big_) consider(k);
    return best;
  }

 private:
  static Circle bounding_circle(const BlockSpec& b) {
    if (b.kind == BlockKind::Disc || b.vertices.empty())
      return {b.position.x, b.position.y, b.radius};
    Vec2 c{};
    for (const Vec2& v : b.vertices) c += v;
    c = c / static_cast<double>(b.vertices.size());
    double r2 = 0.0;
    for (const Vec2& v : b.vertices) r2 = std::max(r2, norm2(v - c));
    return {c.x, c.y, std::sqrt(r2)};
  }
  int cx(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - origin_.x) / h_)), 0, nx_ - 1);
  }
  int cy(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - origin_.y) / h_)), 0, ny_ - 1);
  }
  std::size_t cell(int ix, int iy) const { return static_cast<std::size_t>(iy) * nx_ + ix; }

  struct Entry {
    int piece, next;
  };
  Box region_;
  double h_;
  Vec2 origin_;
  int nx_ = 1, ny_ = 1;
  int first_new_ = 0;  // discs_[first_new_..] are the generated ones
  std::vector<Circle> discs_;
  std::vector<int> head_, next_, big_;
  std::vector<WallPiece> pieces_;
  std::vector<CubicSpline2D> splines_;  // the curves of spline pieces
  std::vector<int> phead_;
  std::vector<Entry> pentry_;
};

// What stopped a disc rolling over the upper half of the circle (centre c, radius R) of its
// support: another disc, the floor or a side of the region; or nothing (it rolls off).
struct RollStop {
  enum Kind { None, Disc, Floor, Side } kind = None;
  Vec2 p;
  int other = -1;
};

// The disc rolls from p0 in direction dir (+1: towards +x). On the upper half-circle x moves
// monotonically, so "first reached" is "smallest travel in x"; no angles are needed.
// A disc already touching at p0 on the side it rolls towards stops it at once (a pocket).
RollStop roll(const Packer& pk, Vec2 c, double R, Vec2 p0, int dir, double r, int support, int prev,
              const Box& limits) {
  RollStop best;
  const double eps = 1e-12 * R;
  const double side = dir > 0 ? limits.hi.x : limits.lo.x;
  if (dir * (side - p0.x) <= eps) return {RollStop::Side, p0, -1};  // against the side already
  // A stop exactly at the end of the half-circle still counts (hence the slack).
  const double end_travel = dir * (c.x + dir * R - p0.x);
  double best_travel = end_travel + eps;
  auto offer = [&](Vec2 q, RollStop::Kind kind, int other) {
    if (q.y < c.y) return;
    const double t = dir * (q.x - p0.x);
    if (t <= eps || t >= best_travel) return;
    best_travel = t, best = {kind, q, other};
  };
  const Vec2 u = (p0 - c) / R;
  const Vec2 heading = Vec2{u.y, -u.x} * static_cast<double>(dir);  // direction of motion at p0
  int blocker = -1;
  pk.for_discs(c, c, R + r * kGap, [&](int k) {
    if (k == support) return;
    const Circle& o = pk.disc(k);
    const double Rk = (r + o.r) * kGap;
    const Vec2 e{o.x - p0.x, o.y - p0.y};
    if (k != prev && blocker < 0 && norm2(e) <= Rk * Rk * (1.0 + 1e-9) && dot(heading, e) > 0.0)
      blocker = k;
    const Vec2 d{o.x - c.x, o.y - c.y};
    const double dist = norm(d);
    if (dist <= 0.0 || dist >= R + Rk || dist <= std::abs(R - Rk)) return;
    const double a = (R * R - Rk * Rk + dist * dist) / (2.0 * dist);
    const double h2 = R * R - a * a;
    if (h2 < 0.0) return;
    const Vec2 u = d / dist, base = c + u * a, off = perp(u) * std::sqrt(h2);
    offer(base + off, RollStop::Disc, k);
    offer(base - off, RollStop::Disc, k);
  });
  if (blocker >= 0) return {RollStop::Disc, p0, blocker};
  const double floor_y = limits.lo.y;
  if (floor_y >= c.y && floor_y - c.y <= R) {
    const double dx = std::sqrt(R * R - (floor_y - c.y) * (floor_y - c.y));
    offer({c.x + dir * dx, floor_y}, RollStop::Floor, -1);
  }
  if (std::abs(side - c.x) <= R) {
    const double dx = side - c.x;
    offer({side, c.y + std::sqrt(R * R - dx * dx)}, RollStop::Side, -1);
  }
  if (best.kind == RollStop::None) best.p = {c.x + dir * R, c.y};
  return best;
}

// Drops one disc of radius r at a random x and lets it roll to rest. False if it finds no
// place inside the region (the region is full there).
bool deposit(const Packer& pk, const Box& region, double r, Rng& rng, Vec2& out) {
  // Where the centre may go: the region shrunk by the radius (and the placement gap).
  const Box limits{region.lo + Vec2{r * kGap, r * kGap}, region.hi - Vec2{r * kGap, r * kGap}};
  if (limits.hi.x < limits.lo.x || limits.hi.y < limits.lo.y) return false;
  Vec2 p{rng.uniform(limits.lo.x, limits.hi.x), std::numeric_limits<double>::infinity()};
  int skip = -1;
  for (int move = 0; move < kMaxMoves; ++move) {
    int j = -1;
    p.y = pk.drop(p.x, p.y, r, skip, j);
    if (j < 0) break;  // on the floor
    // Roll over support j, downhill; then over whatever it meets, until at rest.
    int dir = p.x < pk.disc(j).x ? -1 : p.x > pk.disc(j).x ? 1 : (rng.next() >> 63 ? 1 : -1);
    bool rolled_off = false, rest = false;
    int prev = -1;
    for (; move < kMaxMoves && !rest && !rolled_off; ++move) {
      const Circle& s = pk.disc(j);
      const RollStop stop = roll(pk, {s.x, s.y}, (r + s.r) * kGap, p, dir, r, j, prev, limits);
      p = stop.p;
      switch (stop.kind) {
        case RollStop::None:
          rolled_off = true, skip = j;
          break;
        case RollStop::Floor:
        case RollStop::Side:
          rest = true;
          break;
        case RollStop::Disc: {
          const Circle& o = pk.disc(stop.other);
          // Wedged under a disc, or cradled between two: at rest. Else roll on over the new one.
          if (p.y < o.y || (s.x - p.x) * (o.x - p.x) <= 0.0) {
            rest = true;
          } else {
            prev = j, j = stop.other;
            dir = p.x > o.x ? 1 : -1;
          }
          break;
        }
      }
    }
    if (!rolled_off) break;
  }
  out = p;
  return pk.fits(p, r);
}

void check_spec(const Scene& scene, const GenerateSpec& g) {
  auto require = [](bool ok, const std::string& what, const char* key) {
    if (!ok) throw SceneError(what, key);
  };
  const Box& b = g.region;
  require(std::isfinite(b.lo.x) && std::isfinite(b.lo.y) && std::isfinite(b.hi.x) &&
              std::isfinite(b.hi.y) && b.hi.x > b.lo.x && b.hi.y > b.lo.y,
          "region must be {x0, y0, x1, y1} with x1 > x0 and y1 > y0", "region");
  if (g.radii.empty()) {
    require(std::isfinite(g.r_min) && std::isfinite(g.r_max) && g.r_min > 0.0 && g.r_max >= g.r_min,
            "radius must be > 0 (and min <= max)", "radius");
  } else {
    for (double r : g.radii) require(std::isfinite(r) && r > 0.0, "radii must all be > 0", "radii");
  }
  require(g.material >= 0 && g.material < static_cast<int>(scene.materials.size()),
          "material does not exist", "material");
  if (g.density_max >= 0.0 || g.density_min >= 0.0)
    require(std::isfinite(g.density_min) && std::isfinite(g.density_max) && g.density_min > 0.0 &&
                g.density_max >= g.density_min,
            "density must be {min = ..., max = ...} with 0 < min <= max", "density");
  require(std::isfinite(g.velocity.x) && std::isfinite(g.velocity.y), "velocity must be finite",
          "velocity");
}

}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (std::uint64_t& s : s_) s = splitmix64(seed);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

GenerateResult generate_discs(Scene& scene, const GenerateSpec& g) {
  check_spec(scene, g);
  const bool listed = !g.radii.empty();
  double r_min = g.r_min, r_max = g.r_max;
  if (listed) {
    r_min = *std::min_element(g.radii.begin(), g.radii.end());
    r_max = *std::max_element(g.radii.begin(), g.radii.end());
  }
  const Box& region = g.region;
  const double area = (region.hi.x - region.lo.x) * (region.hi.y - region.lo.y);
  if (area / (kPi * r_min * r_min) > kMaxDiscs)
    throw SceneError("the region would hold more than " +
                         std::to_string(static_cast<long long>(kMaxDiscs)) +
                         " discs of that radius",
                     "radius");
  const long long wanted = listed ? static_cast<long long>(g.radii.size()) : g.count;
  GenerateResult res;
  res.first_id = static_cast<int>(scene.blocks.size());
  if (wanted == 0) return res;

  Rng rng(g.seed);
  Packer pk(scene, region, r_max, r_min);
  pk.mark_first_new();
  auto next_radius = [&]() {
    return listed ? g.radii[static_cast<std::size_t>(res.count)] : rng.uniform(r_min, r_max);
  };
  auto place = [&](Vec2 p, double r) {
    BlockSpec b;
    b.kind = BlockKind::Disc;
    b.position = p;
    b.radius = r;
    b.material = g.material;
    b.velocity = g.velocity;
    b.source_line = g.source_line;
    if (g.density_max > 0.0) b.density = rng.uniform(g.density_min, g.density_max);
    scene.add_block(b);
    pk.add({p.x, p.y, r});
    ++res.count;
  };
  auto done = [&]() { return wanted >= 0 && res.count >= wanted; };

  if (g.layout == Layout::Dense) {
    for (int fails = 0; !done() && fails < kMaxFails;) {
      const double r = next_radius();
      Vec2 p;
      if (deposit(pk, region, r, rng, p))
        place(p, r), fails = 0;
      else
        ++fails;
    }
  } else {
    // Lattice: cells 2*r_max wide (so a region that is a whole number of cells is filled,
    // neighbours of r_max just touching); hexagonal rows are sqrt(3)/2 apart, odd ones offset.
    const bool hex = g.layout == Layout::Hexagonal;
    const double s = 2.0 * r_max, half = r_max, slack = 1e-9 * s;
    const double dy = hex ? s * std::sqrt(3.0) / 2.0 : s;
    for (long long row = 0; !done(); ++row) {
      const double y = region.lo.y + half + static_cast<double>(row) * dy;
      if (y + half > region.hi.y + slack) break;
      const double x0 = region.lo.x + half + (hex && row % 2 ? 0.5 * s : 0.0);
      for (long long col = 0; !done(); ++col) {
        const double x = x0 + static_cast<double>(col) * s;
        if (x + half > region.hi.x + slack) break;
        const double r = next_radius();
        if (pk.fits({x, y}, r, true)) place({x, y}, r);
      }
    }
  }
  if (wanted >= 0 && res.count < wanted) {
    scene.blocks.resize(static_cast<std::size_t>(res.first_id));  // leave the scene as it was
    throw SceneError("only " + std::to_string(res.count) + " of the " + std::to_string(wanted) +
                         " discs asked for fit in the region",
                     listed ? "radii" : "count");
  }
  return res;
}

}  // namespace dem
