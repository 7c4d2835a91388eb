// Polygon blocks (PBlock): mass properties against closed forms, validation, the deterministic
// rotation, the contact geometry of each feature (disc-polygon, vertex and corner against walls,
// Feng's area overlap: gradient, continuity), checkpoints, VTK output.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "geometry/polygon_overlap.hpp"
#include "io/binary_io.hpp"
#include "io/checkpoint.hpp"
#include "io/vtk_writer.hpp"
#include "model/generate_polygons.hpp"
#include "model/shapes.hpp"
#include "polygon_helpers.hpp"
#include "world.hpp"

using namespace dem;

namespace {
ConvexPolygon make(const std::vector<Vec2>& v) {
  return polygon_from_vertices(v);
}
std::string rejection(const std::vector<Vec2>& v) {
  Scene s;
  s.add_material(test::material(2500, 1e6));
  test::polygon(s, v);
  try {
    Simulation sim(s);
  } catch (const SceneError& e) {
    return e.key + ": " + e.what();
  }
  return "accepted";
}
Scene no_gravity(double kn = 1e6, double mu = 0.0, double e = 1.0) {
  Scene s;
  s.settings.gravity = {0, 0};
  s.add_material(test::material(2500, kn, mu, e));
  return s;
}
}  // namespace

TEST_CASE("polygon mass properties match the closed forms", "[polygon]") {
  SECTION("a right triangle, either winding") {
    const double a = 0.3, b = 0.2;
    for (bool ccw : {true, false}) {
      std::vector<Vec2> v{{1, 2}, {1 + a, 2}, {1, 2 + b}};
      if (!ccw) std::swap(v[1], v[2]);
      const ConvexPolygon p = make(v);
      CHECK(p.area == Approx(a * b / 2).epsilon(1e-13));
      CHECK(p.centroid.x == Approx(1 + a / 3).epsilon(1e-13));
      CHECK(p.centroid.y == Approx(2 + b / 3).epsilon(1e-13));
      CHECK(p.polar ==
            Approx(p.area * (a * a + b * b) / 18).epsilon(1e-12));         // J/A = (a^2+b^2+c^2)/36
      CHECK(cross(p.local[1] - p.local[0], p.local[2] - p.local[1]) > 0);  // stored CCW
    }
  }
  SECTION("a square, turned") {
    const double L = 0.1;
    const ConvexPolygon p = make(test::rect(L, L, {0.3, -0.2}, 0.5));
    CHECK(p.area == Approx(L * L).epsilon(1e-13));
    CHECK(p.polar == Approx(L * L * L * L / 6).epsilon(1e-12));
    CHECK(p.bounding_radius == Approx(L / std::sqrt(2.0)).epsilon(1e-13));
  }
  SECTION("regular n-gons: A = n R^2 sin(2pi/n) / 2, J = A R^2 (2 + cos(2pi/n)) / 6") {
    const double R = 0.05;
    for (int n = 3; n <= 16; ++n) {
      const ConvexPolygon p = make(test::ngon(n, R, {2, 3}, 0.1 * n));
      const double t = 2 * kPi / n, A = 0.5 * n * R * R * std::sin(t);
      CHECK(p.area == Approx(A).epsilon(1e-12));
      CHECK(p.polar == Approx(A * R * R * (2 + std::cos(t)) / 6).epsilon(1e-12));
      CHECK(p.centroid.x == Approx(2).epsilon(1e-12));
      CHECK(p.bounding_radius == Approx(R).epsilon(1e-12));
    }
  }
  SECTION("the block arrays: mass = rho A t, I = rho J t, radius = bounding radius") {
    Scene s = no_gravity();
    s.settings.thickness = 0.5;
    test::polygon(s, test::ngon(6, 0.05, {1, 1}));
    Simulation sim(s);
    const ConvexPolygon p = make(test::ngon(6, 0.05, {1, 1}));
    const BlockArrays& B = sim.blocks();
    CHECK(B.kind[0] == static_cast<std::uint8_t>(BlockKind::Polygon));
    CHECK(B.mass[0] == Approx(2500 * p.area * 0.5).epsilon(1e-13));
    CHECK(1.0 / B.inv_inertia[0] == Approx(2500 * p.polar * 0.5).epsilon(1e-13));
    CHECK(B.radius[0] == Approx(0.05).epsilon(1e-12));
    CHECK(B.x[0] == Approx(1.0).epsilon(1e-12));
  }
}

