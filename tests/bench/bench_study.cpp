// Seed 000's study at full size: the map set (13 fixed ψ + 1 band + "some ψ"
// + "constant ψ" over a 101×101 grid × 36 path points) and the placement
// search (51×51 grid, the planner at 2° in every cell). One iteration each:
// they take seconds.
#include <benchmark/benchmark.h>

#include "analysis/studies/feasibility_map.hpp"
#include "analysis/studies/placement.hpp"
#include "analysis/io/study_file.hpp"
#include "analysis/studies/study_results.hpp"
#include "meshes/collision/study_environment.hpp"

namespace {

using namespace swivel;

void BM_Seed000MapSet(benchmark::State& state) {
  const Study st = load_study("seed000");
  for (auto _ : state) {
    const FeasibilityMaps m =
        feasibility_maps(st.robot, st.path, st.configurations, st.reference, st.map_grid, st.map_psi, st.map_bands());
    benchmark::DoNotOptimize(m.some_psi.data());
  }
  state.counters["cells"] = st.map_grid.cells();
  state.counters["maps"] = double(st.map_psi.size() + st.map_bands_study.size() + 2);
}
BENCHMARK(BM_Seed000MapSet)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_Seed000Placement51x51(benchmark::State& state) {
  const Study st = load_study("seed000");
  PlannerSettings coarse = st.planner;
  coarse.resolution_rad = st.placement_resolution_rad;
  for (auto _ : state) {
    const Placement p = best_placement(st.robot, st.path, st.configurations, st.reference, st.metric, coarse,
                                       st.placement_grid, st.placement_lambda);
    benchmark::DoNotOptimize(p.best);
  }
  state.counters["cells"] = st.placement_grid.cells();
}
BENCHMARK(BM_Seed000Placement51x51)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// The whole shipped study (`swivel study`'s run_study) as the seed poses it
// (joint limits only) and in its cell (issue 15: table, wall, self-collision,
// min_condition, plus the joint-limits-only answers it gives beside them).
void BM_Seed000StudyJointLimitsOnly(benchmark::State& state) {
  const Study st = as_posed(load_study("seed000"));
  for (auto _ : state) {
    const StudyResults r = run_study(st);
    benchmark::DoNotOptimize(r.maps.some_psi.data());
  }
}
BENCHMARK(BM_Seed000StudyJointLimitsOnly)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_Seed000StudyInItsCell(benchmark::State& state) {
  Study st = load_study("seed000");
  st.collision = study_environment(st);  // the built-in model's collision meshes, once
  for (auto _ : state) {
    const StudyResults r = run_study(st);
    benchmark::DoNotOptimize(r.maps.some_psi.data());
  }
}
BENCHMARK(BM_Seed000StudyInItsCell)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
