// Cubic splines through control points and their cutting into straight pieces (LWall).
// Rationale: the thesis's SPLINE routine. Parametrised by x where x strictly increases (so a
// cubic y(x) with clamped ends is reproduced exactly), by chord length otherwise (a bed may
// fold back). Natural or clamped ends; the tridiagonal system is solved in O(n) (Thomas).
// Pieces are cut so that each turns by at most `max_turn` radians (kappa * L <= max_turn);
// a minimum piece length wins over that rule; the largest deviation from the curve is reported.
#pragma once
#include <vector>

#include "geometry/vec2.hpp"

namespace dem {

// A 1D cubic spline s -> f(s) through (s_i, f_i).
class CubicSpline1D {
 public:
  // clamped: first derivatives d0, dn at the ends; otherwise natural (f'' = 0 at ends).
  CubicSpline1D(std::vector<double> s, std::vector<double> f, bool clamped, double d0, double dn);
  double value(double s) const;
  double d1(double s) const;
  double d2(double s) const;
  double s_begin() const { return s_.front(); }
  double s_end() const { return s_.back(); }
  const std::vector<double>& knots() const { return s_; }
  int interval(double s) const;
  // Value and first and second derivatives at s in interval i (one knot lookup for all three).
  void eval(int i, double s, double& f, double& f1, double& f2) const;

 private:
  std::vector<double> s_, f_, m_;  // m_: second derivatives at the knots
};

class CubicSpline2D {
 public:
  // boundary angles in radians (used when clamped).
  CubicSpline2D(const std::vector<Vec2>& points, bool clamped, double start_angle,
                double end_angle);
  Vec2 point(double s) const;
  Vec2 d1(double s) const;
  Vec2 d2(double s) const;
  void eval(double s, Vec2& p, Vec2& d1, Vec2& d2) const;  // all three, one knot lookup
  double curvature(double s) const;                        // signed, 1/m
  double s_begin() const { return x_.s_begin(); }
  double s_end() const { return x_.s_end(); }
  bool by_x() const { return by_x_; }
  const std::vector<double>& knots() const { return x_.knots(); }  // parameter at the points

 private:
  bool by_x_ = false;
  CubicSpline1D x_, y_;
};

struct SplineCut {
  std::vector<Vec2> points;    // polyline vertices (pieces = points.size() - 1)
  std::vector<double> params;  // the curve's parameter at each vertex
  double max_deviation = 0.0;  // m, largest distance from the curve to its piece
  double max_turn = 0.0;       // rad, largest turning of the curve over one piece
};

// Cuts the curve where the next sample would turn the current piece by more than max_turn
// (rad), unless the piece is still shorter than min_piece (m); a last piece shorter than
// min_piece is merged into the one before. The curve is sampled at least 16 times per interval
// between control points (and 4000 times in all); the cut is O(samples).
SplineCut cut_spline(const CubicSpline2D& sp, double max_turn, double min_piece);

// The point of the curve closest to p for parameters in [lo, hi], by Newton's method on
// (S(s) - p) . S'(s) = 0 from `guess` (clamped to the range). Converges in a few iterations when
// the range turns little (a piece of a cut: at most max_turn). Returns the parameter.
double closest_parameter(const CubicSpline2D& sp, Vec2 p, double lo, double hi, double guess);

}  // namespace dem
