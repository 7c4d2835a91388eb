// Small helpers shared by the benchmark programs: their command lines and their statistics.
// Rationale: every bench takes a few positional numbers and a few "--name value" options or
// "--switch"es, and reports medians of repeated runs; one parser and one median instead of a
// hand-written loop in each program.
#pragma once
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace bench {

// The middle value (the mean of the two middle ones for an even count); 0 for none.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

class Args {
 public:
  explicit Args(std::string usage) : usage_(std::move(usage)) {}
  // "--name VALUE"
  Args& option(const char* name, std::function<void(const char*)> set) {
    options_.push_back({name, std::move(set), true});
    return *this;
  }
  Args& option(const char* name, int& v) {
    return option(name, [&v](const char* s) { v = std::atoi(s); });
  }
  Args& option(const char* name, std::string& v) {
    return option(name, [&v](const char* s) { v = s; });
  }
  // "--name", no value
  Args& flag(const char* name, bool& v, bool value = true) {
    options_.push_back({name, [&v, value](const char*) { v = value; }, false});
    return *this;
  }
  // The next positional argument (in the order declared).
  Args& positional(int& v) {
    positionals_.push_back([&v](const char* s) { v = std::atoi(s); });
    return *this;
  }
  // False (after printing the usage, or what is missing) on an unknown or incomplete argument.
  bool parse(int argc, char** argv) const {
    std::size_t next = 0;
    for (int a = 1; a < argc; ++a) {
      const std::string k = argv[a];
      auto o = std::find_if(options_.begin(), options_.end(),
                            [&](const Option& x) { return k == x.name; });
      if (o != options_.end()) {
        if (o->value && a + 1 >= argc) {
          std::fprintf(stderr, "%s needs a value\nusage: %s\n", k.c_str(), usage_.c_str());
          return false;
        }
        o->set(o->value ? argv[++a] : nullptr);
      } else if (next < positionals_.size() &&
                 (k.empty() || k[0] != '-' || k.size() == 1 || (k[1] >= '0' && k[1] <= '9'))) {
        positionals_[next++](argv[a]);
      } else {
        std::fprintf(stderr, "usage: %s\n", usage_.c_str());
        return false;
      }
    }
    return true;
  }

 private:
  struct Option {
    std::string name;
    std::function<void(const char*)> set;
    bool value;
  };
  std::string usage_;
  std::vector<Option> options_;
  std::vector<std::function<void(const char*)>> positionals_;
};

}  // namespace bench
