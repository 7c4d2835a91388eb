// The scene -> Lua writer (see scene_writer.hpp).
#include "scene_writer.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

namespace sand::lua {

std::string lua_number(double v) {
  if (std::isinf(v)) return v > 0 ? "math.huge" : "-math.huge";
  if (std::isnan(v)) return "(0/0)";
  if (v == 0.0) return std::signbit(v) ? "-0.0" : "0";
  char buf[40];
  if (std::abs(v) < 1e15 && std::floor(v) == v) {  // integral: no exponent ("2650", not "2.65e+03")
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 32 || c == 127) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03d", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

bool identifier(const std::string& s) {
  static const std::set<std::string> reserved = {
      "and",   "break", "do",    "else", "elseif", "end",    "false",  "for",    "function", "goto",
      "if",    "in",    "local", "nil",  "not",    "or",     "repeat", "return", "then",     "true",
      "until", "while", "scene", "sand", "math",   "string", "table",  "print",  "require"};
  if (s.empty() || s.size() > 40 || reserved.count(s)) return false;
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_')) return false;
  return true;
}

std::string vec(dem::Vec2 p) {
  return "{" + lua_number(p.x) + ", " + lua_number(p.y) + "}";
}

std::string points(const std::vector<dem::Vec2>& pts) {
  std::string out = "{";
  for (std::size_t k = 0; k < pts.size(); ++k) out += (k ? ", " : "") + vec(pts[k]);
  return out + "}";
}

class Writer {
 public:
  explicit Writer(const dem::Scene& s) : s_(s) {}

  std::string run(const std::string& title) {
    o_ << "-- " << (title.empty() ? std::string("Scene") : title)
       << ", written by the SAND workbench.\n"
       << "-- Run it with `sand-run FILE --time T` or open it in `sand`.\n\n";
    settings();
    materials();
    if (!s_.walls.empty()) o_ << "\n-- Walls\n";
    for (const dem::WallSpec& w : s_.walls) wall(w);
    if (!s_.blocks.empty()) o_ << "\n-- Blocks\n";
    for (const dem::BlockSpec& b : s_.blocks) block(b);
    fluid();
    probes();
    o_ << "\nreturn scene\n";
    return o_.str();
  }

 private:
  void settings() {
    const dem::Settings& st = s_.settings;
    o_ << "local scene = sand.scene {\n";
    o_ << "  gravity = " << vec(st.gravity) << ",\n";
    if (st.dt > 0.0) o_ << "  dt = " << lua_number(st.dt) << ",\n";
    o_ << "  dt_safety = " << lua_number(st.dt_safety) << ",\n";
    if (st.thickness != 1.0) o_ << "  thickness = " << lua_number(st.thickness) << ",\n";
    o_ << "  damping = { kind = \"" << dem::to_string(st.damping) << "\"";
    switch (st.damping) {
      case dem::DampingKind::None:
        break;
      case dem::DampingKind::Local:
        o_ << ", alpha = " << lua_number(st.damping_value);
        break;
      case dem::DampingKind::Viscous:
        o_ << ", c = " << lua_number(st.damping_value);
        break;
      case dem::DampingKind::Adaptive:
        o_ << ", ratio = " << lua_number(st.damping_value);
        break;
    }
    o_ << " },\n";
    o_ << "  search = \"" << dem::to_string(st.search) << "\",\n";
    if (st.domain)
      o_ << "  domain = {" << lua_number(st.domain->lo.x) << ", " << lua_number(st.domain->lo.y)
         << ", " << lua_number(st.domain->hi.x) << ", " << lua_number(st.domain->hi.y) << "},\n";
    if (st.seed != 0) o_ << "  seed = " << st.seed << ",\n";
    if (st.margin > 0.0) o_ << "  margin = " << lua_number(st.margin) << ",\n";
    if (st.reorder_every != 0) o_ << "  reorder_every = " << st.reorder_every << ",\n";
    o_ << "}\n";
  }

  void materials() {
    if (!s_.materials.empty())
      o_ << "\n-- Materials (a block or wall without one gets the first)\n";
    std::set<std::string> used;
    for (std::size_t k = 0; k < s_.materials.size(); ++k) {
      const dem::Material& m = s_.materials[k];
      std::string var =
          identifier(m.name) && !used.count(m.name) ? m.name : "material" + std::to_string(k + 1);
      while (used.count(var)) var += "_";
      used.insert(var);
      vars_.push_back(var);
      o_ << "local " << var << " = scene:material { name = " << quoted(m.name)
         << ", density = " << lua_number(m.density) << ", kn = " << lua_number(m.kn);
      if (m.kt >= 0.0) o_ << ", kt = " << lua_number(m.kt);
      o_ << ",\n    friction = " << lua_number(m.friction)
         << ", restitution = " << lua_number(m.restitution);
      if (m.rolling != 0.0) o_ << ", rolling = " << lua_number(m.rolling);
      if (m.cohesion != 0.0) o_ << ", cohesion = " << lua_number(m.cohesion);
      if (m.rolling_damping != 0.0) o_ << ", rolling_damping = " << lua_number(m.rolling_damping);
      o_ << " }\n";
    }
  }

  std::string material(int m) const {
    if (m <= 0 || m >= static_cast<int>(vars_.size())) return {};
    return ", material = " + vars_[m];
  }

  void wall(const dem::WallSpec& w) {
    switch (w.kind) {
      case dem::WallKind::Segment:
        o_ << "scene:segment { from = " << vec(w.points.at(0)) << ", to = " << vec(w.points.at(1));
        break;
      case dem::WallKind::Polyline:
        o_ << "scene:polyline { points = " << points(w.points);
        if (w.closed) o_ << ", closed = true";
        break;
      case dem::WallKind::Arc:
        o_ << "scene:arc { center = " << vec(w.center) << ", radius = " << lua_number(w.radius)
           << ", from = " << lua_number(w.from_deg) << ", to = " << lua_number(w.to_deg);
        break;
      case dem::WallKind::Spline:
        o_ << "scene:spline { points = " << points(w.points) << ",\n    boundary = ";
        if (w.boundary.natural)
          o_ << "\"natural\"";
        else
          o_ << "{ start_angle = " << lua_number(w.boundary.start_angle_deg)
             << ", end_angle = " << lua_number(w.boundary.end_angle_deg) << " }";
        o_ << ", max_curvature = " << lua_number(w.max_curvature);
        break;
    }
    o_ << material(w.material);
    if (!(w.velocity == dem::Vec2{})) o_ << ", velocity = " << vec(w.velocity);
    if (std::isfinite(w.remove_at)) o_ << ", remove_at = " << lua_number(w.remove_at);
    o_ << " }\n";
  }

  void fluid() {
    if (!s_.fluid) return;
    const dem::FluidSpec& f = *s_.fluid;
    o_ << "\n-- Pore fluid\nscene:fluid { level = " << lua_number(f.level)
       << ", density = " << lua_number(f.density) << ", viscosity = " << lua_number(f.viscosity)
       << ",\n    velocity = " << vec(f.velocity) << ", drag = \"" << dem::to_string(f.drag)
       << "\"";
    if (f.drag != dem::DragLaw::Linear) o_ << ", cd = " << lua_number(f.cd);
    if (f.drag != dem::DragLaw::Quadratic) o_ << ", linear = " << lua_number(f.linear);
    o_ << " }\n";
  }

  void probes() {
    const dem::ProbeSpecs& p = s_.probes;
    if (!p.any()) return;
    const std::string every = p.every > 0 ? ", every = " + std::to_string(p.every) : "";
    o_ << "\n-- Probes\n";
    for (const dem::StationSpec& st : p.stations) {
      o_ << "scene:station { name = " << quoted(st.name) << ", from = " << vec(st.from)
         << ", to = " << vec(st.to);
      if (st.width > 0.0) o_ << ", width = " << lua_number(st.width);
      if (st.layer > 0.0) o_ << ", layer = " << lua_number(st.layer);
      o_ << every << " }\n";
    }
    if (!p.tracked.empty()) {
      o_ << "scene:track { id = {";
      for (std::size_t k = 0; k < p.tracked.size(); ++k) o_ << (k ? ", " : "") << p.tracked[k];
      o_ << "}" << every << " }\n";
    }
    if (p.front) {
      const dem::FrontSpec& f = p.front_spec;
      o_ << "scene:front { origin = " << vec(f.origin) << ", direction = " << vec(f.direction)
         << ", percentile = " << lua_number(f.percentile) << ", gap = " << lua_number(f.gap);
      if (f.bin > 0.0) o_ << ", bin = " << lua_number(f.bin);
      o_ << every << " }\n";
    }
    if (p.segregation) {
      const dem::SegregationSpec& g = p.segregation_spec;
      o_ << "scene:segregation { bands = " << g.bands;
      if (g.split > 0.0) o_ << ", split = " << lua_number(g.split);
      o_ << every << " }\n";
    }
  }

  void block(const dem::BlockSpec& b) {
    if (b.kind == dem::BlockKind::Disc)
      o_ << "scene:disc { x = " << lua_number(b.position.x) << ", y = " << lua_number(b.position.y)
         << ", radius = " << lua_number(b.radius);
    else
      o_ << "scene:polygon { vertices = " << points(b.vertices);
    o_ << material(b.material);
    if (b.density >= 0.0) o_ << ", density = " << lua_number(b.density);
    if (!(b.velocity == dem::Vec2{})) o_ << ", velocity = " << vec(b.velocity);
    if (b.spin != 0.0) o_ << ", spin = " << lua_number(b.spin);
    if (b.angle != 0.0) o_ << ", angle = " << lua_number(b.angle);
    o_ << " }\n";
  }

  const dem::Scene& s_;
  std::ostringstream o_;
  std::vector<std::string> vars_;
};

}  // namespace

std::string write_scene_lua(const dem::Scene& scene, const std::string& title) {
  return Writer(scene).run(title);
}

}  // namespace sand::lua
