// VTK XML writers (see vtk_writer.hpp); polygons are a second piece of polys in the blocks file.
#include "io/vtk_writer.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "geometry/polygon.hpp"
#include "simulation.hpp"
#include "world.hpp"

namespace dem::io {

std::string base64(const void* data, std::size_t n) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const unsigned char* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 2 < n; k += 3) {
    const unsigned v = (p[k] << 16) | (p[k + 1] << 8) | p[k + 2];
    out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (k + 1 == n) {
    const unsigned v = p[k] << 16;
    out += t[v >> 18], out += t[(v >> 12) & 63], out += "==";
  } else if (k + 2 == n) {
    const unsigned v = (p[k] << 16) | (p[k + 1] << 8);
    out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
  }
  return out;
}

namespace {
template <class T>
std::string encoded(const std::vector<T>& v) {
  // VTK "binary" inline data: a UInt32 byte count, then the bytes, all base64-encoded.
  std::vector<unsigned char> buf(4 + v.size() * sizeof(T));
  const std::uint32_t bytes = static_cast<std::uint32_t>(v.size() * sizeof(T));
  std::memcpy(buf.data(), &bytes, 4);
  if (!v.empty()) std::memcpy(buf.data() + 4, v.data(), bytes);
  return base64(buf.data(), buf.size());
}

template <class T>
const char* vtk_type();
template <>
const char* vtk_type<double>() {
  return "Float64";
}
template <>
const char* vtk_type<std::int32_t>() {
  return "Int32";
}

template <class T>
void array(std::ostream& o, const char* name, int comps, const std::vector<T>& v) {
  o << "<DataArray type=\"" << vtk_type<T>() << "\" Name=\"" << name << "\" NumberOfComponents=\""
    << comps << "\" format=\"binary\">" << encoded(v) << "</DataArray>\n";
}

void save(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error("cannot write " + path);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + path);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write " + path);
}

const char* kHeader =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
    "byte_order=\"LittleEndian\" "
    "header_type=\"UInt32\">\n<PolyData>\n";

// One piece: points with the blocks' data; discs as vertices (glyph them by `radius`), polygons
// as polys whose points are their vertices (radius 0 there, so a glyph filter draws nothing).
struct PieceData {
  std::vector<double> pts, vel, disp, radius, angle, spin, y0;
  std::vector<std::int32_t> id, mat, conn, offs;
  void point(const BlockArrays& B, std::size_t k, Vec2 p, double r) {
    pts.insert(pts.end(), {p.x, p.y, 0.0});
    vel.insert(vel.end(), {B.vx[k], B.vy[k], 0.0});
    disp.insert(disp.end(), {B.x[k] - B.x0[k], B.y[k] - B.y0[k], 0.0});
    radius.push_back(r), angle.push_back(B.angle[k]), spin.push_back(B.spin[k]),
        y0.push_back(B.y0[k]);
    id.push_back(B.id[k]), mat.push_back(B.material[k]);
  }
  void write(std::ostream& o, bool polys) const {
    const std::size_t np = radius.size(), nc = offs.size();
    o << "<Piece NumberOfPoints=\"" << np << "\" NumberOfVerts=\"" << (polys ? 0 : nc)
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << (polys ? nc : 0)
      << "\">\n";
    o << "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    array(o, "radius", 1, radius);
    array(o, "velocity", 3, vel);
    array(o, "displacement", 3, disp);
    array(o, "angle", 1, angle);
    array(o, "spin", 1, spin);
    array(o, "id", 1, id);
    array(o, "material", 1, mat);
    array(o, "initial_height", 1, y0);
    o << "</PointData>\n<Points>\n";
    array(o, "Points", 3, pts);
    o << "</Points>\n" << (polys ? "<Polys>\n" : "<Verts>\n");
    array(o, "connectivity", 1, conn);
    array(o, "offsets", 1, offs);
    o << (polys ? "</Polys>\n" : "</Verts>\n") << "</Piece>\n";
  }
};
}  // namespace

void write_blocks_vtp(const Simulation& sim, const std::string& path) {
  const BlockArrays& B = sim.blocks();
  const ShapeStore& S = sim.world().s.shapes;
  const std::size_t n = B.size();
  PieceData discs, polys;
  bool any_polygon = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (B.shape[k] < 0) {
      discs.point(B, k, {B.x[k], B.y[k]}, B.radius[k]);
      discs.conn.push_back(static_cast<std::int32_t>(discs.offs.size()));
      discs.offs.push_back(static_cast<std::int32_t>(discs.offs.size() + 1));
      continue;
    }
    any_polygon = true;
    double sn, cs;
    sin_cos(B.angle[k], sn, cs);
    const int s = B.shape[k];
    for (int v = S.offset[s]; v < S.offset[s + 1]; ++v) {
      polys.conn.push_back(static_cast<std::int32_t>(polys.radius.size()));
      polys.point(B, k, Vec2{B.x[k], B.y[k]} + rotate(S.local[v], sn, cs), 0.0);
    }
    polys.offs.push_back(static_cast<std::int32_t>(polys.conn.size()));
  }
  std::ostringstream o;
  o << kHeader;
  discs.write(o, false);
  if (any_polygon) polys.write(o, true);  // a second piece (a disc-only scene has none)
  o << "</PolyData>\n</VTKFile>\n";
  save(path, o.str());
}

void write_walls_vtp(const Simulation& sim, const std::string& path) {
  const WallPieces& W = sim.walls();
  std::vector<double> pts;
  std::vector<std::int32_t> conn, offs, ids;
  for (std::size_t w = 0; w < W.wall_lines.size(); ++w) {
    if (!sim.wall_alive(static_cast<int>(w))) continue;
    for (const Vec2& p : W.wall_lines[w]) {
      conn.push_back(static_cast<std::int32_t>(pts.size() / 3));
      pts.push_back(p.x), pts.push_back(p.y), pts.push_back(0.0);
    }
    offs.push_back(static_cast<std::int32_t>(conn.size()));
    ids.push_back(static_cast<std::int32_t>(w));
  }
  std::ostringstream o;
  o << kHeader << "<Piece NumberOfPoints=\"" << pts.size() / 3
    << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << offs.size()
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<CellData Scalars=\"wall\">\n";
  array(o, "wall", 1, ids);
  o << "</CellData>\n<Points>\n";
  array(o, "Points", 3, pts);
  o << "</Points>\n<Lines>\n";
  array(o, "connectivity", 1, conn);
  array(o, "offsets", 1, offs);
  o << "</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  save(path, o.str());
}

void write_pvd(const std::string& path, const std::vector<SeriesEntry>& entries) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<Collection>\n";
  char t[64];
  for (const SeriesEntry& e : entries) {
    std::snprintf(t, sizeof t, "%.9g", e.time);
    o << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << e.blocks_file << "\"/>\n";
    o << "<DataSet timestep=\"" << t << "\" part=\"1\" file=\"" << e.walls_file << "\"/>\n";
  }
  o << "</Collection>\n</VTKFile>\n";
  save(path, o.str());
}

}  // namespace dem::io
