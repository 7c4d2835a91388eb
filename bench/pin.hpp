// Pinning a benchmark's threads to cores, and which cores there are.
// Rationale: on a virtual machine the cores need not run at the same speed. On this project's
// 2-vCPU machines one vCPU has measured 17 M particle-steps/s while the other ran the same pile
// at 30 M, and the gap moves from one core to the other over minutes. An unpinned one-thread run
// lands on either, so a speed-up over "one thread", or a ratio of two codes run one after the
// other, measures which core each run got as much as the code. The benchmarks therefore pin
// one-thread runs to a named core (and both codes of a side-by-side round to the same core).
// Linux only (sched_setaffinity); elsewhere pin_calling_thread returns false and the benchmarks
// run unpinned (and print no per-core figures).
#pragma once
#include <omp.h>

#include <string>
#include <vector>
#ifdef __linux__
#include <sched.h>
#endif

namespace bench {

// The cores this process may run on, in increasing order (one core 0 where unknown).
inline std::vector<int> allowed_cpus() {
  std::vector<int> cpus;
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) cpus.push_back(c);
#endif
  if (cpus.empty()) cpus.push_back(0);
  return cpus;
}

// Pins the calling thread to `cpus` (one core, or several); false where it cannot.
inline bool pin_calling_thread(const std::vector<int>& cpus) {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) CPU_SET(c, &set);
  return sched_setaffinity(0, sizeof set, &set) == 0;
#else
  (void)cpus;
  return false;
#endif
}

// Pins every thread of an OpenMP team of `threads`: thread t to cpus[t % size] when `one_each`,
// else each to all of `cpus` (free to move, as an ordinary run). The team's threads persist
// between parallel regions (libgomp keeps them), so a later region of that size runs on them.
inline bool pin_team(int threads, const std::vector<int>& cpus, bool one_each) {
  bool ok = true;
#pragma omp parallel num_threads(threads) reduction(&& : ok)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    ok = one_each ? pin_calling_thread({cpus[t % cpus.size()]}) : pin_calling_thread(cpus);
  }
  return ok;
}

// "0,1" for the cores' list.
inline std::string cpu_list(const std::vector<int>& cpus) {
  std::string s;
  for (int c : cpus) s += (s.empty() ? "" : ",") + std::to_string(c);
  return s;
}

}  // namespace bench
