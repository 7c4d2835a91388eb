// sand-run --checkpoint-every N and --restart FILE, as a user runs them: a run of 3000 steps
// and a run of 1500 steps + restart to step 3000 end in the same state bit for bit (a settling
// frictional pile: friction springs loaded at the checkpoint); bad restarts exit with the
// contract's statuses and a message that names the file.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <vector>

#include "cli_helpers.hpp"
#include "simulation.hpp"

namespace fs = std::filesystem;
using test::quote;

namespace {

const char* kPile = R"(
local scene = sand.scene { gravity = {0, -9.81}, damping = { kind = "local", alpha = 0.05 } }
scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:polyline { points = {{-0.1, 0.2}, {-0.1, 0}, {0.1, 0}, {0.1, 0.2}} }
sand.generate { scene = scene, region = {-0.095, 0.001, 0.095, 0.08},
                radius = { min = 0.006, max = 0.009 }, layout = "dense", seed = 2 }
)";

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void check_same(const dem::Simulation& a, const dem::Simulation& b) {
  REQUIRE(a.steps() == b.steps());
  CHECK(a.state_hash() == b.state_hash());
  CHECK(same_bits(a.blocks().x, b.blocks().x));
  CHECK(same_bits(a.blocks().y, b.blocks().y));
  CHECK(same_bits(a.blocks().vx, b.blocks().vx));
  CHECK(same_bits(a.blocks().vy, b.blocks().vy));
  CHECK(same_bits(a.blocks().spin, b.blocks().spin));
}

int loaded_springs(const dem::Simulation& sim) {
  int n = 0;
  for (const dem::ContactInfo& c : sim.contacts()) n += c.ft != 0.0;
  return n;
}

}  // namespace

TEST_CASE("sand-run --checkpoint-every and --restart continue a run bit-identically",
          "[cli][restart]") {
  test::Dir d("cli_restart");
  for (const std::string& tail :
       {std::string("return scene\n"),
        std::string("local sim = scene:simulate()\nsim:run { steps = 100000 }\n")}) {
    INFO(tail);
    for (const char* o : {"all", "half", "rest", "time"}) fs::remove_all(d / o);
    const std::string scene = d.file("pile.lua", std::string(kPile) + tail);
    // The whole run (a self-driving script is capped by --steps).
    const auto all = test::sand_run(
        d, quote(scene) + " --steps 3000 --checkpoint-every 1500 -q --out " + quote(d / "all"));
    INFO(all.out << all.err);
    REQUIRE(all.status == 0);
    // The first half, then a restart to step 3000.
    const auto half = test::sand_run(
        d, quote(scene) + " --steps 1500 --checkpoint-every 1500 -q --out " + quote(d / "half"));
    REQUIRE(half.status == 0);
    REQUIRE(fs::exists(d / "half/checkpoint.sandck"));
    CHECK(!fs::exists(d / "half/checkpoint.sandck.tmp"));
    const dem::Simulation mid = dem::Simulation::read_checkpoint(d / "half/checkpoint.sandck");
    CHECK(mid.steps() == 1500);
    CHECK(loaded_springs(mid) > 30);
    const auto rest = test::sand_run(d, "--restart " + quote(d / "half/checkpoint.sandck") +
                                            " --steps 3000 --checkpoint-every 1500 -q --out " +
                                            quote(d / "rest"));
    INFO(rest.out << rest.err);
    REQUIRE(rest.status == 0);
    CHECK(fs::exists(d / "rest/stats.csv"));
    CHECK(fs::exists(d / "rest/frames/000000.vtp"));
    const dem::Simulation a = dem::Simulation::read_checkpoint(d / "all/checkpoint.sandck");
    const dem::Simulation b = dem::Simulation::read_checkpoint(d / "rest/checkpoint.sandck");
    CHECK(a.steps() == 3000);
    check_same(a, b);
    // --time T: the restart ends at the step the whole run for T ends at.
    const double t = 3000 * mid.dt();
    const auto timed =
        test::sand_run(d, "--restart " + quote(d / "half/checkpoint.sandck") + " --time " +
                              std::to_string(t * (1 - 1e-9)) +
                              " --checkpoint-every 1500 -q --out " + quote(d / "time"));
    REQUIRE(timed.status == 0);
    check_same(a, dem::Simulation::read_checkpoint(d / "time/checkpoint.sandck"));
  }
}

TEST_CASE("sand-run --restart: bad uses exit 2, damaged checkpoints exit 1 naming the file",
          "[cli][restart]") {
  test::Dir d("cli_restart_bad");
  const std::string scene = d.file("pile.lua", std::string(kPile) + "return scene\n");
  REQUIRE(test::sand_run(
              d, quote(scene) + " --steps 20 --checkpoint-every 10 -q --out " + quote(d / "out"))
              .status == 0);
  const std::string ck = d / "out/checkpoint.sandck";
  REQUIRE(dem::Simulation::read_checkpoint(ck).steps() == 20);
  // Usage mistakes: status 2.
  for (const std::string& args :
       {"--restart " + quote(ck),                                    // no --steps / --time
        "--restart " + quote(d / "missing.sandck") + " --steps 10",  // no such file
        quote(scene) + " --restart " + quote(ck) + " --steps 10",    // a scene and a checkpoint
        quote(scene) + " --steps 10 --checkpoint-every 0",           // not a positive count
        quote(scene) + " --steps 10 --checkpoint-every x", std::string("--steps 10")}) {
    INFO(args);
    const auto r = test::sand_run(d, args + " -q --out " + quote(d / "o2"));
    CHECK(r.status == 2);
    CHECK(!r.err.empty());
  }
  // Damaged files: status 1, the message names the file and what is wrong.
  const std::string good = test::read_text(ck);
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 4);
  const std::pair<std::string, std::string> cases[] = {
      {good.substr(0, good.size() / 2), "exceeds the file"},
      {flipped, "checksum mismatch"},
      {"", "truncated"},
      {"local scene = sand.scene {}\n", "not a SAND checkpoint"},
  };
  for (const auto& [bytes, what] : cases) {
    INFO(what);
    const std::string bad = d.file("bad.sandck", bytes);
    const auto r =
        test::sand_run(d, "--restart " + quote(bad) + " --steps 30 -q --out " + quote(d / "o3"));
    CHECK(r.status == 1);
    CHECK(r.err.rfind(bad + ": ", 0) == 0);
    CHECK(r.err.find(what) != std::string::npos);
  }
}
