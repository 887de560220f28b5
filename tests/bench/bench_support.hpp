// What a bench_*.cpp file can hook into build/swivel_bench's main()
// (bench_main.cpp). A file with plain BENCHMARK()s needs none of this; a file
// that must prepare data, check it, or print a comparison after the run adds
// a Suite at namespace scope:
//
//   const bool registered = swivel::bench::add_suite({"name", setup, summary});
//
// setup runs once before any benchmark, untimed; it may register benchmarks
// (benchmark::RegisterBenchmark) and print its checks. summary runs after
// all benchmarks with the median times of those that ran.
#pragma once

#include <functional>
#include <map>
#include <string>

namespace swivel::bench {

// Per-call time of one benchmark: the median over --benchmark_repetitions,
// or the single run's time without repetitions.
struct Timing {
  double real_ns = 0;
  double cpu_ns = 0;
  long long repetitions = 1;
};
using Timings = std::map<std::string, Timing>;  // by benchmark name

struct Suite {
  std::string name;
  std::function<bool()> setup;  // false: the check failed, swivel_bench exits 1
  std::function<void(const Timings&)> summary;
};

bool add_suite(Suite suite);

}  // namespace swivel::bench
