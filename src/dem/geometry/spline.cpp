// Cubic splines (natural or clamped, Thomas solve) and their cutting into pieces (see spline.hpp).
#include "geometry/spline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem {

CubicSpline1D::CubicSpline1D(std::vector<double> s, std::vector<double> f, bool clamped, double d0,
                             double dn)
    : s_(std::move(s)), f_(std::move(f)), m_(s_.size(), 0.0) {
  const int n = static_cast<int>(s_.size());
  if (n < 2 || f_.size() != s_.size()) throw std::invalid_argument("spline needs two points");
  // Tridiagonal system for the second derivatives m_i (Thomas algorithm, O(n)).
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 0.0), r(n, 0.0);
  for (int i = 1; i < n - 1; ++i) {
    const double h0 = s_[i] - s_[i - 1], h1 = s_[i + 1] - s_[i];
    a[i] = h0 / 6.0;
    b[i] = (h0 + h1) / 3.0;
    c[i] = h1 / 6.0;
    r[i] = (f_[i + 1] - f_[i]) / h1 - (f_[i] - f_[i - 1]) / h0;
  }
  if (clamped) {
    const double h0 = s_[1] - s_[0], hn = s_[n - 1] - s_[n - 2];
    b[0] = h0 / 3.0;
    c[0] = h0 / 6.0;
    r[0] = (f_[1] - f_[0]) / h0 - d0;
    a[n - 1] = hn / 6.0;
    b[n - 1] = hn / 3.0;
    r[n - 1] = dn - (f_[n - 1] - f_[n - 2]) / hn;
  }
  for (int i = 1; i < n; ++i) {
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    r[i] -= w * r[i - 1];
  }
  m_[n - 1] = r[n - 1] / b[n - 1];
  for (int i = n - 2; i >= 0; --i) m_[i] = (r[i] - c[i] * m_[i + 1]) / b[i];
}

int CubicSpline1D::interval(double s) const {
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  int i = static_cast<int>(it - s_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(s_.size()) - 2);
}

double CubicSpline1D::value(double s) const {
  const int i = interval(s);
  const double h = s_[i + 1] - s_[i], A = (s_[i + 1] - s) / h, B = (s - s_[i]) / h;
  return A * f_[i] + B * f_[i + 1] +
         ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * h * h / 6.0;
}

double CubicSpline1D::d1(double s) const {
  const int i = interval(s);
  const double h = s_[i + 1] - s_[i], A = (s_[i + 1] - s) / h, B = (s - s_[i]) / h;
  return (f_[i + 1] - f_[i]) / h - (3 * A * A - 1) / 6.0 * h * m_[i] +
         (3 * B * B - 1) / 6.0 * h * m_[i + 1];
}

double CubicSpline1D::d2(double s) const {
  const int i = interval(s);
  const double h = s_[i + 1] - s_[i], A = (s_[i + 1] - s) / h, B = (s - s_[i]) / h;
  return A * m_[i] + B * m_[i + 1];
}

void CubicSpline1D::eval(int i, double s, double& f, double& f1, double& f2) const {
  const double h = s_[i + 1] - s_[i], A = (s_[i + 1] - s) / h, B = (s - s_[i]) / h;
  f = A * f_[i] + B * f_[i + 1] +
      ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * h * h / 6.0;
  f1 = (f_[i + 1] - f_[i]) / h - (3 * A * A - 1) / 6.0 * h * m_[i] +
       (3 * B * B - 1) / 6.0 * h * m_[i + 1];
  f2 = A * m_[i] + B * m_[i + 1];
}

namespace {
bool strictly_increasing_x(const std::vector<Vec2>& p) {
  for (size_t i = 1; i < p.size(); ++i)
    if (!(p[i].x > p[i - 1].x)) return false;
  return true;
}
std::vector<double> params(const std::vector<Vec2>& p, bool by_x) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 0; i < p.size(); ++i)
    s[i] = by_x ? p[i].x : (i == 0 ? 0.0 : s[i - 1] + norm(p[i] - p[i - 1]));
  return s;
}
std::vector<double> coord(const std::vector<Vec2>& p, bool want_x) {
  std::vector<double> v;
  for (const Vec2& q : p) v.push_back(want_x ? q.x : q.y);
  return v;
}
}  // namespace

CubicSpline2D::CubicSpline2D(const std::vector<Vec2>& p, bool clamped, double a0, double a1)
    : by_x_(strictly_increasing_x(p) && (!clamped || (std::cos(a0) > 1e-9 && std::cos(a1) > 1e-9))),
      x_(params(p, by_x_), coord(p, true), clamped, by_x_ ? 1.0 : std::cos(a0),
         by_x_ ? 1.0 : std::cos(a1)),
      y_(params(p, by_x_), coord(p, false), clamped, by_x_ ? std::tan(a0) : std::sin(a0),
         by_x_ ? std::tan(a1) : std::sin(a1)) {}

