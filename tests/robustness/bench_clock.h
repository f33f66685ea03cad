#pragma once

// Timing for the benchmark (raster_bench): wall time, and the processor time of the whole process
// (all its threads, llvmpipe's rasterizer thread included), which other programs on a busy
// machine disturb far less.

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

namespace kit_test {

struct bench_time {
  double wall_ms = 0, cpu_ms = 0;
};

class bench_stopwatch {
public:
  bench_stopwatch() : wall(std::chrono::steady_clock::now()), cpu(process_ms()) {}
  bench_time elapsed() const {
    const std::chrono::duration<double, std::milli> w = std::chrono::steady_clock::now() - wall;
    return {w.count(), process_ms() - cpu};
  }

private:
  static double process_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
  }
  std::chrono::steady_clock::time_point wall;
  double cpu;
};

// The median of each, taken separately.
inline bench_time median(std::vector<bench_time> runs) {
  auto mid = [&](double bench_time::*field) {
    std::vector<double> v;
    for (const bench_time& r : runs) v.push_back(r.*field);
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return {mid(&bench_time::wall_ms), mid(&bench_time::cpu_ms)};
}

}  // namespace kit_test
