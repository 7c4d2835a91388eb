// The fuzzers' corpus (tests/fuzz/corpus/<target>/) as a regression test: every file goes
// through the same entry function as the libFuzzer target, built with the normal compiler.
// Each must come back clean (accepted, or refused with a message), never crash; and the
// corpus must hold both kinds, so the entries' checks are really exercised.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_entries.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> corpus(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(SAND_FUZZ_CORPUS) / target))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<char> bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(f), {});
}

template <class Entry>
void replay(const std::string& target, Entry entry, int min_accepted, int min_refused) {
  const std::vector<fs::path> files = corpus(target);
  REQUIRE(files.size() >= 10);
  int accepted = 0, refused = 0;
  for (const fs::path& p : files) {
    INFO(p.filename().string());
    const std::vector<char> b = bytes_of(p);
    const sand::fuzz::Outcome o = entry(b.data(), b.size());
    if (o.accepted) {
      ++accepted;
    } else {
      ++refused;
      CHECK(!o.message.empty());
    }
  }
  INFO(accepted << " accepted, " << refused << " refused");
  CHECK(accepted >= min_accepted);
  CHECK(refused >= min_refused);
}

}  // namespace

TEST_CASE("fuzz corpus: scene scripts", "[fuzz]") {
  replay("scene", sand::fuzz::scene_script, 5, 5);
}

TEST_CASE("fuzz corpus: checkpoints", "[fuzz]") {
  replay("checkpoint", sand::fuzz::checkpoint, 3, 5);
}