TEST_CASE("degenerate or non-convex polygons are refused, naming vertices", "[polygon]") {
  CHECK(rejection({{0, 0}, {1, 0}}).rfind("vertices: ", 0) == 0);
  CHECK(rejection({{0, 0}, {1, 0}, {2, 0}}).find("collinear") != std::string::npos);
  CHECK(rejection({{0, 0}, {0, 0}, {1, 1}}).find("coincide") != std::string::npos);
  CHECK(rejection({{0, 0}, {1, 0}, {0.2, 0.2}, {0, 1}}).find("convex") !=
        std::string::npos);  // arrow
  const auto star = test::ngon(5, 1.0);
  CHECK(rejection({star[0], star[2], star[4], star[1], star[3]}).find("vertices: ") ==
        0);  // pentagram
  CHECK(rejection({{0, 0}, {1, 0}, {1, 1}, {0, 1}}) == "accepted");
  // Collinear vertices are dropped: a square with mid-edge points is a square.
  const ConvexPolygon p = make({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}, {0, 0.5}});
  CHECK(p.local.size() == 4);
  CHECK(p.area == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("our sine and cosine match the C library's", "[polygon]") {
  double worst = 0.0;
  for (int k = -20000; k <= 20000; ++k) {
    const double a = k * 0.00731;
    double s, c;
    sin_cos(a, s, c);
    worst = std::max({worst, std::abs(s - std::sin(a)), std::abs(c - std::cos(a))});
  }
  CHECK(worst < 4e-16);
}

TEST_CASE("a disc on a polygon's edge or vertex: one contact, kn * overlap along the normal",
          "[polygon]") {
  const double r = 0.01, d = 1e-4;
  for (bool vertex : {false, true}) {
    Scene s = no_gravity(1e5);
    test::polygon(s, test::rect(0.1, 0.1));
    const Vec2 dir = vertex ? Vec2{1, 1} / std::sqrt(2.0) : Vec2{0, 1};
    const Vec2 touch = vertex ? Vec2{0.05, 0.05} : Vec2{0.01, 0.05};
    test::disc(s, touch.x + dir.x * (r - d), touch.y + dir.y * (r - d), r);
    Simulation sim(s);
    const auto c = sim.contacts();
    REQUIRE(c.size() == 1);
    CHECK(c[0].fn == Approx(1e5 * d).epsilon(1e-9));
    CHECK(std::abs(c[0].nx * dir.x + c[0].ny * dir.y) == Approx(1.0).epsilon(1e-12));
    const BlockArrays& B = sim.blocks();
    CHECK(B.fx[1] == Approx(1e5 * d * dir.x).margin(1e-12));
    CHECK(B.fy[1] == Approx(1e5 * d * dir.y).epsilon(1e-9));
    CHECK(std::abs(B.torque[1]) < 1e-15);  // the normal force on the disc passes through its centre
    // On the polygon: the opposite force, with the torque of the contact point's lever.
    CHECK(B.fy[0] == Approx(-B.fy[1]).epsilon(1e-12));
    CHECK(B.torque[0] ==
          Approx(cross(Vec2{c[0].x, c[0].y}, Vec2{-B.fx[1], -B.fy[1]})).margin(1e-12));
  }
}

TEST_CASE("a polygon lying on a floor has two vertex contacts; on a wall's corner, one",
          "[polygon]") {
  const double d = 1e-4, L = 0.1;
  {
    Scene s = no_gravity(1e5);
    test::segment(s, {-1, 0}, {1, 0});
    test::polygon(s, test::rect(L, L, {0.2, L / 2 - d}));
    Simulation sim(s);
    const auto c = sim.contacts();
    REQUIRE(c.size() == 2);
    for (const auto& k : c) CHECK(k.fn == Approx(1e5 * d).epsilon(1e-9));
    CHECK(std::abs(sim.blocks().torque[0]) < 1e-9);
  }
  {
    Scene s = no_gravity(1e5);
    test::polyline(s, {{-1, 0}, {0, 0}, {0, -1}});  // a box's outer corner at the origin
    test::polygon(s, test::rect(L, L, {0.02, L / 2 - d}));
    Simulation sim(s);
    const auto c = sim.contacts();
    REQUIRE(c.size() == 2);  // its left vertex on the top face and the corner under its bottom
    CHECK(c[0].fn + c[1].fn == Approx(2e5 * d).epsilon(1e-9));
  }
  const double t = std::tan(10 * kPi / 180);
  {  // a smooth ridge (20 degrees, one group): only its joint touches a flat face
    Scene s = no_gravity(1e5);
    test::polyline(s, {{-1, -t}, {0, 0}, {1, -t}});
    test::polygon(s, test::rect(L, L, {0.01, L / 2 - d}));
    Simulation sim(s);
    const auto c = sim.contacts();
    REQUIRE(c.size() == 1);
    CHECK(c[0].fn == Approx(1e5 * d).epsilon(1e-9));
    CHECK(c[0].ny == Approx(1.0).epsilon(1e-12));
  }
  {  // a smooth valley: the face's two corners touch the slopes, the joint does not
    Scene s = no_gravity(1e5);
    test::polyline(s, {{-1, t}, {0, 0}, {1, t}});
    test::polygon(s, test::rect(L, L, {0.0, 0.05 * t + L / 2 - d}));
    Simulation sim(s);
    const auto c = sim.contacts();
    REQUIRE(c.size() == 2);
    for (const auto& k : c) CHECK(k.fn == Approx(1e5 * d * std::cos(10 * kPi / 180)).epsilon(1e-6));
  }
}

TEST_CASE("Feng's area overlap: S, chord and midpoint; its force is the potential's gradient",
          "[polygon]") {
  const double L = 0.1, d = 0.002;
  const auto a = test::rect(L, L, {0, 0});
  SECTION("face to face") {
    const auto b = test::rect(L, L, {0.03, L - d});
    const AreaOverlap ov = area_overlap(a.data(), 4, b.data(), 4, 1e-12);
    REQUIRE(ov.touching);
    CHECK(ov.area == Approx(d * (L - 0.03)).epsilon(1e-9));
    // The chord runs from b's left side on a's top (-0.02, L/2) to b's bottom on a's right side
    // (L/2, L/2 - d): g = R_-90 (B - A), pointing from b into a; the force acts at its midpoint.
    CHECK(ov.g.x == Approx(-d).epsilon(1e-9));
    CHECK(ov.g.y == Approx(-(L - 0.03)).epsilon(1e-9));
    CHECK(ov.point.x == Approx(0.015).epsilon(1e-9));
    CHECK(ov.point.y == Approx(L / 2 - d / 2).epsilon(1e-9));
  }
  SECTION("F = -grad w for w = S^2/2: dS/dx, dS/dy, dS/dtheta") {
    for (int k = 0; k < 20; ++k) {
      const double ang = 0.37 * k, off = 0.01 * (k % 7) - 0.03;
      auto pose = [&](double x, double y, double t) { return test::ngon(5, 0.06, {x, y}, t); };
      const double x = off, y = 0.095 - 0.001 * (k % 5), h = 1e-7;
      auto S = [&](double dx, double dy, double dt) {
        const auto b = pose(x + dx, y + dy, ang + dt);
        return area_overlap(a.data(), 4, b.data(), 5, 1e-12).area;
      };
      const auto b = pose(x, y, ang);
      const AreaOverlap ov = area_overlap(a.data(), 4, b.data(), 5, 1e-12);
      if (!ov.touching) continue;
      const Vec2 c = make(b).centroid;  // the ngon's centroid is its centre (x, y)
      CHECK((S(h, 0, 0) - S(-h, 0, 0)) / (2 * h) == Approx(ov.g.x).margin(1e-6));
      CHECK((S(0, h, 0) - S(0, -h, 0)) / (2 * h) == Approx(ov.g.y).margin(1e-6));
      CHECK((S(0, 0, h) - S(0, 0, -h)) / (2 * h) == Approx(cross(ov.point - c, ov.g)).margin(1e-7));
    }
  }
  SECTION("vertex-vertex and edge-edge: the force grows from zero, continuously, no NaN") {
    struct Path {
      std::vector<Vec2> base, b;
      Vec2 step;
    };
    const auto diamond = test::rect(L, L, {}, kPi / 4);
    const std::vector<Path> paths{
        {a, test::rect(L, L, {0.0, L + 1e-4}), {0, -1e-6}},  // face onto face
        {diamond,
         test::rect(L, L, {0.0, L * std::sqrt(2.0) + 1e-4}, kPi / 4),
         {0, -1e-6}},                                              // corner onto corner
        {a, test::rect(L, L, {L + 1e-4, L - 0.001}), {-1e-6, 0}},  // corner past corner
    };
    for (const Path& p : paths) {
      std::vector<Vec2> b = p.b;
      double prev = 0.0, worst_jump = 0.0, peak = 0.0;
      for (int k = 0; k < 4000; ++k) {
        for (Vec2& v : b) v += p.step;
        const AreaOverlap ov = area_overlap(p.base.data(), 4, b.data(), 4, 1e-12);
        const double f = ov.touching ? ov.area * norm(ov.g) : 0.0;  // |F| / k
        REQUIRE(std::isfinite(f));
        REQUIRE(std::isfinite(ov.point.x + ov.point.y + ov.g.x + ov.g.y));
        worst_jump = std::max(worst_jump, std::abs(f - prev));
        peak = std::max(peak, f), prev = f;
      }
      CHECK(peak > 0.0);
      CHECK(worst_jump < 0.01 * peak);
    }
  }
  SECTION("sliding through collinear side edges: only the potential's own kink, 2 d / L of Fn") {
    // S = d (L - |x|) for a square sliding by x over an equal one at depth d: dS/dx jumps by
    // 2d at x = 0, where the overlap's sides lie on both squares (weight 1/2: dS/dx = 0).
    double worst = 0.0;
    for (int k = -100; k <= 100; ++k) {
      const double x = 1e-5 * k;
      const auto b = test::rect(L, L, {x, L - d});
      const AreaOverlap ov = area_overlap(a.data(), 4, b.data(), 4, 1e-12);
      REQUIRE(ov.touching);
      const double expect = k == 0 ? 0.0 : (k < 0 ? d : -d);
      worst = std::max(worst, std::abs(ov.g.x - expect));
      CHECK(ov.area == Approx(d * (L - std::abs(x))).epsilon(1e-9));
    }
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("checkpoints carry polygons and restart bit-identically; version 1 files still load",
          "[polygon]") {
  Scene s;
  s.add_material(test::material(2500, 1e6, 0.5, 0.5));
  test::polyline(s, {{-0.3, 0.5}, {-0.3, 0}, {0.3, 0}, {0.3, 0.5}});
  for (int k = 0; k < 6; ++k)
    test::polygon(s, test::ngon(4 + k % 3, 0.04, {-0.2 + 0.08 * k, 0.06 + 0.02 * k}, 0.3 * k));
  test::disc(s, 0.0, 0.3, 0.02);
  Simulation a(s);
  a.run(300);
  const std::string path = "test_polygon.sandck";
  a.write_checkpoint(path);
  Simulation b = Simulation::read_checkpoint(path);
  a.run(500), b.run(500);
  CHECK(a.state_hash() == b.state_hash());
  CHECK(b.world().s.shapes.size() == 6);
  std::remove(path.c_str());

  // A disc-only checkpoint written as version 1 (no polygon section) reads as before.
  Scene d;
  d.add_material(test::material(2500, 1e6, 0.5, 0.5));
  test::segment(d, {-1, 0}, {1, 0});
  test::disc(d, 0, 0.01, 0.01);
  Simulation c(d);
  c.run(50);
  Scene sc = c.scene();
  sc.blocks.clear();
  std::vector<char> bytes = io::encode_checkpoint(sc, c.world().s);
  // Layout: magic (8), version (4), body length (8), body, checksum (8); the v2 section is the
  // last 2 + 15 + 18 arrays of the body (shape offsets {0} hold one int, the others are empty).
  // The version 3 tail follows: one material's rolling damping (8), no fluid (1), two empty
  // rolling-history arrays (8 + 8).
  const std::size_t v2 = 8 + 4 + 8 * 34, v3 = 8 + 1 + 8 + 8;
  std::vector<char> body(bytes.begin() + 20, bytes.end() - 8 - v2 - v3);
  io::Writer w;
  for (char ch : {'S', 'A', 'N', 'D', 'C', 'K', '\0', '\0'}) w.pod(ch);
  w.pod<std::uint32_t>(1), w.vec(body), w.pod<std::uint64_t>(io::fnv1a(body.data(), body.size()));
  Scene rs;
  State st;
  io::decode_checkpoint(w.data(), rs, st);
  CHECK(st.blocks.size() == 1);
  CHECK(st.shapes.size() == 0);
}

TEST_CASE("VTK: polygons are a second piece of polys; a disc-only file has one piece",
          "[polygon]") {
  Scene s = no_gravity();
  test::disc(s, 0.5, 0.5, 0.01);
  test::polygon(s, test::ngon(5, 0.03));
  test::polygon(s, test::ngon(3, 0.03, {0.2, 0}));
  Simulation sim(s);
  io::write_blocks_vtp(sim, "test_polygon.vtp");
  std::ifstream f("test_polygon.vtp");
  std::stringstream text;
  text << f.rdbuf();
  const std::string t = text.str();
  CHECK(t.find("NumberOfPoints=\"1\" NumberOfVerts=\"1\"") != std::string::npos);
  CHECK(t.find("NumberOfPoints=\"8\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
               "NumberOfPolys=\"2\"") != std::string::npos);
  std::remove("test_polygon.vtp");
}

TEST_CASE("generate_polygons: random convex polygons, non-overlapping, the same for a seed",
          "[polygon]") {
  auto base = [] {
    Scene s;
    s.add_material(test::material(2500, 1e6, 0.5, 0.5));
    test::segment(s, {0, 0.05}, {1, 0.05});  // a wall across the region
    test::disc(s, 0.5, 0.5, 0.05);           // and a block already there
    return s;
  };
  PolygonGenerateSpec g;
  g.region = {{0, 0}, {1, 1}};
  g.vertices_min = 4, g.vertices_max = 7;
  g.r_min = 0.02, g.r_max = 0.03;
  g.layout = Layout::Hexagonal;
  g.seed = 7;
  Scene a = base(), b = base();
  const GenerateResult ra = generate_polygons(a, g);
  generate_polygons(b, g);
  REQUIRE(ra.count > 200);
  CHECK(ra.first_id == 1);
  std::vector<std::vector<Vec2>> world;
  int sizes[8] = {};
  for (int k = ra.first_id; k < ra.first_id + ra.count; ++k) {
    const BlockSpec& p = a.blocks[k];
    REQUIRE(p.kind == BlockKind::Polygon);
    CHECK(p.vertices == b.blocks[k].vertices);  // bit-identical for the seed
    const ConvexPolygon c = make(p.vertices);   // convex, valid
    const int n = static_cast<int>(c.local.size());
    REQUIRE((n >= 4 && n <= 7));
    ++sizes[n];
    for (const Vec2& v : p.vertices) {
      CHECK((v.x >= 0 && v.x <= 1 && v.y >= 0 && v.y <= 1));
      CHECK(v.y > 0.05);  // never across the wall
    }
    std::vector<Vec2> w = c.local;
    for (Vec2& v : w) v += c.centroid;
    CHECK(polygon_distance({0.5, 0.5}, w.data(), n).sd >= 0.05);  // clear of the disc
    world.push_back(std::move(w));
  }
  for (int n = 4; n <= 7; ++n) CHECK(sizes[n] > 20);  // every vertex count drawn
  for (std::size_t i = 0; i < world.size(); ++i)
    for (std::size_t j = i + 1; j < world.size(); ++j)
      CHECK_FALSE(area_overlap(world[i].data(), static_cast<int>(world[i].size()), world[j].data(),
                               static_cast<int>(world[j].size()), 0.0)
                      .touching);
  // Another seed, another scene; a count; too many asked for.
  Scene c = base();
  g.seed = 8;
  generate_polygons(c, g);
  CHECK(c.blocks[5].vertices != a.blocks[5].vertices);
  Scene d = base();
  g.count = 10;
  CHECK(generate_polygons(d, g).count == 10);
  g.count = 100000;
  try {
    generate_polygons(d, g);
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(e.key == "count");
  }
  Simulation sim(a);  // and they simulate
  CHECK(sim.blocks().size() == a.blocks.size());
}
