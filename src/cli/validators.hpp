// Checks of sand-run's command-line values, with plain messages: "--every: expected a whole
// number >= 1, not '0'" instead of CLI11's "Value 0 not in range 0.000000 to 1.79e308".
#pragma once
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace sand::cli {

// A whole number in [lo, hi].
inline CLI::Validator whole_number(long long lo, long long hi = 1'000'000'000'000'000'000ll) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        long long v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi)
          return "expected a whole number >= " + std::to_string(lo) + ", not '" + s + "'";
        return {};
      },
      "INT>=" + std::to_string(lo), "whole number");
}

// A finite number of seconds > 0.
inline CLI::Validator seconds() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || !(v > 0.0))
          return "expected a time in seconds > 0, not '" + s + "'";
        return {};
      },
      "SECONDS>0", "seconds");
}

}  // namespace sand::cli
