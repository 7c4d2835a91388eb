// Running sand-run (the built binary, SAND_RUN) from tests: a scratch folder and a subprocess
// whose exit status, stdout and stderr come back.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace test {

struct Dir {
  std::filesystem::path path;
  explicit Dir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("sand_test_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~Dir() { std::filesystem::remove_all(path); }
  Dir(const Dir&) = delete;
  Dir& operator=(const Dir&) = delete;
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct RunResult {
  int status = -1;  // exit status; -1 if it did not exit normally (a crash)
  std::string out, err;
};

// `args` is pasted into a shell command line: quote paths with quote().
inline RunResult sand_run(const Dir& d, const std::string& args) {
  const std::string o = d / "stdout.txt", e = d / "stderr.txt";
  const std::string cmd = std::string("'") + SAND_RUN + "' " + args + " >'" + o + "' 2>'" + e + "'";
  const int rc = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(o), r.err = read_text(e);
  return r;
}

inline std::string quote(const std::string& s) {
  return "'" + s + "'";
}

}  // namespace test
