// main() of build/swivel_bench: Google Benchmark's own, plus the suites'
// setup before the run and their summaries after it (bench_support.hpp).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <set>
#include <utility>
#include <vector>

#include "tests/bench/bench_support.hpp"

namespace swivel::bench {
namespace {

std::vector<Suite>& suites() {
  static std::vector<Suite> all;
  return all;
}

// The console table as usual, keeping each benchmark's per-call median
// (or its only run) for the summaries.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  explicit RecordingReporter(OutputOptions opts) : ConsoleReporter(opts) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      std::string name = run.run_name.function_name;
      if (!run.run_name.args.empty()) name += "/" + run.run_name.args;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool single = run.run_type == Run::RT_Iteration && !have_median_.count(name);
      if (!median && !single) continue;
      if (median) have_median_.insert(name);
      const double to_ns = 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit);
      timings_[name] = {run.GetAdjustedRealTime() * to_ns, run.GetAdjustedCPUTime() * to_ns,
                        median ? run.repetitions : 1};
    }
    ConsoleReporter::ReportRuns(runs);
  }

  const Timings& timings() const { return timings_; }

 private:
  Timings timings_;
  std::set<std::string> have_median_;
};

}  // namespace

bool add_suite(Suite suite) {
  suites().push_back(std::move(suite));
  return true;
}

}  // namespace swivel::bench

int main(int argc, char** argv) {
  using namespace swivel::bench;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (const Suite& s : suites()) {
    if (s.setup && !s.setup()) {
      std::cerr << "swivel_bench: setup of suite '" << s.name << "' failed\n";
      return 1;
    }
  }
  std::cout.flush();
  RecordingReporter reporter(isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_ColorTabular
                                                   : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::fflush(stdout);
  for (const Suite& s : suites())
    if (s.summary) s.summary(reporter.timings());
  benchmark::Shutdown();
  return 0;
}
