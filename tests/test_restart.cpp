// Restarts: a run of N steps and a run of N/2 steps + checkpoint + read + N/2 steps end in
// the same state, bit for bit (state hash, and every block's position, velocity, angle and
// spin compared bitwise), with contact history in play (friction springs loaded in a settling
// pile), for discs and polygons, with moving and timed walls and every damping kind. Damaged
// files (truncated, a flipped byte, a wrong version, empty, not a checkpoint) are refused with
// a message; an interrupted write (a stale .tmp) leaves the previous checkpoint loadable.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/binary_io.hpp"
#include "io/checkpoint.hpp"
#include "model/generate.hpp"
#include "model/generate_polygons.hpp"
#include "polygon_helpers.hpp"
#include "world.hpp"

using namespace dem;
namespace fs = std::filesystem;

namespace {

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() /
          ("sand_test_restart_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// A box of three segments with a frictional material (restitution 0.5: a dashpot too).
Scene box_scene(DampingKind damping, double value) {
  Scene s;
  s.add_material(test::material(2650, 1e6, 0.5, 0.5));
  test::polyline(s, {{-0.2, 0.4}, {-0.2, 0}, {0.2, 0}, {0.2, 0.4}});
  s.settings.damping = damping;
  s.settings.damping_value = value;
  return s;
}

Scene disc_pile(DampingKind damping = DampingKind::None, double value = 0.0) {
  Scene s = box_scene(damping, value);
  GenerateSpec g;
  g.region = {-0.19, 0.001, 0.19, 0.15};
  g.r_min = 0.008, g.r_max = 0.012;
  g.layout = Layout::Dense;
  g.seed = 3;
  generate_discs(s, g);
  return s;
}

Scene polygon_pile() {
  Scene s = box_scene(DampingKind::Local, 0.1);
  PolygonGenerateSpec g;
  g.region = {-0.19, 0.001, 0.19, 0.2};
  g.r_min = 0.015, g.r_max = 0.02;
  g.layout = Layout::Hexagonal;
  g.seed = 5;
  generate_polygons(s, g);
  test::disc(s, 0.0, 0.3, 0.015);  // a disc among them: disc-polygon contacts too
  return s;
}

// Loaded friction springs: touching pairs (block-block and block-wall) whose tangential force
// is not zero.
int loaded_springs(const Simulation& sim) {
  int n = 0;
  for (const ContactInfo& c : sim.contacts())
    if (c.ft != 0.0) ++n;
  return n;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void require_same_state(const Simulation& a, const Simulation& b) {
  REQUIRE(a.steps() == b.steps());
  CHECK(std::memcmp(&a.world().s.time, &b.world().s.time, sizeof(double)) == 0);
  CHECK(a.state_hash() == b.state_hash());
  const BlockArrays &A = a.blocks(), &B = b.blocks();
  REQUIRE(A.size() == B.size());
  CHECK(bitwise_equal(A.id, B.id));
  CHECK(bitwise_equal(A.x, B.x));
  CHECK(bitwise_equal(A.y, B.y));
  CHECK(bitwise_equal(A.vx, B.vx));
  CHECK(bitwise_equal(A.vy, B.vy));
  CHECK(bitwise_equal(A.angle, B.angle));
  CHECK(bitwise_equal(A.spin, B.spin));
  const Energy ea = a.energy(), eb = b.energy();
  CHECK(std::memcmp(&ea, &eb, sizeof(Energy)) == 0);
  CHECK(a.contact_count() == b.contact_count());
}

// Runs `scene` for 2 * half steps straight, and for half steps + checkpoint + read + half steps;
// returns the loaded springs at the checkpoint.
int check_restart(const Scene& scene, std::uint64_t half, const std::string& name) {
  Simulation straight(scene);
  straight.run(2 * half);

  Simulation first(scene);
  first.run(half);
  const int springs = loaded_springs(first);
  const std::string path = temp_path(name + ".sandck");
  first.write_checkpoint(path);
  Simulation second = Simulation::read_checkpoint(path);
  std::remove(path.c_str());
  CHECK(second.steps() == half);
  CHECK(second.state_hash() == first.state_hash());
  second.run(half);
  require_same_state(straight, second);
  // The writer's own continuation agrees too (reading changed nothing it relies on).
  first.run(half);
  CHECK(first.state_hash() == straight.state_hash());
  return springs;
}

std::vector<char> slurp(const std::string& path) {
  return io::read_file(path);
}

void spit(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The message read_checkpoint refuses `bytes` with (empty if it loaded).
std::string refusal(const std::vector<char>& bytes, const std::string& name) {
  const std::string path = temp_path(name);
  spit(path, bytes);
  std::string msg;
  try {
    Simulation::read_checkpoint(path);
  } catch (const io::FormatError& e) {
    msg = e.what();
    CHECK(msg.rfind(path + ": ", 0) == 0);  // names the file
  }
  std::remove(path.c_str());
  return msg;
}

}  // namespace

TEST_CASE("restart: a settling frictional disc pile continues bit-identically", "[restart]") {
  const Scene pile = disc_pile();
  const int springs = check_restart(pile, 1500, "discs");
  INFO("loaded friction springs at the checkpoint: " << springs);
  CHECK(springs > 50);  // the history matters: many tangential springs carry force
}

TEST_CASE("restart: polygons (and a disc among them) continue bit-identically", "[restart]") {
  const Scene pile = polygon_pile();
  Simulation probe(pile);
  REQUIRE(probe.world().polygons);
  INFO("dt = " << probe.dt() << " s");
  const int springs = check_restart(pile, 6000, "polygons");
  INFO("loaded friction springs at the checkpoint: " << springs);
  CHECK(springs > 10);
}

TEST_CASE("restart: a moving wall and a timed wall continue bit-identically", "[restart]") {
  Scene s = disc_pile(DampingKind::Local, 0.05);
  // A piston pushing the pile from the left, and a lid that goes away after the checkpoint.
  WallSpec piston;
  piston.kind = WallKind::Segment;
  piston.points = {{-0.199, 0.005}, {-0.199, 0.3}};
  piston.velocity = {0.05, 0.0};
  s.add_wall(piston);
  WallSpec lid;
  lid.kind = WallKind::Segment;
  lid.points = {{-0.2, 0.16}, {0.2, 0.16}};
  Simulation probe(s);
  const double half_time = 1200 * probe.dt();
  lid.remove_at = 1.5 * half_time;  // removed during the second half, after the restart
  s.add_wall(lid);
  Simulation check(s);
  const auto effects = check.effects();
  REQUIRE(std::find(effects.begin(), effects.end(), "moving walls") != effects.end());
  REQUIRE(std::find(effects.begin(), effects.end(), "timed walls") != effects.end());
  const int springs = check_restart(s, 1200, "walls");
  CHECK(springs > 50);
  // The lid went away in both, the piston moved in both.
  Simulation done = Simulation::read_checkpoint([&] {
    Simulation a(s);
    a.run(2400);
    const std::string p = temp_path("walls_end.sandck");
    a.write_checkpoint(p);
    return p;
  }());
  CHECK(!done.wall_alive(2));
  CHECK(done.world().s.wall_offset[1].x == Approx(0.05 * done.time()).epsilon(1e-9));
  std::remove(temp_path("walls_end.sandck").c_str());
}

TEST_CASE("restart: local, viscous and adaptive damping continue bit-identically", "[restart]") {
  for (const auto& [kind, value] :
       {std::pair{DampingKind::Local, 0.3}, std::pair{DampingKind::Viscous, 5.0},
        std::pair{DampingKind::Adaptive, 0.5}}) {
    INFO(to_string(kind));
    const Scene pile = disc_pile(kind, value);
    Simulation probe(pile);
    const auto effects = probe.effects();
    REQUIRE(std::find(effects.begin(), effects.end(), to_string(kind) + " damping") !=
            effects.end());
    CHECK(check_restart(pile, 1000, "damping_" + to_string(kind)) > 20);
  }
}

TEST_CASE("restart: spatial re-ordering and the reference searches continue bit-identically",
          "[restart]") {
  Scene reorder = disc_pile(DampingKind::Local, 0.1);
  reorder.settings.reorder_every = 700;  // a re-ordering in each half
  CHECK(check_restart(reorder, 1000, "reorder") > 20);
  {  // ... a real one: the stage is in the pipeline, and it moves the blocks in memory
    Simulation sim(reorder);
    const auto effects = sim.effects();
    REQUIRE(std::find(effects.begin(), effects.end(), "reorder") != effects.end());
    const std::vector<std::int32_t> start = sim.blocks().id;  // the scene's order
    sim.run(1);  // the first step re-orders too (a scene may list its blocks in any order)
    CHECK(sim.blocks().id != start);
    sim.run(698);
    const std::vector<std::int32_t> before = sim.blocks().id;
    sim.run(1);
    CHECK(sim.blocks().id != before);
    std::vector<std::int32_t> sorted = sim.blocks().id, was = before;
    std::sort(sorted.begin(), sorted.end()), std::sort(was.begin(), was.end());
    CHECK(sorted == was);  // a permutation of the same ids
    CHECK(sorted == start);
  }
  for (const SearchMethod m : {SearchMethod::Grid, SearchMethod::AllPairs}) {
    INFO(to_string(m));
    Scene s = disc_pile(DampingKind::Local, 0.1);
    s.settings.search = m;
    CHECK(check_restart(s, 1000, "search_" + to_string(m)) > 20);
  }
}

TEST_CASE("restart: damaged files are refused with a message, never a crash", "[restart]") {
  Simulation sim(disc_pile());
  sim.run(200);
  const std::string path = temp_path("good.sandck");
  sim.write_checkpoint(path);
  const std::vector<char> good = slurp(path);
  std::remove(path.c_str());
  REQUIRE(good.size() > 1000);
  CHECK(refusal(good, "copy.sandck").empty());

  CHECK(refusal({}, "empty.sandck").find("truncated") != std::string::npos);
  const std::string text = "local scene = sand.scene {}\nreturn scene\n";
  CHECK(refusal(std::vector<char>(text.begin(), text.end()), "text.sandck")
            .find("not a SAND checkpoint") != std::string::npos);
  for (std::size_t cut :
       {std::size_t{4}, std::size_t{10}, std::size_t{19}, good.size() / 2, good.size() - 1}) {
    INFO("truncated to " << cut << " bytes");
    const std::string msg =
        refusal(std::vector<char>(good.begin(), good.begin() + cut), "cut.sandck");
    CHECK((msg.find("truncated") != std::string::npos ||
           msg.find("exceeds the file") != std::string::npos ||
           msg.find("bad magic") != std::string::npos));
  }
  // A flipped byte anywhere in the body: the checksum catches it.
  for (std::size_t at : {std::size_t{20}, std::size_t{100}, good.size() / 3, good.size() - 9}) {
    INFO("byte " << at << " flipped");
    std::vector<char> bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    CHECK(refusal(bad, "flip.sandck").find("checksum mismatch") != std::string::npos);
  }
  // In the checksum itself, too.
  std::vector<char> sum = good;
  sum.back() = static_cast<char>(sum.back() ^ 1);
  CHECK(refusal(sum, "sum.sandck").find("checksum mismatch") != std::string::npos);
  // A version from the future.
  std::vector<char> future = good;
  const std::uint32_t v = 99;
  std::memcpy(future.data() + 8, &v, sizeof v);
  CHECK(refusal(future, "future.sandck").find("version 99 is not supported") != std::string::npos);
  // Extra bytes after the checksum.
  std::vector<char> longer = good;
  longer.push_back('x');
  CHECK(refusal(longer, "longer.sandck").find("trailing bytes") != std::string::npos);
  // A missing file.
  CHECK_THROWS_WITH(Simulation::read_checkpoint(temp_path("missing.sandck")),
                    Catch::Contains("cannot open"));
}

TEST_CASE("restart: an interrupted write leaves the previous checkpoint loadable", "[restart]") {
  Simulation sim(disc_pile());
  sim.run(100);
  const std::string path = temp_path("atomic.sandck");
  sim.write_checkpoint(path);
  const std::uint64_t at_100 = sim.state_hash();
  // A crash in the middle of the next write: half of a newer checkpoint lies in PATH.tmp.
  sim.run(100);
  const std::vector<char> newer = io::encode_checkpoint(
      [&] {
        Scene sc = sim.scene();
        sc.blocks.clear();
        return sc;
      }(),
      sim.world().s);
  spit(path + ".tmp", std::vector<char>(newer.begin(), newer.begin() + newer.size() / 2));
  {
    const Simulation back = Simulation::read_checkpoint(path);
    CHECK(back.steps() == 100);
    CHECK(back.state_hash() == at_100);
  }
  // The next write replaces the stale .tmp and then the file, whole.
  sim.write_checkpoint(path);
  CHECK(!fs::exists(path + ".tmp"));
  const Simulation back = Simulation::read_checkpoint(path);
  CHECK(back.steps() == 200);
  CHECK(back.state_hash() == sim.state_hash());
  // A write that cannot complete (its .tmp cannot be created: a folder is in the way) throws
  // and leaves the previous file as it was.
  fs::remove(path + ".tmp");
  fs::create_directory(path + ".tmp");
  sim.run(10);
  CHECK_THROWS(sim.write_checkpoint(path));
  CHECK(Simulation::read_checkpoint(path).steps() == 200);
  fs::remove_all(path + ".tmp");
  std::remove(path.c_str());
}