Vec2 CubicSpline2D::point(double s) const {
  return {x_.value(s), y_.value(s)};
}
Vec2 CubicSpline2D::d1(double s) const {
  return {x_.d1(s), y_.d1(s)};
}
Vec2 CubicSpline2D::d2(double s) const {
  return {x_.d2(s), y_.d2(s)};
}
void CubicSpline2D::eval(double s, Vec2& p, Vec2& d1, Vec2& d2) const {
  const int i = x_.interval(s);  // both coordinates share the knots
  x_.eval(i, s, p.x, d1.x, d2.x);
  y_.eval(i, s, p.y, d1.y, d2.y);
}
double CubicSpline2D::curvature(double s) const {
  const Vec2 a = d1(s), b = d2(s);
  const double sp = norm(a);
  return sp > 0.0 ? cross(a, b) / (sp * sp * sp) : 0.0;
}

SplineCut cut_spline(const CubicSpline2D& sp, double max_turn, double min_piece) {
  // Samples: uniform in the parameter within each interval between control points.
  const std::vector<double>& knots = sp.knots();
  const int intervals = static_cast<int>(knots.size()) - 1;
  const int per = std::max(16, (4000 + intervals - 1) / intervals);
  const int samples = per * intervals;
  std::vector<Vec2> pts(samples + 1);
  std::vector<double> ang(samples + 1), par(samples + 1);
  for (int k = 0; k <= samples; ++k) {
    const int iv = std::min(k / per, intervals - 1);
    const double s = k == samples ? knots.back()
                                  : knots[iv] + (knots[iv + 1] - knots[iv]) * (k - iv * per) / per;
    pts[k] = sp.point(s);
    par[k] = s;
    const Vec2 t = sp.d1(s);
    ang[k] = std::atan2(t.y, t.x);
  }
  for (int k = 1; k <= samples; ++k) {  // unwrap
    while (ang[k] - ang[k - 1] > kPi) ang[k] -= 2 * kPi;
    while (ang[k] - ang[k - 1] < -kPi) ang[k] += 2 * kPi;
  }
  // Greedy cut with the running range of the tangent angle over the current piece.
  // A piece's length is its chord's (the straight piece the wall is made of).
  std::vector<int> cuts{0};
  double lo = ang[0], hi = ang[0];
  for (int k = 1; k < samples; ++k) {
    lo = std::min(lo, ang[k]), hi = std::max(hi, ang[k]);
    const double next_range = std::max(hi, ang[k + 1]) - std::min(lo, ang[k + 1]);
    if (next_range > max_turn && norm(pts[k] - pts[cuts.back()]) >= min_piece) {
      cuts.push_back(k);
      lo = hi = ang[k];
    }
  }
  if (cuts.size() > 1 && norm(pts[samples] - pts[cuts.back()]) < min_piece)
    cuts.pop_back();  // merge a short last piece
  cuts.push_back(samples);
  // Pieces, their deviation from the curve and their turning.
  SplineCut cut;
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    const int a = cuts[p], b = cuts[p + 1];
    const Vec2 A = pts[a], ab = pts[b] - A;
    const double l2 = norm2(ab);
    double plo = ang[a], phi = ang[a];
    for (int k = a; k <= b; ++k) {
      const double t = l2 > 0 ? std::clamp(dot(pts[k] - A, ab) / l2, 0.0, 1.0) : 0.0;
      cut.max_deviation = std::max(cut.max_deviation, norm(pts[k] - (A + ab * t)));
      plo = std::min(plo, ang[k]), phi = std::max(phi, ang[k]);
    }
    cut.max_turn = std::max(cut.max_turn, phi - plo);
    cut.points.push_back(A);
    cut.params.push_back(par[a]);
  }
  cut.points.push_back(pts[samples]);
  cut.params.push_back(par[samples]);
  return cut;
}

double closest_parameter(const CubicSpline2D& sp, Vec2 p, double lo, double hi, double guess) {
  double s = std::clamp(guess, lo, hi);
  for (int it = 0; it < 8; ++it) {
    Vec2 q, t, a;
    sp.eval(s, q, t, a);
    const Vec2 d = q - p;
    const double g = dot(d, t), h = dot(t, t) + dot(d, a);
    if (!(h > 0.0)) break;  // not a minimum here: keep the clamped guess
    const double next = std::clamp(s - g / h, lo, hi);
    // Quadratic convergence: once a step is below 1e-9 of the range, the next error is ~1e-18.
    const bool done = std::abs(next - s) <= 1e-9 * (hi - lo);
    s = next;
    if (done) break;
  }
  return s;
}

}  // namespace dem
